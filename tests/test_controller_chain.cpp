// The controller's chain unit by unit (controller.hpp): FrameInputs, RateLimiter, PaperLaw,
// StuckRecovery, MapGuard, each with numbers worked by hand. test_control_law.cpp runs them together.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "poleguard/common/speed_change.hpp"
#include "poleguard/controller/controller.hpp"

namespace poleguard {
namespace {

constexpr std::uint8_t kObstacle = 1, kFloor = 4;

// The detector's grid: 40 x 40 cells of 0.125 m, x from 0, y from -2.5; every cell `fill`.
GridView gridOf(std::uint8_t fill, std::initializer_list<std::pair<int, int>> obstacles = {}, std::int64_t seq = 1) {
  GridView g;
  g.num_x = g.num_y = 40;
  g.cells.assign(1600, fill);
  for (const auto& [ix, iy] : obstacles) g.cells[g.index(ix, iy)] |= kObstacle;
  g.seq = seq;
  g.utime = seq * 33'333;
  return g;
}

ValidityView ratioOf(const GridView& g, double ratio) { return {ratio, g.utime, g.seq}; }

// --- FrameInputs ---

TEST(FrameInputs, StalenessIsAValueThatNamesTheCause) {
  FrameInputs in(0.2);
  ASSERT_TRUE(in.staleness(0).has_value());
  EXPECT_EQ(in.staleness(0)->cause, Staleness::Cause::kNoFrameYet);
  EXPECT_EQ(describe(*in.staleness(0)), "no grid and validity of one frame yet");

  const GridView g1 = gridOf(kFloor, {}, 1);  // captured at 33.333 ms
  in.onGrid(g1, 40'000);
  EXPECT_FALSE(in.newFrameReady());           // its ratio has not come
  in.onValidity(ratioOf(g1, 0.1), 45'000);
  EXPECT_TRUE(in.newFrameReady());
  EXPECT_FALSE(in.staleness(45'000).has_value());
  EXPECT_EQ(in.take().first.seq, 1);
  EXPECT_FALSE(in.newFrameReady());  // one command a frame

  // 201 ms after the pair's second message and nothing since: the grid is named first.
  ASSERT_TRUE(in.staleness(246'000).has_value());
  EXPECT_EQ(in.staleness(246'000)->cause, Staleness::Cause::kNoGrid);
  EXPECT_EQ(describe(*in.staleness(246'000)), "no grid for over 200 ms");

  // Grids go on coming (frame 2 at 230 ms), ratios do not.
  const GridView g2 = gridOf(kFloor, {}, 2);
  in.onGrid(g2, 230'000);
  EXPECT_EQ(in.staleness(246'000)->cause, Staleness::Cause::kNoValidity);
  // A ratio arrives, of frame 1 again: both come, of different frames.
  in.onValidity(ratioOf(g1, 0.1), 240'000);
  EXPECT_EQ(in.staleness(246'000)->cause, Staleness::Cause::kFramesDisagree);
  EXPECT_EQ(in.latestGrid()->seq, 2);
}

TEST(FrameInputs, AFrameDeliveredInTimeButCapturedLongAgoIsStale) {
  FrameInputs in(0.2);
  const GridView g = gridOf(kFloor, {}, 3);  // captured at 99.999 ms
  in.onGrid(g, 390'000);
  in.onValidity(ratioOf(g, 0.1), 399'999);
  const auto s = in.staleness(400'000);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->cause, Staleness::Cause::kCapturedLongAgo);
  EXPECT_EQ(s->frame_age_us, 300'001);
  EXPECT_EQ(describe(*s), "the newest frame was captured 300 ms ago (over 200 ms)");
}

// --- RateLimiter ---

// One rule, hand-worked: 10 ms steps, speeding up at 1 /s^2, slowing at 2, reversing at 3.
TEST(SpeedChange, EachKindOfChangeHasItsRate) {
  const SpeedChangeRates rates{1.0, 2.0, 3.0};
  EXPECT_DOUBLE_EQ(speedToward(0.0, 0.5, rates, 0.01), 0.01);     // from rest: speeding up
  EXPECT_DOUBLE_EQ(speedToward(0.3, 0.5, rates, 0.01), 0.31);
  EXPECT_DOUBLE_EQ(speedToward(-0.3, -0.5, rates, 0.01), -0.31);  // the same on the other side
  EXPECT_DOUBLE_EQ(speedToward(0.3, 0.1, rates, 0.01), 0.28);     // slowing
  EXPECT_DOUBLE_EQ(speedToward(0.3, 0.0, rates, 0.01), 0.28);     // to rest: slowing
  EXPECT_DOUBLE_EQ(speedToward(0.3, -0.2, rates, 0.01), 0.27);    // reversing
  EXPECT_DOUBLE_EQ(speedToward(0.3, 0.295, rates, 0.01), 0.295);  // nearer than a step: there
  const double at_once = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(speedToward(0.3, 0.1, {1.0, at_once, 1.0}, 0.01), 0.1);
  EXPECT_DOUBLE_EQ(speedToward(0.3, -0.1, {1.0, at_once, 1.0}, 0.01), 0.29);  // a reversal is not slowing
  const SpeedChangeRates body = bodyRates(1.0, 2.0);
  EXPECT_DOUBLE_EQ(speedToward(0.3, -0.2, body, 0.01), 0.28);  // a body reverses by braking
}

TEST(RateLimiter, SpeedingUpIsRampedSlowingDownIsNot) {
  RateLimiter limiter({0.8, 5.6, 0.6, 6.0, 1.0 / 30.0});
  VelocityCommand want;
  want.linear_mps = 0.8;
  want.angular_radps = 1.0;
  // From rest: one frame period, 0.6 / 30 = 0.02 m/s and 6 / 30 = 0.2 rad/s.
  auto c = limiter.limit(want, 1'000'000);
  EXPECT_NEAR(c.linear_mps, 0.02, 1e-12);
  EXPECT_NEAR(c.angular_radps, 0.2, 1e-12);
  // 100 ms on: + 0.06 m/s, + 0.6 rad/s.
  c = limiter.limit(want, 1'100'000);
  EXPECT_NEAR(c.linear_mps, 0.08, 1e-12);
  EXPECT_NEAR(c.angular_radps, 0.8, 1e-12);
  EXPECT_NEAR(limiter.secondsSince(1'150'000), 0.05, 1e-12);
  // Slower and a gentler turn the same way: at once.
  want.linear_mps = 0.01;
  want.angular_radps = 0.1;
  c = limiter.limit(want, 1'110'000);
  EXPECT_DOUBLE_EQ(c.linear_mps, 0.01);
  EXPECT_DOUBLE_EQ(c.angular_radps, 0.1);
  // Reversing is speeding up the other way: ramped through zero (10 ms: 0.006 m/s, 0.06 rad/s).
  want.linear_mps = -0.1;
  want.angular_radps = -1.0;
  c = limiter.limit(want, 1'120'000);
  EXPECT_NEAR(c.linear_mps, 0.004, 1e-12);
  EXPECT_NEAR(c.angular_radps, 0.04, 1e-12);
  // Beyond the profile's top speed: clamped (after a long enough step).
  want.linear_mps = 5.0;
  c = limiter.limit(want, 9'000'000);
  EXPECT_DOUBLE_EQ(c.linear_mps, 0.8);
  limiter.stopNow(9'010'000);
  EXPECT_EQ(limiter.linear(), 0.0);
  EXPECT_EQ(limiter.angular(), 0.0);
  EXPECT_EQ(*limiter.lastUpdate(), 9'010'000);
}

// --- PaperLaw ---

TEST(PaperLaw, AvoidSlowsWithTheDistanceAndTurnsAwayFromTheCentroid) {
  ControllerParams p;  // c1 0.2, stop at 0.3 m, c2 6, box 0-1 m by +-0.35 m
  PaperLaw law(p);
  // Cell (4, 20): centre (0.5625, 0.0625), nearest point 0.5 m off; the centroid 6.34 deg left.
  const GridView g = gridOf(kFloor, {{4, 20}});
  const auto c = law.wish(g, ratioOf(g, 0.1), 0, 0.0);
  EXPECT_EQ(c.reason, CommandReason::kAvoid);
  EXPECT_EQ(law.mode(), LawMode::kAvoid);
  EXPECT_NEAR(c.linear_mps, 0.2 * (0.5 - 0.3), 1e-12);
  EXPECT_NEAR(c.angular_radps, -6.0 * std::atan2(0.0625, 0.5625), 1e-12);  // away: to the right
  EXPECT_EQ(law.turnDirection(), -1);
  EXPECT_EQ(c.seq, g.seq);
  // The box clear: cruise, and the turn is over.
  const GridView clear = gridOf(kFloor);
  const auto d = law.wish(clear, ratioOf(clear, 0.1), 33'333, 0.0);
  EXPECT_EQ(d.reason, CommandReason::kCruise);
  EXPECT_DOUBLE_EQ(d.linear_mps, 0.2);
  EXPECT_EQ(law.turnDirection(), 0);
}

TEST(PaperLaw, BlindStopsThenTurnsUntilTheRatioFallsAndTheTurnIsLongEnough) {
  ControllerParams p;  // tau_v 0.4, stop 0.3 s, turn 1 rad/s, at least 1.3 rad
  p.blind_back_off = false;
  PaperLaw law(p);
  const GridView g = gridOf(kFloor);
  EXPECT_EQ(law.wish(g, ratioOf(g, 0.5), 0, 0.0).reason, CommandReason::kBlindStop);
  EXPECT_EQ(law.wish(g, ratioOf(g, 0.5), 299'999, 0.0).reason, CommandReason::kBlindStop);
  auto c = law.wish(g, ratioOf(g, 0.5), 300'000, 0.0);
  EXPECT_EQ(c.reason, CommandReason::kBlindTurn);
  EXPECT_DOUBLE_EQ(c.angular_radps, 1.0);  // nothing near: left
  EXPECT_DOUBLE_EQ(c.linear_mps, 0.0);
  // The ratio falls back after 0.5 rad: the turn goes on; no stop again.
  c = law.wish(g, ratioOf(g, 0.1), 800'000, 0.5);
  EXPECT_EQ(c.reason, CommandReason::kBlindTurn);
  EXPECT_EQ(c.detail, "10 % invalid, turned 29 of 74 deg");
  c = law.wish(g, ratioOf(g, 0.1), 1'500'000, 0.7);  // 1.2 rad
  EXPECT_EQ(c.reason, CommandReason::kBlindTurn);
  c = law.wish(g, ratioOf(g, 0.1), 1'600'000, 0.1);  // 1.3 rad: done
  EXPECT_EQ(c.reason, CommandReason::kCruise);
  // Blind again: a new stop first.
  EXPECT_EQ(law.wish(g, ratioOf(g, 0.5), 2'000'000, 0.0).reason, CommandReason::kBlindStop);
  law.forgetBlindness();
  EXPECT_EQ(law.wish(g, ratioOf(g, 0.5), 2'400'000, 0.0).reason, CommandReason::kBlindStop);  // the clock restarted
}

// With the guard on the map, a blind stop is followed by a back-off before the turn: from the 0.5 x
// 0.5 m footprint's front (0.25 m from its centre) to its corners' circle (0.354 m) and the check's
// 0.05 m margin, 0.154 m, counted by the commands; then the turn as before.
TEST(PaperLaw, WithTheGuardOnTheMapABlindStopBacksOffUntilTheTurningCircleClearsTheFront) {
  ControllerParams p;  // the map and the guard on, backoff_mps 0.1, blind_back_off by default
  ASSERT_TRUE(backsOffWhenBlind(p));
  p.blind_back_off = false;
  EXPECT_FALSE(backsOffWhenBlind(p));
  p.blind_back_off = true;
  p.guard_sweep = false;
  EXPECT_FALSE(backsOffWhenBlind(p));  // no driven space to back into without the guard's map
  p.guard_sweep = true;
  EXPECT_NEAR(blindBackOffM(p), std::hypot(0.25, 0.25) + 0.05 - 0.25, 1e-12);
  PaperLaw law(p);
  const GridView g = gridOf(kFloor);
  EXPECT_EQ(law.wish(g, ratioOf(g, 0.5), 0, 0.0).reason, CommandReason::kBlindStop);
  auto c = law.wish(g, ratioOf(g, 0.5), 300'000, 0.0);
  EXPECT_EQ(law.mode(), LawMode::kBlindBackOff);
  EXPECT_EQ(c.reason, CommandReason::kBlindTurn);
  EXPECT_DOUBLE_EQ(c.linear_mps, -0.1);
  EXPECT_DOUBLE_EQ(c.angular_radps, 0.0);
  EXPECT_NE(c.detail.find("backing off 0.00 of 0.15 m"), std::string::npos) << c.detail;
  // 0.1 m backed (turning counts nothing toward it): still backing; 0.16 m: the turn begins.
  c = law.wish(g, ratioOf(g, 0.5), 1'300'000, 0.3, -0.1);
  EXPECT_EQ(law.mode(), LawMode::kBlindBackOff);
  c = law.wish(g, ratioOf(g, 0.5), 1'900'000, 0.0, -0.06);
  EXPECT_EQ(law.mode(), LawMode::kBlindTurn);
  EXPECT_DOUBLE_EQ(c.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(c.angular_radps, 1.0);
  // The turn once begun is not interrupted by another back-off.
  c = law.wish(g, ratioOf(g, 0.5), 2'000'000, 0.1, -0.5);
  EXPECT_EQ(law.mode(), LawMode::kBlindTurn);

  // Backing refused by the guard (nothing backed): the turn begins after twice the back-off's time.
  PaperLaw refused(p);
  EXPECT_EQ(refused.wish(g, ratioOf(g, 0.5), 0, 0.0).reason, CommandReason::kBlindStop);
  refused.wish(g, ratioOf(g, 0.5), 300'000, 0.0);
  refused.wish(g, ratioOf(g, 0.5), 300'000 + 3'000'000, 0.0, 0.0);
  EXPECT_EQ(refused.mode(), LawMode::kBlindBackOff);
  refused.wish(g, ratioOf(g, 0.5), 300'000 + 3'100'000, 0.0, 0.0);
  EXPECT_EQ(refused.mode(), LawMode::kBlindTurn);

  // The view clears while backing (what was too near is now seen): the law drives on, no turn to finish.
  PaperLaw cleared(p);
  cleared.wish(g, ratioOf(g, 0.5), 0, 0.0);
  cleared.wish(g, ratioOf(g, 0.5), 300'000, 0.0);
  EXPECT_EQ(cleared.wish(g, ratioOf(g, 0.1), 400'000, 0.0, -0.01).reason, CommandReason::kCruise);

  // Without the map (the near memory) or without the guard (the paper): the turn at once.
  for (auto off : {+[](ControllerParams& q) { q.use_local_map = false; }, +[](ControllerParams& q) { q.guard_sweep = false; }}) {
    ControllerParams q;
    q.blind_back_off = true;
    off(q);
    EXPECT_FALSE(backsOffWhenBlind(q));
    PaperLaw at_once(q);
    at_once.wish(g, ratioOf(g, 0.5), 0, 0.0);
    EXPECT_EQ(at_once.wish(g, ratioOf(g, 0.5), 300'000, 0.0).reason, CommandReason::kBlindTurn);
    EXPECT_EQ(at_once.mode(), LawMode::kBlindTurn);
  }
}

// --- StuckRecovery ---

TEST(StuckRecovery, CommandedButStillBacksOffThenTurnsAway) {
  ControllerParams p;  // after 0.6 s; back 0.1 m/s for 0.8 s; turn 1 rad at 1 rad/s
  p.recover_when_stuck = true;
  StuckRecovery recovery(p);
  RecoveryInputs in;
  in.commanded_linear_mps = 0.2;
  in.odometry = OdometryView{};  // fresh, not moving
  bool behind_blocked = false;
  in.backing_blocked = [&] { return behind_blocked; };
  in.turn_side = [] { return -1; };
  in.now_us = 0;
  EXPECT_FALSE(recovery.step(in));
  in.now_us = 599'999;
  EXPECT_FALSE(recovery.step(in));
  in.now_us = 600'000;
  auto c = recovery.step(in);
  ASSERT_TRUE(c);
  EXPECT_EQ(c->reason, CommandReason::kRecover);
  EXPECT_DOUBLE_EQ(c->linear_mps, -0.1);
  in.commanded_linear_mps = -0.1;
  in.now_us = 1'399'999;
  EXPECT_DOUBLE_EQ(recovery.step(in)->linear_mps, -0.1);
  in.now_us = 1'400'000;  // backed 0.8 s: turning, the way turn_side said
  c = recovery.step(in);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(c->angular_radps, -1.0);
  in.commanded_angular_radps = -1.0;
  in.since_s = 0.5;
  EXPECT_TRUE(recovery.step(in));   // 0.5 rad
  EXPECT_FALSE(recovery.step(in));  // 1.0 rad: done
  EXPECT_FALSE(recovery.recovering());
  // Moving as commanded is not stuck; something behind cuts the backing short.
  in.commanded_linear_mps = 0.2;
  in.odometry->linear_mps = 0.15;
  in.now_us = 5'000'000;
  EXPECT_FALSE(recovery.step(in));
  in.now_us = 9'000'000;
  EXPECT_FALSE(recovery.step(in));
  in.odometry->stalled = true;  // a stall flag counts as still
  EXPECT_FALSE(recovery.step(in));
  in.now_us = 9'600'000;
  behind_blocked = true;
  c = recovery.step(in);
  ASSERT_TRUE(c);
  EXPECT_DOUBLE_EQ(c->angular_radps, -1.0);
}

TEST(StuckRecovery, OffByDefault) {
  StuckRecovery recovery(ControllerParams{});
  RecoveryInputs in;
  in.commanded_linear_mps = 0.2;
  in.odometry = OdometryView{};
  for (std::int64_t t = 0; t < 3'000'000; t += 100'000) {
    in.now_us = t;
    EXPECT_FALSE(recovery.step(in));
  }
}

// --- MapGuard ---

TEST(MapGuard, AnAdmissibleWishPassesUnchanged) {
  ControllerParams p;
  LocalMap map(p.local_map, Footprint{});
  map.update(gridOf(kFloor, {{10, 20}}), {}, false);  // a cell 1.25 m ahead
  MapGuard guard(p);
  VelocityCommand want;
  want.linear_mps = 0.2;
  want.reason = CommandReason::kCruise;
  const Guarded g = guard.check(want, {map, {}, 0.0, 0.0, false}, 0, 0);
  EXPECT_EQ(g.command.linear_mps, 0.2);
  EXPECT_EQ(g.command.angular_radps, 0.0);
  EXPECT_EQ(g.command.detail, "");
  EXPECT_EQ(g.turn_direction, 0);
  EXPECT_FALSE(guard.escaping());
}

// Nothing seen beside or behind the robot, only its footprint known: every motion meets unknown
// space, so it holds still; after trapped_after_s (1.5 s) it turns in place through unseen space at
// half the blind-turn rate, the law's way (or left).
TEST(MapGuard, NothingAdmissibleHoldsStillThenTurnsThroughUnseenSpace) {
  ControllerParams p;
  p.local_map.start_disc_free = p.local_map.turning_disc_free = false;
  p.local_map.near_clear_range_m = 0.0;
  LocalMap map(p.local_map, Footprint{});
  map.update(gridOf(0), {}, false);
  MapGuard guard(p);
  VelocityCommand want;
  want.linear_mps = 0.2;
  const GuardView view{map, {}, 0.0, 0.0, false};
  Guarded g = guard.check(want, view, 0, 0);
  EXPECT_TRUE(g.command.still());
  EXPECT_NE(g.command.detail.find("holding still: every motion would touch: unseen space"), std::string::npos)
      << g.command.detail;
  g = guard.check(want, view, 0, 1'499'999);
  EXPECT_TRUE(g.command.still());
  g = guard.check(want, view, -1, 1'500'000);
  EXPECT_DOUBLE_EQ(g.command.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(g.command.angular_radps, -0.5);
  EXPECT_NE(g.command.detail.find("trapped: turning in place through unseen space"), std::string::npos);
}

// A wall across the way 0.47-0.6 m ahead of the centre (grid row 1 is 0.345 m on; row 2 here) and
// the robot moving at 0.2 m/s: going on turning right swings the front-left corner into it; the
// nearest admissible command is straight on at the same speed (the grown front brakes to 0.41 m).
TEST(MapGuard, ABlockedArcGivesTheNearestAdmissibleCommand) {
  ControllerParams p;
  p.motion_check.margin_m = 0.05;  // the numbers below are worked for 5 cm
  LocalMap map(p.local_map, Footprint{});
  map.update(gridOf(kFloor, {{2, 16}, {2, 17}, {2, 18}, {2, 19}, {2, 20}, {2, 21}, {2, 22}, {2, 23}}), {}, false);
  MapGuard guard(p);
  VelocityCommand want;
  want.reason = CommandReason::kAvoid;
  want.linear_mps = 0.2;
  want.angular_radps = -0.5;
  const GuardView view{map, {}, 0.2, 0.0, false};
  const Guarded g = guard.check(want, view, -1, 0);
  EXPECT_DOUBLE_EQ(g.command.linear_mps, 0.2);
  EXPECT_DOUBLE_EQ(g.command.angular_radps, 0.0);
  EXPECT_EQ(g.command.reason, CommandReason::kAvoid);
  EXPECT_EQ(g.command.detail, "instead 0.20 m/s, 0.00 rad/s: occupied space at 0.45 m ahead, 0.25 m left");
  EXPECT_EQ(g.turn_direction, -1);
  EXPECT_FALSE(guard.escaping());  // going on is no escape
}

// Boxes ahead and to the right (grid row 1, 0.345-0.47 m ahead of the centre, 0-0.5 m right): a
// blind turn left at 1 rad/s swings the front-right corner into them within the 0.3 s it is held;
// at 0.5 rad/s it does not, so the guard turns in place at that; it keeps turning (at 1.5 rad/s)
// for at least escape_turn_min_s, 0.6 s, even once the wish opens.
TEST(MapGuard, ABlockedTurnTurnsSlowerAndTheEscapeHolds) {
  ControllerParams p;
  p.motion_check.margin_m = 0.05;  // the numbers below are worked for 5 cm
  LocalMap map(p.local_map, Footprint{});
  map.update(gridOf(kFloor, {{1, 16}, {1, 17}, {1, 18}, {1, 19}}), {}, false);
  MapGuard guard(p);
  VelocityCommand want;
  want.reason = CommandReason::kBlindTurn;
  want.angular_radps = 1.0;
  const GuardView view{map, {}, 0.0, 0.0, true};
  ASSERT_EQ(sweepOf(view, p.motion_check, 0.0, 1.0).blocker, Blocker::kOccupied);
  Guarded g = guard.check(want, view, +1, 0);
  EXPECT_DOUBLE_EQ(g.command.linear_mps, 0.0);
  EXPECT_DOUBLE_EQ(g.command.angular_radps, 0.5);
  EXPECT_EQ(g.command.detail, "instead 0.00 m/s, 0.50 rad/s: occupied space at 0.35 m ahead, -0.24 m left");
  EXPECT_EQ(g.turn_direction, +1);
  EXPECT_TRUE(guard.escaping());
  // 0.3 s later the robot is asked to cruise, which the map allows: it turns on, at 1.5 rad/s.
  VelocityCommand cruise;
  cruise.reason = CommandReason::kCruise;
  cruise.linear_mps = 0.2;
  LocalMap open(p.local_map, Footprint{});
  open.update(gridOf(kFloor), {}, false);
  const GuardView clear{open, {}, 0.0, 0.0, false};
  ASSERT_TRUE(sweepOf(clear, p.motion_check, 0.2, 0.0).ok());
  for (std::int64_t t : {300'000, 599'999}) {
    g = guard.check(cruise, clear, 0, t);
    EXPECT_DOUBLE_EQ(g.command.linear_mps, 0.0);
    EXPECT_DOUBLE_EQ(g.command.angular_radps, 1.5);
    EXPECT_EQ(g.command.detail, "turning in place until the way is open");
  }
  // From 0.6 s the wish goes through again.
  g = guard.check(cruise, clear, 0, 600'000);
  EXPECT_DOUBLE_EQ(g.command.linear_mps, 0.2);
  EXPECT_FALSE(guard.escaping());
}

}  // namespace
}  // namespace poleguard
