// The simulator's sensor model, robot and worlds.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <filesystem>

#include "poleguard/common/config_reader.hpp"
#include "poleguard/simulator/world_file.hpp"

namespace poleguard {
namespace {

constexpr double kDegree = M_PI / 180.0;

SensorModel noiseless() {
  SensorModel m;
  m.noise_per_metre_squared = 0.0;
  return m;
}

CameraPose robotCamera(double height = 0.45, double pitch_deg = 15.0) {
  CameraPose pose;
  pose.position = {0.0, 0.0, height};
  pose.pitch = pitch_deg * kDegree;
  return pose;
}

std::uint16_t at(const DepthImage& f, int u, int v) { return f.pixels[static_cast<std::size_t>(v) * f.width + u]; }

// The depth (along the optical axis) at which pixel (u, v)'s ray meets the floor.
double floorDepth(const SensorModel& m, const CameraPose& pose, int u, int v) {
  const Eigen::Vector3d ray((u - m.intrinsics.cx) / m.intrinsics.fx, (v - m.intrinsics.cy) / m.intrinsics.fy, 1.0);
  const Eigen::Vector3d world = pose.cameraToWorldRotation() * ray;
  return -pose.position.z() / world.z();
}

TEST(SensorModel, AFlatFloorRendersToItsDepthsWithinTheQuantisationStep) {
  const SensorModel m = noiseless();
  const CameraPose pose = robotCamera();
  const DepthImage f = DepthRenderer(m).render(Scene{}, pose, 1, 0, 0);
  int checked = 0;
  for (int v = 200; v < 480; v += 20)
    for (int u = 0; u < 640; u += 40) {
      const double z = floorDepth(m, pose, u, v);
      if (z > 4.0) continue;  // beyond, the floor is seen too edge-on and drops out
      const std::uint16_t raw = at(f, u, v);
      ASSERT_LT(raw, DepthEncoding::kRawNoReading) << u << "," << v;
      // One raw step is about 0.0031 z^2; rounding to the nearest is within half a step.
      const double step = 0.00307 * z * z;
      EXPECT_NEAR(f.encoding.toMetres(raw), z, 0.5 * step + 1e-4) << u << "," << v << " z " << z;
      ++checked;
    }
  EXPECT_GT(checked, 100);
}

TEST(SensorModel, NoiseGrowsWithDistanceAndIsRepeatable) {
  const SensorModel m;  // sigma_z = 1.4 mm z^2
  const CameraPose pose = robotCamera();
  const DepthRenderer renderer(m);
  const DepthImage a = renderer.render(Scene{}, pose, 7, 0, 3), b = renderer.render(Scene{}, pose, 7, 0, 3);
  EXPECT_EQ(a.pixels, b.pixels);  // same seed and frame: the same frame
  const DepthImage c = renderer.render(Scene{}, pose, 7, 0, 4);
  EXPECT_NE(a.pixels, c.pixels);
  // Residual spread against the ideal floor in a near band and a far band of rows.
  auto spread = [&](int v0, int v1) {
    double sum = 0, sum2 = 0;
    int n = 0;
    for (int v = v0; v < v1; ++v)
      for (int u = 100; u < 540; ++u) {
        const std::uint16_t raw = at(a, u, v);
        if (raw >= DepthEncoding::kRawNoReading) continue;
        const double e = a.encoding.toMetres(raw) - floorDepth(m, pose, u, v);
        sum += e;
        sum2 += e * e;
        ++n;
      }
    return std::sqrt(sum2 / n - (sum / n) * (sum / n));
  };
  const double near = spread(440, 460), far = spread(250, 260);
  EXPECT_GT(far, 2.0 * near);
}

TEST(SensorModel, ThreadsShareTheRowsWithoutChangingTheFrame) {
  const World world = loadWorldFile(std::string(POLEGUARD_SOURCE_DIR) + "/worlds/open_room.yaml");
  Simulation sim(world, RobotParams{}, SensorModel{}, 1);
  const Scene scene = sim.scene();
  SensorModel one, three;
  three.render_threads = 3;
  const DepthImage a = DepthRenderer(one).render(scene, sim.cameraPose(), 9, 0, 5);
  const DepthImage b = DepthRenderer(three).render(scene, sim.cameraPose(), 9, 0, 5);
  EXPECT_EQ(a.pixels, b.pixels);
}

// Every vector path this CPU runs renders the same bits as the baseline, in every shipped world and
// every family, along a drive (boxes, cylinders, thin and specular things, people, glossy floors,
// openings, stairs and ramps).
TEST(SensorModel, EveryVectorPathRendersTheSameFrames) {
  std::vector<std::string> specs;
  for (const auto& e : std::filesystem::directory_iterator(std::string(POLEGUARD_SOURCE_DIR) + "/worlds"))
    if (e.path().extension() == ".yaml") specs.push_back(e.path().string());
  for (const char* family : {"random:7", "corridor:1", "office:3", "clutter:5", "alcoves:2", "glossy:2", "crowd:4", "mixed:6", "drops:3",
                             "drops:4", "drops:5"})
    specs.push_back(family);
  const auto paths = DepthRenderer::availableVectorPaths();
  for (const auto& spec : specs) {
    Simulation sim(loadWorld(spec), RobotParams{}, SensorModel{}, 3);
    for (int step = 0; step < 6; ++step) {
      const Scene scene = sim.scene();
      DepthRenderer baseline(SensorModel{});
      baseline.setVectorPath(DepthRenderer::VectorPath::kBaseline);
      const DepthImage expected = baseline.render(scene, sim.cameraPose(), 9, 0, step);
      for (const auto path : paths) {
        DepthRenderer renderer(SensorModel{});
        renderer.setVectorPath(path);
        ASSERT_EQ(renderer.render(scene, sim.cameraPose(), 9, 0, step).pixels, expected.pixels)
            << spec << " step " << step << ": " << toString(path);
      }
      sim.advance(0.3, step % 2 ? 0.6 : -0.4, 0.5);
    }
  }
  std::printf("vector paths compared on %zu worlds: %zu\n", specs.size(), paths.size());
}

TEST(SensorModel, AWallCloserThanTheMinimumRangeIsInvalid) {
  Scene scene;
  scene.boxes.push_back({{0.3, -5, 0}, {0.4, 5, 3}, false});  // 0.3 m ahead of the camera
  const DepthImage f = DepthRenderer(noiseless()).render(scene, robotCamera(0.45, 0.0), 1, 0, 0);
  for (std::uint16_t s : f.pixels) ASSERT_EQ(s, DepthEncoding::kRawNoReading);
}

TEST(SensorModel, ASpecularBoxGivesNoReturnAndADullOneDoes) {
  const CameraPose pose = robotCamera(0.45, 0.0);
  auto centreOf = [&](bool specular) {
    Scene scene;
    scene.boxes.push_back({{2.0, -0.3, 0}, {2.3, 0.3, 0.9}, specular});
    return at(DepthRenderer(noiseless()).render(scene, pose, 1, 0, 0), 339, 242);
  };
  EXPECT_EQ(centreOf(true), DepthEncoding::kRawNoReading);
  const std::uint16_t dull = centreOf(false);
  ASSERT_LT(dull, DepthEncoding::kRawNoReading);
  EXPECT_NEAR(DepthEncoding::kinectRaw().toMetres(dull), 2.0, 0.01);
}

// A post 1 m ahead of a wall 2 m ahead, level camera: in the row through it, the projector's shadow
// is a band of no reading beside the post, on the side away from the projector (which sits to the
// camera's right, +x, so the band is left of the post). The band's width is f b (1/z_post - 1/z_wall)
// = 594 * 0.075 * (1 - 0.5) = 22 px.
int shadowColumnsBeside(double projector_offset_m, bool left) {
  SensorModel m = noiseless();
  m.projector_offset_m = projector_offset_m;
  Scene scene;
  // World y is the camera's -x: the post is centred on the optical axis, 10 cm wide.
  scene.boxes.push_back({{1.0, -0.05, 0}, {1.1, 0.05, 2.0}, false});
  scene.boxes.push_back({{2.0, -5, 0}, {2.1, 5, 3.0}, false});
  const DepthImage f = DepthRenderer(m).render(scene, robotCamera(0.45, 0.0), 1, 0, 0);
  const int v = 200;  // above the floor's horizon: only the post and the wall
  // Find the post's columns (depth about 1 m), then count invalid columns next to it.
  int first = -1, last = -1;
  for (int u = 0; u < f.width; ++u) {
    const std::uint16_t s = at(f, u, v);
    if (s < DepthEncoding::kRawNoReading && std::abs(f.encoding.toMetres(s) - 1.0) < 0.05) {
      if (first < 0) first = u;
      last = u;
    }
  }
  EXPECT_GT(first, 0);
  int count = 0;
  if (left)
    for (int u = first - 1; u >= 0 && at(f, u, v) == DepthEncoding::kRawNoReading; --u) ++count;
  else
    for (int u = last + 1; u < f.width && at(f, u, v) == DepthEncoding::kRawNoReading; ++u) ++count;
  return count;
}

TEST(SensorModel, TheProjectorsShadowIsABandBesideTheEdgeAwayFromTheProjector) {
  EXPECT_NEAR(shadowColumnsBeside(0.075, true), 22, 2);
  EXPECT_EQ(shadowColumnsBeside(0.075, false), 0);
  // The projector on the other side: the band moves to the other side.
  EXPECT_NEAR(shadowColumnsBeside(-0.075, false), 22, 2);
  EXPECT_EQ(shadowColumnsBeside(-0.075, true), 0);
  EXPECT_EQ(shadowColumnsBeside(0.0, true), 0);
}

TEST(SensorModel, TheFloorSeenEdgeOnDropsOut) {
  const SensorModel m = noiseless();  // below cos 0.1: beyond 4.5 m for a camera 0.45 m up
  const CameraPose pose = robotCamera();
  const DepthImage f = DepthRenderer(m).render(Scene{}, pose, 1, 0, 0);
  int far_valid = 0, far = 0;
  for (int v = 0; v < 480; ++v) {
    const double z = floorDepth(m, pose, 320, v);
    if (z > 0 && z < 7.0 && z * std::cos(15 * kDegree) > 4.6) {  // horizontal distance well past 4.5 m
      ++far;
      far_valid += at(f, 320, v) < DepthEncoding::kRawNoReading;
    }
  }
  EXPECT_GT(far, 3);
  EXPECT_EQ(far_valid, 0);
}

TEST(SensorModel, ThinCablesAndAGlossyFloorDropOutInPart) {
  const CameraPose pose = robotCamera(0.45, 0.0);
  Scene scene;
  scene.cylinders.push_back({{1.5, 0.0}, 0.0025, 0.0, 2.5, false});  // a 5 mm cable 1.5 m ahead
  scene.floor_dropout = 0.05;
  auto count = [&](double thin_dropout, int* floor_valid, int* floor_total) {
    SensorModel m = noiseless();
    m.thin_dropout = thin_dropout;
    const DepthImage f = DepthRenderer(m).render(scene, pose, 3, 0, 0);
    int cable = 0;
    for (int v = 0; v < 240; ++v)  // above the horizon: only the cable and the far wall-less dark
      for (int u = 330; u < 350; ++u) cable += at(f, u, v) < DepthEncoding::kRawNoReading;
    *floor_valid = *floor_total = 0;
    for (int v = 360; v < 480; ++v)  // floor nearer than 2.3 m, away from the cable and its shadow
      for (int u = 0; u < 250; ++u) {
        ++*floor_total;
        *floor_valid += at(f, u, v) < DepthEncoding::kRawNoReading;
      }
    return cable;
  };
  int floor_valid, floor_total;
  const int whole = count(0.0, &floor_valid, &floor_total);
  // Seen at least a pixel wide in each of the 240 rows, whatever the distance.
  EXPECT_GE(whole, 240);
  const int half = count(0.5, &floor_valid, &floor_total);
  EXPECT_NEAR(double(half) / whole, 0.5, 0.1);
  EXPECT_NEAR(1.0 - double(floor_valid) / floor_total, 0.05, 0.01);
}

World emptyRoom() { return worldFromYaml("name: test\nroom: {min: [0, -3], max: [10, 3]}\nrobot_start: [1, 0, 0]\n"); }

TEST(Simulation, TheRobotSpeedsUpWithinItsAcceleration) {
  Simulation sim(emptyRoom(), RobotParams{}, noiseless(), 1);
  sim.advance(1.0, 0.0, 0.1);  // 1 m/s^2 for 0.1 s
  EXPECT_NEAR(sim.truth().robot.linear_mps, 0.1, 1e-9);
  sim.advance(1.0, 0.0, 0.1);
  EXPECT_NEAR(sim.truth().robot.linear_mps, 0.2, 1e-9);
  EXPECT_NEAR(sim.truth().robot.x, 1.0 + 0.5 * 1.0 * 0.2 * 0.2, 1e-3);
  sim.advance(0.0, 0.0, 0.1);  // 1.5 m/s^2 braking
  EXPECT_NEAR(sim.truth().robot.linear_mps, 0.05, 1e-9);
  EXPECT_NEAR(sim.truth().distance_travelled_m, sim.truth().robot.x - 1.0, 1e-9);
}

TEST(Simulation, DrivingIntoABoxIsOneCollisionAndStopsTheRobot) {
  World w = emptyRoom();
  w.boxes.push_back({{2.0, -0.5, 0.0}, {2.5, 0.5, 0.3}, false});
  Simulation sim(w, RobotParams{}, noiseless(), 1);
  EXPECT_NEAR(sim.truth().clearance_m, 2.0 - 1.25, 1e-9);
  for (int i = 0; i < 90; ++i) sim.advance(0.5, 0.0, 1.0 / 30);
  EXPECT_EQ(sim.truth().collisions_total, 1);
  EXPECT_TRUE(sim.truth().in_collision);
  EXPECT_NEAR(sim.truth().robot.x, 1.75, 0.01);  // its front against the box
  EXPECT_LT(sim.truth().clearance_m, 0.01);
  // The truth names what was hit: the last box of the world (the room's four walls come first).
  EXPECT_EQ(sim.truth().contact.kind, ObstacleKind::kBox);
  EXPECT_EQ(sim.truth().contact.index, static_cast<int>(w.boxes.size()) - 1);
  EXPECT_EQ(sim.truth().contact.describe(), "box " + std::to_string(w.boxes.size() - 1));
  // Backing off ends the contact; driving in again is a second collision.
  for (int i = 0; i < 15; ++i) sim.advance(-0.3, 0.0, 1.0 / 30);
  EXPECT_FALSE(sim.truth().in_collision);
  for (int i = 0; i < 60; ++i) sim.advance(0.3, 0.0, 1.0 / 30);
  EXPECT_EQ(sim.truth().collisions_total, 2);
}

TEST(Simulation, AContactNamesASpecularCylinderOrAPerson) {
  World w = emptyRoom();
  w.cylinders.push_back({{2.0, 0.0}, 0.02, 0.0, 0.7, true});  // a polished table leg
  Simulation sim(w, RobotParams{}, noiseless(), 1);
  for (int i = 0; i < 90; ++i) sim.advance(0.5, 0.0, 1.0 / 30);
  ASSERT_EQ(sim.truth().collisions_total, 1);
  EXPECT_EQ(sim.truth().contact.describe(), "cylinder 0 (specular)");
  World p = emptyRoom();
  Person standing;
  standing.start = {2.0, 0.0};
  standing.speed_mps = 0.0;
  p.people.push_back(standing);
  Simulation walk(p, RobotParams{}, noiseless(), 1);
  for (int i = 0; i < 90; ++i) walk.advance(0.5, 0.0, 1.0 / 30);
  ASSERT_EQ(walk.truth().collisions_total, 1);
  EXPECT_EQ(walk.truth().contact.describe(), "person 0");
  // Where they met, in the robot's frame, and the motion that met them: the leg dead ahead just past
  // the front, where the robot stopped, at the 0.5 m/s it was driving; the person likewise, with what
  // they were doing (standing, no path: the walking phase).
  auto place = [](const std::string& text, const char* head) {
    double ahead = 0, left = 0, v = 0, w = 0;
    const std::string format = std::string(head) + " %lf m ahead, %lf m left; the robot at %lf m/s, %lf rad/s";
    EXPECT_EQ(std::sscanf(text.c_str(), format.c_str(), &ahead, &left, &v, &w), 4) << text;
    return std::array<double, 4>{ahead, left, v, w};
  };
  const auto leg = place(sim.truth().contact_place, "cylinder 0 (specular), centre");
  EXPECT_NEAR(leg[0], 2.0 - sim.truth().robot.x, 0.02);
  EXPECT_NEAR(leg[1], 0.0, 0.005);
  EXPECT_NEAR(leg[2], 0.5, 0.005);
  EXPECT_NEAR(leg[3], 0.0, 0.005);
  const auto person = place(walk.truth().contact_place, "person 0, walking, centre");
  EXPECT_NEAR(person[0], 2.0 - walk.truth().robot.x, 0.02);
  EXPECT_NEAR(person[2], 0.5, 0.005);
  // Heading north with someone 0.3 m to the east of its line: met at the front right corner, their
  // centre to the robot's right (negative left).
  World north = worldFromYaml("name: test\nroom: {min: [-2, -3], max: [4, 3]}\nrobot_start: [1, -2, 90]\n");
  standing.start = {1.3, 0.0};
  north.people.push_back(standing);
  Simulation turned(north, RobotParams{}, noiseless(), 1);
  for (int i = 0; i < 120; ++i) turned.advance(0.5, 0.0, 1.0 / 30);
  ASSERT_EQ(turned.truth().collisions_total, 1)
      << "the robot ended at " << turned.truth().robot.x << ", " << turned.truth().robot.y;
  const auto beside = place(turned.truth().contact_place, "person 0, walking, centre");
  EXPECT_NEAR(beside[0], 0.0 - turned.truth().robot.y, 0.02);
  EXPECT_NEAR(beside[1], -0.3, 0.005);
}

TEST(Simulation, TheRobotPassesUnderAHighBridgeAndNotUnderALowOne) {
  for (double underside : {0.6, 0.3}) {
    World w = emptyRoom();
    w.boxes.push_back({{2.0, -3.0, underside}, {2.4, 3.0, underside + 0.1}, false});
    Simulation sim(w, RobotParams{}, noiseless(), 1);
    bool under = false;
    for (int i = 0; i < 150; ++i) {
      sim.advance(0.5, 0.0, 1.0 / 30);
      under |= sim.truth().under_passable;
    }
    if (underside > RobotParams{}.height_m) {
      EXPECT_EQ(sim.truth().collisions_total, 0);
      EXPECT_TRUE(under);
      EXPECT_GT(sim.truth().robot.x, 3.0);
    } else {
      EXPECT_EQ(sim.truth().collisions_total, 1);
      EXPECT_FALSE(under);
    }
  }
}

TEST(Simulation, SomeoneSteppingInStopsInFrontOfTheRobotAndNeverWalksIntoIt) {
  World w = emptyRoom();
  Person p;
  p.start = {3.0, 0.75};
  p.step_in = StepIn{0.85, 0.12, 2.0, 2.5};
  w.people.push_back(p);
  Simulation sim(w, RobotParams{}, noiseless(), 1);
  int steps = 0;
  for (; steps < 300 && std::abs(sim.peoplePositions().front().y()) > 0.01; ++steps) {
    sim.advance(0.2, 0.0, 1.0 / 30);
    ASSERT_EQ(sim.truth().collisions_total, 0) << "they walked into the robot";
  }
  ASSERT_LT(steps, 300) << "they never stepped in";
  // In front of the robot: 0.12 m beyond its stopping distance at 0.2 m/s (0.007 + 0.013 m).
  const Eigen::Vector2d person = sim.peoplePositions().front();
  EXPECT_NEAR(person.x() - 0.25 - (sim.truth().robot.x + 0.25), 0.12 + 0.02, 0.02);
  // A robot that does not stop runs into them.
  for (int i = 0; i < 60; ++i) sim.advance(0.2, 0.0, 1.0 / 30);
  EXPECT_EQ(sim.truth().collisions_total, 1);
}

TEST(Simulation, ARobotThatBrakesWhenSomeoneSteppingInComesIntoViewDoesNotHitThem) {
  // The robot cruises at 0.8 m/s; they wait beside its path, as the world families place them, and
  // step in. It brakes the frame after any of them is inside the camera's 57 degrees. Chasing the spot
  // in front (where it is, not where it will be), they met the robot's front corner from beside, out
  // of the view: no robot with this camera could have stopped.
  const RobotParams robot;
  const double half_view = 28.5 * M_PI / 180.0;
  for (const double speed : {1.0, 1.5, 2.0}) {
    for (const double beside : {0.7, 0.85, 1.0}) {
      SCOPED_TRACE("at " + std::to_string(speed) + " m/s from " + std::to_string(beside) + " m beside");
      World w = emptyRoom();
      Person p;
      p.start = {2.6, -beside};
      p.step_in = StepIn{1.1, 0.1, speed, 2.0};
      w.people.push_back(p);
      Simulation sim(w, robot, noiseless(), 1);
      sim.advance(0.8, 0.0, 0.8);  // up to speed
      bool seen = false;
      for (int i = 0; i < 120; ++i) {
        sim.advance(seen ? 0.0 : 0.8, 0.0, 1.0 / 30);
        const Eigen::Vector2d to_them =
            sim.peoplePositions().front() - Eigen::Vector2d(sim.truth().robot.x + robot.sensor_forward_m, 0.0);
        seen |= std::abs(std::atan2(to_them.y(), to_them.x())) - std::asin(p.radius_m / to_them.norm()) < half_view;
      }
      EXPECT_TRUE(seen);
      EXPECT_EQ(sim.truth().collisions_total, 0) << "they met it where it could not see them";
    }
  }
}

TEST(Simulation, SomeoneSteppingInDoesNotFollowTheRobotsFrontRoundAsItTurnsAway) {
  // The robot sees them set off, stops and turns in place away from them: they step into the path it
  // was on, 0.2 m beyond where its front had got to, and stand there; its corners (0.354 m from its
  // centre) pass them by. Had their spot come back with the front as it swung round, the corners
  // would have met them (crowd_2101 at the normal profile).
  const RobotParams robot;
  for (const double side : {-1.0, 1.0}) {
    SCOPED_TRACE(side > 0 ? "from the left" : "from the right");
    World w = emptyRoom();
    Person p;
    p.start = {2.6, side * 0.75};
    p.step_in = StepIn{1.0, 0.2, 1.0, 3.0};
    w.people.push_back(p);
    Simulation sim(w, robot, noiseless(), 1);
    int i = 0;
    for (; i < 300 && (sim.peoplePositions().front() - p.start).norm() < 1e-9; ++i) sim.advance(0.2, 0.0, 1.0 / 30);
    ASSERT_LT(i, 300) << "they never set off";
    double least = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 90; ++k) {
      sim.advance(0.0, side * -1.5, 1.0 / 30);
      least = std::min(least, sim.truth().clearance_m);
    }
    EXPECT_EQ(sim.truth().collisions_total, 0);
    EXPECT_GT(least, 0.05);
  }
}

TEST(Simulation, AMovingBoxIsRenderedAndCollidedWithAsABox) {
  World w = worldFromYaml(
      "name: t\nroom: {min: [-5, -3], max: [10, 3]}\nrobot_start: [1, 0, 0]\n"
      "movers:\n  - {start: [3.0, 0.0], path: [[3.0, 2.0]], speed_mps: 0.5, size_m: [0.6, 0.4, 0.9]}\n");
  Simulation sim(w, RobotParams{}, noiseless(), 1);
  EXPECT_NEAR(sim.truth().clearance_m, (3.0 - 0.3) - 1.25, 1e-9);  // its near face 1.45 m from the robot's front
  const Scene scene = sim.scene();
  ASSERT_EQ(scene.boxes.size(), 5u);  // four walls and the cart
  EXPECT_NEAR(scene.boxes.back().max_corner.z(), 0.9, 1e-12);
  sim.advance(0.0, 0.0, 2.0);  // it moves 1 m along its path
  EXPECT_NEAR(sim.peoplePositions().front().y(), 1.0, 1e-6);
}

TEST(Worlds, EveryShippedWorldLoadsAndUnknownKeysAreNamed) {
  int loaded = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(POLEGUARD_SOURCE_DIR) / "worlds")) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    const World w = loadWorldFile(e.path().string());
    EXPECT_FALSE(w.name.empty());
    EXPECT_FALSE(w.boxes.empty());  // every one has walls
    Simulation sim(w, RobotParams{}, SensorModel{}, 1);
    EXPECT_GT(sim.truth().clearance_m, 0.2) << "the robot starts clear";
    ++loaded;
  }
  EXPECT_EQ(loaded, 10);  // the paper's four, the glossy hallway, the platform edge, guard mode's four
  // Drops: each key's mistake named.
  for (const auto& [yaml, named] : std::vector<std::pair<std::string, std::string>>{
           {"openings:\n  - {min: [1, 1], max: [0, 2]}\n", "openings[0].max"},
           {"openings:\n  - {min: [0, 0], max: [1, 1], ramp: {from: up}}\n", "openings[0].ramp.from"},
           {"openings:\n  - {min: [0, 0], max: [1, 1], depth_m: -1}\n", "openings[0].depth_m"},
           {"stairs_down:\n  - {min: [0, 0], max: [3, 1], steps: 0}\n", "stairs_down[0].steps"},
           {"thresholds:\n  - {min: [0, 0], max: [0.05, 1], height_m: 0.5}\n", "thresholds[0].height_m"}}) {
    try {
      worldFromYaml("name: x\n" + yaml, "bad.yaml");
      ADD_FAILURE() << yaml;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(named), std::string::npos) << e.what();
    }
  }
  try {
    worldFromYaml("name: x\nboxes:\n  - {min: [0, 0, 0], max: [1, 1, 1], shiny: true}\n", "bad.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("boxes[0].shiny"), std::string::npos) << e.what();
  }
  EXPECT_THROW(loadWorld("random:abc"), ConfigError);
}

TEST(Worlds, ARandomRoomIsTheSameForTheSameSeedAndKeepsTheStartClear) {
  const World a = randomClutteredRoom(5), b = randomClutteredRoom(5), c = randomClutteredRoom(6);
  ASSERT_EQ(a.boxes.size(), b.boxes.size());
  for (std::size_t i = 0; i < a.boxes.size(); ++i) EXPECT_EQ(a.boxes[i].min_corner, b.boxes[i].min_corner);
  EXPECT_GT(a.boxes.size() + a.cylinders.size(), 10u);
  bool differs = a.boxes.size() != c.boxes.size() || a.cylinders.size() != c.cylinders.size();
  for (std::size_t i = 0; !differs && i < a.boxes.size(); ++i) differs = a.boxes[i].min_corner != c.boxes[i].min_corner;
  EXPECT_TRUE(differs);
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    Simulation sim(randomClutteredRoom(seed), RobotParams{}, SensorModel{}, 1);
    EXPECT_GT(sim.truth().clearance_m, 0.3) << seed;
  }
}

// A transducer at the origin pointing along +x, noiseless.
SonarModelParams exactSonar() {
  SonarModelParams p;
  p.noise_m = 0.0;
  return p;
}

TEST(Sonar, ATransducerHearsTheNearestSurfaceInItsConeAtItsHeightGlassIncluded) {
  const SonarModelParams p = exactSonar();
  Scene scene;
  scene.cylinders.push_back({{1.0, 0.0}, 0.25, 0.0, 1.7, false});  // a person 0.75 m off
  EXPECT_NEAR(sonarRange(scene, {0.0, 0.0}, 0.0, p, 0.0), 0.75, 1e-9);
  // Glass the camera cannot see echoes: a specular pane at 0.5 m is heard before the person.
  scene.boxes.push_back({{0.5, -1.0, 0.0}, {0.52, 1.0, 1.0}, true});
  EXPECT_NEAR(sonarRange(scene, {0.0, 0.0}, 0.0, p, 0.0), 0.5, 1e-9);
  // Off the beam's axis, at the edge of its cone (12.5 deg): a leg 0.4 m off, in front of the pane.
  scene.cylinders.push_back({{0.4 * std::cos(12.5 * kDegree), 0.4 * std::sin(12.5 * kDegree)}, 0.02, 0.0, 0.7, true});
  EXPECT_NEAR(sonarRange(scene, {0.0, 0.0}, 0.0, p, 0.0), 0.38, 1e-3);
  // A table top above the rings is not heard; nothing at all: the most it can hear.
  Scene table;
  table.boxes.push_back({{0.5, -1.0, 0.7}, {1.5, 1.0, 0.75}, false});
  EXPECT_EQ(sonarRange(table, {0.0, 0.0}, 0.0, p, 0.0), p.beam.max_range_m);
  // The noise draw moves an echo by noise_m per unit.
  SonarModelParams noisy = p;
  noisy.noise_m = 0.01;
  EXPECT_NEAR(sonarRange(scene, {0.0, 0.0}, 0.0, noisy, 2.0), 0.38 + 0.02, 1e-3);
}

TEST(Sonar, NothingIsHeardInsideTheBlankingDistanceOrOffAWallMetAtAGlance) {
  const SonarModelParams p = exactSonar();
  Scene near;
  near.cylinders.push_back({{0.35, 0.0}, 0.25, 0.0, 1.7, false});  // its surface 0.10 m off: blanked
  EXPECT_EQ(sonarRange(near, {0.0, 0.0}, 0.0, p, 0.0), p.beam.max_range_m);
  // A wall along x at y = 1: pointing straight at it, an echo at 1 m; at 80 deg from its normal
  // (10 deg above the wall's line, the cone 67.5-92.5 deg from the normal) the sound glances off.
  Scene wall;
  wall.boxes.push_back({{-5.0, 1.0, 0.0}, {5.0, 1.2, 2.0}, false});
  EXPECT_NEAR(sonarRange(wall, {0.0, 0.0}, M_PI / 2, p, 0.0), 1.0, 1e-9);
  EXPECT_EQ(sonarRange(wall, {0.0, 0.0}, 10 * kDegree, p, 0.0), p.beam.max_range_m);
  // 45 deg from the normal is within the 60 deg the sound comes back from.
  EXPECT_NEAR(sonarRange(wall, {0.0, 0.0}, M_PI / 4, p, 0.0), 1.0 / std::sin(M_PI / 4 + p.beam.half_angle_rad), 1e-6);
}

TEST(Simulation, EachRingFiresOneTransducerInTurnAndTheSideOneHearsAPersonBeside) {
  World w = emptyRoom();
  Person beside;
  beside.start = {1.0, -0.75};  // the robot at (1, 0) facing +x: 0.5 m from its right side's centre
  beside.speed_mps = 0.0;
  w.people.push_back(beside);
  Simulation sim(w, RobotParams{}, noiseless(), 1);
  std::vector<SonarReading> heard;
  for (int i = 0; i < 9; ++i) {
    sim.advance(0.0, 0.0, 0.035);  // 0.315 s: eight firings of each ring, at 0, 0.04, ... 0.28 s
    for (const SonarReading& r : sim.takeSonarReadings()) heard.push_back(r);
  }
  ASSERT_EQ(heard.size(), 16u);
  std::array<int, kP3atSonarCount> times{};
  for (const SonarReading& r : heard) ++times[static_cast<std::size_t>(r.index)];
  for (int n : times) EXPECT_EQ(n, 1);
  EXPECT_TRUE(sim.takeSonarReadings().empty());  // taken once
  for (const SonarReading& r : heard) {
    if (r.index == 7 || r.index == 8) {
      // The right side's two transducers, 0.136 m right of the centre line: the person's side
      // 0.75 - 0.25 - 0.136 = 0.364 m away (nearer off the axis: their curve comes toward the cone).
      EXPECT_GT(r.range_m, 0.30) << r.index;
      EXPECT_LT(r.range_m, 0.42) << r.index;
    } else if (r.index == 0 || r.index == 15) {
      EXPECT_NEAR(r.range_m, 3.0 - 0.136, 0.05) << r.index;  // the room's left wall
    }
  }
}

}  // namespace
}  // namespace poleguard
