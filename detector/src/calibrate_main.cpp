// poleguard_calibrate: fits the floor from DEPTH frames (live, or from files) and writes the plane
// file the detector loads. It refuses an implausible fit and says why.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <optional>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/depth_file.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/detector/detector_config.hpp"
#include "poleguard/detector/detector_messages.hpp"
#include "poleguard/detector/plane_file.hpp"

namespace {
using namespace poleguard;

constexpr int kExitRefused = 3;

std::vector<DepthImage> captureFrames(lcm::LCM& lcm, int wanted, double timeout_s, std::int64_t* rejected) {
  std::vector<DepthImage> frames;
  struct Collector {
    std::vector<DepthImage>* frames;
    std::int64_t* rejected;
    void onDepth(const lcm::ReceiveBuffer* rbuf, const std::string&) {
      depth_image_t msg;
      DepthImage frame;
      if (!decodeMessage(msg, rbuf->data, static_cast<int>(rbuf->data_size))) {
        ++*rejected;
        return;
      }
      if (std::string error = depthFromMessage(msg, frame); !error.empty()) {
        ++*rejected;
        spdlog::warn("frame rejected: {}", error);
        return;
      }
      frames->push_back(std::move(frame));
    }
  } collector{&frames, rejected};
  lcm::Subscription* sub = lcm.subscribe(channels::kDepth, &Collector::onDepth, &collector);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  installStopSignalHandlers();
  while (static_cast<int>(frames.size()) < wanted && std::chrono::steady_clock::now() < deadline && !stopRequested())
    lcm.handleTimeout(50);
  lcm.unsubscribe(sub);
  return frames;
}

DepthFileSpec parseFileFormat(const std::string& name, double units_per_metre) {
  DepthFileSpec spec;
  if (name == "mm") spec.format = DepthFileFormat::kMillimetres;
  else if (name == "units") {
    spec.format = DepthFileFormat::kUnitsPerMetre;
    spec.units_per_metre = units_per_metre;
  } else if (name == "sun") spec.format = DepthFileFormat::kSunRotatedMillimetres;
  else if (name == "fakenect") spec.format = DepthFileFormat::kFakenectRaw11Bit;
  else throw std::invalid_argument("unknown --file-format '" + name + "' (mm, units, sun, fakenect)");
  return spec;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poleguard calibration: fit the floor plane and write the plane file"};
  std::string config_path, output, lcm_url, file_format = "mm";
  std::vector<std::string> files;
  std::vector<double> intrinsics{594.2, 591.0, 339.3, 242.7};
  double units_per_metre = 1000.0;
  bool publish = false;
  int frames_wanted = 0;
  app.add_option("-o,--output", output, "plane file to write (YAML; the mask goes beside it)")->required();
  app.add_option("-c,--config", config_path, "calibration YAML config")->check(CLI::ExistingFile);
  app.add_option("--lcm-url", lcm_url, "LCM URL for live capture");
  app.add_option("-n,--frames", frames_wanted, "frames to capture (overrides the config)");
  app.add_option("--from-file", files, "depth files instead of live capture (repeatable)")->check(CLI::ExistingFile);
  app.add_option("--file-format", file_format, "format of --from-file: mm, units, sun, fakenect");
  app.add_option("--units-per-metre", units_per_metre, "for --file-format units");
  app.add_option("--intrinsics", intrinsics, "fx fy cx cy for --from-file")->expected(4);
  app.add_flag("--publish", publish, "also publish the plane on GROUND_PLANE, signed with the bus key (for a detector run with --plane-from-bus)");
  std::string key_file;
  app.add_option("--key-file", key_file, "bus key for --publish (default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
  CLI11_PARSE(app, argc, argv);

  try {
    CalibrateConfig config = config_path.empty() ? loadCalibrateConfig(ConfigReader::fromString("{}"))
                                                 : loadCalibrateConfigFile(config_path);
    if (frames_wanted > 0) config.frames = frames_wanted;
    if (!lcm_url.empty()) config.lcm_url = lcm_url;
    if (!key_file.empty()) config.auth.key_file = key_file;
    std::optional<auth::Signer> signer;  // read before any capture: a missing key fails at once
    if (publish) signer.emplace(auth::readKeyFile(config.auth.resolvedKeyPath()), "calibrate", wallClockMicros());

    std::vector<DepthImage> frames;
    std::unique_ptr<lcm::LCM> lcm;
    if (!files.empty()) {
      const DepthFileSpec spec = parseFileFormat(file_format, units_per_metre);
      for (const auto& f : files)
        frames.push_back(readDepthFile(f, spec, {intrinsics[0], intrinsics[1], intrinsics[2], intrinsics[3]}));
    } else {
      lcm = openLcm(config.lcm_url);
      std::int64_t rejected = 0;
      spdlog::info("capturing {} frames from {} (timeout {} s)", config.frames, channels::kDepth, config.timeout_s);
      frames = captureFrames(*lcm, config.frames, config.timeout_s, &rejected);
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
    writePlaneFile(output, result.calibration);
    spdlog::info("wrote {}", output);
    if (publish) {
      if (!lcm) lcm = openLcm(config.lcm_url);
      ground_plane_t msg = planeToMessage(result.calibration);
      signer->sign(msg, wallClockMicros());
      lcm->publish(channels::kGroundPlane, &msg);
      spdlog::info("published the plane on {}, signed", channels::kGroundPlane);
    }
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
