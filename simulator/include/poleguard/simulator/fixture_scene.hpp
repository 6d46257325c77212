#pragma once
// The synthetic scene of the detector's replay fixture (tools/make_detector_fixture.cpp), shared with
// the tests that check what the detector makes of it.
#include <cmath>

#include "poleguard/simulator/depth_renderer.hpp"

namespace poleguard {

inline constexpr const char* kFixtureInputLog = "detector_replay_input.lcmlog";
inline constexpr const char* kFixtureExpectedLog = "detector_replay_expected.lcmlog";
inline constexpr const char* kFixtureExpectedCommandsLog = "controller_replay_expected.lcmlog";
// The log's GROUND_PLANE as a plane file (and its empty mask), for processes run on the fixture:
// a detector takes a plane from the bus only when signed and fresh, which a log's never is.
inline constexpr const char* kFixturePlaneFile = "detector_replay_plane.yaml";
inline constexpr std::int64_t kFixtureControllerLatencyUs = 10'000;
inline constexpr int kFixtureFrames = 24;
inline constexpr std::int64_t kFixtureStartUtime = 1'700'000'000'000'000;
inline constexpr double kFixtureCameraHeight = 0.55;
inline constexpr double kFixturePitch = 12.0 * M_PI / 180.0;

// World x forward from the start pose, y left, z up.
inline Box fixtureObstacleBox() { return {{1.5, -0.30, 0.0}, {1.8, 0.10, 0.30}, false}; }
inline Box fixtureSpecularLeg() { return {{2.0, 0.60, 0.0}, {2.05, 0.65, 0.70}, true}; }
inline Box fixtureHighBridge() { return {{3.5, -1.5, 0.70}, {3.7, 1.5, 0.80}, false}; }
inline Box fixtureLowBridge() { return {{4.2, -1.5, 0.30}, {4.4, -0.5, 0.40}, false}; }
inline Box fixtureWall() { return {{6.0, -4.0, 0.0}, {6.2, 4.0, 2.5}, false}; }

inline Scene fixtureScene() {
  return Scene{{fixtureObstacleBox(), fixtureSpecularLeg(), fixtureHighBridge(), fixtureLowBridge(), fixtureWall()}, {}, 0.0, {}};
}

// The robot drives straight ahead 3 cm a frame; the camera keeps its height and pitch.
inline CameraPose fixturePose(int frame_index) {
  CameraPose pose;
  pose.position = {0.03 * frame_index, 0.0, kFixtureCameraHeight};
  pose.yaw = 0.0;
  pose.pitch = kFixturePitch;
  return pose;
}

}  // namespace poleguard
