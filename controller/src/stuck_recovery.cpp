#include "poleguard/controller/stuck_recovery.hpp"

#include <cmath>
#include <cstdio>

namespace poleguard {

std::optional<VelocityCommand> StuckRecovery::step(const RecoveryInputs& in) {
  if (!params_.recover_when_stuck) return std::nullopt;
  VelocityCommand c;
  c.reason = CommandReason::kRecover;
  if (phase_ == Phase::kNone) {
    // Stuck: motion commanded, the wheels still (or stalled), for stuck_after_s.
    const bool commanding = std::abs(in.commanded_linear_mps) >= params_.stuck_min_command_mps;
    const bool still =
        in.odometry && (std::abs(in.odometry->linear_mps) <= params_.stuck_max_speed_mps || in.odometry->stalled);
    if (!(commanding && still)) {
      stuck_since_us_.reset();
      return std::nullopt;
    }
    if (!stuck_since_us_) stuck_since_us_ = in.now_us;
    if (in.now_us - *stuck_since_us_ < static_cast<std::int64_t>(params_.stuck_after_s * 1e6)) return std::nullopt;
    stuck_since_us_.reset();
    phase_ = Phase::kBackingOff;
    phase_since_us_ = in.now_us;
    direction_ = in.turn_side();
    turned_rad_ = 0.0;
  }
  if (phase_ == Phase::kBackingOff) {
    const bool done = in.now_us - phase_since_us_ >= static_cast<std::int64_t>(params_.backoff_s * 1e6);
    if (!done && !in.backing_blocked()) {
      c.linear_mps = -params_.backoff_mps;
      c.detail = "stuck: commanded motion, none measured: backing off the way it came";
      return c;
    }
    phase_ = Phase::kTurning;
    phase_since_us_ = in.now_us;
  }
  turned_rad_ += std::abs(in.commanded_angular_radps) * in.since_s;
  if (turned_rad_ >= params_.recover_turn_rad) {
    phase_ = Phase::kNone;
    return std::nullopt;
  }
  c.angular_radps = direction_ * params_.blind_turn_radps;
  char detail[96];
  std::snprintf(detail, sizeof detail, "stuck: turning away, %.0f of %.0f deg", turned_rad_ * 180 / M_PI,
                params_.recover_turn_rad * 180 / M_PI);
  c.detail = detail;
  return c;
}

}  // namespace poleguard
