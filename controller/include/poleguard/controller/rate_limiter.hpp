#pragma once
// The last unit of the controller's chain: bounds how fast the command speeds up or turns harder,
// frame to frame; slowing down and easing a turn pass at once (the base brakes at its own limit,
// and an obstacle that appears close must not wait for a ramp). It remembers what was commanded.
#include <cstdint>
#include <optional>

#include "poleguard/controller/controller_views.hpp"

namespace poleguard {

struct RateLimits {
  double max_linear_mps = 0.2, max_angular_radps = 2.8;  // the command is clamped to these
  double linear_accel_mps2 = 0.6, angular_accel_radps2 = 6.0;
  double first_step_s = 1.0 / 30.0;  // the step allowed from rest, before any earlier command
};

class RateLimiter {
 public:
  explicit RateLimiter(RateLimits limits) : limits_(limits) {}
  // The wanted command, changed no more than the limits allow since the last one (at now_us).
  VelocityCommand limit(VelocityCommand wanted, std::int64_t now_us);
  // Zero at once, not ramped down: a stop for blindness or stale inputs.
  void stopNow(std::int64_t now_us);
  double linear() const { return linear_; }    // the last command given
  double angular() const { return angular_; }
  const std::optional<std::int64_t>& lastUpdate() const { return last_us_; }
  // Seconds since the last command (0 before the first).
  double secondsSince(std::int64_t now_us) const;

 private:
  RateLimits limits_;
  double linear_ = 0.0, angular_ = 0.0;
  std::optional<std::int64_t> last_us_;
};

}  // namespace poleguard
