#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "poleguard/controller/controller.hpp"
#include "poleguard/controller/local_map.hpp"
#include "poleguard/controller/motion_check.hpp"
#include "poleguard/controller/open_side.hpp"

namespace poleguard {
namespace {

constexpr std::uint8_t kObstacle = 1, kPole = 2, kFloor = 4;

// 40 x 40 cells of 0.125 m, x from 0, y from -2.5 (the detector's grid); every cell `fill`.
GridView gridOf(std::uint8_t fill, std::initializer_list<std::pair<int, int>> obstacles = {}) {
  GridView g;
  g.num_x = g.num_y = 40;
  g.cells.assign(1600, fill);
  for (const auto& [ix, iy] : obstacles) g.cells[g.index(ix, iy)] = kObstacle;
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

TEST(LocalMap, ADropIsKeptOutOfLikeAnObstacleUntilItsFloorIsSeen) {
  LocalMapParams p = bare();
  p.clear_after_frames = 4;
  LocalMap map(p, Footprint{});
  GridView drop = gridOf(0);
  drop.cells[drop.index(8, 20)] = kCellDrop;
  map.update(drop, {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kDrop);
  EXPECT_TRUE(occupied(map.at(1.2825, 0.0625)));
  GridView pole = gridOf(0);
  pole.cells[pole.index(8, 20)] = kPole;
  map.update(pole, {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kDrop);  // not downgraded to a pole
  // Not seen in the frame: the law is given the drop.
  EXPECT_TRUE(map.withRemembered(gridOf(0), {0.0, 0.0, 0.0}).cells[drop.index(8, 20)] & kCellDrop);
  for (int i = 0; i < 3; ++i) map.update(gridOf(kFloor), {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kDrop);
  map.update(gridOf(kFloor), {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kFree);  // its floor seen in 4 frames
}

// A stair's first step seen from afar is below the floor but not yet a drop (CELL_BELOW_FLOOR). The
// blind spot's rule takes unknown floor just ahead as free (what stood there would be in view), but
// not such a cell: a hole in the blind spot is not in view. Its floor seen frees it as any other.
TEST(LocalMap, FloorALittleBelowIsNotTakenAsFreeInTheBlindSpot) {
  LocalMapParams p = bare();
  p.near_clear_range_m = 0.8;  // as shipped: up to 0.8 m ahead of the sensor, in view
  LocalMap map(p, Footprint{});
  GridView far = gridOf(0);
  far.cells[far.index(8, 20)] = kCellBelowFloor;  // odometry x [1.22, 1.345), y [0, 0.125)
  map.update(far, {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kUnknown);
  // Driven up to it: now 0.3 m ahead of the sensor, in its blind spot, with nothing in the grid.
  map.update(gridOf(0), {0.8, 0.0, 0.0}, false);
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kUnknown);
  EXPECT_EQ(map.at(1.2825, -0.0625), MapCell::kFree);  // beside it: the rule as before
  // Its floor seen: free.
  map.update(gridOf(kFloor), {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(map.at(1.2825, 0.0625), MapCell::kFree);
}

GridView gridAt(std::int64_t utime, GridView g) {
  g.utime = utime;
  return g;
}

// Floor seen everywhere at t = 0; at 0.1 s grid cells (8..9, 20..21) hold an obstacle and nothing
// else is seen (what a frame sees as floor then is not where the one who came went). They cover
// odometry x [1.22, 1.47), y [0, 0.25); the 4 x 5 map cells wholly on them, x [1.25, 1.45), had their
// floor seen: something came there, one sighting at their mean (1.35, 0.125). The map cells the grid
// cells cover only in part are marked occupied but are no arrival (the edge of a wall's grid cell
// takes in the floor beside it).
TEST(LocalMap, SomethingSeenWhereItsFloorWasIsAMoverThatMayBeAnywhereItCouldWalkTo) {
  LocalMapParams p = bare();
  p.mover_speed_mps = 1.0;
  p.mover_reach_m = 0.15;
  p.mover_reach_max_m = 0.8;
  p.mover_memory_s = 3.0;
  p.mover_min_cells = 3;
  p.mover_bin_m = 0.25;
  p.mover_window_m = 2.0;  // marked up to 2 m from the robot's centre along each axis
  p.mover_fresh_s = 0.3;
  auto seen = [&](LocalMap& map) {
    map.update(gridAt(0, gridOf(kFloor)), {}, false);
    map.update(gridAt(100'000, gridOf(0, {{8, 20}, {8, 21}, {9, 20}, {9, 21}})), {}, false);
  };
  LocalMap map(p, Footprint{});
  seen(map);
  ASSERT_EQ(map.moverSightings().size(), 1u);
  EXPECT_NEAR(map.moverSightings()[0].x, 1.35, 1e-9);
  EXPECT_NEAR(map.moverSightings()[0].y, 0.125, 1e-9);
  EXPECT_EQ(map.at(1.235, 0.125), MapCell::kObstacle);
  // Nothing seen since. At 0.6 s the reach is 0.15 + 0.5 = 0.65 m: (1.325, 0.575) is 0.45 m from the
  // sighting, (1.325, 0.825) 0.70 m.
  map.update(gridAt(600'000, gridOf(0)), {}, false);
  EXPECT_TRUE(map.mayHoldMover(1.325, 0.575));
  EXPECT_FALSE(map.mayHoldMover(1.325, 0.825));
  EXPECT_FALSE(map.mayHoldMover(0.0, 0.0));  // the robot stands there
  p.mover_window_m = 1.25;  // the default: x 1.325 is outside the window, not marked
  LocalMap nearer(p, Footprint{});
  seen(nearer);
  nearer.update(gridAt(600'000, gridOf(0)), {}, false);
  EXPECT_FALSE(nearer.mayHoldMover(1.325, 0.575));
  EXPECT_TRUE(nearer.mayHoldMover(1.225, 0.575));
  // Moving at 0.8 m/s its stopping sweep (to 0.98 m) enters that floor: blocked as possibly walked into.
  MotionCheckParams check;
  EXPECT_EQ(checkSweep(map, {}, 0.8, 0.0, 0.8, 0.0, check).blocker, Blocker::kMover);
  EXPECT_TRUE(checkSweep(map, {}, 0.8, 0.0, 0.8, 0.0, check, true).ok());  // a trapped robot's last resort
  // At 2.1 s the reach is at its most, 0.8 m; at 3.2 s the sighting is 3.1 s old and forgotten.
  map.update(gridAt(2'100'000, gridOf(0)), {}, false);
  EXPECT_TRUE(map.mayHoldMover(1.325, 0.875));   // 0.75 m
  EXPECT_FALSE(map.mayHoldMover(1.325, 0.975));  // 0.85 m
  map.update(gridAt(3'200'000, gridOf(0)), {}, false);
  EXPECT_TRUE(map.moverSightings().empty());
  EXPECT_FALSE(map.mayHoldMover(1.325, 0.575));
  // Floor seen again after the sighting is evidence: nothing came there.
  LocalMap again(p, Footprint{});
  seen(again);
  again.update(gridAt(600'000, gridOf(kFloor, {{8, 20}, {8, 21}, {9, 20}, {9, 21}})), {}, false);
  EXPECT_FALSE(again.mayHoldMover(1.225, 0.575));
  EXPECT_EQ(again.moverSightings().size(), 1u);  // the obstacle stays where it was: no new arrival
  // But only as of then: 0.4 s on, not seen since, they may have walked onto it (mover_fresh_s 0.3).
  // (Within the default 1.25 m window: x 1.225.)
  again.update(gridAt(1'000'000, gridOf(0)), {}, false);
  EXPECT_TRUE(again.mayHoldMover(1.225, 0.575));
  p.mover_fresh_s = 60.0;  // floor seen once since the sighting holds nobody for good
  LocalMap for_good(p, Footprint{});
  seen(for_good);
  for_good.update(gridAt(600'000, gridOf(kFloor, {{8, 20}, {8, 21}, {9, 20}, {9, 21}})), {}, false);
  for_good.update(gridAt(1'000'000, gridOf(0)), {}, false);
  EXPECT_FALSE(for_good.mayHoldMover(1.225, 0.575));
}

TEST(LocalMap, AnObstacleFirstSeenOnUnseenFloorOrWithMoversOffIsNoSighting) {
  LocalMapParams p = bare();
  p.mover_speed_mps = 1.0;
  LocalMap map(p, Footprint{});
  map.update(gridAt(0, gridOf(kFloor, {{8, 20}, {8, 21}, {9, 20}, {9, 21}})), {}, false);  // a wall
  map.update(gridAt(100'000, gridOf(kFloor, {{8, 20}, {8, 21}, {9, 20}, {9, 21}})), {}, false);
  EXPECT_TRUE(map.moverSightings().empty());
  // One grid cell, x [1.22, 1.345), y [0, 0.125), holds wholly only the 2 map cells x [1.25, 1.30):
  // fewer than 3, no sighting (the edge of a wall's grid cell seen from a step further on).
  LocalMap edge(p, Footprint{});
  edge.update(gridAt(0, gridOf(kFloor)), {}, false);
  edge.update(gridAt(100'000, gridOf(0, {{8, 20}})), {}, false);
  EXPECT_EQ(edge.at(1.225, 0.025), MapCell::kObstacle);
  EXPECT_TRUE(edge.moverSightings().empty());
  // Poles where the floor was seen (drop-out on a glossy floor): no sighting.
  LocalMap poles(p, Footprint{});
  poles.update(gridAt(0, gridOf(kFloor)), {}, false);
  GridView dropped = gridOf(0);
  for (int ix : {8, 9})
    for (int iy : {20, 21}) dropped.cells[dropped.index(ix, iy)] = kPole;
  poles.update(gridAt(100'000, dropped), {}, false);
  EXPECT_EQ(poles.at(1.275, 0.125), MapCell::kPole);
  EXPECT_TRUE(poles.moverSightings().empty());
  LocalMapParams no_movers = bare();
  no_movers.mover_speed_mps = 0.0;
  LocalMap off(no_movers, Footprint{});
  off.update(gridAt(0, gridOf(kFloor)), {}, false);
  off.update(gridAt(100'000, gridOf(0, {{8, 20}, {8, 21}, {9, 20}, {9, 21}})), {}, false);
  EXPECT_TRUE(off.moverSightings().empty());
  off.update(gridAt(600'000, gridOf(0)), {}, false);
  EXPECT_FALSE(off.mayHoldMover(1.325, 0.575));
}

// A map cell is its floor seen only when the whole of it lies on grid cells that saw floor. With the
// robot at x = 0.01 the grid's row 7 covers odometry x [1.105, 1.23) and row 8 [1.23, 1.355): the
// map cell x [1.20, 1.25) lies 3 cm on row 7 and 2 cm on row 8.
TEST(LocalMap, FloorBesideAnObstacleDoesNotClearTheCellItSharesWithIt) {
  LocalMapParams p = bare();
  p.clear_after_frames = 4;
  LocalMap map(p, Footprint{});
  const Pose2 robot{0.01, 0.0, 0.0};
  map.update(gridOf(0, {{8, 20}}), robot, false);
  EXPECT_EQ(map.at(1.225, 0.025), MapCell::kObstacle);  // partly under the obstacle's grid cell: marked
  GridView floor_beside = gridOf(0);
  floor_beside.cells[7 * 40 + 20] = kFloor;  // row 7 sees floor, row 8 sees nothing (out of view)
  for (int i = 0; i < 10; ++i) map.update(floor_beside, robot, false);
  EXPECT_EQ(map.at(1.225, 0.025), MapCell::kObstacle);  // its part on row 8 was not seen again
  EXPECT_EQ(map.at(1.175, 0.025), MapCell::kFree);      // wholly on row 7: its floor seen
  EXPECT_EQ(map.at(1.275, 0.025), MapCell::kObstacle);
  // Nor is an unknown cell half on seen floor and half on unseen space taken as free.
  EXPECT_EQ(map.at(1.125, 0.025), MapCell::kUnknown);   // x [1.10, 1.15): 0.5 cm of it on row 6, unseen
  for (int i = 0; i < 4; ++i) map.update(gridOf(kFloor), robot, false);  // all floor: cleared
  EXPECT_EQ(map.at(1.225, 0.025), MapCell::kFree);
}

// The detector puts a floor pixel where its ray meets the floor: the bottom 5 cm of a box's face seen
// from 0.45 m up is floor that far beyond the face, up to 0.11 of the range. Grid cell (32, 20) is
// the face, 4.0-4.125 m ahead. With share 0.12, floor reported at a cell's centre is looked back from
// by 0.12 of its range plus a cell: from row 38 (centre 4.8125) 0.70 m, to x 4.11, inside the face's
// row: not seen; from row 39 (4.9375) 0.72 m, to x 4.22, short of it: seen.
TEST(LocalMap, FloorJustBehindAnObstacleOnTheLineOfSightIsNotSeen) {
  GridView g;
  g.num_x = 48;
  g.num_y = 40;
  g.cells.assign(48 * 40, kFloor);
  g.cells[g.index(32, 20)] = kObstacle;
  const GridView evidence = withoutFloorBehindObstacles(g, 0.12);
  for (int ix = 33; ix <= 38; ++ix) EXPECT_EQ(evidence.cells[g.index(ix, 20)], 0) << ix;
  for (int ix : {31, 39, 47}) EXPECT_EQ(evidence.cells[g.index(ix, 20)], kFloor) << ix;  // in front; past the reach
  EXPECT_EQ(evidence.cells[g.index(34, 23)], kFloor);  // beside the line of sight: seen
  EXPECT_EQ(evidence.cells[g.index(32, 20)], kObstacle);
  EXPECT_EQ(withoutFloorBehindObstacles(g, 0.0).cells, g.cells);  // off

  // In the map: the box's inside, marked when it was seen at 1 m, is not cleared by floor reported
  // behind its face from 4 m, and unknown cells there stay unknown; floor past the reach is seen.
  LocalMapParams p = bare();
  p.clear_after_frames = 1;
  p.size_cells = 240;  // 12 m: from the robot at 0 the window reaches x 6
  LocalMap map(p, Footprint{});
  GridView near = g;
  std::fill(near.cells.begin(), near.cells.end(), 0);
  near.cells[near.index(8, 20)] = near.cells[near.index(9, 20)] = kObstacle;  // x 1.0-1.25 from the sensor
  map.update(near, {3.0, 0.0, 0.0}, false);  // the sensor at x 3.22: the box at x 4.22-4.47
  EXPECT_EQ(map.at(4.40, 0.06), MapCell::kObstacle);
  for (int i = 0; i < 4; ++i) map.update(g, {0.0, 0.0, 0.0}, false);  // the face (32, 20) at x 4.22-4.345
  EXPECT_EQ(map.at(4.40, 0.06), MapCell::kObstacle);  // row 33 behind the face: not cleared
  EXPECT_EQ(map.at(4.80, 0.06), MapCell::kUnknown);   // row 36: not seen
  EXPECT_EQ(map.at(5.15, 0.06), MapCell::kFree);      // row 39: seen
  EXPECT_EQ(map.at(4.40, 0.50), MapCell::kFree);      // beside the line of sight
  LocalMapParams off = p;
  off.floor_behind_obstacle_share = 0.0;
  LocalMap believing(off, Footprint{});
  believing.update(near, {3.0, 0.0, 0.0}, false);
  believing.update(g, {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(believing.at(4.40, 0.06), MapCell::kFree);  // what random_2904 did: the box's inside cleared
}

// What the law is given: the frame's grid with the remembered cells under it. Grid cell (8, 20) seen
// from the start marks the map cells x [1.20, 1.35), y [0, 0.15) (each map cell it touches).
// With the robot 0.5 m on, its sensor at x 0.72, they are at x [0.48, 0.63) from the sensor: grid
// rows 3 and 4 (nearer than the camera's floor: no longer in view), columns 20 and 21 (y from -2.5 by
// 0.125): every grid cell they touch.
TEST(LocalMap, TheLawIsGivenWhatTheMapRemembersUnderTheGrid) {
  LocalMap map(bare(), Footprint{});
  map.update(gridOf(0, {{8, 20}}), {0.0, 0.0, 0.0}, false);
  const Pose2 on{0.5, 0.0, 0.0};
  map.update(gridOf(0), on, false);
  auto marked = [](const GridView& g) {
    std::vector<std::pair<int, int>> cells;
    for (int ix = 0; ix < g.num_x; ++ix)
      for (int iy = 0; iy < g.num_y; ++iy)
        if (g.cells[g.index(ix, iy)] != 0) cells.emplace_back(ix, iy);
    return cells;
  };
  using Cells = std::vector<std::pair<int, int>>;
  EXPECT_EQ(marked(map.withRemembered(gridOf(0), on)), (Cells{{3, 20}, {3, 21}, {4, 20}, {4, 21}}));
  // At (1.0, -0.5) facing +y, the sensor at (1.0, -0.28): ahead is +y, left is -x, so the cells are
  // x [0.28, 0.43) ahead (rows 2 and 3) and y (-0.35, -0.20] (columns 17 and 18).
  EXPECT_EQ(marked(map.withRemembered(gridOf(0), {1.0, -0.5, M_PI / 2})), (Cells{{2, 17}, {2, 18}, {3, 17}, {3, 18}}));
  // What the frame saw stands: a pole stays a pole, floor stays floor (the map's cell there clears
  // in its own time); only the cells it saw nothing in are filled.
  GridView seen_now = gridOf(0);
  seen_now.cells[4 * 40 + 20] = 2;
  seen_now.cells[4 * 40 + 21] = kFloor;
  const GridView with = map.withRemembered(seen_now, on);
  EXPECT_EQ(with.cells[4 * 40 + 20], 2);
  EXPECT_EQ(with.cells[4 * 40 + 21], kFloor);
  EXPECT_EQ(with.cells[3 * 40 + 21], kObstacle);
  EXPECT_EQ(with.cells[4 * 40 + 22], 0);
  // An empty map adds nothing.
  EXPECT_TRUE(marked(LocalMap(bare(), Footprint{}).withRemembered(gridOf(0), on)).empty());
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

// The turning circle (radius hypot(0.25, 0.25) + 0.1 = 0.454 m) is assumed free in a frame that is
// not blind; with turning_disc_ahead_free false (the default) only beside and behind the front edge (0.25 m ahead
// of the centre), not ahead of it outside the view: a table leg at the front-left corner, (0.33,
// 0.30) from the centre, is 70 degrees off the sensor's axis (0.11 m ahead of it, 0.30 m left) and
// in no image.
TEST(LocalMap, TheTurningCircleIsAssumedFreeBesideTheRobotAndAheadOfItsFrontOnlyIfSoConfigured) {
  LocalMapParams p = bare();
  p.turning_disc_free = true;
  p.turning_disc_ahead_free = true;
  LocalMap whole(p, Footprint{});
  whole.update(gridOf(0), {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(whole.at(0.0, 0.40), MapCell::kFree);
  EXPECT_EQ(whole.at(0.33, 0.30), MapCell::kFree);
  p.turning_disc_ahead_free = false;
  LocalMap map(p, Footprint{});
  map.update(gridOf(0), {0.0, 0.0, 0.0}, false);
  EXPECT_EQ(map.at(0.0, 0.40), MapCell::kFree);     // beside the body
  EXPECT_EQ(map.at(-0.30, -0.25), MapCell::kFree);  // behind the right rear corner
  EXPECT_EQ(map.at(0.20, 0.38), MapCell::kFree);    // beside, just behind the front edge
  EXPECT_EQ(map.at(0.33, 0.30), MapCell::kUnknown);  // ahead of the front, out of view
  EXPECT_EQ(map.at(0.33, -0.30), MapCell::kUnknown);
  // Turned a quarter left, at (0, 1): the same places relative to the robot.
  map.update(gridOf(0), {0.0, 1.0, M_PI / 2}, false);
  EXPECT_EQ(map.at(-0.40, 1.0), MapCell::kFree);
  EXPECT_EQ(map.at(-0.30, 1.33), MapCell::kUnknown);
  // A blind frame assumes nothing.
  LocalMap blind(p, Footprint{});
  blind.update(gridOf(0), {0.0, 0.0, 0.0}, true);
  EXPECT_EQ(blind.at(0.0, 0.40), MapCell::kUnknown);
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

// The right side's front transducer (P3-AT number 7: 0.147 m ahead, 0.136 m right, pointing right).
SonarReading rightSide(double range_m) { return {7, p3atSonarRing()[7], range_m}; }

TEST(LocalMap, AnEchoIsHeardAcrossItsConeAtItsRangeUntilAReadingOrTheFloorSaysOtherwise) {
  LocalMapParams p = bare();
  LocalMap map(p, Footprint{});
  map.update(gridOf(0), {0.0, 0.0, 0.0}, false);
  const SonarBeam beam;  // 12.5 deg half angle, 0.15 m blanking, 5 m the most
  // From (0.147, -0.136) pointing -y: an echo at 0.40 m is the arc at y = -0.536 across
  // x = 0.147 +- 0.40 sin(12.5 deg) = +- 0.087.
  // First an echo at 0.30 m (y = -0.436); the one at 0.40 m passes through it: gone.
  map.hear({rightSide(0.30)}, beam, {0.0, 0.0, 0.0});
  ASSERT_TRUE(map.heard(0.147, -0.436));
  map.hear({rightSide(0.40)}, beam, {0.0, 0.0, 0.0});
  EXPECT_TRUE(map.heard(0.147, -0.536));
  EXPECT_TRUE(map.heard(0.147 + 0.07, -0.536 + 0.01));
  EXPECT_FALSE(map.heard(0.147 + 0.15, -0.536));  // outside the cone
  EXPECT_FALSE(map.heard(0.147, -0.436));          // nearer than the echo: nothing there
  EXPECT_EQ(map.at(0.147, -0.536), MapCell::kUnknown);  // the camera's cells are the camera's
  // Heard again, nothing within 1.2 m (or no echo at all): what was heard has gone.
  map.hear({rightSide(beam.max_range_m)}, beam, {0.0, 0.0, 0.0});
  EXPECT_FALSE(map.heard(0.147, -0.536));
  // An echo again; then the robot, turned a quarter left and moved, hears it from elsewhere: the
  // cell stays in the odometry frame, and a reading that does not pass over it leaves it.
  map.hear({rightSide(0.40)}, beam, {0.0, 0.0, 0.0});
  map.hear({rightSide(beam.max_range_m)}, beam, {0.0, 0.0, M_PI / 2});  // pointing +x now
  EXPECT_TRUE(map.heard(0.147, -0.536));
  // Nearer than the blanking distance a reading says nothing: an echo there is not cleared by it.
  map.hear({rightSide(0.40)}, beam, {0.0, -0.30, 0.0});  // the arc at y = -0.836
  EXPECT_TRUE(map.heard(0.147, -0.536));                  // 0.10 m from the transducer: blanked
  // The camera seeing the cell's floor clears it: the frame's grid (x forward of the sensor, 0.22 m
  // ahead of the centre) from the robot at (-1, -0.536) facing +x: floor everywhere.
  map.update(gridOf(kFloor), {-1.0, -0.536, 0.0}, false);
  EXPECT_FALSE(map.heard(0.147, -0.536));
  // Sonar off: nothing is heard.
  p.sonar_use_within_m = 0.0;
  LocalMap deaf(p, Footprint{});
  deaf.update(gridOf(0), {0.0, 0.0, 0.0}, false);
  deaf.hear({rightSide(0.40)}, beam, {0.0, 0.0, 0.0});
  EXPECT_FALSE(deaf.heard(0.147, -0.536));
}

TEST(MotionCheck, AnEchoBesideTheRearHalfBlocksTheTurnInPlaceThatSwingsTheCornerIntoIt) {
  LocalMapParams lp = bare();
  lp.turning_disc_free = true;  // the turning circle free, the floor ahead seen: only the echo says otherwise
  LocalMap map(lp, Footprint{});
  map.update(gridOf(kFloor), {0.0, 0.0, 0.0}, false);
  // Rear ring number 8 (0.144 m behind the centre, 0.136 m right, pointing right) hears someone
  // 0.19 m off: at (-0.144, -0.326), 0.026 m outside the outline grown by its 0.05 m margin. Turning
  // in place left, the outline's right rear corner swings forward and outward into them within
  // 0.2 rad; turning right, the right side draws away from them.
  map.hear({{8, p3atSonarRing()[8], 0.19}}, SonarBeam{}, {0.0, 0.0, 0.0});
  ASSERT_TRUE(map.heard(-0.144, -0.326));
  MotionCheckParams p;
  EXPECT_TRUE(checkSweep(map, {}, 0.0, 0.0, 0.0, -1.0, p).ok());
  const SweepVerdict left = checkSweep(map, {}, 0.0, 0.0, 0.0, 1.0, p);
  EXPECT_EQ(left.blocker, Blocker::kHeard);
  EXPECT_LT(left.x, 0.0);
  EXPECT_LT(left.y, -0.25);
  // Not even a trapped robot's last resort (unseen space allowed) turns into it.
  EXPECT_EQ(checkSweep(map, {}, 0.0, 0.0, 0.0, 1.0, p, true).blocker, Blocker::kHeard);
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

// The wish (0.31 m/s, 1.5 rad/s left) cannot be had. Without a discount, the nearest is driving on
// slower while turning the same way: 2 * (0.31 - 0.217) / 0.8 = 0.23 for (0.217, 1.5) against
// 2 * 0.31 / 0.8 = 0.775 for turning in place at 1.5. A discount of 1.0 puts turning in place the
// wish's way (0.775 - 1.0 < 0) before anything that still drives on; never the other way.
TEST(MotionCheck, ADiscountPutsTurningInPlaceTheWishsWayFirst) {
  // Where the first candidate that `is` stands (the list's size when there is none).
  auto firstWhere = [](const std::vector<Candidate>& c, auto is) {
    return static_cast<std::size_t>(std::find_if(c.begin(), c.end(), is) - c.begin());
  };
  auto inPlace = [](const Candidate& k) { return k.linear_mps == 0.0 && k.angular_radps != 0.0; };
  auto inPlaceRight = [](const Candidate& k) { return k.linear_mps == 0.0 && k.angular_radps < 0.0; };
  const auto plain = candidatesNear(0.31, 1.5, 0.8, 5.6, 0.1);
  EXPECT_DOUBLE_EQ(plain.front().linear_mps, 0.31);
  EXPECT_GT(plain[1].linear_mps, 0.0);
  EXPECT_GT(firstWhere(plain, inPlace), 5u);

  CandidateChoice discount;
  discount.in_place_turn_discount = 1.0;
  const auto discounted = candidatesNear(0.31, 1.5, 0.8, 5.6, 0.1, discount);
  EXPECT_DOUBLE_EQ(discounted.front().linear_mps, 0.0);  // before the wish itself: the wish is not had
  EXPECT_DOUBLE_EQ(discounted.front().angular_radps, 1.5);
  for (std::size_t i = 0; i < 6; ++i) {
    if (discounted[i].linear_mps == 0.0) {
      EXPECT_GT(discounted[i].angular_radps, 0.0) << i;
    }
  }
  // Turning right in place, against the wish, gets no discount.
  ASSERT_LT(firstWhere(discounted, inPlaceRight), discounted.size());
  EXPECT_GE(firstWhere(discounted, inPlaceRight), firstWhere(plain, inPlaceRight));
  // A wish that does not turn gets no discount either.
  const auto straight = candidatesNear(0.5, 0.0, 0.8, 5.6, 0.1, discount);
  EXPECT_GT(firstWhere(straight, inPlace), 5u);
}

// A wish of 0.16 m/s turning right at 1.5 rad/s (0.5 m from a wall, at high_speed). Driving straight on
// at that speed is among the candidates by default (0.05 m/s is the least), and left out when the least
// is a quarter of the top speed, 0.2 m/s: creeping at the wall makes no way.
TEST(MotionCheck, StraightCreepSlowerThanTheLeastIsLeftOut) {
  auto straightOn = [](const std::vector<Candidate>& c) {
    return std::count_if(c.begin(), c.end(), [](const Candidate& k) { return k.linear_mps > 0.0 && k.angular_radps == 0.0; });
  };
  EXPECT_GT(straightOn(candidatesNear(0.16, -1.5, 0.8, 5.6, 0.1)), 0);
  CandidateChoice quarter;
  quarter.straight_creep_min_mps = 0.2;
  const auto c = candidatesNear(0.16, -1.5, 0.8, 5.6, 0.1, quarter);
  EXPECT_EQ(straightOn(c), 0);
  // The arcs at that speed stay: turning less, the same way.
  EXPECT_TRUE(std::any_of(c.begin(), c.end(), [](const Candidate& k) { return k.linear_mps == 0.16 && k.angular_radps == -0.5; }));
  // A faster wish still drives straight on: 0.5 m/s is above the least.
  EXPECT_GT(straightOn(candidatesNear(0.5, -1.5, 0.8, 5.6, 0.1, quarter)), 0);
}

// The wish (0.16, -1.5). Turning left at 0.5 rad/s at that speed costs 2 / 2 + 0.5 = 1.5 by default,
// before backing off (2 * 0.26 / 0.8 + 0.75 + 1.5 = 2.9); at an other-way cost of 2.5 it costs 3.5, after it.
TEST(MotionCheck, TheOtherWaysCostPutsBackingOffBeforeTurningAgainstTheWish) {
  auto firstWhere = [](const std::vector<Candidate>& c, auto is) {
    return std::find_if(c.begin(), c.end(), is) - c.begin();
  };
  auto otherWay = [](const Candidate& k) { return k.angular_radps > 0.0; };
  auto backing = [](const Candidate& k) { return k.linear_mps < 0.0; };
  const auto plain = candidatesNear(0.16, -1.5, 0.8, 5.6, 0.1);
  EXPECT_LT(firstWhere(plain, otherWay), firstWhere(plain, backing));
  CandidateChoice dear;
  dear.other_way_cost = 2.5;
  const auto c = candidatesNear(0.16, -1.5, 0.8, 5.6, 0.1, dear);
  EXPECT_GT(firstWhere(c, otherWay), firstWhere(c, backing));
  EXPECT_LT(firstWhere(c, otherWay), static_cast<std::ptrdiff_t>(c.size()));  // still tried, last
}

// --- OpenSide ---

// The whole grid seen as floor from the origin, with a wall across it at grid row 16 (sensor x
// [2.0, 2.125), odometry x from 2.22): straight ahead the free run ends there, sampled every 2.5 cm.
// Behind, only the footprint (driven, to 0.25 m) is known: the run ends at its edge.
TEST(OpenSide, AFreeRunEndsAtTheFirstOccupiedOrUnknownCell) {
  LocalMap map(bare(), Footprint{});
  GridView g = gridOf(kFloor);
  for (int iy = 0; iy < 40; ++iy) g.cells[g.index(16, iy)] = kObstacle;
  map.update(g, {}, false);
  EXPECT_NEAR(freeRunM(map, {}, 0.0, 3.0), 2.22, 0.026);
  EXPECT_NEAR(freeRunM(map, {}, M_PI, 3.0), 0.25, 0.026);
  EXPECT_DOUBLE_EQ(freeRunM(map, {}, 0.0, 1.0), 1.0);  // no farther than asked
}

// A wall along the robot's right, grid column 15 (y [-0.625, -0.5)), the floor seen everywhere
// else ahead: the rays to the right end at it (the 15 degree one after 0.5 / sin 15 = 1.9 m), those
// to the left run on for 3 m or leave the seen floor later, so a turn should go left; mirrored, right;
// with a wall each side, neither side is clearly more open.
TEST(OpenSide, TheSideWhoseFloorReachesFartherIsOpen) {
  auto mapWithWallsAt = [](std::initializer_list<int> columns) {
    LocalMap map(bare(), Footprint{});
    GridView g = gridOf(kFloor);
    for (int iy : columns)
      for (int ix = 0; ix < 40; ++ix) g.cells[g.index(ix, iy)] = kObstacle;
    map.update(g, {}, false);
    return map;
  };
  EXPECT_NEAR(freeRunM(mapWithWallsAt({15}), {}, -0.26, 3.0), 0.5 / std::sin(0.26), 0.03);
  EXPECT_EQ(openSide(mapWithWallsAt({15}), {}), +1);
  EXPECT_EQ(openSide(mapWithWallsAt({24}), {}), -1);  // y [0.5, 0.625)
  EXPECT_EQ(openSide(mapWithWallsAt({15, 24}), {}), 0);
}

}  // namespace
}  // namespace poleguard
