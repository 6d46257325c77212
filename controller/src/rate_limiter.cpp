#include "poleguard/controller/rate_limiter.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "poleguard/common/speed_change.hpp"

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
  // Slowing and easing a turn at once; speeding up and reversing at the limits.
  constexpr double kAtOnce = std::numeric_limits<double>::infinity();
  const double a = limits_.linear_accel_mps2, alpha = limits_.angular_accel_radps2;
  wanted.linear_mps = speedToward(linear_, std::clamp(wanted.linear_mps, -limits_.max_linear_mps, limits_.max_linear_mps),
                                  {a, kAtOnce, a}, dt);
  wanted.angular_radps = speedToward(
      angular_, std::clamp(wanted.angular_radps, -limits_.max_angular_radps, limits_.max_angular_radps), {alpha, kAtOnce, alpha}, dt);
  linear_ = wanted.linear_mps;
  angular_ = wanted.angular_radps;
  last_us_ = now_us;
  return wanted;
}

}  // namespace poleguard
