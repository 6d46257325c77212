#include <gtest/gtest.h>

#include <cmath>

#include "poleguard/controller/controller.hpp"
#include "poleguard/controller/local_map.hpp"
#include "poleguard/controller/motion_check.hpp"

namespace poleguard {
namespace {

constexpr std::uint8_t kObstacle = 1, kFloor = 4;

// 40 x 40 cells of 0.125 m, x from 0, y from -2.5 (the detector's grid); every cell `fill`.
GridView gridOf(std::uint8_t fill, std::initializer_list<std::pair<int, int>> obstacles = {}) {
  GridView g;
  g.num_x = g.num_y = 40;
  g.cells.assign(1600, fill);
  for (const auto& [ix, iy] : obstacles) g.cells[static_cast<std::size_t>(ix) * g.num_y + iy] = kObstacle;
  return g;
}

LocalMapParams bare() {
  LocalMapParams p;  // nothing assumed: only what the grids say
  p.start_disc_free = p.turning_disc_free = false;
  p.near_clear_range_m = 0.0;
  return p;
}

TEST(LocalMap, ACellLandsWhereTheGeometrySaysAndStaysThereAsTheRobotMoves) {
  LocalMap map(bare(), Footprint{});
  // Grid cell (8, 20) spans x [1.0, 1.125), y [0, 0.125) from the sensor's floor origin, which is
  // 0.22 m ahead of the robot's centre: odometry x [1.22, 1.345), y [0, 0.125) with the robot at 0.
  map.update(gridOf(0, {{8, 20}}), {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kObstacle);
  EXPECT_EQ(map.at(1.2825, -0.0625), MapCell::kUnknown);
  EXPECT_EQ(map.at(1.40, 0.0625), MapCell::kUnknown);
  // Turned a quarter left at (1, 1): the grid's x is odometry +y, its y odometry -x, and the origin
  // at (1, 1.22). The same grid cell is now odometry x [0.875, 1.0), y [2.22, 2.345).
  map.update(gridOf(0, {{8, 20}}), {1.0, 1.0, M_PI / 2}, false);
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kObstacle);  // kept: nothing said otherwise
  EXPECT_EQ(map.at(0.9375, 2.2825), MapCell::kObstacle);
  EXPECT_EQ(map.at(1.0, 1.0), MapCell::kDriven);  // the footprint
  EXPECT_EQ(map.at(-2.0, 0.0), MapCell::kUnknown);  // never seen is not free
}

TEST(LocalMap, AnObstacleIsClearedOnlyByItsFloorSeenAgainNotByTime) {
  LocalMapParams p = bare();
  p.clear_after_frames = 4;
  LocalMap map(p, Footprint{});
  map.update(gridOf(0, {{8, 20}}), {0.0, 0.0, 0.0}, false);
  for (int i = 0; i < 100; ++i) map.update(gridOf(0), {0.0, 0.0, 0.0}, false);  // nothing seen there
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kObstacle);
  for (int i = 0; i < 3; ++i) map.update(gridOf(kFloor), {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kObstacle);  // one drop-out frame does not clear a leg
  map.update(gridOf(kFloor), {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kFree);
  map.update(gridOf(kFloor, {{8, 20}}), {0.0, 0.0, 0.0}, false);  // seen again: back at once
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kObstacle);
}

TEST(LocalMap, NearFloorIsAssumedFreeOnlyInAFrameThatIsNotBlind) {
  LocalMapParams p = bare();
  p.near_clear_range_m = 0.8;
  LocalMap blind(p, Footprint{}), clear(p, Footprint{});
  // 0.5 m ahead of the sensor (0.72 m ahead of the centre): nearer than any floor the camera sees.
  blind.update(gridOf(0), {0.0, 0.0, 0.0}, true);
  clear.update(gridOf(0), {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(blind.at(0.72, 0.0), MapCell::kUnknown);
  EXPECT_EQ(clear.at(0.72, 0.0), MapCell::kFree);
  EXPECT_EQ(clear.at(0.72, 0.6), MapCell::kUnknown);  // out of view and beside the footprint's way
}

TEST(LocalMap, WhereTheRobotIsPutDownTheStripInFrontOfItIsAssumedFreeOnce) {
  LocalMapParams p = bare();
  p.start_disc_free = true;
  p.near_clear_range_m = 0.8;
  // 0.3 m ahead of the sensor and 0.28 m left: outside the 57 degree view (43 degrees off its axis),
  // inside the footprint's half width grown by two cells (0.35 m), 0.41 m from the sensor, and
  // beyond the start disc (0.59 m from the centre, the disc's radius hypot(0.25, 0.25) + 0.1).
  LocalMap put_down(p, Footprint{}), blind_start(p, Footprint{});
  put_down.update(gridOf(0), {0.0, 0.0, 0.0}, false);
  blind_start.update(gridOf(0), {0.0, 0.0, 0.0}, true);
  EXPECT_EQ(put_down.at(0.52, 0.28), MapCell::kFree);
  EXPECT_EQ(put_down.at(0.52, 0.40), MapCell::kUnknown);  // beside the strip
  EXPECT_EQ(blind_start.at(0.52, 0.28), MapCell::kUnknown);  // a blind first frame assumes no strip
  // Later frames assume no strip: at (0, 2) the same place relative to the robot stays unknown.
  put_down.update(gridOf(0), {0.0, 2.0, 0.0}, false);
  EXPECT_EQ(put_down.at(0.52, 2.28), MapCell::kUnknown);
}

TEST(LocalMap, TheWindowRollsWithTheRobotAndForgetsWhatFallsOutOfIt) {
  LocalMap map(bare(), Footprint{});  // 8 m at 5 cm, moved when the robot is 1 m from its centre
  map.update(gridOf(0, {{8, 20}}), {0.0, 0.0, 0.0}, false);
  map.update(gridOf(0), {2.5, 0.0, 0.0}, false);  // window now about x [-1.5, 6.5)
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kObstacle);
  EXPECT_EQ(map.at(0.0, 0.0), MapCell::kDriven);
  map.update(gridOf(0), {7.0, 0.0, 0.0}, false);  // about x [3, 11)
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kUnknown);
  EXPECT_EQ(map.count(MapCell::kObstacle), 0u);
}

// A 0.5 x 0.5 m robot grown by 10 cm (half sizes 0.35 m, corners 0.495 m out), at rest at the origin;
// grid cell (1, 17) holds an obstacle: odometry x [0.345, 0.47), y [-0.375, -0.25), ahead of the
// front-right corner. Its nearest marked point (0.35, -0.25) is 0.43 m out at -35.5 degrees.
TEST(MotionCheck, HandWorkedCornerCase) {
  LocalMapParams lp;
  lp.near_clear_range_m = 0.8;
  LocalMap map(lp, Footprint{});
  map.update(gridOf(kFloor, {{1, 17}}), {0.0, 0.0, 0.0}, false);
  ASSERT_EQ(map.at(0.375, -0.275), MapCell::kObstacle);
  MotionCheckParams p;
  p.margin_m = 0.1;
  // Forward: the front edge moves past x = 0.35, and the cell lies within the 0.35 m half width.
  EXPECT_EQ(checkSweep(map, {}, 0.0, 0.0, 0.2, 0.0, p).blocker, Blocker::kOccupied);
  // Turning in place the grown rear corners reach unseen space (the grids saw only ahead): allowed
  // here, to look at the obstacle alone. Turning left, the front-right corner (-45 deg) swings up
  // through -35.5 deg.
  EXPECT_EQ(checkSweep(map, {}, 0.0, 0.0, 0.0, 1.0, p, true).blocker, Blocker::kOccupied);
  EXPECT_EQ(checkSweep(map, {}, 0.0, 0.0, 0.0, 1.0, p).blocker, Blocker::kUnknown);
  // Turning right takes the corner away; the about 0.3 rad turned (0.3 s held, then braking) puts
  // the point at -18 deg, 0.41 m ahead of the centre: beyond the front.
  EXPECT_TRUE(checkSweep(map, {}, 0.0, 0.0, 0.0, -1.0, p, true).ok());
  // Backing: behind the footprint it stands on lies space never driven through (nor seen).
  EXPECT_FALSE(checkSweep(map, {}, 0.0, 0.0, -0.1, 0.0, p, true).ok());
  EXPECT_EQ(checkSweep(map, {}, 0.0, 0.0, -0.1, 0.0, p, true).blocker, Blocker::kNotDriven);
  // Having come 0.3 m straight on, it may back along its way.
  LocalMap driven(lp, Footprint{});
  driven.update(gridOf(kFloor), {-0.3, 0.0, 0.0}, false);
  driven.update(gridOf(kFloor), {-0.15, 0.0, 0.0}, false);
  driven.update(gridOf(kFloor, {{1, 17}}), {0.0, 0.0, 0.0}, false);
  EXPECT_TRUE(checkSweep(driven, {}, 0.0, 0.0, -0.1, 0.0, p).ok());
}

TEST(MotionCheck, TheSweepReachesTheStoppingDistanceAtTheMeasuredSpeed) {
  LocalMapParams lp;
  lp.near_clear_range_m = 0.8;
  MotionCheckParams p;  // 5 cm margin: the grown front at 0.30 m; 0.15 s latency, 0.3 s held, 1 m/s^2
  // Moving at 0.8 m/s and asked for 0.8: 0.12 + 0.24 + 0.32 = 0.68 m, the front to 0.98 m.
  // Grid cell (5, 20) starts at odometry x 0.845 (marked from 0.85): in the way; cell (7, 20), from
  // 1.095 (marked from 1.10), is not.
  for (const auto& [ix, hit] : {std::pair{5, true}, std::pair{7, false}}) {
    LocalMap map(lp, Footprint{});
    map.update(gridOf(kFloor, {{ix, 20}}), {0.0, 0.0, 0.0}, false);
    EXPECT_EQ(!checkSweep(map, {}, 0.8, 0.0, 0.8, 0.0, p).ok(), hit) << "cell " << ix;
    // From rest the same command moves about 4 cm before it would have to brake: no cell is reached.
    EXPECT_TRUE(checkSweep(map, {}, 0.0, 0.0, 0.8, 0.0, p).ok()) << "cell " << ix;
  }
}

TEST(MotionCheck, UnseenSpaceBesideTheRobotBlocksATurnUnlessAllowed) {
  LocalMap map(bare(), Footprint{});
  map.update(gridOf(0), {0.0, 0.0, 0.0}, false);  // nothing seen: only the footprint is known
  MotionCheckParams p;
  EXPECT_EQ(checkSweep(map, {}, 0.0, 0.0, 0.0, 1.0, p).blocker, Blocker::kUnknown);
  EXPECT_TRUE(checkSweep(map, {}, 0.0, 0.0, 0.0, 1.0, p, true).ok());
  EXPECT_TRUE(checkSweep(map, {}, 0.0, 0.0, 0.0, 0.0, p).ok());  // standing still touches nothing
}

TEST(MotionCheck, CandidatesStartAtTheWishAndEndAtHoldingStill) {
  const auto c = candidatesNear(0.8, 0.5, 0.8, 5.6, 0.1);
  ASSERT_FALSE(c.empty());
  EXPECT_DOUBLE_EQ(c.front().linear_mps, 0.8);
  EXPECT_DOUBLE_EQ(c.front().angular_radps, 0.5);
  EXPECT_DOUBLE_EQ(c.back().linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(c.back().angular_radps, 0.0);
  auto has = [&](double v, double w) {
    for (const Candidate& k : c)
      if (k.linear_mps == v && k.angular_radps == w) return true;
    return false;
  };
  EXPECT_TRUE(has(0.0, 1.0));
  EXPECT_TRUE(has(0.0, -1.0));
  EXPECT_TRUE(has(-0.1, 0.0));
}

}  // namespace
}  // namespace poleguard
