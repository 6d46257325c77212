// libFuzzer target: arbitrary bytes as every message type the processes decode, through the same
// decoding, translation and node code as the live handlers, on fresh state for every input (a saved
// crash reproduces alone). The first byte (fuzz::MessageKind, modulo 11) chooses what the rest is:
//   0 DEPTH            decode, depthFromMessage
//   1 OBSTACLE_GRID    a fresh ControllerNode's onGrid (gridFromMessage), then poll
//   2 DEPTH_VALIDITY   a fresh ControllerNode's onValidity, then poll
//   3 VELOCITY_COMMAND a fresh CommandIntake (decode, MAC, freshness)
//   4 GROUND_PLANE     decode, MAC check, a fresh DetectorNode's onGroundPlane (planeFromMessage, plausibility)
//   5 BASE_STATE       a fresh ControllerNode's onBaseState (odometry and sonar checks), then poll
//   6 SIM_TRUTH, 7 PROCESS_STATUS: decode
//   8 DEPTH of a small frame through a fresh, calibrated DetectorNode (the core's passes)
//   9 a sequence for the controller: [1 byte kind (modulo 3: grid, validity, base state), 2 bytes
//     length, payload]... (sonar readings are heard into the map at the next command)
//  10 a sequence for the command intake: [2 bytes length, payload]..., each 10 ms after the last
// Seeds: fuzz/corpus/messages_fuzz (poleguard_make_fuzz_seeds), signed with fuzzKey().
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_inputs.hpp"
#include "poleguard/base_driver/command_intake.hpp"
#include "poleguard/base_state_t.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/controller/controller_node.hpp"
#include "poleguard/detector/detector_messages.hpp"
#include "poleguard/detector/detector_node.hpp"
#include "poleguard/goal_status_t.hpp"
#include "poleguard/process_status_t.hpp"
#include "poleguard/sim_truth_t.hpp"

namespace {
using namespace poleguard;

const ControllerConfig& controllerConfig() {
  static const ControllerConfig config = loadControllerConfig(ConfigReader::fromString("{}"));
  return config;
}
const DetectorConfig& detectorConfig() {
  static const DetectorConfig config = loadDetectorConfig(ConfigReader::fromString("{}"));
  return config;
}

template <typename Message>
void decodeOnly(const std::uint8_t* data, int size) {
  Message msg;
  decodeMessage(msg, data, size);
}

// Splits `data` into length-prefixed pieces (big-endian 16-bit lengths, `kind_bytes` before each).
template <typename Each>
void forEachPiece(const std::uint8_t* data, std::size_t size, std::size_t kind_bytes, Each&& each) {
  std::size_t at = 0;
  while (at + kind_bytes + 2 <= size) {
    const std::uint8_t kind = kind_bytes ? data[at] : 0;
    const std::size_t length = (std::size_t(data[at + kind_bytes]) << 8) | data[at + kind_bytes + 1];
    at += kind_bytes + 2;
    const std::size_t n = std::min(length, size - at);
    each(kind, data + at, static_cast<int>(n));
    at += n;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t kind = data[0];
  const std::uint8_t* payload = data + 1;
  const int n = static_cast<int>(size - 1);
  const std::int64_t now = fuzz::kNowUs;
  std::string problem;
  using Kind = fuzz::MessageKind;
  switch (static_cast<Kind>(kind % fuzz::kMessageKinds)) {
    case Kind::kDepth: {
      depth_image_t depth;
      DepthImage frame;
      if (decodeMessage(depth, payload, n)) depthFromMessage(depth, frame);
      break;
    }
    case Kind::kGrid: {
      ControllerNode node(controllerConfig());
      node.onGrid(payload, n, now, &problem);
      node.poll(now);
      break;
    }
    case Kind::kValidity: {
      ControllerNode node(controllerConfig());
      node.onValidity(payload, n, now, &problem);
      node.poll(now);
      break;
    }
    case Kind::kCommand: {
      CommandIntake intake(fuzz::fuzzKey(), CommandIntakeParams{});
      intake.onMessage(payload, n, now);
      break;
    }
    case Kind::kPlane: {
      ground_plane_t plane;
      if (decodeMessage(plane, payload, n)) {
        auth::Verifier verifier(fuzz::fuzzKey(), auth::Window{});
        verifier.verify(plane, payload, n, now);
      }
      DetectorNode node(detectorConfig(), std::nullopt);
      node.onGroundPlane(payload, n, &problem);
      break;
    }
    case Kind::kBaseState: {
      ControllerNode node(controllerConfig());
      node.onBaseState(payload, n, now, &problem);
      node.poll(now);
      break;
    }
    case Kind::kSimTruth: decodeOnly<sim_truth_t>(payload, n); break;
    case Kind::kProcessStatus: decodeOnly<process_status_t>(payload, n); break;
    case Kind::kSmallFrame: {
      // A small frame through a calibrated detector node (the core's passes on fuzzed pixels).
      Calibration calibration;
      calibration.plane = GroundPlane{{0.0, -1.0, 0.0}, 1.0};
      calibration.mask = CalibrationMask::none(fuzz::kFrameWidth, fuzz::kFrameHeight);
      DetectorNode node(detectorConfig(), calibration);
      node.onDepth(payload, n, now, &problem);
      break;
    }
    case Kind::kControllerSequence: {
      ControllerNode node(controllerConfig());
      std::int64_t t = now;
      forEachPiece(payload, size - 1, 1, [&](std::uint8_t piece_kind, const std::uint8_t* p, int len) {
        t += 16'667;
        if (piece_kind % 3 == 0) node.onGrid(p, len, t, &problem);
        else if (piece_kind % 3 == 1) node.onValidity(p, len, t, &problem);
        else node.onBaseState(p, len, t, &problem);
        node.poll(t);
      });
      break;
    }
    case Kind::kRequest:
    case Kind::kGoal: {
      // Into a controller in guard (goal) mode, then one frame of floor, so that what it took drives
      // the command.
      ControllerConfig config = controllerConfig();
      config.law.mode = static_cast<Kind>(kind % fuzz::kMessageKinds) == Kind::kRequest ? ControlMode::kGuard : ControlMode::kGoal;
      ControllerNode node(config);
      if (config.law.mode == ControlMode::kGuard) node.onRequest(payload, n, now, &problem);
      else node.onGoal(payload, n, now, &problem);
      const std::vector<std::uint8_t> grid = encodeMessage(fuzz::gridMessage(now - 20'000, 1));
      const std::vector<std::uint8_t> validity = encodeMessage(fuzz::validityMessage(now - 20'000, 1, 0.1f));
      node.onGrid(grid.data(), static_cast<int>(grid.size()), now, &problem);
      node.onValidity(validity.data(), static_cast<int>(validity.size()), now, &problem);
      node.poll(now);
      node.goalStatusDue();
      break;
    }
    case Kind::kGoalStatus: decodeOnly<goal_status_t>(payload, n); break;
    case Kind::kCommandSequence: {
      CommandIntake intake(fuzz::fuzzKey(), CommandIntakeParams{});
      std::int64_t t = now;
      forEachPiece(payload, size - 1, 0, [&](std::uint8_t, const std::uint8_t* p, int len) {
        intake.onMessage(p, len, t);
        t += 10'000;
      });
      break;
    }
  }
  return 0;
}
