#include <gtest/gtest.h>

#include <cmath>

#include "poleguard/controller/controller.hpp"
#include "poleguard/controller/near_memory.hpp"

namespace poleguard {
namespace {

GridView gridWith(std::initializer_list<std::pair<int, int>> occupied) {
  GridView g;  // 0.125 m cells, x from 0, y from -2.5
  g.num_x = g.num_y = 40;
  g.cells.assign(1600, 0);
  for (const auto& [ix, iy] : occupied) g.cells[g.index(ix, iy)] = 1;
  return g;
}

// Defaults: the centre 0.22 m behind the sensor, a 0.5 x 0.5 m body grown by half a cell and 3 cm
// (half sizes 0.3425 m), 0.4 s of a command's arc.
TEST(NearMemory, CellsMoveWithTheRobotsCommands) {
  NearMemory m{NearMemoryParams{}};
  // Cell (5, 20): centre (0.6875, 0.0625), 0.9075 m ahead of the robot's centre.
  m.update(gridWith({{5, 20}}), arcMotion(0.0, 0.0, 0.0), 0);
  EXPECT_EQ(m.size(), 1u);
  EXPECT_FALSE(m.sweepHits(0.2, 0.0));  // 8 cm of the 0.565 m to the grown front
  // 0.5 m on (out of the camera's near range now, the grid empty): 0.4075 m ahead of the centre,
  // 6.5 cm beyond the grown front. 0.2 m/s for 0.4 s covers 8 cm, 0.1 m/s 4 cm.
  m.update(gridWith({}), arcMotion(0.5, 0.0, 1.0), 1'000'000);
  EXPECT_EQ(m.size(), 1u);
  EXPECT_TRUE(m.sweepHits(0.2, 0.0));
  EXPECT_FALSE(m.sweepHits(0.1, 0.0));
  EXPECT_FALSE(m.sweepHits(-0.2, 0.0));  // backing away
}

TEST(NearMemory, ATurnThatSwingsACornerIntoACellIsCaughtAndTheOtherWayIsNot) {
  NearMemory m{NearMemoryParams{}};
  // Cell (4, 17): centre (0.5625, -0.3125); after 0.425 m forward it is at (0.3575, -0.3125) from the
  // robot's centre: 1.5 cm ahead of the grown front, right of the axis, 41 deg off it, 0.475 m out,
  // inside the 0.484 m the grown corners reach. Turning left swings the front-right corner's
  // diagonal (-45 deg) through it; turning right takes it away.
  m.update(gridWith({{4, 17}}), arcMotion(0.0, 0.0, 0.0), 0);
  m.update(gridWith({}), arcMotion(0.425, 0.0, 1.0), 1'000'000);
  EXPECT_TRUE(m.sweepHits(0.0, 1.0));
  EXPECT_FALSE(m.sweepHits(0.0, -1.0));
  EXPECT_TRUE(m.sweepHits(0.2, 0.0));  // straight on takes the front into it
  // A quarter turn left in place moves it to (-0.3125, -0.3575) from the centre: right of the robot,
  // by its rear-right corner (-131 deg). Driving on leaves it behind; turning left on swings that
  // corner's diagonal (-135 deg) into it, turning right takes the corner away.
  NearMemory q{NearMemoryParams{}};
  q.update(gridWith({{4, 17}}), arcMotion(0.0, 0.0, 0.0), 0);
  q.update(gridWith({}), arcMotion(0.425, 0.0, 1.0), 1'000'000);
  q.update(gridWith({}), arcMotion(0.0, M_PI / 2, 1.0), 2'000'000);
  EXPECT_FALSE(q.sweepHits(0.2, 0.0));
  EXPECT_TRUE(q.sweepHits(0.0, 1.0));
  EXPECT_FALSE(q.sweepHits(0.0, -1.0));
}

TEST(NearMemory, ACellNotSeenAgainIsForgottenAfterKeepSAndFarOnesAreNotKept) {
  NearMemoryParams p;
  p.keep_s = 2.0;
  NearMemory m{p};
  // (5, 20) is near; (20, 20), 2.7 m ahead, is beyond region_m (1.2 m) and never kept.
  m.update(gridWith({{5, 20}, {20, 20}}), arcMotion(0.0, 0.0, 0.0), 0);
  EXPECT_EQ(m.size(), 1u);
  m.update(gridWith({}), arcMotion(0.0, 0.0, 1.0), 2'000'000);
  EXPECT_EQ(m.size(), 1u);
  m.update(gridWith({}), arcMotion(0.0, 0.0, 1.0), 2'000'001);
  EXPECT_EQ(m.size(), 0u);
  // Seen again, it is remembered afresh, once.
  m.update(gridWith({{5, 20}}), arcMotion(0.0, 0.0, 0.0), 3'000'000);
  m.update(gridWith({{5, 20}}), arcMotion(0.0, 0.0, 0.0), 3'033'000);
  EXPECT_EQ(m.size(), 1u);
}

TEST(ControlLaw, TheGuardTurnsInPlaceRatherThanCreepIntoWhatHasLeftTheView) {
  ControllerParams p;
  p.linear_accel_mps2 = p.angular_accel_radps2 = 1e6;
  p.use_local_map = false;  // the near memory's guard
  Controller c(p);
  auto frame = [&](GridView g, std::int64_t seq) {
    g.seq = seq;
    g.utime = 1000 + seq * 33'333;
    c.onGrid(g, g.utime);
    c.onValidity({0.1, g.utime, seq}, g.utime);
    return c.update(g.utime);
  };
  // Something ahead and to the right, in the box: avoid, slowing and turning left.
  auto cmd = frame(gridWith({{4, 17}, {4, 18}}), 0);
  ASSERT_EQ(cmd.reason, CommandReason::kAvoid);
  EXPECT_GT(cmd.angular_radps, 0.0);
  // Whatever the grid says, the command given carries the remembered cells along; once a creep
  // forward would take the front-right corner into them it turns in place instead.
  bool held = false;
  for (std::int64_t seq = 1; seq < 90 && !held; ++seq) {
    cmd = frame(gridWith({}), seq);
    held = cmd.linear_mps == 0.0 && cmd.detail.find("would touch") != std::string::npos;
  }
  EXPECT_TRUE(held) << cmd.detail;
}

}  // namespace
}  // namespace poleguard
