// The local map's cost a frame (issue target: <= 1 ms on one core for the map's update, the sonar
// heard with it), and the motion check's: one sweep, and the worst case of a frame, every candidate
// tried and refused.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "median_collector.hpp"
#include "poleguard/controller/controller_views.hpp"
#include "poleguard/controller/local_map.hpp"
#include "poleguard/controller/goal_planner.hpp"
#include "poleguard/controller/motion_check.hpp"
#include "poleguard/controller/request_guard.hpp"

namespace {
using namespace poleguard;

// The detector's grid (0.125 m cells, x [0, 5), y [-2.5, 2.5)): floor in the camera's 57 degree view
// beyond 0.6 m, a wall of obstacle cells at 3 m and a few posts, as a room looks.
GridView roomGrid() {
  GridView g;
  g.num_x = g.num_y = 40;
  g.cells.assign(1600, 0);
  for (int ix = 0; ix < g.num_x; ++ix)
    for (int iy = 0; iy < g.num_y; ++iy) {
      const double x = (ix + 0.5) * 0.125, y = -2.5 + (iy + 0.5) * 0.125;
      if (x < 0.6 || std::abs(std::atan2(y, x)) > 0.497) continue;
      std::uint8_t& cell = g.cells[static_cast<std::size_t>(ix) * g.num_y + iy];
      cell = x > 3.0 ? 1 : 4;
      if ((ix == 10 && iy == 18) || (ix == 14 && iy == 23) || (ix == 8 && iy == 25)) cell = 1 | 4;
    }
  return g;
}

// The room with six people, 2 x 2 grid cells each, 1 to 2 m ahead, who walk sideways a grid cell
// every other frame (1.9 m/s) and back to where they began after 8 steps, so that frame after frame
// they stand on floor seen before: sightings all the time, more than a crowd gives (the movers'
// worst case).
constexpr int kWalkFrames = 16;
GridView roomWithPeople(int frame) {
  GridView g = roomGrid();
  const int shift = (frame % kWalkFrames) / 2;
  for (const auto& [x0, y0] : {std::pair{8, 16}, std::pair{8, 22}, std::pair{11, 13}, std::pair{11, 19}, std::pair{14, 16}, std::pair{14, 22}})
    for (int ix = x0; ix < x0 + 2; ++ix)  // y0 + 7 + 2 at most: within the 40 cells
      for (int iy = y0 + shift; iy < y0 + shift + 2; ++iy) g.cells[static_cast<std::size_t>(ix) * g.num_y + iy] = 1 | 4;
  return g;
}

void BM_LocalMapUpdate(benchmark::State& state) {
  LocalMap map(LocalMapParams{}, Footprint{});
  std::vector<GridView> grids;
  for (int f = 0; f < kWalkFrames; ++f) grids.push_back(roomWithPeople(f));
  Pose2 pose;
  std::int64_t utime = 0;
  int frame = 0;
  auto next = [&] {
    pose = compose(pose, arcMotion(0.8, 0.5, 1.0 / 30));  // moving at the high-speed profile's top speed
    GridView grid = grids[static_cast<std::size_t>(++frame % kWalkFrames)];  // a copy, as the controller's frame is
    grid.utime = utime += 33'333;        // 30 frames a second
    map.update(grid, pose, false);
    // The sonar of a frame: each ring fires a transducer every 40 ms, two readings a 33 ms frame at
    // most. The front one hears nothing (its cone cleared to the 1.2 m used, the most work), the
    // rear one someone 0.6 m off (cleared to there, its arc marked).
    const auto& ring = p3atSonarRing();
    const std::size_t turn = static_cast<std::size_t>(frame % 8);
    map.hear({{static_cast<int>(turn), ring[turn], 5.0}, {static_cast<int>(turn + 8), ring[turn + 8], 0.6}}, SonarBeam{},
             pose);
  };
  for (int i = 0; i < 120; ++i) next();  // 4 s: the sightings of the last 3 s held
  for (auto _ : state) {
    next();
    benchmark::DoNotOptimize(map.cells().data());
  }
  state.counters["sightings"] = static_cast<double>(map.moverSightings().size());
}
BENCHMARK(BM_LocalMapUpdate)->Unit(benchmark::kMicrosecond)->Repetitions(15)->ReportAggregatesOnly(true);

void BM_OneSweep(benchmark::State& state) {
  LocalMap map(LocalMapParams{}, Footprint{});
  map.update(roomGrid(), {}, false);
  for (auto _ : state) benchmark::DoNotOptimize(checkSweep(map, {}, 0.8, 0.0, 0.8, 0.5, MotionCheckParams{}).blocker);
}
BENCHMARK(BM_OneSweep)->Unit(benchmark::kMicrosecond)->Repetitions(15)->ReportAggregatesOnly(true);

void BM_EveryCandidateRefused(benchmark::State& state) {
  // Nothing seen at all: every sweep meets unknown space at once, the cheapest refusal; then with a
  // box of obstacle cells just ahead of the front, which refuses each after some poses.
  LocalMapParams p;
  p.near_clear_range_m = 2.0;
  LocalMap map(p, Footprint{});
  GridView g = roomGrid();
  for (int ix = 0; ix < 3; ++ix)
    for (int iy = 14; iy < 26; ++iy) g.cells[static_cast<std::size_t>(ix) * g.num_y + iy] = 1;
  map.update(g, {}, false);
  const auto candidates = candidatesNear(0.8, 0.5, 0.8, 5.6, 0.1);
  for (auto _ : state) {
    int refused = 0;
    for (const Candidate& c : candidates) refused += !checkSweep(map, {}, 0.8, 0.0, c.linear_mps, c.angular_radps, MotionCheckParams{}).ok();
    benchmark::DoNotOptimize(refused);
  }
  state.counters["candidates"] = static_cast<double>(candidates.size());
}
BENCHMARK(BM_EveryCandidateRefused)->Unit(benchmark::kMicrosecond)->Repetitions(15)->ReportAggregatesOnly(true);

// Guard and goal mode's work a frame (issue 17): the guard on a request at 0.8 m/s toward the room's
// posts (the zones' arc and the around arcs it tries, then the motion check), and the goal planner's
// way across the map to a goal 4 m off beyond the room's wall (the whole window searched).
void BM_GuardRequest(benchmark::State& state) {
  LocalMap map(LocalMapParams{}, Footprint{});
  map.update(roomGrid(), {}, false);
  const GuardView view{map, {}, 0.0, 0.0, false};
  for (auto _ : state)
    benchmark::DoNotOptimize(guardRequest(0.8, 0.2, view, GuardZones{}, MotionCheckParams{}).command.linear_mps);
}
BENCHMARK(BM_GuardRequest)->Unit(benchmark::kMicrosecond)->Repetitions(15)->ReportAggregatesOnly(true);

void BM_GoalPlan(benchmark::State& state) {
  LocalMap map(LocalMapParams{}, Footprint{});
  map.update(roomGrid(), {}, false);
  for (auto _ : state) benchmark::DoNotOptimize(planToGoal(map, {}, 4.0, 0.5, GoalParams{})->length_m);
}
BENCHMARK(BM_GoalPlan)->Unit(benchmark::kMicrosecond)->Repetitions(15)->ReportAggregatesOnly(true);

}  // namespace

int main(int argc, char** argv) {
  bool check = false;
  std::vector<char*> args = withoutFlag(argc, argv, "--check", check);
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  MedianCollector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  const double update_us = reporter.median["BM_LocalMapUpdate"];
  const bool met = update_us > 0.0 && update_us <= 1000.0;
  std::printf("local map update %.1f us a frame; target <= 1000 us on one core: %s\n", update_us, met ? "met" : "MISSED");
  // Guard and goal mode's own work a frame, beside the map's: within a tenth and a sixth of the
  // controller's 33 ms frame (filtered out, a benchmark that did not run is not judged).
  bool modes_met = true;
  for (const auto& [name, target_us] : {std::pair{"BM_GuardRequest", 3000.0}, std::pair{"BM_GoalPlan", 5000.0}}) {
    if (!reporter.median.count(name)) continue;
    const double us = reporter.median[name];
    const bool ok = us > 0.0 && us <= target_us;
    modes_met &= ok;
    std::printf("%s %.1f us a frame; target <= %.0f us on one core: %s\n", name, us, target_us, ok ? "met" : "MISSED");
  }
  return check && !(met && modes_met) ? 1 : 0;
}
