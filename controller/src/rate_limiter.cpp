#include "poleguard/controller/rate_limiter.hpp"

#include <algorithm>
#include <cmath>

namespace poleguard {

double RateLimiter::secondsSince(std::int64_t now_us) const {
  return last_us_ ? std::max<std::int64_t>(0, now_us - *last_us_) * 1e-6 : 0.0;
}

void RateLimiter::stopNow(std::int64_t now_us) {
  linear_ = angular_ = 0.0;
  last_us_ = now_us;
}

VelocityCommand RateLimiter::limit(VelocityCommand wanted, std::int64_t now_us) {
  const double dt = last_us_ ? std::max(0.0, (now_us - *last_us_) * 1e-6) : limits_.first_step_s;
  auto approach = [](double from, double to, double max_step) { return from + std::clamp(to - from, -max_step, max_step); };
  const double target_linear = std::clamp(wanted.linear_mps, -limits_.max_linear_mps, limits_.max_linear_mps);
  const bool slowing = std::abs(target_linear) < std::abs(linear_) && target_linear * linear_ >= 0.0;
  wanted.linear_mps = slowing ? target_linear : approach(linear_, target_linear, limits_.linear_accel_mps2 * dt);
  const double target_angular = std::clamp(wanted.angular_radps, -limits_.max_angular_radps, limits_.max_angular_radps);
  const bool easing = std::abs(target_angular) < std::abs(angular_) && target_angular * angular_ >= 0.0;
  wanted.angular_radps = easing ? target_angular : approach(angular_, target_angular, limits_.angular_accel_radps2 * dt);
  linear_ = wanted.linear_mps;
  angular_ = wanted.angular_radps;
  last_us_ = now_us;
  return wanted;
}

}  // namespace poleguard
