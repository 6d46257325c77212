// After a fault at KILL_UTIME (wall clock, us): the robot (SIM_TRUTH, real time) was moving, came
// to rest within ALLOWED_S, and was moving again before KILL + WITHIN_S (WITHIN_S 0: a fault that
// lasts, and the robot must stay at rest to the end of the log). With ZERO_WITHIN_S, a zero
// command must have reached the robot within that long: its wheels began to brake (SIM_TRUTH, a
// frame's resolution), whether the zero came from the controller or from base_driver's stale stop.
//   poleguard_check_fault_stop LOG KILL_UTIME ALLOWED_S WITHIN_S [ZERO_WITHIN_S]
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "poleguard/common/message_checks.hpp"
#include "poleguard/sim_truth_t.hpp"
#include "poleguard/velocity_command_t.hpp"

namespace {
std::string after(std::int64_t at, std::int64_t kill) {
  return at < 0 ? "never" : std::to_string((at - kill) / 1000) + " ms after";
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 5 && argc != 6) {
    std::fprintf(stderr, "usage: %s LOG KILL_UTIME ALLOWED_S WITHIN_S [ZERO_WITHIN_S]\n", argv[0]);
    return 2;
  }
  const std::int64_t kill = std::stoll(argv[2]);
  const double allowed = std::stod(argv[3]), within = std::stod(argv[4]);
  const double zero_within = argc == 6 ? std::stod(argv[5]) : -1.0;
  lcm::LogFile log(argv[1], "r");
  if (!log.good()) return std::fprintf(stderr, "%s: cannot open the LCM log\n", argv[1]), 2;
  double speed_before = 0.0;
  std::int64_t rest = -1, again = -1, zero = -1, braking = -1;
  for (const lcm::LogEvent* e = log.readNextEvent(); e; e = log.readNextEvent()) {
    if (e->channel == "VELOCITY_COMMAND" && zero < 0 && e->timestamp > kill) {
      poleguard::velocity_command_t c{};
      if (poleguard::decodeMessage(c, e->data, e->datalen) && c.linear_mps == 0.0 && c.angular_radps == 0.0)
        zero = e->timestamp;
    }
    if (e->channel != "SIM_TRUTH") continue;
    poleguard::sim_truth_t t{};
    if (!poleguard::decodeMessage(t, e->data, e->datalen)) continue;
    const double v = std::abs(t.linear_mps);
    if (t.utime <= kill) {
      speed_before = v;
      continue;
    }
    if (braking < 0 && v < speed_before - 0.01) braking = t.utime;
    if (rest < 0) {
      if (v < 0.005) rest = t.utime;
    } else if (again < 0 && v > 0.05 && (within == 0.0 || t.utime < kill + static_cast<std::int64_t>(within * 1e6))) {
      again = t.utime;
    }
  }
  std::printf("moving %.3f m/s at the fault; a zero VELOCITY_COMMAND %s; braking %s; at rest %s; moving again %s\n",
              speed_before, after(zero, kill).c_str(), after(braking, kill).c_str(), after(rest, kill).c_str(),
              after(again, kill).c_str());
  if (speed_before < 0.05) return std::printf("FAILED: the robot was not moving when the fault came\n"), 1;
  if (zero_within >= 0.0 && (braking < 0 || braking - kill > static_cast<std::int64_t>(zero_within * 1e6)))
    return std::printf("FAILED: the robot did not begin to brake within %.2f s\n", zero_within), 1;
  if (rest < 0 || rest - kill > static_cast<std::int64_t>(allowed * 1e6))
    return std::printf("FAILED: not at rest within %.2f s\n", allowed), 1;
  if (within == 0.0) return again < 0 ? 0 : (std::printf("FAILED: moving again though the fault lasts\n"), 1);
  if (again < 0) return std::printf("FAILED: not moving again within %.1f s\n", within), 1;
  return 0;
}
