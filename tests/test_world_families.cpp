// The generated world families (FAMILY:SEED): each loads, the same seed gives the same world and
// another seed another, the start pose is clear, and the world is navigable: the robot's footprint
// reaches nearly every place it could stand from the start (no room, corridor or nook shut off by
// a gap narrower than the robot).
#include <gtest/gtest.h>

#include <deque>

#include "poleguard/common/config_reader.hpp"
#include "poleguard/simulator/world_builder.hpp"
#include "poleguard/simulator/world_families.hpp"
#include "poleguard/simulator/world_file.hpp"

namespace poleguard {
namespace {

bool sameWorld(const World& a, const World& b) {
  if (a.boxes.size() != b.boxes.size() || a.cylinders.size() != b.cylinders.size() || a.people.size() != b.people.size() ||
      a.floor_dropout != b.floor_dropout || a.robot_start != b.robot_start)
    return false;
  for (std::size_t i = 0; i < a.boxes.size(); ++i)
    if (a.boxes[i].min_corner != b.boxes[i].min_corner || a.boxes[i].max_corner != b.boxes[i].max_corner) return false;
  for (std::size_t i = 0; i < a.cylinders.size(); ++i)
    if (a.cylinders[i].centre != b.cylinders[i].centre || a.cylinders[i].radius != b.cylinders[i].radius) return false;
  for (std::size_t i = 0; i < a.people.size(); ++i)
    if (a.people[i].start != b.people[i].start || a.people[i].path.size() != b.people[i].path.size()) return false;
  return true;
}

// On a 10 cm lattice over the world's view, where the robot (square, 0.5 m, axis-aligned, people
// left out: they move) can stand with 1 cm to spare; of those inside the world (not reachable from
// the view's border, which lies outside its walls), how many it reaches from the start. Floor past an
// edge is not meant to be reached: a place counts only on a floor at most 10 cm down (a sunken floor
// down a ramp).
struct Reach {
  int inside = 0, reached = 0;
  double share() const { return inside ? double(reached) / inside : 0.0; }
};
Reach reachFromStart(World world) {
  world.people.clear();
  const Simulation sim(world, RobotParams{}, SensorModel{}, 1);
  constexpr double kCell = 0.1;
  const int nx = static_cast<int>((world.view_max.x() - world.view_min.x()) / kCell) + 3;
  const int ny = static_cast<int>((world.view_max.y() - world.view_min.y()) / kCell) + 3;
  std::vector<std::int8_t> free(static_cast<std::size_t>(nx) * ny, 0);
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy) {
      const Eigen::Vector2d p(world.view_min.x() + (ix - 1) * kCell, world.view_min.y() + (iy - 1) * kCell);
      free[ix * ny + iy] = sim.bodyClearance({p.x(), p.y(), 0.0, 0.0, 0.0}) > 0.01 &&
                           floorHeightAt(world.openings, p) >= -0.1 - 1e-9;
    }
  // Flood fill: returns how many cells it marked.
  auto flood = [&](std::vector<std::int8_t>& seen, int x0, int y0) {
    int marked = 0;
    std::deque<std::pair<int, int>> queue{{x0, y0}};
    while (!queue.empty()) {
      const auto [ix, iy] = queue.front();
      queue.pop_front();
      if (ix < 0 || iy < 0 || ix >= nx || iy >= ny || !free[ix * ny + iy] || seen[ix * ny + iy]) continue;
      seen[ix * ny + iy] = 1;
      ++marked;
      queue.insert(queue.end(), {{ix + 1, iy}, {ix - 1, iy}, {ix, iy + 1}, {ix, iy - 1}});
    }
    return marked;
  };
  std::vector<std::int8_t> outside(free.size(), 0), reached(free.size(), 0);
  for (int ix = 0; ix < nx; ++ix) flood(outside, ix, 0), flood(outside, ix, ny - 1);
  for (int iy = 0; iy < ny; ++iy) flood(outside, 0, iy), flood(outside, nx - 1, iy);
  Reach r;
  for (std::size_t i = 0; i < free.size(); ++i) r.inside += free[i] && !outside[i];
  const int sx = static_cast<int>(std::lround((world.robot_start.x() - world.view_min.x()) / kCell)) + 1;
  const int sy = static_cast<int>(std::lround((world.robot_start.y() - world.view_min.y()) / kCell)) + 1;
  r.reached = flood(reached, sx, sy);
  return r;
}

TEST(WorldFamilies, EachLoadsByNameTheSameForItsSeedAndOtherForAnother) {
  ASSERT_EQ(worldFamilies().size(), 9u);
  for (const std::string& family : worldFamilies()) {
    SCOPED_TRACE(family);
    const World a = loadWorld(family + ":1000"), b = loadWorld(family + ":1000"), c = loadWorld(family + ":1001");
    EXPECT_TRUE(sameWorld(a, b));
    EXPECT_FALSE(sameWorld(a, c));
    EXPECT_EQ(a.name, family + "_1000");
    EXPECT_FALSE(a.description.empty());
    EXPECT_GT(a.boxes.size(), 3u);  // walls at least
  }
  EXPECT_THROW(loadWorld("kitchen:3"), ConfigError);
  EXPECT_THROW(loadWorld("corridor:x"), ConfigError);
  EXPECT_THROW(loadWorld("corridor:"), ConfigError);
}

TEST(WorldFamilies, TheStartIsClearAndNearlyEverywhereIsReachable) {
  for (const std::string& family : worldFamilies()) {
    if (family == "random") continue;  // the original generator: the start clear, nothing promised of its gaps
    for (std::uint64_t seed = 1000; seed < 1010; ++seed) {
      SCOPED_TRACE(family + ":" + std::to_string(seed));
      const World world = generatedWorld(family, seed);
      const Simulation sim(world, RobotParams{}, SensorModel{}, 1);
      EXPECT_GT(sim.truth().clearance_m, 0.15);
      const Reach reach = reachFromStart(world);
      EXPECT_GT(reach.inside, 500);
      EXPECT_GE(reach.share(), 0.9) << reach.reached << " of " << reach.inside << " places reached";
    }
  }
}

TEST(WorldFamilies, WhatEachPromisesIsThere) {
  for (std::uint64_t seed = 1000; seed < 1020; ++seed) {
    SCOPED_TRACE(seed);
    const World glossy = generatedWorld("glossy", seed);
    EXPECT_GE(glossy.floor_dropout, 0.02);
    EXPECT_LE(glossy.floor_dropout, 0.10);
    int specular = 0;
    for (const auto& c : glossy.cylinders) specular += c.specular;
    for (const auto& b : glossy.boxes) specular += b.specular;
    EXPECT_GE(specular, 2);
    const World crowd = generatedWorld("crowd", seed);
    int stepping = 0, walking = 0;
    for (const auto& p : crowd.people) {
      stepping += p.step_in.has_value();
      walking += !p.path.empty() && p.speed_mps >= 0.5 && p.speed_mps <= 1.5;
    }
    EXPECT_GE(stepping, 1);
    EXPECT_GE(walking, 3);
    const World clutter = generatedWorld("clutter", seed);
    int low = 0;
    for (const auto& b : clutter.boxes) low += b.max_corner.z() >= 0.08 && b.max_corner.z() <= 0.30;
    EXPECT_GE(low, 12);
    const World office = generatedWorld("office", seed);
    int legs = 0;
    for (const auto& c : office.cylinders) legs += c.radius >= 0.01 - 1e-9 && c.radius <= 0.025 + 1e-9 && c.z_min == 0.0;
    EXPECT_GE(legs, 16);  // desks and chairs on legs 2-5 cm thick
  }
}

// The drops family: by the seed's remainder by 3, stairs (steps nested, each a rise below the last),
// an edge 0.3-1.0 m deep across the room, or a ramp of 1 in 20 down 5-10 cm before such an edge;
// thresholds 1-3 cm high (driven over: they do not count against the clearance) in every one.
TEST(WorldFamilies, DropsHoldStairsEdgesRampsAndThresholds) {
  for (std::uint64_t seed = 1000; seed < 1012; ++seed) {
    SCOPED_TRACE(seed);
    const World w = generatedWorld("drops", seed);
    int thresholds = 0;
    for (const auto& b : w.boxes) thresholds += b.max_corner.z() >= 0.01 && b.max_corner.z() <= 0.03;
    EXPECT_GE(thresholds, 1);
    ASSERT_FALSE(w.openings.empty());
    const Simulation sim(w, RobotParams{}, SensorModel{}, 1);
    EXPECT_GT(sim.truth().clearance_m, 0.5);  // the start well back from any edge
    switch (seed % 3) {
      case 0: {
        EXPECT_GE(w.openings.size(), 6u);
        for (std::size_t k = 0; k < w.openings.size(); ++k) {
          EXPECT_NEAR(w.openings[k].top_m - w.openings[k].bottom_m, w.openings[0].top_m - w.openings[0].bottom_m, 1e-12);
          EXPECT_NEAR(w.openings[k].top_m, -double(k) * (w.openings[0].top_m - w.openings[0].bottom_m), 1e-12);
        }
        break;
      }
      case 1:
        ASSERT_EQ(w.openings.size(), 1u);
        EXPECT_GE(-w.openings[0].bottom_m, 0.3);
        EXPECT_LE(-w.openings[0].bottom_m, 1.0);
        break;
      case 2:
        ASSERT_EQ(w.openings.size(), 2u);
        EXPECT_NEAR(w.openings[0].ramp_slope, 0.05, 1e-12);
        EXPECT_GE(-w.openings[0].bottom_m, 0.05);
        EXPECT_LE(-w.openings[0].bottom_m, 0.10);
        EXPECT_EQ(w.openings[1].top_m, w.openings[0].bottom_m);  // the edge is on the sunken floor
        EXPECT_GT(w.openings[1].min_corner.x(), w.openings[0].min_corner.x() - w.openings[0].bottom_m / 0.05 + 1.9);
        break;
    }
  }
}

TEST(WorldBuilder, WallsAroundFreeRectanglesLeaveTheirJoinsOpen) {
  // A corridor with a doorway into a room: the robot gets from the corridor into the room, and
  // nothing stands in the doorway.
  World w;
  WorldBuilder b(w);
  b.wallsAround({{{0.0, -0.5}, {6.0, 0.5}}, {{2.0, 0.5}, {2.9, 0.6}}, {{1.0, 0.6}, {5.0, 4.0}}});
  w.robot_start = {0.5, 0.0, 0.0};
  const Simulation sim(w, RobotParams{}, SensorModel{}, 1);
  EXPECT_GT(sim.bodyClearance({2.45, 0.55, 0.0, 0.0, 0.0}), 0.1);  // in the doorway: 20 cm each side
  EXPECT_LE(sim.bodyClearance({2.45, -0.7, 0.0, 0.0, 0.0}), 0.0);  // the corridor's far wall
  const Reach reach = reachFromStart(w);
  EXPECT_EQ(reach.reached, reach.inside);
  EXPECT_GT(reach.inside, 600);  // the corridor and the room
}

}  // namespace
}  // namespace poleguard
