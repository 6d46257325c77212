// After a fault at KILL_UTIME (wall clock, us): the robot (SIM_TRUTH, real time) was moving, came
// to rest within ALLOWED_S, and was moving again before KILL + WITHIN_S.
//   poleguard_check_fault_stop LOG KILL_UTIME ALLOWED_S WITHIN_S
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdio>
#include <string>

#include "poleguard/common/message_checks.hpp"
#include "poleguard/sim_truth_t.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s LOG KILL_UTIME ALLOWED_S WITHIN_S\n", argv[0]);
    return 2;
  }
  const std::int64_t kill = std::stoll(argv[2]);
  const double allowed = std::stod(argv[3]), within = std::stod(argv[4]);
  lcm::LogFile log(argv[1], "r");
  double speed_before = 0.0;
  std::int64_t rest = -1, again = -1;
  for (const lcm::LogEvent* e = log.readNextEvent(); e; e = log.readNextEvent()) {
    if (e->channel != "SIM_TRUTH") continue;
    poleguard::sim_truth_t t{};
    if (!poleguard::decodeMessage(t, e->data, e->datalen)) continue;
    const double v = std::abs(t.linear_mps);
    if (t.utime <= kill) {
      speed_before = v;
    } else if (rest < 0) {
      if (v < 0.005) rest = t.utime;
    } else if (again < 0 && v > 0.05 && t.utime < kill + static_cast<std::int64_t>(within * 1e6)) {
      again = t.utime;
    }
  }
  std::printf("moving %.3f m/s at the fault; at rest %s; moving again %s\n", speed_before,
              rest < 0 ? "never" : (std::to_string((rest - kill) / 1000) + " ms after").c_str(),
              again < 0 ? "never" : (std::to_string((again - kill) / 1000) + " ms after").c_str());
  if (speed_before < 0.05) return std::printf("FAILED: the robot was not moving when the fault came\n"), 1;
  if (rest < 0 || rest - kill > static_cast<std::int64_t>(allowed * 1e6))
    return std::printf("FAILED: not at rest within %.2f s\n", allowed), 1;
  if (again < 0) return std::printf("FAILED: not moving again within %.1f s\n", within), 1;
  return 0;
}
