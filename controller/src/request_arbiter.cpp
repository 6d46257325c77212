#include "poleguard/controller/request_arbiter.hpp"

#include <algorithm>
#include <cmath>

namespace poleguard {

std::string RequestArbiter::offer(const MotionRequest& r, std::int64_t now_us) {
  if (r.source.empty()) return "no source name";
  if (!std::isfinite(r.linear_mps) || !std::isfinite(r.angular_radps)) return "speeds not finite";
  if (!(r.hold_s > 0.0) || r.hold_s > limits_.max_hold_s)
    return "hold " + std::to_string(r.hold_s) + " s is not in (0, " + std::to_string(limits_.max_hold_s) + "]";
  if (static_cast<double>(r.utime - now_us) > limits_.max_future_s * 1e6) return "from the future";
  const auto it = latest_.find(r.source);
  if (it != latest_.end() && r.utime < it->second.utime) return "older than " + r.source + "'s last";
  latest_[r.source] = r;
  return "";
}

std::optional<MotionRequest> RequestArbiter::inForce(std::int64_t now_us) const {
  const MotionRequest* best = nullptr;
  for (const auto& [source, r] : latest_) {
    const bool holding = static_cast<double>(now_us - r.utime) <= r.hold_s * 1e6;
    if (!holding) continue;
    if (!best || r.priority > best->priority || (r.priority == best->priority && r.utime > best->utime)) best = &r;
  }
  if (!best) return std::nullopt;
  MotionRequest out = *best;
  out.linear_mps = std::clamp(out.linear_mps, -limits_.max_linear_mps, limits_.max_linear_mps);
  out.angular_radps = std::clamp(out.angular_radps, -limits_.max_angular_radps, limits_.max_angular_radps);
  return out;
}

}  // namespace poleguard
