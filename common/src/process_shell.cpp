#include "poleguard/common/process_shell.hpp"

#include <malloc.h>

#include <chrono>
#include <csignal>
#include <exception>
#include <stdexcept>

#include <spdlog/spdlog.h>

#include "poleguard/common/channels.hpp"
#include "poleguard/process_status_t.hpp"

namespace poleguard {

std::int64_t wallClockMicros() {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

std::int64_t steadyClockMicros() {
  using namespace std::chrono;
  return duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count();
}

std::string warningKind(const std::string& what) {
  std::string kind;
  for (char c : what.substr(0, what.find(':')))
    if (c < '0' || c > '9') kind += c;
  return kind;
}

LogRateLimiter& WarningLimiter::forKind(const std::string& kind) {
  if (auto it = by_kind_.find(kind); it != by_kind_.end()) return it->second;
  if (by_kind_.size() >= kMaxKinds) return others_;
  return by_kind_[kind];
}

void warnLimited(WarningLimiter& limiter, const std::string& what) {
  std::int64_t suppressed = 0;
  if (!limiter.forKind(warningKind(what)).allow(wallClockMicros(), &suppressed)) return;
  if (suppressed > 0) spdlog::warn("({} similar messages suppressed)", suppressed);
  spdlog::warn("{}", what);
}

void keepFreedMemoryForFrames() {
  // Frames come from the heap, not from mmap, and the heap is not trimmed: a steady stream of
  // frames then costs no page faults (they were a fifth of the simulator's time in lockstep).
  mallopt(M_MMAP_THRESHOLD, 64 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
}

namespace {
volatile std::sig_atomic_t g_stop_requested = 0;
extern "C" void onStopSignal(int) { g_stop_requested = 1; }
}  // namespace

void installStopSignalHandlers(bool stop_on_sigpipe) {
  struct sigaction action {};
  action.sa_handler = onStopSignal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  sigaction(SIGHUP, &action, nullptr);
  if (stop_on_sigpipe) sigaction(SIGPIPE, &action, nullptr);
  else signal(SIGPIPE, SIG_IGN);
}

bool stopRequested() { return g_stop_requested != 0; }

bool stopSignalHandlersInstalled() {
  struct sigaction current {};
  sigaction(SIGHUP, nullptr, &current);
  return current.sa_handler == onStopSignal;
}

StatusReporter::StatusReporter(Bus& bus, std::string process_name, std::int64_t period_us)
    : bus_(bus), name_(std::move(process_name)), period_us_(period_us) {}

bool StatusReporter::update(std::int64_t now_us, const std::string& state, const ProcessCounters& counters,
                            bool force) {
  if (!force && last_us_ != 0 && now_us - last_us_ < period_us_) return false;
  last_us_ = now_us;
  process_status_t status;
  status.utime = now_us;
  status.name = name_;
  status.state = state;
  status.received = counters.received;
  status.published = counters.published;
  status.dropped = counters.dropped;
  status.rejected = counters.rejected;
  status.lost = counters.lost;
  bus_.publish(channels::kProcessStatus, status);
  return true;
}

int runProcess(const std::string& name, ProcessNode& node, Bus& bus, double status_period_s) {
  if (!stopSignalHandlersInstalled()) installStopSignalHandlers();
  node.attach(bus);
  StatusReporter status(bus, name, static_cast<std::int64_t>(status_period_s * 1e6));
  while (!stopRequested() && !node.done()) {
    if (bus.deliver(node.tickPeriodMs()) == Bus::Delivery::ended) break;
    node.tick(bus.now());
    status.update(bus.now(), node.state(bus.now()), node.counters());
  }
  node.finish(bus.now());
  status.update(bus.now(), "stopped", node.counters(), true);
  return node.exitCode();
}

int exitCodeOf(const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}

bool LogRateLimiter::allow(std::int64_t now_us, std::int64_t* suppressed) {
  if (now_us - window_start_us_ >= period_us_) {
    window_start_us_ = now_us;
    in_window_ = 0;
  }
  if (in_window_ < burst_) {
    ++in_window_;
    if (suppressed) *suppressed = suppressed_;
    suppressed_ = 0;
    return true;
  }
  ++suppressed_;
  return false;
}

}  // namespace poleguard
