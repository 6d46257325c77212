// Writes the fuzzers' starting inputs: for messages_fuzz a valid message of every kind (signed with
// the fuzz key where it is checked), for p2os_fuzz both ends' bytes of a whole P2OS session. The
// committed corpus (fuzz/corpus/) began as these and grows with `scripts/run_fuzzers.sh --grow`:
//   poleguard_make_fuzz_seeds --output-dir DIR   (writes DIR/messages_fuzz/seed_* and DIR/p2os_fuzz/seed_*)
#include <CLI/CLI.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <optional>

#include "../fuzz/fuzz_inputs.hpp"
#include "poleguard/common/cli_app.hpp"
#include "poleguard/base_driver/base_link.hpp"
#include "poleguard/base_driver/emulated_pioneer.hpp"
#include "poleguard/base_state_t.hpp"
#include "poleguard/common/sonar_message.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/message_bytes.hpp"
#include "poleguard/detector/detector_messages.hpp"
#include "poleguard/process_status_t.hpp"
#include "poleguard/sim_truth_t.hpp"
#include "poleguard/simulator/fixture_scene.hpp"
#include "poleguard/goal_status_t.hpp"
#include "poleguard/goal_t.hpp"
#include "poleguard/velocity_command_t.hpp"
#include "poleguard/velocity_request_t.hpp"

namespace {
using namespace poleguard;
namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;
using Kind = fuzz::MessageKind;

int written = 0;

void write(const fs::path& dir, const std::string& name, const Bytes& bytes) {
  fs::create_directories(dir);
  std::ofstream(dir / ("seed_" + name), std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                                                static_cast<std::streamsize>(bytes.size()));
  ++written;
}

Bytes withKind(Kind kind, const Bytes& payload) {
  Bytes out{static_cast<std::uint8_t>(kind)};
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

void appendPiece(Bytes& out, const Bytes& piece, std::optional<std::uint8_t> kind = std::nullopt) {
  if (kind) out.push_back(*kind);
  out.push_back(static_cast<std::uint8_t>(piece.size() >> 8));
  out.push_back(static_cast<std::uint8_t>(piece.size() & 0xFF));
  out.insert(out.end(), piece.begin(), piece.end());
}

DepthImage smallFrame(std::int64_t utime) {
  DepthImage f;
  f.utime = utime;
  f.seq = 1;
  f.width = fuzz::kFrameWidth;
  f.height = fuzz::kFrameHeight;
  f.intrinsics = {8.0, 8.0, 7.5, 5.5};
  f.encoding = {DepthFormat::kRaw11Bit, -0.0030711016f, 3.3309495161f};
  f.pixels.resize(static_cast<std::size_t>(f.width) * f.height);
  for (std::size_t i = 0; i < f.pixels.size(); ++i)
    f.pixels[i] = static_cast<std::uint16_t>(i % 17 == 0 ? DepthEncoding::kRawNoReading : 600 + (i * 37) % 400);
  return f;
}


void messageSeeds(const fs::path& dir) {
  const std::int64_t now = fuzz::kNowUs;
  const DepthImage frame = smallFrame(now - 30'000);
  write(dir, "depth_raw", withKind(Kind::kDepth, encodeMessage(depthToMessage(frame))));
  write(dir, "depth_zstd", withKind(Kind::kDepth, encodeMessage(depthToMessage(frame, depth_image_t::COMPRESSION_ZSTD))));
  write(dir, "small_frame", withKind(Kind::kSmallFrame, encodeMessage(depthToMessage(frame))));
  write(dir, "grid", withKind(Kind::kGrid, encodeMessage(fuzz::gridMessage(now - 20'000, 1))));
  write(dir, "validity", withKind(Kind::kValidity, encodeMessage(fuzz::validityMessage(now - 20'000, 1, 0.1f))));
  Bytes controller{static_cast<std::uint8_t>(Kind::kControllerSequence)};
  for (int i = 0; i < 4; ++i) {
    const std::int64_t utime = now - 20'000 + i * 33'333;
    base_state_t base{};  // the base at rest, its right side's sonar hearing something 0.4 m off
    base.utime = utime - 1'000;
    base.link_state = base_state_t::LINK_CONNECTED;
    base.sonar = sonarMessages({{7, p3atSonarRing()[7], 0.4}});
    base.sonar_count = 1;
    base.sonar_half_angle_rad = 0.22f;
    base.sonar_min_range_m = 0.15f;
    base.sonar_max_range_m = 5.0f;
    appendPiece(controller, encodeMessage(base), 2);
    appendPiece(controller, encodeMessage(fuzz::gridMessage(utime, i + 1)), 0);
    appendPiece(controller, encodeMessage(fuzz::validityMessage(utime, i + 1, i == 3 ? 0.6f : 0.1f)), 1);
  }
  write(dir, "controller_sequence", controller);

  auth::Signer controller_signer(fuzz::fuzzKey(), "controller", 1);
  velocity_command_t command{};
  command.utime = now - 5'000;
  command.seq = 7;
  command.linear_mps = 0.2f;
  command.angular_radps = 0.3f;
  command.reason = velocity_command_t::REASON_AVOID;
  command.reason_text = "avoid";
  controller_signer.sign(command, now);
  const Bytes signed_command = encodeMessage(command);
  write(dir, "command", withKind(Kind::kCommand, signed_command));
  Bytes sequence{static_cast<std::uint8_t>(Kind::kCommandSequence)};
  appendPiece(sequence, signed_command);
  for (int i = 1; i <= 3; ++i) {
    command.utime += 33'333;
    controller_signer.sign(command, now + i * 10'000);
    appendPiece(sequence, encodeMessage(command));
  }
  appendPiece(sequence, signed_command);  // a replay
  velocity_command_t unsigned_command = command;
  unsigned_command.auth = auth_tag_t{};
  appendPiece(sequence, encodeMessage(unsigned_command));
  write(dir, "command_sequence", sequence);

  Calibration calibration;
  calibration.plane = floorInCameraFrame(fixturePose(0));
  ground_plane_t plane = planeToMessage(calibration);
  auth::Signer plane_signer(fuzz::fuzzKey(), "calibrate", 2);
  plane_signer.sign(plane, now);
  write(dir, "plane", withKind(Kind::kPlane, encodeMessage(plane)));

  base_state_t state{};
  state.utime = now;
  state.x_m = 1.5;
  state.link_state = base_state_t::LINK_CONNECTED;
  write(dir, "base_state", withKind(Kind::kBaseState, encodeMessage(state)));
  // With two sonar readings, so that mutations reach their checks.
  state.sonar = sonarMessages({{7, p3atSonarRing()[7], 0.4}, {10, p3atSonarRing()[10], 5.0}});
  state.sonar_count = 2;
  state.sonar_half_angle_rad = 0.22f;
  state.sonar_min_range_m = 0.15f;
  state.sonar_max_range_m = 5.0f;
  write(dir, "base_state_sonar", withKind(Kind::kBaseState, encodeMessage(state)));
  sim_truth_t truth{};
  truth.utime = now;
  truth.clearance_m = 0.4f;
  write(dir, "sim_truth", withKind(Kind::kSimTruth, encodeMessage(truth)));
  process_status_t status{};
  status.utime = now;
  status.name = "detector";
  status.state = "running";
  write(dir, "process_status", withKind(Kind::kProcessStatus, encodeMessage(status)));
  velocity_request_t request{};  // teleop's, forward, held 0.15 s (the controller takes it past its MAC check)
  request.utime = now - 20'000;
  request.seq = 1;
  request.source = "teleop";
  request.priority = 10;
  request.linear_mps = 0.2f;
  request.angular_radps = 0.1f;
  request.hold_s = 0.15f;
  auth::Signer(fuzz::fuzzKey(), "teleop", 1).sign(request, now - 20'000);
  write(dir, "request", withKind(Kind::kRequest, encodeMessage(request)));
  goal_t goal{};  // 2 m ahead, 0.5 m left, turned left there
  goal.utime = now - 20'000;
  goal.seq = 1;
  goal.source = "planner";
  goal.x_m = 2.0;
  goal.y_m = 0.5;
  goal.has_heading = 1;
  goal.heading_rad = 1.57f;
  goal.tolerance_m = 0.25f;
  auth::Signer(fuzz::fuzzKey(), "planner", 1).sign(goal, now - 20'000);
  write(dir, "goal", withKind(Kind::kGoal, encodeMessage(goal)));
  goal_status_t goal_status{};
  goal_status.goal_seq = 1;
  goal_status.source = "planner";
  goal_status.state = goal_status_t::STATE_BLOCKED;
  goal_status.reason = "no way found shorter than 4.50 m for 15 s";
  write(dir, "goal_status", withKind(Kind::kGoalStatus, encodeMessage(goal_status)));
}

// Both ends of a session between BaseLink and the emulated Pioneer: handshake, CONFIG, SIPs, motion.
void p2osSeeds(const fs::path& dir) {
  using namespace p2os;
  BaseLink link(BaseLinkParams{});
  EmulatedPioneer robot;
  Bytes to_robot, to_link;
  std::int64_t now = 0;
  std::function<void(const Bytes&)> send_to_link;
  auto send_to_robot = [&](const Bytes& b) {
    to_robot.insert(to_robot.end(), b.begin(), b.end());
    const Bytes reply = robot.receive(b, now);
    if (!reply.empty()) send_to_link(reply);
  };
  send_to_link = [&](const Bytes& b) {
    to_link.insert(to_link.end(), b.begin(), b.end());
    const Bytes answer = link.receive(b, now);
    if (!answer.empty()) send_to_robot(answer);
  };
  send_to_robot(link.connected(now));
  for (int step = 0; step < 60; ++step) {
    now += 10'000;
    const Bytes sip = robot.advance(now);
    if (!sip.empty()) send_to_link(sip);
    if (step % 5 == 0) {
      link.setCommand(0.3, step < 30 ? 0.4 : -0.4, now);
      send_to_robot(link.tick(now));
    }
  }
  send_to_robot(command(Command::kVel2) /* no argument */);
  send_to_robot(vel2(5, -5));
  send_to_robot(link.shutdown());
  for (const std::uint8_t chunk : {0, 7, 63}) {  // the harness's first byte cuts the stream into reads
    Bytes a{chunk};
    a.insert(a.end(), to_link.begin(), to_link.end());
    write(dir, "robot_to_client_" + std::to_string(chunk), a);
    Bytes b{chunk};
    b.insert(b.end(), to_robot.begin(), to_robot.end());
    write(dir, "client_to_robot_" + std::to_string(chunk), b);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Write the fuzzers' seed inputs"};
  poleguard::standardFlags(app);
  std::string output_dir;
  app.add_option("--output-dir", output_dir, "where to write messages_fuzz/ and p2os_fuzz/")->required();
  CLI11_PARSE(app, argc, argv);
  messageSeeds(fs::path(output_dir) / "messages_fuzz");
  p2osSeeds(fs::path(output_dir) / "p2os_fuzz");
  std::printf("wrote %d seeds under %s\n", written, output_dir.c_str());
  return 0;
}
