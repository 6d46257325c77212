// poleguard_detector: DEPTH (+ GROUND_PLANE) in, OBSTACLE_GRID and DEPTH_VALIDITY out, one of each per frame.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <exception>
#include <filesystem>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/detector/detector_node.hpp"
#include "poleguard/detector/plane_file.hpp"

namespace {
using namespace poleguard;

class DetectorShell {
 public:
  DetectorShell(lcm::LCM& lcm, DetectorNode& node) : lcm_(lcm), node_(node) {}

  void onDepth(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    std::string problem;
    const auto out = node_.onDepth(rbuf->data, static_cast<int>(rbuf->data_size), &problem);
    if (!out) return report(problem);
    lcm_.publish(channels::kObstacleGrid, &out->grid);
    lcm_.publish(channels::kDepthValidity, &out->validity);
  }

  void onGroundPlane(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    std::string problem;
    if (node_.onGroundPlane(rbuf->data, static_cast<int>(rbuf->data_size), &problem))
      spdlog::info("ground plane updated from {}", channels::kGroundPlane);
    else
      report(problem);
  }

 private:
  void report(const std::string& problem) { warnLimited(log_limit_, problem); }

  lcm::LCM& lcm_;
  DetectorNode& node_;
  LogRateLimiter log_limit_;
};

ProcessCounters toProcessCounters(const DetectorCounters& c) { return {c.received, c.published, c.dropped, c.rejected}; }

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poleguard detector: depth frames to obstacle grids and validity ratios"};
  std::string config_path, plane_path, lcm_url;
  app.add_option("-c,--config", config_path, "detector YAML config (defaults apply to missing keys)")->check(CLI::ExistingFile);
  app.add_option("-p,--plane", plane_path, "plane file from poleguard_calibrate (overrides the config's plane_file)");
  app.add_option("--lcm-url", lcm_url, "LCM URL (overrides the config and LCM_DEFAULT_URL)");
  CLI11_PARSE(app, argc, argv);

  try {
    DetectorConfig config = config_path.empty() ? loadDetectorConfig(ConfigReader::fromString("{}"))
                                                : loadDetectorConfigFile(config_path);
    if (!plane_path.empty()) config.plane_file = plane_path;
    if (!lcm_url.empty()) config.lcm_url = lcm_url;

    std::optional<Calibration> calibration;
    if (!config.plane_file.empty()) {
      if (!std::filesystem::exists(config.plane_file))
        throw std::runtime_error("plane file " + config.plane_file + " does not exist: calibrate first (poleguard_calibrate -o " +
                                 config.plane_file + "), or set plane_file: \"\" to wait for GROUND_PLANE");
      calibration = readPlaneFile(config.plane_file);
      spdlog::info("plane {}: camera height {:.3f} m, pitch {:.1f} deg, roll {:.1f} deg, {} masked pixels",
                   config.plane_file, calibration->plane.cameraHeight(), calibration->quality.pitch_deg,
                   calibration->quality.roll_deg, calibration->mask.maskedCount());
    } else {
      spdlog::warn("no plane file: waiting for {}", channels::kGroundPlane);
    }
    spdlog::info("vector path: {}", toString(ObstacleDetector::bestVectorPath()));

    auto lcm = openLcm(config.lcm_url);
    DetectorNode node(config, std::move(calibration));
    DetectorShell shell(*lcm, node);
    lcm->subscribe(channels::kDepth, &DetectorShell::onDepth, &shell);
    lcm->subscribe(channels::kGroundPlane, &DetectorShell::onGroundPlane, &shell);
    StatusReporter status(*lcm, "detector", static_cast<std::int64_t>(config.status_period_s * 1e6));

    installStopSignalHandlers();
    while (!stopRequested()) {
      // A stop signal interrupts the wait and makes it return -1: that is no error.
      if (lcm->handleTimeout(100) < 0 && !stopRequested()) throw std::runtime_error("LCM receive failed");
      status.update(wallClockMicros(), node.state(), toProcessCounters(node.counters()));
    }
    status.update(wallClockMicros(), "stopped", toProcessCounters(node.counters()), true);
    const auto& c = node.counters();
    spdlog::info("stopped: received {}, published {}, dropped {}, rejected {}", c.received, c.published, c.dropped,
                 c.rejected);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
