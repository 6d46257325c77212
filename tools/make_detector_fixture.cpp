// Writes the detector's replay fixture: a short drive through a synthetic scene rendered as Kinect raw
// 11-bit frames (zstd-compressed), with GROUND_PLANE first and two malformed DEPTH messages among the
// frames, as an lcm-logger file; then the detector process's outputs for it and the controller
// process's commands for those (signed with an all-zero key), run on the logs as buses, as two more logs
// to be committed as the expected outputs. Rerun it (and review the change) only when the detector's behaviour is meant
// to change:  poleguard_make_detector_fixture --output-dir tests/fixtures
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/message_bytes.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/controller/controller_process.hpp"
#include "poleguard/detector/detector_messages.hpp"
#include "poleguard/detector/detector_process.hpp"
#include "poleguard/detector/plane_file.hpp"
#include "poleguard/simulator/fixture_scene.hpp"
#include "poleguard/simulator/depth_renderer.hpp"

namespace {
using namespace poleguard;

void writeRawEvent(lcm::LogFile& log, std::int64_t timestamp, const char* channel, std::vector<std::uint8_t> bytes) {
  lcm::LogEvent event;
  event.eventnum = 0;
  event.timestamp = timestamp;
  event.channel = channel;
  event.datalen = static_cast<std::int32_t>(bytes.size());
  event.data = bytes.data();
  if (log.writeEvent(&event) != 0) throw std::runtime_error("cannot write a log event");
}

template <typename Message>
void writeEvent(lcm::LogFile& log, std::int64_t timestamp, const char* channel, const Message& msg) {
  writeRawEvent(log, timestamp, channel, encodeMessage(msg));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Generate the detector replay fixture"};
  poleguard::standardFlags(app);
  std::string output_dir = "tests/fixtures";
  app.add_option("--output-dir", output_dir, "where to write the logs");
  CLI11_PARSE(app, argc, argv);
  std::filesystem::create_directories(output_dir);
  const std::string input_path = output_dir + "/" + kFixtureInputLog;
  const std::string expected_path = output_dir + "/" + kFixtureExpectedLog;

  const Scene scene = fixtureScene();
  const DepthRenderer renderer{SensorModel{}};
  {
    lcm::LogFile log(input_path, "w");
    if (!log.good()) throw std::runtime_error(input_path + ": cannot create");
    const std::int64_t start = kFixtureStartUtime;
    Calibration calibration;
    calibration.plane = floorInCameraFrame(fixturePose(0));
    calibration.quality.camera_height_m = calibration.plane.offset;
    calibration.utime = start;
    calibration.num_frames = 1;
    const ground_plane_t plane_msg = planeToMessage(calibration);
    writeEvent(log, start, channels::kGroundPlane, plane_msg);
    // The same plane (as the message rounds it) as a plane file with an empty mask: what a detector
    // process given --plane sees is then what the replay's node took from the log.
    Calibration as_file = calibration;
    if (const std::string error = planeFromMessage(plane_msg, as_file.plane); !error.empty())
      throw std::runtime_error("the fixture's plane: " + error);
    as_file.mask = CalibrationMask::none(SensorModel{}.width, SensorModel{}.height);
    writePlaneFile(output_dir + "/" + kFixturePlaneFile, as_file);
    for (int i = 0; i < kFixtureFrames; ++i) {
      const std::int64_t utime = start + (i + 1) * 33333;
      const DepthImage frame = renderer.render(scene, fixturePose(i), 1000 + i, utime, i);
      const depth_image_t msg = depthToMessage(frame, depth_image_t::COMPRESSION_ZSTD);
      writeEvent(log, utime, channels::kDepth, msg);
      if (i == kFixtureFrames / 3) {
        // A truncated message (undecodable) and a well-formed one whose pixel data is too short.
        std::vector<std::uint8_t> bytes = encodeMessage(msg);
        bytes.resize(bytes.size() / 2);
        writeRawEvent(log, utime + 1000, channels::kDepth, bytes);
        depth_image_t short_frame = depthToMessage(frame, depth_image_t::COMPRESSION_NONE);
        short_frame.data.resize(1000);
        short_frame.data_size = 1000;
        writeEvent(log, utime + 2000, channels::kDepth, short_frame);
      }
    }
  }
  // The detector process on the input log, given the plane file, as detector_system_test.sh runs it;
  // the controller process on what it published, each message 10 ms after it was captured.
  DetectorConfig detector_config = loadDetectorConfig(ConfigReader::fromString("{}"));
  detector_config.plane_file = output_dir + "/" + kFixturePlaneFile;
  std::vector<std::string> problems;
  std::int64_t messages = 0, commands = 0;
  {
    DetectorProcess detector(detector_config, [&](const std::string& problem) { problems.push_back(problem); });
    LogBus bus(input_path, {expected_path, {channels::kObstacleGrid, channels::kDepthValidity}, 0});
    runProcess("detector", detector, bus);
    messages = bus.recorded();
  }  // the bus closes its output log
  const std::string commands_path = output_dir + "/" + kFixtureExpectedCommandsLog;
  {
    ControllerProcess controller(loadControllerConfig(ConfigReader::fromString("{}")),
                                 auth::Signer(auth::Key{}, "controller", kFixtureStartUtime));
    LogBus bus(expected_path, {commands_path, {channels::kVelocityCommand}, kFixtureControllerLatencyUs});
    runProcess("controller", controller, bus);
    commands = bus.recorded();
  }
  std::printf("wrote %s (%ju bytes), %s (%jd messages, %zu problems reported) and %s (%jd commands)\n",
              input_path.c_str(), static_cast<std::uintmax_t>(std::filesystem::file_size(input_path)),
              expected_path.c_str(), static_cast<std::intmax_t>(messages), problems.size(),
              commands_path.c_str(), static_cast<std::intmax_t>(commands));
  for (const auto& p : problems) std::printf("  %s\n", p.c_str());
  return 0;
}
