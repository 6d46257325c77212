// The robot (SIM_TRUTH) after FROM_UTIME (wall clock, us) to the end of LOG: its speed never above
// MAX_SPEED_MPS and its path no longer than MAX_DISTANCE_M.
//   poleguard_check_motion_after LOG FROM_UTIME MAX_SPEED_MPS MAX_DISTANCE_M
#include <cmath>
#include <cstdio>
#include <string>

#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/tool_main.hpp"
#include "poleguard/sim_truth_t.hpp"

static int run(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s LOG FROM_UTIME MAX_SPEED_MPS MAX_DISTANCE_M\n", argv[0]);
    return 2;
  }
  const std::int64_t from = std::stoll(argv[2]);
  const double max_speed = std::stod(argv[3]), max_distance = std::stod(argv[4]);
  double top = 0.0, first_distance = -1.0, last_distance = 0.0;
  int frames = 0;
  poleguard::forEachLogMessage<poleguard::sim_truth_t>(argv[1], "SIM_TRUTH", [&](const poleguard::sim_truth_t& t, std::int64_t) {
    if (t.utime < from) return;
    ++frames;
    top = std::max(top, std::abs(static_cast<double>(t.linear_mps)));
    if (first_distance < 0) first_distance = t.distance_travelled_m;
    last_distance = t.distance_travelled_m;
  });
  const double moved = first_distance < 0 ? 0.0 : last_distance - first_distance;
  std::printf("after %lld: %d frames, top speed %.4f m/s, %.4f m travelled\n", static_cast<long long>(from), frames, top,
              moved);
  if (frames < 10) return std::printf("FAILED: too few frames after that time\n"), 1;
  if (top > max_speed || moved > max_distance)
    return std::printf("FAILED: faster than %.3f m/s or farther than %.3f m\n", max_speed, max_distance), 1;
  return 0;
}

int main(int argc, char** argv) { return poleguard::mainReportingErrors(argc, argv, run); }
