// poleguard_pick_goal: a goal for goal-mode runs in a world: a place the robot can stand (its
// footprint, square to the world's axes, 30 cm clear of everything, people left out), on a floor at
// most 10 cm down, whose way from the start on a 10 cm lattice is between --min-m and --max-m, the
// farthest from the start in a straight line of those. Prints the goal as an operator script (its
// point in the start pose's frame, the odometry frame) and, as a comment, the lattice way's length.
//   poleguard_pick_goal --world clutter:3 [--min-m 3] [--max-m 6] [--source planner]
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdio>
#include <deque>
#include <vector>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/tool_main.hpp"
#include "poleguard/simulator/simulation.hpp"
#include "poleguard/simulator/world_file.hpp"

namespace {
using namespace poleguard;

int run(int argc, char** argv) {
  CLI::App app{"A goal a world's robot can reach, as an operator script"};
  poleguard::standardFlags(app);
  std::string spec, source = "planner";
  double min_m = 3.0, max_m = 6.0;
  app.add_option("--world", spec, "world file or FAMILY:SEED")->required();
  app.add_option("--min-m", min_m, "the way from the start at least this long")->capture_default_str();
  app.add_option("--max-m", max_m, "and at most this")->capture_default_str();
  app.add_option("--source", source, "the goal's source name")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  World world = loadWorld(spec);
  world.people.clear();
  const Simulation sim(world, RobotParams{}, SensorModel{}, 1);
  constexpr double kCell = 0.1;
  const Eigen::Vector2d lo = world.view_min;
  const int nx = static_cast<int>((world.view_max.x() - lo.x()) / kCell) + 1;
  const int ny = static_cast<int>((world.view_max.y() - lo.y()) / kCell) + 1;
  std::vector<std::int8_t> free(static_cast<std::size_t>(nx) * ny, 0);
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy) {
      const Eigen::Vector2d p(lo.x() + ix * kCell, lo.y() + iy * kCell);
      free[ix * ny + iy] = sim.bodyClearance({p.x(), p.y(), 0.0, 0.0, 0.0}) > 0.30 &&
                           floorHeightAt(world.openings, p) >= -0.1 - 1e-9;
    }
  const Eigen::Vector3d& start = world.robot_start;
  const int sx = static_cast<int>(std::lround((start.x() - lo.x()) / kCell));
  const int sy = static_cast<int>(std::lround((start.y() - lo.y()) / kCell));
  // Breadth first over the lattice, 4-connected: the way's length in cells.
  std::vector<int> steps(free.size(), -1);
  std::deque<std::pair<int, int>> queue{{sx, sy}};
  if (sx >= 0 && sy >= 0 && sx < nx && sy < ny) steps[sx * ny + sy] = 0;
  while (!queue.empty()) {
    const auto [ix, iy] = queue.front();
    queue.pop_front();
    for (const auto& [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}}) {
      const int jx = ix + dx, jy = iy + dy;
      if (jx < 0 || jy < 0 || jx >= nx || jy >= ny || !free[jx * ny + jy] || steps[jx * ny + jy] >= 0) continue;
      steps[jx * ny + jy] = steps[ix * ny + iy] + 1;
      queue.push_back({jx, jy});
    }
  }
  int best = -1;
  double best_straight = -1.0;
  for (std::size_t k = 0; k < free.size(); ++k) {
    const double way = steps[k] * kCell;
    if (steps[k] < 0 || way < min_m || way > max_m) continue;
    const double x = lo.x() + static_cast<int>(k / ny) * kCell, y = lo.y() + static_cast<int>(k % ny) * kCell;
    const double straight = std::hypot(x - start.x(), y - start.y());
    if (straight > best_straight) best_straight = straight, best = static_cast<int>(k);
  }
  if (best < 0) {
    std::fprintf(stderr, "poleguard_pick_goal: no place in %s has a way of %.1f to %.1f m from the start\n", spec.c_str(),
                 min_m, max_m);
    return 1;
  }
  const double x = lo.x() + (best / ny) * kCell, y = lo.y() + (best % ny) * kCell;
  const double heading = start.z(), c = std::cos(heading), s = std::sin(heading);
  const double gx = c * (x - start.x()) + s * (y - start.y()), gy = -s * (x - start.x()) + c * (y - start.y());
  std::printf("# %s: the goal at (%.2f, %.2f) in the world, its way on the lattice %.1f m, %.2f m straight\n", spec.c_str(),
              x, y, steps[best] * kCell, best_straight);
  std::printf("source: %s\ngoal: {x_m: %.2f, y_m: %.2f}\n", source.c_str(), gx, gy);
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return mainReportingErrors(argc, argv, run); }
