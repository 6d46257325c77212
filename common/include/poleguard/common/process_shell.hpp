#pragma once
// Helpers every process shell shares: running a node on a bus, stop signals, the 1 Hz PROCESS_STATUS
// report and rate-limited logging. Cores never include this.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "poleguard/common/lcm_bus.hpp"
#include "poleguard/common/process_counters.hpp"
#include "poleguard/common/process_node.hpp"

namespace poleguard {

// Wall-clock time in microseconds since the epoch (shells only; cores take time as an argument).
std::int64_t wallClockMicros();
// Monotonic time in microseconds, for timeouts and rates in shells.
std::int64_t steadyClockMicros();

// For processes that pass depth frames (614 KB each): glibc keeps freed memory instead of giving it
// back, so that a frame's buffers are not mapped in afresh (page faults) every frame.
void keepFreedMemoryForFrames();

// SIGINT, SIGTERM and SIGHUP (the terminal or ssh session gone) set a flag that stopRequested()
// reads. SIGPIPE is ignored: a peer that vanishes mid-write makes the write fail (EPIPE) instead of
// killing the process; or, `stop_on_sigpipe`, it stops the process as Ctrl-C does (the launcher, whose
// output piped into `head` is gone). runProcess installs them unless they are already.
void installStopSignalHandlers(bool stop_on_sigpipe = false);
bool stopSignalHandlersInstalled();
bool stopRequested();

// Publishes PROCESS_STATUS at most once per period.
class StatusReporter {
 public:
  StatusReporter(Bus& bus, std::string process_name, std::int64_t period_us = 1'000'000);
  // Publishes if a period has passed since the last report (or `force`). Returns true if it published.
  bool update(std::int64_t now_us, const std::string& state, const ProcessCounters& counters, bool force = false);

 private:
  Bus& bus_;
  std::string name_;
  std::int64_t period_us_;
  std::int64_t last_us_ = 0;
};

// Runs `node` on `bus` until a stop signal, the bus's end (a log's last event) or the node is done:
// attaches it, then delivers and ticks, reports PROCESS_STATUS as `name` every
// `status_period_s` of the bus's clock, and at the end lets it finish and reports "stopped". Returns
// the node's exit code; what the node or the bus throws goes through.
int runProcess(const std::string& name, ProcessNode& node, Bus& bus, double status_period_s = 1.0);

// A main's body: what it throws is logged as an error and the process exits 2 (a bad config, a bus
// that cannot start), as a usage error does.
int exitCodeOf(const std::function<int()>& body);

// Lets through at most `burst` messages per `period_us`, and says how many it held back.
class LogRateLimiter {
 public:
  explicit LogRateLimiter(int burst = 5, std::int64_t period_us = 1'000'000) : burst_(burst), period_us_(period_us) {}
  // True if a message may be logged now; `suppressed` gets how many were held back since the last one.
  bool allow(std::int64_t now_us, std::int64_t* suppressed);

 private:
  int burst_;
  std::int64_t period_us_;
  std::int64_t window_start_us_ = 0;
  int in_window_ = 0;
  std::int64_t suppressed_ = 0;
};

// A LogRateLimiter for each kind of warning, so that a flood of one kind (forged commands, say)
// cannot hide another (a signed but implausible plane). A warning's kind is its text up to the first
// ':' with digits left out ("DEPTH frame 12 rejected: ..." and "DEPTH frame 13 rejected: ..." are one
// kind). At most kMaxKinds kinds are kept; the rest share one limiter.
class WarningLimiter {
 public:
  static constexpr std::size_t kMaxKinds = 64;
  LogRateLimiter& forKind(const std::string& kind);

 private:
  std::map<std::string, LogRateLimiter> by_kind_;
  LogRateLimiter others_;
};
std::string warningKind(const std::string& what);

// Logs `what` as a warning unless its kind's limiter holds it back, saying how many of its kind were
// held back before.
void warnLimited(WarningLimiter& limiter, const std::string& what);

}  // namespace poleguard
