#include "poleguard/base_driver/command_intake.hpp"

#include <cmath>

#include "poleguard/common/message_checks.hpp"
#include "poleguard/velocity_command_t.hpp"

namespace poleguard {

IntakeResult CommandIntake::onMessage(const void* data, int size, std::int64_t now_us) {
  IntakeResult result;
  velocity_command_t msg;
  if (!decodeMessage(msg, data, size)) {
    result.why = "does not decode (" + std::to_string(size) + " bytes)";
    return result;
  }
  const auth::Check check = verifier_.verify(msg, data, size, now_us);
  result.lost = check.lost;
  if (!check.authentic()) {
    // Genuine but signed too long ago: stale (a stalled path, a slow host), not a forgery.
    if (check.verdict == auth::Verdict::kOutsideWindow && check.too_old) result.outcome = IntakeOutcome::kDropped;
    result.why = check.why;
    return result;
  }
  const double v = msg.linear_mps, w = msg.angular_radps;
  if (!std::isfinite(v) || !std::isfinite(w)) {
    result.why = "holds NaN or an infinite velocity";
    return result;
  }
  if (std::abs(v) > kAbsurdLinearMps || std::abs(w) > kAbsurdAngularRadps) {
    result.why = "holds a velocity no base could mean (" + std::to_string(v) + " m/s, " + std::to_string(w) + " rad/s)";
    return result;
  }
  AcceptedCommand command{v, w, msg.utime, 0, v == 0.0 && w == 0.0, msg.auth.sender};
  if (!command.stop) {
    const auto max_age_us = static_cast<std::int64_t>(params_.max_age_s * 1e6);
    const auto max_skew_us = static_cast<std::int64_t>(params_.max_skew_s * 1e6);
    // Compared so that no utime, however extreme, overflows.
    if (msg.utime > now_us + max_skew_us) {
      result.why = "comes from the future (source frame " + std::to_string(msg.utime) + " us, now " +
                   std::to_string(now_us) + " us)";
      return result;
    }
    if (msg.utime < now_us - max_age_us) {
      result.outcome = IntakeOutcome::kDropped;
      result.why = "is stale: its source frame is " + std::to_string((now_us - msg.utime) / 1000) + " ms old (limit " +
                   std::to_string(max_age_us / 1000) + " ms)";
      return result;
    }
    if (newest_utime_ && msg.utime < *newest_utime_) {
      result.outcome = IntakeOutcome::kDropped;
      result.why = "is older than the newest command (source frame " + std::to_string(msg.utime) + " < " +
                   std::to_string(*newest_utime_) + ")";
      return result;
    }
    newest_utime_ = msg.utime;
    command.age_us = std::max<std::int64_t>(0, now_us - msg.utime);
  }
  result.outcome = IntakeOutcome::kAccepted;
  result.command = std::move(command);
  return result;
}

}  // namespace poleguard
