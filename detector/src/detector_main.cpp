// poleguard_detector: DEPTH (+ GROUND_PLANE) in, OBSTACLE_GRID and DEPTH_VALIDITY out, one of each per frame.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <poll.h>

#include <cerrno>
#include <exception>
#include <filesystem>
#include <optional>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/detector/detector_node.hpp"
#include "poleguard/detector/plane_file.hpp"
#include "poleguard/ground_plane_t.hpp"

namespace {
using namespace poleguard;

class DetectorShell {
 public:
  DetectorShell(lcm::LCM& lcm, DetectorNode& node, std::optional<auth::Verifier> plane_verifier)
      : lcm_(lcm), node_(node), plane_verifier_(std::move(plane_verifier)) {}

  void onDepth(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    std::string problem;
    const auto out = node_.onDepth(rbuf->data, static_cast<int>(rbuf->data_size), wallClockMicros(), &problem);
    if (!out) return report(problem);
    lcm_.publish(channels::kObstacleGrid, &out->grid);
    lcm_.publish(channels::kDepthValidity, &out->validity);
  }

  // Only with --plane-from-bus: a plane moves the floor only when its MAC is right.
  void onGroundPlane(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    const int size = static_cast<int>(rbuf->data_size);
    ground_plane_t msg;
    if (decodeMessage(msg, rbuf->data, size)) {
      const auth::Check check = plane_verifier_->verify(msg, rbuf->data, size, wallClockMicros());
      lost_ += check.lost;
      if (!check.authentic()) {
        ++unauthenticated_;
        return report("GROUND_PLANE refused: it " + check.why);
      }
    }
    std::string problem;
    if (node_.onGroundPlane(rbuf->data, size, &problem))
      spdlog::info("ground plane updated from {} (signed by '{}')", channels::kGroundPlane, msg.auth.sender);
    else
      report(problem);
  }

  ProcessCounters counters() const {
    ProcessCounters out = node_.counters();
    out.lost = lost_;
    // Refused planes were never handed to the node: counted here.
    out.received += unauthenticated_;
    out.rejected += unauthenticated_;
    return out;
  }

 private:
  void report(const std::string& problem) { warnLimited(log_limit_, problem); }

  lcm::LCM& lcm_;
  DetectorNode& node_;
  std::optional<auth::Verifier> plane_verifier_;
  std::int64_t unauthenticated_ = 0, lost_ = 0;
  WarningLimiter log_limit_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poleguard detector: depth frames to obstacle grids and validity ratios"};
  std::string config_path, plane_path, lcm_url, key_file;
  bool plane_from_bus = false, plane_path_given = false;
  app.add_option("-c,--config", config_path, "detector YAML config (defaults apply to missing keys)")->check(CLI::ExistingFile);
  app.add_option("-p,--plane", plane_path, "plane file from poleguard_calibrate (overrides the config's plane_file; \"\": none)")
      ->each([&](const std::string&) { plane_path_given = true; });
  app.add_flag("--plane-from-bus", plane_from_bus,
               "also take GROUND_PLANE from the bus, signed with the bus key (without a plane file: wait for one)");
  app.add_option("--key-file", key_file, "bus key for --plane-from-bus (default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
  app.add_option("--lcm-url", lcm_url, "LCM URL (overrides the config and LCM_DEFAULT_URL)");
  CLI11_PARSE(app, argc, argv);

  try {
    DetectorConfig config = config_path.empty() ? loadDetectorConfig(ConfigReader::fromString("{}"))
                                                : loadDetectorConfigFile(config_path);
    if (plane_path_given) config.plane_file = plane_path;
    if (!lcm_url.empty()) config.lcm_url = lcm_url;
    if (plane_from_bus) config.plane_from_bus = true;
    if (!key_file.empty()) config.auth.key_file = key_file;

    std::optional<Calibration> calibration;
    if (!config.plane_file.empty()) {
      if (!std::filesystem::exists(config.plane_file))
        throw std::runtime_error("plane file " + config.plane_file + " does not exist: calibrate first (poleguard_calibrate -o " +
                                 config.plane_file + "), or take the plane from the bus (--plane-from-bus)");
      calibration = readPlaneFile(config.plane_file);
      if (const auto problems = planeProblems(calibration->plane, config.plane_limits); !problems.empty())
        throw std::runtime_error("plane file " + config.plane_file + " is implausible: " + problems.front() +
                                 " (plane_limits in the detector's config; or calibrate again)");
      spdlog::info("plane {}: camera height {:.3f} m, pitch {:.1f} deg, roll {:.1f} deg, {} masked pixels",
                   config.plane_file, calibration->plane.cameraHeight(), calibration->quality.pitch_deg,
                   calibration->quality.roll_deg, calibration->mask.maskedCount());
    } else if (config.plane_from_bus) {
      spdlog::warn("no plane file: waiting for a signed {}", channels::kGroundPlane);
    } else {
      throw std::runtime_error("no plane: give a plane file (--plane, or plane_file in the config) or --plane-from-bus");
    }
    std::optional<auth::Verifier> plane_verifier;
    if (config.plane_from_bus) plane_verifier.emplace(auth::readKeyFile(config.auth.resolvedKeyPath()), config.auth.window);
    spdlog::info("vector path: {}", toString(ObstacleDetector::bestVectorPath()));

    keepFreedMemoryForFrames();
    auto lcm = openLcm(config.lcm_url);
    // DEPTH on a bus of its own (depth_lcm_url), when set: its 614 KB frames then reach only the
    // processes that want them, not every LCM process on the host.
    std::unique_ptr<lcm::LCM> depth_lcm;
    if (!config.depth_lcm_url.empty()) depth_lcm = openLcm(config.depth_lcm_url);
    DetectorNode node(config, std::move(calibration));
    DetectorShell shell(*lcm, node, std::move(plane_verifier));
    (depth_lcm ? *depth_lcm : *lcm).subscribe(channels::kDepth, &DetectorShell::onDepth, &shell);
    if (config.plane_from_bus) lcm->subscribe(channels::kGroundPlane, &DetectorShell::onGroundPlane, &shell);
    StatusReporter status(*lcm, "detector", static_cast<std::int64_t>(config.status_period_s * 1e6));

    installStopSignalHandlers();
    while (!stopRequested()) {
      if (depth_lcm) {
        pollfd fds[2] = {{lcm->getFileno(), POLLIN, 0}, {depth_lcm->getFileno(), POLLIN, 0}};
        if (poll(fds, 2, 100) < 0 && errno != EINTR) throw std::runtime_error("poll failed");
        if (fds[0].revents & POLLIN) lcm->handleTimeout(0);
        if (fds[1].revents & POLLIN) depth_lcm->handleTimeout(0);
      } else if (lcm->handleTimeout(100) < 0 && !stopRequested()) {
        // A stop signal interrupts the wait and makes it return -1: that is no error.
        throw std::runtime_error("LCM receive failed");
      }
      status.update(wallClockMicros(), node.state(), shell.counters());
    }
    status.update(wallClockMicros(), "stopped", shell.counters(), true);
    const ProcessCounters c = shell.counters();
    spdlog::info("stopped: received {}, published {}, dropped {} ({} from a frozen sensor), rejected {}", c.received,
                 c.published, c.dropped, node.counters().frozen, c.rejected);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
