#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "poleguard/controller/controller.hpp"
#include "poleguard/controller/paper_law.hpp"

namespace poleguard {
namespace {

constexpr std::int64_t kFrame = 33'333;  // us

// The detector's default grid: 40 x 40 cells of 0.125 m, x from 0, y from -2.5.
// Clear floor seen in every cell (CELL_FLOOR), as the local map needs to let the robot drive.
GridView emptyGrid(std::int64_t seq) {
  GridView g;
  g.num_x = g.num_y = 40;
  g.cells.assign(1600, 4);
  g.seq = seq;
  g.utime = 1000 + seq * kFrame;
  return g;
}

void occupy(GridView& g, double x, double y, std::uint8_t flag = 1) {
  const auto at = g.cellAt(x, y);
  ASSERT_TRUE(at) << x << ", " << y << " is outside the grid";
  g.cells[g.index(at->ix, at->iy)] |= flag;
}

ValidityView validity(const GridView& g, double ratio) { return {ratio, g.utime, g.seq}; }

// Without rate limits, so that one update shows the law itself.
// The law alone, with no rate limit and no guard (the guard's own tests switch it on).
ControllerParams unlimited() {
  ControllerParams p;
  p.linear_accel_mps2 = 1e6;
  p.angular_accel_radps2 = 1e6;
  p.guard_sweep = false;
  return p;
}

struct Step {
  Controller& controller;
  std::int64_t seq = 0;
  VelocityCommand operator()(const GridView& grid, double ratio = 0.1) {
    const std::int64_t now = grid.utime + 5000;
    controller.onGrid(grid, now);
    controller.onValidity(validity(grid, ratio), now);
    return controller.update(now);
  }
};

TEST(ControlLaw, ClearBoxCruisesAtFullSpeedWithTheSourceFrame) {
  Controller c(unlimited());
  Step step{c};
  const auto cmd = step(emptyGrid(7));
  EXPECT_EQ(cmd.reason, CommandReason::kCruise);
  EXPECT_DOUBLE_EQ(cmd.linear_mps, 0.2);
  EXPECT_DOUBLE_EQ(cmd.angular_radps, 0.0);
  EXPECT_EQ(cmd.seq, 7);
  EXPECT_EQ(cmd.utime, 1000 + 7 * kFrame);
}

TEST(ControlLaw, SpeedIsTheGainTimesTheDistanceToTheNearestOccupiedCell) {
  ControllerParams paper = unlimited();
  paper.stop_distance_m = 0.0;  // the paper's v = c1 d
  Controller c(paper);
  Step step{c};
  GridView g = emptyGrid(1);
  occupy(g, 0.55, 0.01);  // cell x [0.5, 0.625), y [0, 0.125): nearest point 0.5 m ahead
  occupy(g, 0.80, 0.01);
  const auto cmd = step(g);
  EXPECT_EQ(cmd.reason, CommandReason::kAvoid);
  EXPECT_NEAR(cmd.linear_mps, 0.2 * 0.5, 1e-12);
  const BoxOccupancy box = occupancyInBox(g, c.params());
  EXPECT_EQ(box.occupied_cells, 2);
  EXPECT_NEAR(box.nearest_m, 0.5, 1e-12);
  // Centroid of the centres (0.5625, 0.0625) and (0.8125, 0.0625): atan2(0.0625, 0.6875).
  EXPECT_NEAR(box.centroid_angle_rad, std::atan2(0.0625, 0.6875), 1e-12);
  // |w| = c2 * angle = 6 * 0.0906 = 0.544, above the 0.5 minimum; turning right, away from it.
  EXPECT_NEAR(cmd.angular_radps, -6.0 * std::atan2(0.0625, 0.6875), 1e-12);

  // With the default stop distance of 0.3 m: v = c1 (d - 0.3), and 0 at or inside it.
  Controller with_stop(unlimited());
  EXPECT_NEAR(Step{with_stop}(g).linear_mps, 0.2 * (0.5 - 0.3), 1e-12);
  GridView near = emptyGrid(2);
  occupy(near, 0.30, 0.01);  // nearest point 0.25 m ahead
  EXPECT_EQ(Step{with_stop}(near).linear_mps, 0.0);
}

TEST(ControlLaw, ADropInTheBoxIsAvoidedLikeAnObstacle) {
  ControllerParams paper = unlimited();
  paper.stop_distance_m = 0.0;
  Controller c(paper);
  GridView g = emptyGrid(1);
  occupy(g, 0.55, 0.01, kCellDrop);  // a stairwell's edge 0.5 m ahead, a little left
  const auto cmd = Step{c}(g);
  EXPECT_EQ(cmd.reason, CommandReason::kAvoid);
  EXPECT_NEAR(cmd.linear_mps, 0.2 * 0.5, 1e-12);
  EXPECT_LT(cmd.angular_radps, 0.0);  // away from it
}

TEST(ControlLaw, TurnsAwayFromTheObstacleSide) {
  {
    Controller c(unlimited());
    GridView g = emptyGrid(1);
    occupy(g, 0.6, 0.2);  // left
    EXPECT_LT(Step{c}(g).angular_radps, 0.0);
    EXPECT_EQ(c.turnDirection(), -1);
  }
  {
    Controller c(unlimited());
    GridView g = emptyGrid(1);
    occupy(g, 0.6, -0.2);  // right
    EXPECT_GT(Step{c}(g).angular_radps, 0.0);
  }
  {
    // Dead ahead: still turns, at the minimum rate.
    Controller c(unlimited());
    GridView g = emptyGrid(1);
    occupy(g, 0.6, -0.0625);
    occupy(g, 0.6, 0.0625);
    EXPECT_NEAR(std::abs(Step{c}(g).angular_radps), 0.5, 1e-12);
  }
  {
    // Poles count like obstacles; cells outside the box do not count (the paper's rule for the side).
    ControllerParams paper = unlimited();
    paper.turn_side_look_m = 0.0;
    Controller c(paper);
    GridView g = emptyGrid(1);
    occupy(g, 0.6, 0.1, /*pole*/ 2);
    occupy(g, 0.6, -0.4);  // beyond y = -0.25
    occupy(g, 1.3, 0.0);   // beyond x = 1.0
    const auto cmd = Step{c}(g);
    EXPECT_EQ(cmd.reason, CommandReason::kAvoid);
    EXPECT_EQ(occupancyInBox(g, c.params()).occupied_cells, 1);
    EXPECT_LT(cmd.angular_radps, 0.0);
  }
}

// Driving along a wall on the right, an obstacle ahead and a little to the left: the paper's rule
// turns right, into the wall, which is outside the box; looking 1.5 m around turns left.
TEST(ControlLaw, ATurnDoesNotGoIntoAWallBesideTheBox) {
  GridView g = emptyGrid(1);
  occupy(g, 0.6, 0.1);
  for (double x = 0.6; x < 1.5; x += 0.125) occupy(g, x, -0.45);
  ControllerParams paper = unlimited();
  paper.turn_side_look_m = 0.0;
  Controller by_box(paper);
  EXPECT_LT(Step{by_box}(g).angular_radps, 0.0);
  Controller looking_around(unlimited());
  EXPECT_GT(Step{looking_around}(g).angular_radps, 0.0);
}

// Something ahead a little to the right: away from it is left, unless the controller says which
// side is open (the map's free floor, openSide); the side is given for the turn that starts, and one
// under way keeps its direction.
TEST(ControlLaw, ATurnStartsTowardThePreferredSide) {
  GridView g = emptyGrid(1);
  occupy(g, 0.6, -0.1);
  const ValidityView clear = validity(g, 0.1);
  PaperLaw by_centroid(unlimited());
  EXPECT_GT(by_centroid.wish(g, clear, g.utime, 0.0).angular_radps, 0.0);
  PaperLaw told(unlimited());
  told.preferTurnSide(-1);
  EXPECT_LT(told.wish(g, clear, g.utime, 0.0).angular_radps, 0.0);
  told.preferTurnSide(+1);
  EXPECT_LT(told.wish(g, clear, g.utime + kFrame, 0.0).angular_radps, 0.0);  // under way: kept
}

TEST(ControlLaw, TheTurningBitHoldsItsDirectionUntilTheBoxIsClear) {
  Controller c(unlimited());
  Step step{c};
  GridView left = emptyGrid(1);
  occupy(left, 0.6, 0.2);
  EXPECT_LT(step(left).angular_radps, 0.0);  // starts turning right
  GridView right = emptyGrid(2);
  occupy(right, 0.6, -0.2);
  EXPECT_LT(step(right).angular_radps, 0.0);  // keeps turning right, though the obstacle is now right
  EXPECT_EQ(step(emptyGrid(3)).reason, CommandReason::kCruise);
  EXPECT_FALSE(c.turning());
  GridView right_again = emptyGrid(4);
  occupy(right_again, 0.6, -0.2);
  EXPECT_GT(step(right_again).angular_radps, 0.0);  // a fresh decision: turn left
}

TEST(ControlLaw, BlindSpotStopsThenTurnsInPlaceUntilTheRatioFallsBack) {
  Controller c(unlimited());
  Step step{c};
  step(emptyGrid(0));
  // Over 40 % invalid: stop at once.
  auto cmd = step(emptyGrid(1), 0.55);
  EXPECT_EQ(cmd.reason, CommandReason::kBlindStop);
  EXPECT_EQ(cmd.linear_mps, 0.0);
  EXPECT_EQ(cmd.angular_radps, 0.0);
  // Still stopped within the 0.3 s stop (frames 1..9 are 0.27 s), then turning in place.
  for (int seq = 2; seq <= 9; ++seq) EXPECT_EQ(step(emptyGrid(seq), 0.55).reason, CommandReason::kBlindStop) << seq;
  cmd = step(emptyGrid(11), 0.55);
  EXPECT_EQ(cmd.reason, CommandReason::kBlindTurn);
  EXPECT_EQ(cmd.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(cmd.angular_radps, 1.0);
  // Exactly 40 % is not over the threshold, but the turn, once begun, goes on in place until it has
  // turned 1.3 rad by its own commands (1 rad/s for a frame period each), then drives again.
  int seq = 12;
  double turned = 1.0 * (emptyGrid(11).utime - emptyGrid(10).utime) * 1e-6;  // frame 11's command, held
  for (; seq < 100; ++seq) {
    cmd = step(emptyGrid(seq), 0.40);
    if (cmd.reason != CommandReason::kBlindTurn) break;
    EXPECT_EQ(cmd.linear_mps, 0.0) << seq;
    EXPECT_DOUBLE_EQ(cmd.angular_radps, 1.0) << seq;
    EXPECT_NE(cmd.detail.find("turned"), std::string::npos) << cmd.detail;
    turned += 1.0 / 30.0;
  }
  EXPECT_EQ(cmd.reason, CommandReason::kCruise);
  EXPECT_DOUBLE_EQ(cmd.linear_mps, 0.2);
  EXPECT_GE(turned, 1.3);
  EXPECT_LT(turned, 1.3 + 2.0 / 30.0);
}

TEST(ControlLaw, ABlindStopThatClearsBeforeTheTurnDrivesOnAtOnce) {
  Controller c(unlimited());
  Step step{c};
  step(emptyGrid(0));
  EXPECT_EQ(step(emptyGrid(1), 0.55).reason, CommandReason::kBlindStop);
  EXPECT_EQ(step(emptyGrid(2), 0.55).reason, CommandReason::kBlindStop);
  // Gone within the 0.3 s stop: no turn was begun, so none is finished.
  EXPECT_EQ(step(emptyGrid(3), 0.2).reason, CommandReason::kCruise);
}

TEST(ControlLaw, WithoutAMinimumBlindTurnTheTurnEndsAsTheRatioFalls) {
  ControllerParams p = unlimited();
  p.blind_turn_min_rad = 0.0;  // the paper
  Controller c(p);
  Step step{c};
  step(emptyGrid(0));
  for (int seq = 1; seq <= 11; ++seq) step(emptyGrid(seq), 0.55);
  EXPECT_EQ(step(emptyGrid(12), 0.55).reason, CommandReason::kBlindTurn);
  EXPECT_EQ(step(emptyGrid(13), 0.40).reason, CommandReason::kCruise);
}

// With the guard on the map: having driven 0.3 m, a blind stop backs off through the space it drove
// (0.154 m by its commands, 0.1 m/s: 47 frames), then turns in place, the corners now clear of what
// stood in front of it.
TEST(ControlLaw, WithTheGuardABlindStopBacksOffThroughDrivenSpaceThenTurns) {
  ControllerParams p = unlimited();
  p.guard_sweep = true;  // on the local map (the default)
  p.blind_back_off = true;
  Controller c(p);
  Step step{c};
  int seq = 0;
  for (; seq < 45; ++seq) ASSERT_EQ(step(emptyGrid(seq)).reason, CommandReason::kCruise) << seq;
  auto cmd = step(emptyGrid(seq++), 0.55);
  EXPECT_EQ(cmd.reason, CommandReason::kBlindStop);
  while (cmd.reason == CommandReason::kBlindStop && seq < 100) cmd = step(emptyGrid(seq++), 0.55);
  int backing = 0;
  for (; cmd.linear_mps < 0.0 && seq < 200; cmd = step(emptyGrid(seq++), 0.55)) {
    EXPECT_EQ(cmd.reason, CommandReason::kBlindTurn);
    EXPECT_DOUBLE_EQ(cmd.linear_mps, -0.1) << cmd.detail;
    EXPECT_DOUBLE_EQ(cmd.angular_radps, 0.0);
    EXPECT_NE(cmd.detail.find("backing off"), std::string::npos) << cmd.detail;
    ++backing;
  }
  EXPECT_GE(backing, 46);
  EXPECT_LE(backing, 48);
  EXPECT_EQ(cmd.reason, CommandReason::kBlindTurn);
  EXPECT_EQ(cmd.linear_mps, 0.0);
  EXPECT_NE(cmd.angular_radps, 0.0) << cmd.detail;
}

TEST(ControlLaw, SlowingDownIsNotRateLimited) {
  ControllerParams p;  // 0.6 m/s^2: 0.02 m/s a frame
  p.max_linear_mps = 0.8;
  p.linear_gain_per_s = 0.8;
  // The rate limiter alone: at 0.8 m/s the object 0.5 m ahead lies inside the braking sweep, and the
  // local map's check would brake at once (MotionCheck's tests).
  p.use_local_map = false;
  Controller c(p);
  Step step{c};
  double v = 0.0;
  int seq = 0;
  for (; seq < 60; ++seq) v = step(emptyGrid(seq)).linear_mps;
  ASSERT_DOUBLE_EQ(v, 0.8);
  // Something 0.5 m ahead: 0.8 (0.5 - 0.3) = 0.16 m/s at once, not 0.78.
  GridView g = emptyGrid(seq);
  occupy(g, 0.55, 0.0);
  const auto cmd = step(g);
  EXPECT_EQ(cmd.reason, CommandReason::kAvoid);
  EXPECT_NEAR(cmd.linear_mps, 0.8 * (0.5 - 0.3), 1e-9);
}

TEST(ControlLaw, StaleOrMismatchedInputGivesAZeroCommand) {
  Controller c(unlimited());
  EXPECT_EQ(c.update(0).reason, CommandReason::kStale);  // nothing yet
  Step step{c};
  const GridView g = emptyGrid(5);
  EXPECT_EQ(step(g).reason, CommandReason::kCruise);
  // 250 ms later with nothing new: stale, zero at once.
  auto cmd = c.update(g.utime + 5000 + 250'000);
  EXPECT_EQ(cmd.reason, CommandReason::kStale);
  EXPECT_EQ(cmd.linear_mps, 0.0);
  EXPECT_EQ(cmd.angular_radps, 0.0);
  EXPECT_NE(cmd.detail.find("200 ms"), std::string::npos) << cmd.detail;
  // Frame 6's grid, but validity ratios only of frame 5: waiting for the partner is no fault at first
  // (no new command), and stale once 200 ms have passed without a matching pair.
  Controller m(unlimited());
  Step{m}(emptyGrid(5));
  const GridView next = emptyGrid(6);
  const std::int64_t now = next.utime + 5000;
  m.onGrid(next, now);
  m.onValidity(validity(g, 0.1), now);
  EXPECT_FALSE(m.newFrameReady());
  EXPECT_FALSE(m.staleness(now).has_value());
  m.onGrid(next, now + 150'000);
  m.onValidity(validity(g, 0.1), now + 150'000);
  cmd = m.update(now + 210'000);
  EXPECT_EQ(cmd.reason, CommandReason::kStale);
  EXPECT_NE(cmd.detail.find("different frames"), std::string::npos) << cmd.detail;
}

TEST(ControlLaw, RateLimitsBoundTheChangeOfTheCommand) {
  ControllerParams p;  // 0.6 m/s^2, 6 rad/s^2
  Controller c(p);
  Step step{c};
  // From rest, the first command moves by one frame period's worth of acceleration.
  EXPECT_NEAR(step(emptyGrid(0)).linear_mps, 0.6 / 30.0, 1e-12);
  const auto one = step(emptyGrid(1));
  EXPECT_NEAR(one.linear_mps, 0.6 / 30.0 + 0.6 * kFrame * 1e-6, 1e-9);
  double v = one.linear_mps;
  for (int seq = 2; seq < 20; ++seq) v = step(emptyGrid(seq)).linear_mps;
  EXPECT_DOUBLE_EQ(v, 0.2);
  // The high-speed profile's limits clamp the law's output.
  ControllerParams fast = unlimited();
  fast.max_linear_mps = 0.8;
  fast.max_angular_radps = 5.6;
  fast.linear_gain_per_s = 0.8;
  fast.stop_distance_m = 0.0;
  fast.guard_sweep = false;  // the law alone: the cell is beside the front corner, which the guard would hold
  Controller f(fast);
  GridView g = emptyGrid(1);
  occupy(g, 0.1, 0.2);  // centre (0.0625, 0.1875): 71 deg to the left, so 6 * 1.25 rad saturates
  const auto cmd = Step{f}(g);
  EXPECT_NEAR(cmd.angular_radps, -5.6, 1e-12);
  EXPECT_NEAR(cmd.linear_mps, 0.8 * 0.125, 1e-12);  // the cell's nearest point is 0.125 m to the left
}

}  // namespace
}  // namespace poleguard

namespace poleguard {
namespace {

// Odometry as base_driver (or the simulator) publishes it, for the frame of `grid`.
OdometryView odometryAt(const GridView& grid, double x, double linear, bool stalled = false) {
  OdometryView o;
  o.x_m = x;
  o.linear_mps = linear;
  o.stalled = stalled;
  o.utime = grid.utime;
  return o;
}

TEST(ControlLaw, StuckAgainstSomethingItBacksOffTheWayItCameThenTurnsAway) {
  // Cruise commanded into a clear box (what it pushes against is in the blind spot), and the
  // wheels say it does not move: after 0.6 s it backs off for 0.8 s, turns 1 rad, then drives on.
  ControllerParams p = unlimited();
  p.recover_when_stuck = true;  // off by default until it measures better on the sweep
  p.use_local_map = false;      // it never moved: the map holds no driven space to back into
  Controller c(p);
  Step step{c};
  std::vector<VelocityCommand> commands;
  for (int i = 0; i < 120; ++i) {
    const GridView g = emptyGrid(i);
    const bool backing = !commands.empty() && commands.back().linear_mps < 0.0;
    c.onOdometry(odometryAt(g, 0.0, backing ? -0.1 : 0.0, !backing));
    commands.push_back(step(g));
  }
  // The first recovery: backing, then turning, then the law again (which, still stuck, recovers again).
  int first_recover = -1, backing = 0, turning = 0, cruising_after = 0;
  for (int i = 0; i < static_cast<int>(commands.size()); ++i) {
    const auto& cmd = commands[i];
    if (cmd.reason == CommandReason::kRecover && first_recover < 0) first_recover = i;
    if (first_recover < 0) continue;
    if (cruising_after == 0 && cmd.reason == CommandReason::kRecover && cmd.linear_mps < 0.0) ++backing;
    if (cruising_after == 0 && cmd.reason == CommandReason::kRecover && cmd.linear_mps == 0.0 && cmd.angular_radps != 0.0)
      ++turning;
    if (cmd.reason == CommandReason::kCruise) ++cruising_after;
  }
  // Stuck once 0.6 s of commanded motion went unmeasured: frame 18 or 19 (the first command starts it).
  EXPECT_GE(first_recover, 18);
  EXPECT_LE(first_recover, 20);
  EXPECT_NEAR(commands[first_recover].linear_mps, -0.1, 1e-9);
  EXPECT_NE(commands[first_recover].detail.find("backing off"), std::string::npos) << commands[first_recover].detail;
  EXPECT_GE(backing, 23);  // 0.8 s at 30 Hz
  EXPECT_LE(backing, 25);
  EXPECT_GE(turning, 25);  // 1 rad at 1 rad/s, at least
  EXPECT_GT(cruising_after, 0);
}

TEST(ControlLaw, MovingWithTheWheelsIsNotStuckAndWithoutOdometryNothingIsAssumed) {
  Controller moving(unlimited());
  Step step{moving};
  for (int i = 0; i < 60; ++i) {
    const GridView g = emptyGrid(i);
    moving.onOdometry(odometryAt(g, 0.2 * i * kFrame * 1e-6, 0.2));
    EXPECT_EQ(step(g).reason, CommandReason::kCruise) << i;
  }
  Controller blind_to_wheels(unlimited());
  Step step2{blind_to_wheels};
  for (int i = 0; i < 60; ++i) EXPECT_EQ(step2(emptyGrid(i)).reason, CommandReason::kCruise) << i;
}

TEST(ControlLaw, OdometryGivesTheMotionInTheRobotsOldFrame) {
  // From (1, 2) heading 90 deg to (1, 2.5) heading 135 deg: 0.5 m forward, nothing sideways, 45 deg left.
  OdometryView a, b;
  a.x_m = 1.0;
  a.y_m = 2.0;
  a.theta_rad = M_PI / 2;
  b.x_m = 1.0;
  b.y_m = 2.5;
  b.theta_rad = 3 * M_PI / 4;
  const Motion m = motionBetween(a, b);
  EXPECT_NEAR(m.x, 0.5, 1e-12);
  EXPECT_NEAR(m.y, 0.0, 1e-12);
  EXPECT_NEAR(m.theta, M_PI / 4, 1e-12);
  // Across the +-pi seam the turn is the short way round; sideways slip shows as y.
  a.theta_rad = 3.1;
  b.theta_rad = -3.1;
  b.x_m = 1.0 + 0.1 * std::sin(3.1);  // 0.1 m to the robot's right: (sin, -cos) of its heading
  b.y_m = 2.0 - 0.1 * std::cos(3.1);
  const Motion n = motionBetween(a, b);
  EXPECT_NEAR(n.theta, 2 * M_PI - 6.2, 1e-12);
  EXPECT_NEAR(n.x, 0.0, 1e-12);
  EXPECT_NEAR(n.y, -0.1, 1e-12);
}

// With the map on, the law also looks at what the map remembers where the frame saw nothing. An
// obstacle seen 0.9 m ahead of the sensor, grid cell (7, 20): odometry x [1.095, 1.22), which marks
// the map cells x [1.10, 1.25), y [0, 0.15). The robot then goes 0.5 m on by its odometry (sensor at
// x 0.72) and the next frame sees nothing nearer than 0.625 m (the camera's floor): those map cells
// are at x [0.38, 0.53) from the sensor, under grid cells (3, 20), (3, 21), (4, 20) and (4, 21):
// 4 cells in the box, nearest 0.375 m, centroid atan(0.125 / 0.5) = 14 deg. Without it, it cruises.
TEST(ControlLaw, WithTheMapTheLawStillAvoidsWhatIsNowNearerThanTheCameraSees) {
  for (const bool law_sees_map : {true, false}) {
    SCOPED_TRACE(law_sees_map);
    ControllerParams p = unlimited();
    p.guard_sweep = true;
    p.use_local_map = true;
    p.law_sees_map = law_sees_map;
    Controller c(p);
    Step step{c};
    GridView first = emptyGrid(1);
    occupy(first, 0.9, 0.01);
    OdometryView at;
    at.utime = first.utime;
    c.onOdometry(at);
    EXPECT_EQ(step(first).reason, CommandReason::kAvoid);
    GridView second = emptyGrid(2);
    for (int ix = 0; ix < 5; ++ix)
      for (int iy = 0; iy < second.num_y; ++iy) second.cells[second.index(ix, iy)] = 0;  // not seen
    at.x_m = 0.5;
    at.utime = second.utime;
    c.onOdometry(at);
    const VelocityCommand then = step(second);
    if (law_sees_map) {
      EXPECT_EQ(then.reason, CommandReason::kAvoid);
      EXPECT_NE(then.detail.find("4 cells in the box, nearest 0.38 m, centroid 14 deg"), std::string::npos) << then.detail;
    } else {
      EXPECT_EQ(then.reason, CommandReason::kCruise);
    }
  }
}

}  // namespace
}  // namespace poleguard
