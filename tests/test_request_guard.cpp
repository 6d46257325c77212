// Guard mode's safety layer on a request (request_guard.hpp): the zones along the requested arc,
// around, stop; and the controller following the request in force. Maps built from hand-made grids:
// the detector's 0.125 m cells from the sensor, whose floor point lies 0.22 m ahead of the robot's
// centre, so grid row ix spans 0.22 + 0.125 ix to 0.345 + 0.125 ix m ahead of the centre. The
// footprint is 0.5 x 0.5 m, grown by the check's 0.05 m margin: its front is 0.30 m ahead.
#include <gtest/gtest.h>

#include <cmath>

#include "poleguard/controller/controller.hpp"
#include "poleguard/controller/controller_config.hpp"
#include "poleguard/controller/request_guard.hpp"

namespace poleguard {
namespace {

constexpr std::uint8_t kObstacle = 1, kFloor = 4;

// 40 x 40 cells of 0.125 m, x from the sensor, y from -2.5 m: floor, with obstacles at (ix, iy).
GridView floorWith(std::initializer_list<std::pair<int, int>> obstacles, std::int64_t seq = 1) {
  GridView g;
  g.num_x = g.num_y = 40;
  g.cells.assign(1600, kFloor);
  for (const auto& [ix, iy] : obstacles) g.cells[g.index(ix, iy)] = kObstacle;
  g.seq = seq;
  g.utime = seq * 33'333;
  return g;
}

// A wall across the whole grid in row ix.
GridView wallAtRow(int ix) {
  GridView g = floorWith({});
  for (int iy = 0; iy < g.num_y; ++iy) g.cells[g.index(ix, iy)] = kObstacle;
  return g;
}

struct Mapped {
  ControllerParams params;
  LocalMap map{params.local_map, footprintOf(params.near_memory)};
  explicit Mapped(const GridView& grid) { map.update(grid, {}, false); }
  GuardView view(bool blind = false) const { return {map, {}, 0.0, 0.0, blind}; }
};

TEST(RequestGuard, ClearanceAlongTheArcIsTheDistanceTheGrownOutlineGoesBeforeTouching) {
  // Row 10 begins 1.47 m ahead of the centre: the grown front (0.30 m) meets it after 1.17 m; in
  // the map's 0.05 m cells (a grid cell's samples reach into its neighbours' map cells) and the
  // arc's 0.025 m steps: 1.05 to 1.20 m.
  const Mapped m(wallAtRow(10));
  const ArcClearance ahead = clearanceAlong(m.map, {}, 0.2, 0.0, 0.05, 2.5);
  EXPECT_GE(ahead.distance_m, 1.05);
  EXPECT_LE(ahead.distance_m, 1.20);
  EXPECT_EQ(ahead.what.blocker, Blocker::kOccupied);
  // Backing, nothing behind within 2.5 m (the map holds nothing there: unknown does not end it).
  const ArcClearance behind = clearanceAlong(m.map, {}, -0.1, 0.0, 0.05, 2.5);
  EXPECT_DOUBLE_EQ(behind.distance_m, 2.5);
  EXPECT_TRUE(behind.what.ok());
  // A turn left of radius 1 m leaves the wall's row ahead later than going straight.
  EXPECT_GT(clearanceAlong(m.map, {}, 0.2, 0.2, 0.05, 2.5).distance_m, ahead.distance_m);
}

TEST(RequestGuard, FarFromAnythingTheRequestIsFollowedAsAsked) {
  const Mapped m(wallAtRow(10));
  const VelocityCommand c = guardRequest(0.2, 0.1, m.view(), GuardZones{}, m.params.motion_check).command;
  EXPECT_EQ(c.reason, CommandReason::kRequested) << c.detail;
  EXPECT_DOUBLE_EQ(c.linear_mps, 0.2);
  EXPECT_DOUBLE_EQ(c.angular_radps, 0.1);
}

TEST(RequestGuard, ApproachIsNeverFasterThanTheTimeToCollisionAllows) {
  // 1.05-1.20 m to the wall along the arc, kept 1.5 s away: 0.70-0.80 m/s. At 0.8 m/s asked,
  // slowed to that, the arc kept (the turn slowed alike).
  const Mapped m(wallAtRow(10));
  const VelocityCommand c = guardRequest(0.8, 0.4, m.view(), GuardZones{}, m.params.motion_check).command;
  EXPECT_EQ(c.reason, CommandReason::kGuardSlow) << c.detail;
  EXPECT_DOUBLE_EQ(c.linear_mps, clearanceAlong(m.map, {}, 0.8, 0.4, 0.05, 2.5).distance_m / 1.5);
  EXPECT_LT(c.linear_mps, 0.8);
  EXPECT_NEAR(c.angular_radps / c.linear_mps, 0.5, 1e-9);
  EXPECT_NE(c.detail.find("approach"), std::string::npos) << c.detail;
}

TEST(RequestGuard, InTheSlowdownZoneAtHalfTheSpeed) {
  // Row 2 begins 0.47 m ahead: 0.17 m (0.15-0.20) for the grown front, inside the 0.4 m zone, not the
  // 0.1 m stop zone: half of 0.2 m/s (the approach allows 0.10-0.13 m/s: at least 0.1).
  const Mapped m(wallAtRow(2));
  const VelocityCommand c = guardRequest(0.2, 0.0, m.view(), GuardZones{}, m.params.motion_check).command;
  EXPECT_EQ(c.reason, CommandReason::kGuardSlow) << c.detail;
  EXPECT_NEAR(c.linear_mps, 0.1, 1e-9);
  EXPECT_NE(c.detail.find("slowdown zone, occupied space at"), std::string::npos) << c.detail;
}

TEST(RequestGuard, InTheStopZoneForwardStopsAndATurnAskedForIsMadeInPlace) {
  // Row 1 begins 0.345 m ahead: 0.045 m for the grown front, in the stop zone.
  const Mapped m(wallAtRow(1));
  VelocityCommand c = guardRequest(0.2, 0.0, m.view(), GuardZones{}, m.params.motion_check).command;
  EXPECT_EQ(c.reason, CommandReason::kGuardStop) << c.detail;
  EXPECT_TRUE(c.still());
  EXPECT_NE(c.detail.find("stop zone"), std::string::npos) << c.detail;
  // With the wall at row 2 (0.47 m), beyond the corners' circle, and the stop zone 0.2 m: the
  // forward part stops and the turn asked for is made in place.
  const Mapped farther(wallAtRow(2));
  GuardZones wide;
  wide.stop_m = 0.2;
  c = guardRequest(0.2, 0.5, farther.view(), wide, farther.params.motion_check).command;
  EXPECT_EQ(c.reason, CommandReason::kGuardStop) << c.detail;
  EXPECT_EQ(c.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(c.angular_radps, 0.5);
}

TEST(RequestGuard, SomethingSmallAheadIsGoneAroundOnTheSideAwayFromIt) {
  // One cell at row 3 (0.595-0.72 m ahead), y 0 to 0.125 m (just left of the heading): 0.295 m to go
  // straight on, inside the slowdown zone. An arc turning right keeps it beyond the zone.
  const Mapped m(floorWith({{3, 20}}));
  const VelocityCommand c = guardRequest(0.2, 0.0, m.view(), GuardZones{}, m.params.motion_check).command;
  EXPECT_EQ(c.reason, CommandReason::kGuardAround) << c.detail;
  EXPECT_LT(c.angular_radps, 0.0);
  EXPECT_GE(c.angular_radps, -1.0);
  EXPECT_GT(c.linear_mps, 0.0);
  EXPECT_GE(clearanceAlong(m.map, {}, c.linear_mps, c.angular_radps, 0.05, 2.5).distance_m, GuardZones{}.slowdown_m);
  // Already turned 0.6 rad (34 deg) right of the request by going around: no farther right; left,
  // toward the thing, is not clear of the slowdown zone either: it slows.
  const VelocityCommand budget_spent =
      guardRequest(0.2, 0.0, m.view(), GuardZones{}, m.params.motion_check, -0.6).command;
  EXPECT_GE(budget_spent.angular_radps, 0.0) << budget_spent.detail;
  // With no steering allowed it slows instead.
  GuardZones straight;
  straight.steer_max_radps = 0.0;
  const VelocityCommand slowed = guardRequest(0.2, 0.0, m.view(), straight, m.params.motion_check).command;
  EXPECT_EQ(slowed.reason, CommandReason::kGuardSlow) << slowed.detail;
  EXPECT_EQ(slowed.angular_radps, 0.0);
}

TEST(RequestGuard, ClearAgainItTurnsBackTowardTheRequestsHeading) {
  // Nothing near: 0.3 rad right of the request's heading after going around, it turns left at
  // 0.3 rad/s (heading_back_per_s 1.0 a radian off); within 0.05 rad it goes as asked.
  const Mapped m(floorWith({}));
  const VelocityCommand back = guardRequest(0.2, 0.0, m.view(), GuardZones{}, m.params.motion_check, -0.3).command;
  EXPECT_EQ(back.reason, CommandReason::kGuardAround) << back.detail;
  EXPECT_NEAR(back.angular_radps, 0.3, 1e-9);
  EXPECT_NE(back.detail.find("back toward the request's heading"), std::string::npos) << back.detail;
  const VelocityCommand on = guardRequest(0.2, 0.0, m.view(), GuardZones{}, m.params.motion_check, -0.04).command;
  EXPECT_EQ(on.reason, CommandReason::kRequested);
  EXPECT_EQ(on.angular_radps, 0.0);
}

TEST(RequestGuard, BlindForwardStopsAndBackingGoesOnlyThroughDrivenSpace) {
  Mapped m(wallAtRow(10));
  VelocityCommand c = guardRequest(0.2, 0.0, m.view(true), GuardZones{}, m.params.motion_check).command;
  EXPECT_EQ(c.reason, CommandReason::kGuardStop);
  EXPECT_TRUE(c.still());
  EXPECT_NE(c.detail.find("blind"), std::string::npos);
  // Backing into space never driven through is refused by the motion check.
  c = guardRequest(-0.1, 0.0, m.view(true), GuardZones{}, m.params.motion_check).command;
  EXPECT_TRUE(c.still()) << c.detail;
  EXPECT_NE(c.detail.find("not driven through"), std::string::npos) << c.detail;
}

// The controller in guard mode: the request in force drives; none, or one that lapsed, stops it.
TEST(GuardMode, TheControllerFollowsTheRequestInForceAndStopsWhenItLapses) {
  ControllerParams p;
  p.mode = ControlMode::kGuard;
  Controller controller(p);
  auto frame = [&](std::int64_t seq) {
    const GridView g = floorWith({}, seq);
    controller.onGrid(g, g.utime);
    controller.onValidity({0.0, g.utime, g.seq}, g.utime);
    return controller.update(g.utime);
  };
  VelocityCommand c = frame(1);
  EXPECT_EQ(c.reason, CommandReason::kStop);
  EXPECT_EQ(c.detail, "no request in force");
  EXPECT_TRUE(c.still());
  // Teleop asks 0.3 m/s (over the profile's 0.2) for 0.2 s: ramped at 0.6 m/s^2 toward 0.2 m/s.
  ASSERT_EQ(controller.onRequest({"teleop", 2, 66'666, 0.3, 0.0, 0.2}, 66'666), "");
  c = frame(2);
  EXPECT_EQ(c.reason, CommandReason::kRequested) << c.detail;
  EXPECT_NEAR(c.linear_mps, 0.6 * 0.0333, 1e-3);
  for (int seq = 3; seq <= 8; ++seq) {
    ASSERT_EQ(controller.onRequest({"teleop", 2, seq * 33'333, 0.3, 0.0, 0.2}, seq * 33'333), "");
    c = frame(seq);
  }
  EXPECT_LE(c.linear_mps, 0.2);
  EXPECT_GT(c.linear_mps, 0.1);
  EXPECT_NE(c.detail.find("request of teleop"), std::string::npos);
  // Teleop stops sending after frame 8 (0.267 s): its request holds to 0.467 s. Between frames the
  // controller stops the robot as soon as it lapses.
  EXPECT_FALSE(controller.stopIfRequestLapsed(466'000));
  const auto stop = controller.stopIfRequestLapsed(467'000);
  ASSERT_TRUE(stop);
  EXPECT_TRUE(stop->still());
  EXPECT_EQ(stop->reason, CommandReason::kStop);
  EXPECT_FALSE(controller.stopIfRequestLapsed(500'000));  // once: it is at rest
  c = frame(15);
  EXPECT_TRUE(c.still());
  EXPECT_EQ(c.detail, "no request in force");
}

TEST(GuardMode, AConfigAsksForTheLocalMapAndTheZonesInOrder) {
  EXPECT_THROW(loadControllerConfig(ConfigReader::fromString("mode: guard\nlocal_map: {enabled: false}")), ConfigError);
  EXPECT_THROW(loadControllerConfig(ConfigReader::fromString("mode: steer")), ConfigError);
  EXPECT_THROW(loadControllerConfig(ConfigReader::fromString("guard: {stop_m: 0.5, slowdown_m: 0.3}")), ConfigError);
  EXPECT_EQ(loadControllerConfig(ConfigReader::fromString("mode: guard")).law.mode, ControlMode::kGuard);
}

}  // namespace
}  // namespace poleguard

namespace poleguard {
namespace {

// Goal mode's planner on maps from hand-made grids (the grid covers 0.22-5.22 m ahead of the
// centre, 2.5 m either side; behind the robot the map is unseen).
TEST(GoalPlanner, OnSeenFloorTheWayIsStraightAndReachesTheGoal) {
  const Mapped m(floorWith({}));
  const GoalParams p;
  const auto path = planToGoal(m.map, {}, 3.0, 0.0, p);
  ASSERT_TRUE(path);
  EXPECT_TRUE(path->reaches_goal);
  EXPECT_NEAR(path->length_m, 3.0, 0.06);
  EXPECT_DOUBLE_EQ(path->points.back().first, 3.0);
  // Toward the way 0.6 m on (its cells' centres 2.5 cm left of the robot's): at nearly full speed.
  const GoalWish wish = followPath(*path, {}, 3.0, 0.0, 0.2, 2.8, p);
  EXPECT_GT(wish.linear_mps, 0.19);
  EXPECT_LT(std::abs(wish.angular_radps), 0.1);
}

TEST(GoalPlanner, AWallAcrossIsGoneAroundKeepingTheInflationOff) {
  // A wall 1.3 m wide across the way in rows 10-11 (1.47-1.72 m ahead), y -0.625 to 0.625.
  GridView g = floorWith({});
  for (int ix = 10; ix <= 11; ++ix)
    for (int iy = 15; iy < 25; ++iy) g.cells[g.index(ix, iy)] = kObstacle;
  const Mapped m(g);
  const GoalParams p;
  const auto path = planToGoal(m.map, {}, 3.0, 0.0, p);
  ASSERT_TRUE(path);
  EXPECT_TRUE(path->reaches_goal);
  EXPECT_GT(path->length_m, 3.3);  // around a 1.25 m wall's end plus 0.45 m, and back
  for (const auto& [x, y] : path->points) {
    const bool beside_wall = x > 1.47 - p.inflate_m && x < 1.72 + p.inflate_m;
    if (beside_wall) EXPECT_GT(std::abs(y), 0.625 + p.inflate_m - 0.08) << x << " " << y;  // a cell's rounding
  }
  EXPECT_FALSE(goalClosed(m.map, 3.0, 0.0, p));
  EXPECT_TRUE(goalClosed(m.map, 1.6, 0.0, p));   // in the wall
  // A goal may lie as near as the footprint's half width and the margin (0.30 m) to what is held.
  EXPECT_TRUE(goalClosed(m.map, 1.25, 0.0, p));   // 0.22 m before it
  EXPECT_FALSE(goalClosed(m.map, 1.05, 0.0, p));  // 0.42 m before it
  const auto beside = planToGoal(m.map, {}, 1.05, 0.0, p);
  ASSERT_TRUE(beside);
  EXPECT_TRUE(beside->reaches_goal);
}

TEST(GoalPlanner, UnseenFloorNearTheRobotIsClosedAndFarOnOnlyDearer) {
  // Seen floor only in a strip 0.5 m wide straight ahead (rows 0-39, columns 18-21); the rest unseen.
  GridView g = floorWith({});
  for (int ix = 0; ix < g.num_x; ++ix)
    for (int iy = 0; iy < g.num_y; ++iy)
      if (iy < 18 || iy > 21) g.cells[g.index(ix, iy)] = 0;
  const Mapped m(g);
  GoalParams p;
  const auto path = planToGoal(m.map, {}, 2.0, 2.0, p);
  ASSERT_TRUE(path);
  // Out of the footprint's circle, the way keeps to seen floor (the strip, and what the map takes
  // as free in view near the sensor) until 1 m from the centre.
  int near_points = 0;
  for (const auto& [x, y] : path->points)
    if (std::hypot(x, y) < p.unknown_closed_within_m && std::hypot(x, y) > 0.36) {
      ++near_points;
      EXPECT_NE(m.map.at(x, y), MapCell::kUnknown) << x << " " << y;
    }
  EXPECT_GT(near_points, 5);
  p.unknown_closed_within_m = 0.0;
  const auto direct = planToGoal(m.map, {}, 2.0, 2.0, p);
  ASSERT_TRUE(direct);
  EXPECT_LT(direct->length_m, path->length_m);
}

TEST(GoalPlanner, WalledInTheWayEndsAtTheReachableCellNearestTheGoal) {
  ControllerParams params;
  LocalMap map(params.local_map, footprintOf(params.near_memory));
  // Obstacles all round at 0.6 m: the start disc inside, nothing else seen.
  GridView g = floorWith({});
  for (int ix = 0; ix < g.num_x; ++ix)
    for (int iy = 0; iy < g.num_y; ++iy) g.cells[g.index(ix, iy)] = ix <= 2 ? kFloor : kObstacle;
  map.update(g, {}, false);
  GoalParams p;
  p.unknown_closed_within_m = 5.0;  // behind the robot, unseen: closed too
  const auto path = planToGoal(map, {}, 3.0, 0.0, p);
  ASSERT_TRUE(path);  // a way to the cell nearest the goal it can reach
  EXPECT_FALSE(path->reaches_goal);
  EXPECT_LT(path->length_m, 0.6);
}

}  // namespace
}  // namespace poleguard
