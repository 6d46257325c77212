#include "calibrate_run.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <stdexcept>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/depth_file.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/common/real_frames.hpp"
#include "poleguard/detector/detector_messages.hpp"
#include "poleguard/detector/plane_file.hpp"

namespace poleguard {
namespace {

// On a bus of its own, gone when the capture ends: nothing is delivered to the handler after.
std::vector<DepthImage> captureFrames(const std::string& lcm_url, int wanted, double timeout_s, std::int64_t* rejected) {
  LcmBus bus(lcm_url);
  std::vector<DepthImage> frames;
  bus.subscribe(channels::kDepth, [&](const void* data, int size) {
    depth_image_t msg;
    DepthImage frame;
    if (!decodeMessage(msg, data, size)) {
      ++*rejected;
      return;
    }
    if (std::string error = depthFromMessage(msg, frame); !error.empty()) {
      ++*rejected;
      spdlog::warn("frame rejected: {}", error);
      return;
    }
    frames.push_back(std::move(frame));
  });
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  installStopSignalHandlers();
  while (static_cast<int>(frames.size()) < wanted && std::chrono::steady_clock::now() < deadline && !stopRequested())
    bus.deliver(50);
  return frames;
}

DepthFileSpec parseFileFormat(const std::string& name, double units_per_metre) {
  DepthFileSpec spec;
  if (name == "mm") spec.format = DepthFileFormat::kMillimetres;
  else if (name == "units") {
    if (!(units_per_metre > 0.0))
      throw std::invalid_argument("--file-format units needs --units-per-metre (e.g. 5000 for TUM's PNGs)");
    spec.format = DepthFileFormat::kUnitsPerMetre;
    spec.units_per_metre = units_per_metre;
  } else if (name == "sun") spec.format = DepthFileFormat::kSunRotatedMillimetres;
  else if (name == "fakenect") spec.format = DepthFileFormat::kFakenectRaw11Bit;
  else throw std::invalid_argument("unknown --file-format '" + name + "' (mm, units, sun, fakenect)");
  return spec;
}

// The frame of shared/data/real's table that `path` is, if any.
const RealFrame* knownRealFrame(const std::string& path) {
  std::error_code error;
  const auto file = std::filesystem::weakly_canonical(path, error);
  for (const auto& frame : realFrames()) {
    const auto known = std::filesystem::weakly_canonical(realDataDirectory() + "/" + frame.relative_path, error);
    if (!error && known == file) return &frame;
  }
  return nullptr;
}

DepthImage readCalibrationFile(const std::string& path, const CalibrationRequest& request) {
  const RealFrame* known = knownRealFrame(path);
  if (known && request.intrinsics.empty() && request.file_format.empty()) {
    spdlog::info("{}: the real frame {} (shared/data/real): its format and intrinsics {} {} {} {} from the frame table",
                 path, known->name, known->intrinsics.fx, known->intrinsics.fy, known->intrinsics.cx, known->intrinsics.cy);
    return loadRealFrame(*known);
  }
  if (request.intrinsics.size() != 4)
    throw std::invalid_argument(path + ": give the camera's --intrinsics fx fy cx cy (the Kinect v1's: 594.2 591.0 339.3 "
                                "242.7); a wrong focal length gives a wrong camera height");
  const DepthFileSpec spec = parseFileFormat(request.file_format.empty() ? "mm" : request.file_format, request.units_per_metre);
  const auto& k = request.intrinsics;
  return readDepthFile(path, spec, {k[0], k[1], k[2], k[3]});
}

}  // namespace

int calibrateAndWrite(const CalibrateConfig& config, const CalibrationRequest& request) {
  std::optional<auth::Signer> signer;  // read before any capture: a missing key fails at once
  if (request.publish) signer.emplace(auth::readKeyFile(config.auth.resolvedKeyPath()), "calibrate", wallClockMicros());
  std::vector<DepthImage> frames;
  if (!request.files.empty()) {
    for (const auto& f : request.files) frames.push_back(readCalibrationFile(f, request));
  } else {
    std::int64_t rejected = 0;
    spdlog::info("capturing {} frames from {} (timeout {} s)", config.frames, channels::kDepth, config.timeout_s);
    frames = captureFrames(config.lcm_url, config.frames, config.timeout_s, &rejected);
    if (frames.empty()) {
      spdlog::error("no usable DEPTH frame within {} s ({} rejected): is the sensor driver running?",
                    config.timeout_s, rejected);
      return kExitRefused;
    }
  }

  const CalibrationResult result = calibrate(frames, config.calibration);
  const auto& q = result.fit.quality;
  spdlog::info("{} frames, {} candidate points: camera height {:.3f} m, pitch {:.2f} deg, roll {:.2f} deg, "
               "RMS {:.4f} m, inliers {:.1f} % ({}), {} masked pixels",
               frames.size(), q.num_candidates, q.camera_height_m, q.pitch_deg, q.roll_deg, q.rms_residual_m,
               100.0 * q.inlier_ratio, q.num_inliers, result.calibration.mask.maskedCount());
  if (!result.fit.acceptable()) {
    for (const auto& p : result.fit.problems) spdlog::error("refused: {}", p);
    spdlog::error("no plane file written");
    return kExitRefused;
  }
  writePlaneFile(request.output, result.calibration);
  spdlog::info("wrote {}", request.output);
  if (signer) {
    ground_plane_t msg = planeToMessage(result.calibration);
    signer->sign(msg, wallClockMicros());
    LcmBus(config.lcm_url).publish(channels::kGroundPlane, msg);
    spdlog::info("published the plane on {}, signed", channels::kGroundPlane);
  }
  return 0;
}

}  // namespace poleguard
