// How closely poleguard_logplayer keeps the log's clock, on an idle machine: the replay fixture
// (27 messages over 0.8 s) played 5 times at speed 1 onto a bus that stamps each send with the
// monotonic clock; each message's lateness against its schedule from its pass's first, as live
// (the player waits by its tick, the bus by a timeout). Targets, for an idle machine: median within
// 3 ms, worst within 20 ms. system.logplayer_on_private_bus checks only what a busy machine keeps
// (tests/check_replay_timing.cpp: the rate within 5 %, the median within 10 ms).
//   poleguard_logplayer_timing_bench [--check]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>
#include <vector>

#include "poleguard/common/bus.hpp"
#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/logplayer/logplayer_process.hpp"

namespace {
using namespace poleguard;

// Stamps what is published; waits as an idle live bus does (nothing arrives).
class StampingBus : public Bus {
 public:
  void publishBytes(const std::string& channel, const void*, int) override {
    if (channel != "PROCESS_STATUS") sent_us.push_back(steadyClockMicros());  // the player's own report is not the log's
  }
  void subscribe(const std::string&, Handler, int) override {}
  Delivery deliver(int timeout_ms) override {
    std::this_thread::sleep_for(std::chrono::milliseconds(timeout_ms));
    return Delivery::timed_out;
  }
  void watch(int, std::function<void()>) override {}
  void unwatch(int) override {}
  std::int64_t now() const override { return wallClockMicros(); }
  std::vector<std::int64_t> sent_us;
};

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * (v.size() - 1))];
}

}  // namespace

int main(int argc, char** argv) {
  const bool check = argc > 1 && std::strcmp(argv[1], "--check") == 0;
  const std::string log = std::string(POLEGUARD_SOURCE_DIR) + "/tests/fixtures/detector_replay_input.lcmlog";
  constexpr int kLoops = 5;
  std::vector<std::int64_t> logged_us;
  forEachLogEvent(log, [&](const lcm::LogEvent& e) { logged_us.push_back(e.timestamp); });
  PlaybackOptions options;
  options.loops = kLoops;
  Pacing pacing;
  pacing.quiet = true;
  LogplayerProcess player(log, options, pacing);
  StampingBus bus;
  runProcess("logplayer_bench", player, bus);
  // The schedule within each pass: the log's offsets from its first event, from the pass's first send.
  std::vector<double> late_ms;
  for (std::size_t i = 0; i < bus.sent_us.size(); ++i) {
    const std::size_t k = i % logged_us.size(), first = i - k;
    late_ms.push_back(((bus.sent_us[i] - bus.sent_us[first]) - (logged_us[k] - logged_us.front())) * 1e-3);
  }
  if (late_ms.size() != logged_us.size() * kLoops) {
    std::printf("FAILED: %zu messages sent, %zu expected\n", late_ms.size(), logged_us.size() * kLoops);
    return 1;
  }
  // About the median: a constant offset (the first message's own lateness) is not the player's error.
  const double offset = percentile(late_ms, 0.5);
  std::vector<double> error_ms;
  for (double l : late_ms) error_ms.push_back(std::abs(l - offset));
  const double median = percentile(error_ms, 0.5), worst = percentile(error_ms, 1.0);
  const bool met = median <= 3.0 && worst <= 20.0;
  std::printf("logplayer timing: %zu messages in %d passes, error about the median: median %.2f ms, worst %.2f ms; "
              "target median <= 3 ms, worst <= 20 ms on an idle machine: %s\n",
              late_ms.size(), kLoops, median, worst, met ? "met" : "MISSED");
  return check && !met ? 1 : 0;
}
