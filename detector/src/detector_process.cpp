#include "poleguard/detector/detector_process.hpp"

#include <spdlog/spdlog.h>

#include <filesystem>
#include <memory>
#include <stdexcept>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/detector/plane_file.hpp"
#include "poleguard/ground_plane_t.hpp"

namespace poleguard {
namespace {

std::optional<Calibration> calibrationOf(const DetectorConfig& config) {
  if (config.plane_file.empty()) {
    if (!config.plane_from_bus)
      throw std::runtime_error("no plane: give a plane file (--plane, or plane_file in the config) or --plane-from-bus");
    spdlog::warn("no plane file: waiting for a signed {}", channels::kGroundPlane);
    return std::nullopt;
  }
  if (!std::filesystem::exists(config.plane_file))
    throw std::runtime_error("plane file " + config.plane_file + " does not exist: calibrate first (poleguard_calibrate -o " +
                             config.plane_file + "), or take the plane from the bus (--plane-from-bus)");
  Calibration calibration = readPlaneFile(config.plane_file);
  if (const auto problems = planeProblems(calibration.plane, config.plane_limits); !problems.empty())
    throw std::runtime_error("plane file " + config.plane_file + " is implausible: " + problems.front() +
                             " (plane_limits in the detector's config; or calibrate again)");
  spdlog::info("plane {}: camera height {:.3f} m, pitch {:.1f} deg, roll {:.1f} deg, {} masked pixels",
               config.plane_file, calibration.plane.cameraHeight(), calibration.quality.pitch_deg,
               calibration.quality.roll_deg, calibration.mask.maskedCount());
  return calibration;
}

std::optional<auth::Verifier> planeVerifierOf(const DetectorConfig& config) {
  if (!config.plane_from_bus) return std::nullopt;
  return auth::Verifier(auth::readKeyFile(config.auth.resolvedKeyPath()), config.auth.window);
}

}  // namespace

DetectorProcess::DetectorProcess(const DetectorConfig& config, ProblemReport report)
    : node_(config, calibrationOf(config)), plane_verifier_(planeVerifierOf(config)), report_(std::move(report)) {
  if (!report_) {
    auto limiter = std::make_shared<WarningLimiter>();
    report_ = [limiter](const std::string& problem) { warnLimited(*limiter, problem); };
  }
}

void DetectorProcess::attach(Bus& bus) {
  bus_ = &bus;
  bus.subscribe(channels::kDepth, [this](const void* data, int size) { onDepth(data, size); });
  // Only with plane_from_bus: a plane moves the floor only when its MAC is right.
  if (plane_verifier_)
    bus.subscribe(channels::kGroundPlane, [this](const void* data, int size) { onGroundPlane(data, size); });
}

void DetectorProcess::onDepth(const void* data, int size) {
  std::string problem;
  const auto out = node_.onDepth(data, size, bus_->now(), &problem);
  if (!out) return report_(problem);
  bus_->publish(channels::kObstacleGrid, out->grid);
  bus_->publish(channels::kDepthValidity, out->validity);
}

void DetectorProcess::onGroundPlane(const void* data, int size) {
  ground_plane_t msg;
  if (decodeMessage(msg, data, size)) {
    const auth::Check check = plane_verifier_->verify(msg, data, size, bus_->now());
    lost_ += check.lost;
    if (!check.authentic()) {
      ++unauthenticated_;
      return report_("GROUND_PLANE refused: it " + check.why);
    }
  }
  std::string problem;
  if (node_.onGroundPlane(data, size, &problem))
    spdlog::info("ground plane updated from {} (signed by '{}')", channels::kGroundPlane, msg.auth.sender);
  else
    report_(problem);
}

ProcessCounters DetectorProcess::counters() const {
  ProcessCounters out = node_.counters();
  out.lost = lost_ + node_.counters().lost;  // GROUND_PLANE's seq gaps, and DEPTH's
  out.received += unauthenticated_;
  out.rejected += unauthenticated_;
  return out;
}

void DetectorProcess::finish(std::int64_t) {
  const ProcessCounters c = counters();
  spdlog::info("stopped: received {}, published {}, dropped {} ({} from a frozen sensor), rejected {}, lost {} ({} DEPTH "
               "frames that never arrived: gaps in their seq)",
               c.received, c.published, c.dropped, node_.counters().frozen, c.rejected, c.lost, node_.counters().lost);
}

}  // namespace poleguard
