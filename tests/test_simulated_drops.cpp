// The simulator's drops: floor openings, stairs and ramps as the sensor sees them, and falls.
#include <gtest/gtest.h>

#include <cmath>

#include "poleguard/simulator/simulation.hpp"
#include "poleguard/simulator/world_file.hpp"

namespace poleguard {
namespace {

// A camera 0.5 m up, level, looking along x, with 10 px focal length and the principal point at
// (4, 0): pixel (4, v)'s ray goes 1 forward and v / 10 down, so it meets height z at x = (0.5 - z) /
// (v / 10), and its depth (along the optical axis, here x) is that x.
SensorModel tinyLevelCamera() {
  SensorModel m;
  m.intrinsics.fx = m.intrinsics.fy = 10.0;
  m.intrinsics.cx = 4.0;
  m.intrinsics.cy = 0.0;
  m.width = 8;
  m.height = 8;
  m.noise_per_metre_squared = 0.0;
  m.projector_offset_m = 0.0;
  return m;
}

double depthAt(const std::vector<RenderedPixel>& pixels, int v) {
  const RenderedPixel& p = pixels[static_cast<std::size_t>(v) * 8 + 4];
  return p.returned ? p.depth_m : -1.0;
}

std::vector<RenderedPixel> seen(const std::vector<FloorOpening>& openings) {
  CameraPose pose;
  pose.position = {0.0, 0.0, 0.5};
  Scene scene;
  scene.openings = openings;
  return DepthRenderer(tinyLevelCamera()).renderIdeal(scene, pose);
}

FloorOpening opening(double x0, double x1, double top, double bottom) {
  FloorOpening o;
  o.min_corner = {x0, -5.0};
  o.max_corner = {x1, 5.0};
  o.top_m = top;
  o.bottom_m = bottom;
  return o;
}

TEST(SimulatedDrops, ARaySeenThroughAnOpeningEndsOnItsBottomOrItsFarWall) {
  // No opening: rows 2, 3, 4 meet the floor at x = 0.5 / 0.2 = 2.5, 0.5 / 0.3 = 1.667, 0.5 / 0.4 = 1.25.
  auto flat = seen({});
  EXPECT_NEAR(depthAt(flat, 2), 2.5, 1e-5);
  EXPECT_NEAR(depthAt(flat, 3), 0.5 / 0.3, 1e-5);
  EXPECT_NEAR(depthAt(flat, 4), 1.25, 1e-5);
  // An opening from x = 1.5 to 9, 0.4 m deep: rows 2 and 3 cross the floor inside it and go on to
  // z = -0.4, at x = 0.9 / 0.2 = 4.5 and 0.9 / 0.3 = 3.0; row 4 crosses at 1.25, before it.
  auto well = seen({opening(1.5, 9.0, 0.0, -0.4)});
  EXPECT_NEAR(depthAt(well, 2), 4.5, 1e-4);
  EXPECT_NEAR(depthAt(well, 3), 3.0, 1e-4);
  EXPECT_NEAR(depthAt(well, 4), 1.25, 1e-5);
  // The opening ends at x = 4, 1 m deep: row 2 (bottom at 1.5 / 0.2 = 7.5) meets its far wall at 4.
  auto short_well = seen({opening(1.5, 4.0, 0.0, -1.0)});
  EXPECT_NEAR(depthAt(short_well, 2), 4.0, 1e-4);
  EXPECT_NEAR(depthAt(short_well, 3), 4.0, 1e-4);  // its bottom at 1.5 / 0.3 = 5.0, beyond the wall too
}

TEST(SimulatedDrops, AStairsStepsAreOpeningsInOpenings) {
  // The well above and a second step from x = 4, 0.4 m lower (listed first: the order is the rims').
  FloorOpening step = opening(4.0, 9.0, -0.4, -0.8);
  auto stairs = seen({step, opening(1.5, 9.0, 0.0, -0.4)});
  // Row 2 reaches the first bottom at 4.5, inside the step: on down to -0.8, at 1.3 / 0.2 = 6.5.
  EXPECT_NEAR(depthAt(stairs, 2), 6.5, 1e-4);
  // Row 3 reaches it at 3.0, before the step's rim.
  EXPECT_NEAR(depthAt(stairs, 3), 3.0, 1e-4);
}

TEST(SimulatedDrops, ARampIsSeenWhereTheRayMeetsItsSlope) {
  // The well with a ramp from its near side down at 1 in 20: its surface is z = 0.075 - 0.05 x. Row 2
  // (z = 0.5 - 0.2 x) meets it at x = 0.425 / 0.15, row 3 (z = 0.5 - 0.3 x) at 0.425 / 0.25 = 1.7.
  FloorOpening ramp = opening(1.5, 9.0, 0.0, -0.4);
  ramp.ramp_slope = 0.05;
  ramp.ramp_side = FloorOpening::Side::kMinX;
  auto sloped = seen({ramp});
  EXPECT_NEAR(depthAt(sloped, 2), 0.425 / 0.15, 1e-4);
  EXPECT_NEAR(depthAt(sloped, 3), 1.7, 1e-4);
  // At 1 in 10 row 2 would meet it more edge-on than the sensor returns (cosine 0.098 < 0.1).
  ramp.ramp_slope = 0.1;
  EXPECT_LT(depthAt(seen({ramp}), 2), 0.0);
  EXPECT_NEAR(ramp.bottomAt({3.5, 0.0}), -0.2, 1e-12);
  EXPECT_NEAR(ramp.bottomAt({8.0, 0.0}), -0.4, 1e-12);  // past the ramp's foot, the lower floor
  EXPECT_NEAR(floorHeightAt({ramp}, {1.0, 0.0}), 0.0, 1e-12);
}

World roomWith(const std::vector<FloorOpening>& openings) {
  World w = worldFromYaml("name: test\nroom: {min: [0, -3], max: [10, 3]}\nrobot_start: [1, 0, 0]\n");
  w.openings = openings;
  return w;
}

SensorModel noiseless() {
  SensorModel m;
  m.noise_per_metre_squared = 0.0;
  return m;
}

FloorOpening rect(Eigen::Vector2d lo, Eigen::Vector2d hi, double bottom) {
  FloorOpening o;
  o.min_corner = lo;
  o.max_corner = hi;
  o.bottom_m = bottom;
  return o;
}

TEST(SimulatedDrops, DrivingOverAnEdgeIsAFallAndACollision) {
  World w = roomWith({rect({3.0, -1.0}, {5.0, 1.0}, -1.0)});
  w.robot_start = {2.0, 0.0, 0.0};
  Simulation sim(w, RobotParams{}, noiseless(), 1);
  EXPECT_NEAR(sim.truth().clearance_m, 3.0 - 2.25, 1e-9);  // its front to the edge
  for (int i = 0; i < 150; ++i) sim.advance(0.5, 0.0, 1.0 / 30);
  EXPECT_EQ(sim.truth().collisions_total, 1);
  EXPECT_EQ(sim.truth().falls_total, 1);
  EXPECT_EQ(sim.truth().contact.kind, ObstacleKind::kDrop);
  EXPECT_EQ(sim.truth().contact.describe(), "drop 0");
  EXPECT_NEAR(sim.truth().robot.x, 2.75, 0.01);  // stopped with its front wheels at the edge
}

TEST(SimulatedDrops, AThresholdIsDrivenOverAndAStepIsNot) {
  World w = roomWith({});
  w.boxes.push_back({{2.0, -3.0, 0.0}, {2.05, 3.0, 0.03}, false});  // a 3 cm door threshold
  Simulation sim(w, RobotParams{}, noiseless(), 1);
  for (int i = 0; i < 150; ++i) sim.advance(0.5, 0.0, 1.0 / 30);
  EXPECT_EQ(sim.truth().collisions_total, 0);
  EXPECT_GT(sim.truth().robot.x, 3.0);
  w.boxes.back().max_corner.z() = 0.06;  // higher than it climbs
  Simulation blocked(w, RobotParams{}, noiseless(), 1);
  for (int i = 0; i < 150; ++i) blocked.advance(0.5, 0.0, 1.0 / 30);
  EXPECT_EQ(blocked.truth().collisions_total, 1);
  EXPECT_EQ(blocked.truth().falls_total, 0);
}

TEST(SimulatedDrops, ARampIsDrivenDownAndTiltsTheCamera) {
  // A sunken floor 10 cm down across the room, reached by a 1 in 12 ramp (1.2 m long) from x = 3.
  FloorOpening ramp = rect({3.0, -3.0}, {9.9, 3.0}, -0.1);
  ramp.ramp_slope = 1.0 / 12.0;
  RobotParams robot;
  Simulation sim(roomWith({ramp}), robot, noiseless(), 1);
  const CameraPose level = sim.cameraPose();
  bool tilted = false;
  for (int i = 0; i < 450 && sim.truth().robot.x < 6.0; ++i) {
    sim.advance(0.5, 0.0, 1.0 / 30);
    const double x = sim.truth().robot.x;
    if (x > 3.5 && x < 3.9) {  // the whole body on the slope
      EXPECT_NEAR(sim.cameraPose().pitch, level.pitch + std::atan(1.0 / 12.0), 1e-9);
      tilted = true;
    }
  }
  EXPECT_TRUE(tilted);
  EXPECT_EQ(sim.truth().collisions_total, 0);
  EXPECT_GE(sim.truth().robot.x, 6.0);
  EXPECT_NEAR(sim.groundHeight(sim.truth().robot), -0.1, 1e-12);
  EXPECT_NEAR(sim.cameraPose().position.z(), level.position.z() - 0.1, 1e-9);
  EXPECT_NEAR(sim.cameraPose().pitch, level.pitch, 1e-12);
}

TEST(SimulatedDrops, DrivingOffARampsSideIsAFall) {
  // The ramp 2 m wide; the robot's left wheels on the floor beside it, its right ones over its edge
  // (5 cm in): past x = 3 + 12 * 0.04 = 3.48 they would be more than 4 cm down.
  FloorOpening ramp = rect({3.0, -1.0}, {9.9, 1.0}, -0.3);
  ramp.ramp_slope = 1.0 / 12.0;
  World w = roomWith({ramp});
  w.robot_start = {1.0, 1.2, 0.0};
  Simulation sim(w, RobotParams{}, noiseless(), 1);
  for (int i = 0; i < 300; ++i) sim.advance(0.5, 0.0, 1.0 / 30);
  EXPECT_EQ(sim.truth().falls_total, 1);
  EXPECT_GT(sim.truth().robot.x, 3.48 - 0.25 - 0.01);
  EXPECT_LT(sim.truth().robot.x, 3.48 + 0.25);
}

}  // namespace
}  // namespace poleguard
