// The replay fixture (tools/make_detector_fixture.cpp) through the detector and controller processes,
// each run on a log as its bus (the code the live processes run on LCM), against the recorded
// expected outputs; and what those outputs say about the scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <iterator>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/controller/controller_process.hpp"
#include "poleguard/detector/detector_process.hpp"
#include "poleguard/detector/detector_log.hpp"
#include "poleguard/simulator/fixture_scene.hpp"
#include "scratch_dir.hpp"

namespace poleguard {
namespace {

const std::string kFixtures = POLEGUARD_FIXTURE_DIR;
const std::string kInput = kFixtures + "/" + kFixtureInputLog;
const std::string kExpected = kFixtures + "/" + kFixtureExpectedLog;

struct ReplayResult {
  std::vector<DetectorOutputs> outputs;
  std::vector<std::string> problems;
};

// The detector given the fixture's plane file, as detector_system_test.sh runs it.
ReplayResult replayFixture() {
  DetectorConfig config = loadDetectorConfig(ConfigReader::fromString("{}"));
  config.plane_file = kFixtures + "/" + kFixturePlaneFile;
  ReplayResult result;
  DetectorProcess detector(config, [&](const std::string& problem) { result.problems.push_back(problem); });
  const ScratchDir dir("replay");
  const std::string out = dir.file("detector.lcmlog");
  {
    LogBus bus(kInput, {out, {}, 0});
    EXPECT_EQ(runProcess("detector", detector, bus), 0);
  }  // the bus closes its output log
  result.outputs = readDetectorOutputs(out);
  return result;
}

TEST(DetectorReplay, OutputsMatchTheRecordedExpectedOutputs) {
  const ReplayResult result = replayFixture();
  const auto expected = readDetectorOutputs(kExpected);
  ASSERT_EQ(result.outputs.size(), static_cast<std::size_t>(kFixtureFrames));
  ASSERT_EQ(expected.size(), result.outputs.size());
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE(i);
    const auto& got = result.outputs[i];
    const auto& want = expected[i];
    EXPECT_EQ(got.grid.utime, want.grid.utime);
    EXPECT_EQ(got.grid.seq, want.grid.seq);
    EXPECT_EQ(got.grid.cells, want.grid.cells);
    EXPECT_EQ(got.grid.num_obstacle_cells, want.grid.num_obstacle_cells);
    EXPECT_EQ(got.grid.num_pole_cells, want.grid.num_pole_cells);
    EXPECT_EQ(got.validity.utime, want.validity.utime);
    EXPECT_EQ(got.validity.num_invalid, want.validity.num_invalid);
    EXPECT_FLOAT_EQ(got.validity.invalid_ratio, want.validity.invalid_ratio);
  }
  // The two malformed DEPTH messages in the log were refused, with reasons.
  ASSERT_EQ(result.problems.size(), 2u);
  EXPECT_NE(result.problems[0].find("does not decode"), std::string::npos);
  EXPECT_NE(result.problems[1].find("needs 614400"), std::string::npos);
}

// Independently of the recording: the scene's objects land where they are.
TEST(DetectorReplay, TheSceneObjectsAreWhereTheyAre) {
  const ReplayResult result = replayFixture();
  ASSERT_FALSE(result.outputs.empty());
  const auto& grid = result.outputs.front().grid;  // frame 0: the robot at the world origin
  GridGeometry g;
  auto flagsAt = [&](double x, double y) { return grid.cells[*g.cellIndex(x, y)]; };
  // The box (x 1.5-1.8, y -0.3-0.1, 0.3 m high): obstacle on its near face.
  EXPECT_TRUE(flagsAt(1.55, -0.1) & obstacle_grid_t::CELL_OBSTACLE);
  // The specular leg (x 2.0-2.05, y 0.6-0.65): no reading, so a pole where it meets the floor.
  bool pole_at_leg = false;
  for (double x = 1.9; x <= 2.1; x += 0.05)
    for (double y = 0.5; y <= 0.75; y += 0.05) pole_at_leg |= (flagsAt(x, y) & obstacle_grid_t::CELL_POLE) != 0;
  EXPECT_TRUE(pole_at_leg);
  // The high bridge (0.7 m up) is passed under: no obstacle in its cells beside the box's shadow.
  EXPECT_FALSE(flagsAt(3.6, 1.2) & obstacle_grid_t::CELL_OBSTACLE);
  // The low bridge (0.3-0.4 m up, y -1.5 to -0.5 at x 4.2): an obstacle.
  EXPECT_TRUE(flagsAt(4.25, -1.0) & obstacle_grid_t::CELL_OBSTACLE);
  // Open floor between the robot and the box.
  EXPECT_EQ(flagsAt(1.0, -0.5), obstacle_grid_t::CELL_FLOOR);
  // The validity ratio: the leg, the projector's shadows left of the box and the leg, and the far
  // wall's top are the only pixels without a reading (5-7 % as the robot nears them).
  for (const auto& out : result.outputs) {
    EXPECT_GT(out.validity.invalid_ratio, 0.0f);
    EXPECT_LT(out.validity.invalid_ratio, 0.10f);
  }
}

}  // namespace
}  // namespace poleguard

namespace poleguard {
namespace {

std::vector<velocity_command_t> readCommands(const std::string& path) {
  std::vector<velocity_command_t> commands;
  const auto undecodable = forEachLogMessage<velocity_command_t>(
      path, channels::kVelocityCommand, [&](const velocity_command_t& c, std::int64_t) { commands.push_back(c); });
  EXPECT_EQ(undecodable, 0) << path;
  return commands;
}

// The fixture through detector and controller, by the live code paths, against the recorded commands.
TEST(ControllerReplay, CommandsMatchTheRecordedExpectedCommands) {
  const ScratchDir dir("replay");
  const std::string detected = dir.file("detected.lcmlog"), controlled = dir.file("controlled.lcmlog");
  DetectorConfig detector_config = loadDetectorConfig(ConfigReader::fromString("{}"));
  detector_config.plane_file = kFixtures + "/" + kFixturePlaneFile;
  {
    DetectorProcess detector(detector_config, [](const std::string&) {});
    LogBus bus(kInput, {detected, {}, 0});
    runProcess("detector", detector, bus);
  }
  {
    ControllerProcess controller(loadControllerConfig(ConfigReader::fromString("{}")),
                                 auth::Signer(auth::Key{}, "controller", kFixtureStartUtime));
    LogBus bus(detected, {controlled, {}, kFixtureControllerLatencyUs});
    runProcess("controller", controller, bus);
  }
  const auto commands = readCommands(controlled);
  std::vector<obstacle_grid_t> grids;
  forEachLogMessage<obstacle_grid_t>(detected, channels::kObstacleGrid,
                                     [&](const obstacle_grid_t& g, std::int64_t) { grids.push_back(g); });
  const auto expected = readCommands(kFixtures + "/" + kFixtureExpectedCommandsLog);
  // Before the first frame's validity arrives the inputs are incomplete: a stale stop; then one
  // command per frame; at the log's end, as at a stop signal, the controller leaves a stop.
  ASSERT_EQ(commands.size(), static_cast<std::size_t>(kFixtureFrames) + 2);
  ASSERT_EQ(expected.size(), commands.size());
  EXPECT_EQ(commands.front().reason, velocity_command_t::REASON_STALE);
  EXPECT_EQ(commands.front().linear_mps, 0.0f);
  for (std::size_t i = 0; i < commands.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(commands[i].utime, expected[i].utime);
    EXPECT_EQ(commands[i].seq, expected[i].seq);
    EXPECT_EQ(commands[i].reason, expected[i].reason);
    EXPECT_FLOAT_EQ(commands[i].linear_mps, expected[i].linear_mps);
    EXPECT_FLOAT_EQ(commands[i].angular_radps, expected[i].angular_radps);
    // Signed (all-zero key, as the fixture tool signs), and every signed byte the same.
    EXPECT_TRUE(std::equal(std::begin(commands[i].auth.mac), std::end(commands[i].auth.mac), std::begin(expected[i].auth.mac)));
    if (i > 0 && i <= grids.size()) {
      EXPECT_EQ(commands[i].utime, grids[i - 1].utime);  // its source frame's capture time
    }
  }
  EXPECT_EQ(commands.back().reason, velocity_command_t::REASON_STOP);
  EXPECT_EQ(commands.back().reason_text, "controller stopping");
  EXPECT_EQ(commands.back().linear_mps, 0.0f);
  // The box starts 1.5 m ahead and the robot drives 3 cm a frame: it cruises, then the box enters the
  // 1 m control box and it slows down and turns left, away from the box's centre, which is right of
  // the robot's axis (y -0.3 to 0.1).
  // The local map has seen nothing beside the robot yet (it starts 0.5 m into the scene): the
  // turn left is taken only as far as the check lets the front-left corner into seen space, and
  // when not at all it says so.
  EXPECT_EQ(commands[1].reason, velocity_command_t::REASON_CRUISE);
  int avoiding = 0, turning_left = 0;
  for (const auto& c : commands)
    if (c.reason == velocity_command_t::REASON_AVOID) {
      ++avoiding;
      EXPECT_GE(c.angular_radps, 0.0f);  // never toward the box
      turning_left += c.angular_radps > 0.0f;
      if (c.angular_radps == 0.0f) {
        EXPECT_NE(c.reason_text.find("unseen space"), std::string::npos) << c.reason_text;
      }
    }
  EXPECT_GT(avoiding, 3);
  EXPECT_GE(turning_left, 2);
  const auto& last_of_frames = commands[commands.size() - 2];
  EXPECT_EQ(last_of_frames.reason, velocity_command_t::REASON_AVOID);
  EXPECT_LT(last_of_frames.linear_mps, 0.2f);
}

}  // namespace
}  // namespace poleguard
