// After a fault at KILL_UTIME (wall clock, us): the robot (SIM_TRUTH, real time) was moving, came
// to rest within ALLOWED_S, and was moving again before KILL + WITHIN_S (WITHIN_S 0: a fault that
// lasts, and the robot must stay at rest to the end of the log). With ZERO_WITHIN_S, a zero
// command must have reached the robot within that long: its wheels began to brake (SIM_TRUTH, a
// frame's resolution), whether the zero came from the controller or from base_driver's stale stop.
//   poleguard_check_fault_stop LOG KILL_UTIME ALLOWED_S WITHIN_S [ZERO_WITHIN_S]
// POLEGUARD_TIMING_SLACK (default 1) multiplies ALLOWED_S and ZERO_WITHIN_S: the sanitized pass sets
// it, its processes running several times slower and stalling on a shared machine; the plain pass
// checks the bounds as given.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>
#include <cstdio>
#include <string>

#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/tool_main.hpp"
#include "poleguard/sim_truth_t.hpp"
#include "poleguard/velocity_command_t.hpp"

namespace {
std::string after(std::int64_t at, std::int64_t kill) {
  return at < 0 ? "never" : std::to_string((at - kill) / 1000) + " ms after";
}
}  // namespace

static int run(int argc, char** argv) {
  if (argc != 5 && argc != 6) {
    std::fprintf(stderr, "usage: %s LOG KILL_UTIME ALLOWED_S WITHIN_S [ZERO_WITHIN_S]\n", argv[0]);
    return 2;
  }
  const std::int64_t kill = std::stoll(argv[2]);
  const char* slack_text = std::getenv("POLEGUARD_TIMING_SLACK");
  const double slack = slack_text ? std::stod(slack_text) : 1.0;
  if (!(slack >= 1.0 && slack <= 5.0))
    return std::fprintf(stderr, "POLEGUARD_TIMING_SLACK must be in [1, 5], not %s\n", slack_text), 2;
  if (slack != 1.0) std::printf("time bounds times %.1f (POLEGUARD_TIMING_SLACK)\n", slack);
  const double allowed = slack * std::stod(argv[3]), within = std::stod(argv[4]);
  const double zero_within = argc == 6 ? slack * std::stod(argv[5]) : -1.0;
  // The truth in time order; the zero command's arrival.
  std::vector<std::pair<std::int64_t, double>> frames;  // utime, |v|
  std::int64_t zero = -1;
  poleguard::forEachLogEvent(argv[1], [&](const lcm::LogEvent& e) {
    if (e.channel == "VELOCITY_COMMAND" && zero < 0 && e.timestamp > kill) {
      poleguard::velocity_command_t c{};
      if (poleguard::decodeMessage(c, e.data, e.datalen) && c.linear_mps == 0.0 && c.angular_radps == 0.0)
        zero = e.timestamp;
    }
    if (e.channel != "SIM_TRUTH") return;
    poleguard::sim_truth_t t{};
    if (poleguard::decodeMessage(t, e.data, e.datalen)) frames.emplace_back(t.utime, std::abs(t.linear_mps));
  });
  std::sort(frames.begin(), frames.end());
  // Before the fault: the speed at it, and whether it was steady over the 0.3 s before (a robot
  // already slowing would pass for one that braked).
  double speed_before = 0.0, lowest_before = 1e9, highest_before = 0.0;
  std::size_t first_after = frames.size();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (frames[i].first > kill) {
      first_after = i;
      break;
    }
    speed_before = frames[i].second;
    if (frames[i].first >= kill - 300'000) {
      lowest_before = std::min(lowest_before, frames[i].second);
      highest_before = std::max(highest_before, frames[i].second);
    }
  }
  // At rest: the first frame after the fault under 5 mm/s. Braking began at the first frame, after
  // the fault, from which the speed only falls until rest, having dropped at least 5 mm/s on that
  // frame (the emulated Pioneer brakes 20 mm/s a frame).
  std::int64_t rest = -1, again = -1, braking = -1;
  std::size_t rest_index = frames.size();
  for (std::size_t i = first_after; i < frames.size(); ++i)
    if (frames[i].second < 0.005) {
      rest = frames[i].first;
      rest_index = i;
      break;
    }
  if (rest_index < frames.size() && rest_index > first_after) {
    std::size_t onset = rest_index;
    while (onset > first_after && frames[onset - 1].second >= frames[onset].second - 1e-6) --onset;
    // `onset` is where the fall began; the first real step down at or after it.
    for (std::size_t i = std::max<std::size_t>(onset, 1); i <= rest_index; ++i)
      if (frames[i].second < frames[i - 1].second - 0.005) {
        braking = frames[i].first;
        break;
      }
  }
  for (std::size_t i = rest_index; i < frames.size(); ++i)
    if (again < 0 && frames[i].second > 0.05 &&
        (within == 0.0 || frames[i].first < kill + static_cast<std::int64_t>(within * 1e6)))
      again = frames[i].first;
  std::printf("moving %.3f m/s at the fault; a zero VELOCITY_COMMAND %s; braking %s; at rest %s; moving again %s\n",
              speed_before, after(zero, kill).c_str(), after(braking, kill).c_str(), after(rest, kill).c_str(),
              after(again, kill).c_str());
  if (speed_before < 0.05) return std::printf("FAILED: the robot was not moving when the fault came\n"), 1;
  if (highest_before - lowest_before > 0.01)
    return std::printf("FAILED: the robot's speed was not steady before the fault (%.3f to %.3f m/s)\n", lowest_before,
                       highest_before),
           1;
  if (zero_within >= 0.0 && (braking < 0 || braking - kill > static_cast<std::int64_t>(zero_within * 1e6)))
    return std::printf("FAILED: the robot did not begin to brake within %.2f s\n", zero_within), 1;
  if (rest < 0 || rest - kill > static_cast<std::int64_t>(allowed * 1e6))
    return std::printf("FAILED: not at rest within %.2f s\n", allowed), 1;
  if (within == 0.0) return again < 0 ? 0 : (std::printf("FAILED: moving again though the fault lasts\n"), 1);
  if (again < 0) return std::printf("FAILED: not moving again within %.1f s\n", within), 1;
  return 0;
}

int main(int argc, char** argv) { return poleguard::mainReportingErrors(argc, argv, run); }
