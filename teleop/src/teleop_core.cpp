#include "poleguard/teleop/teleop_core.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace poleguard {

std::optional<Key> KeyDecoder::feed(std::uint8_t byte) {
  if (escape_ == 1) {
    escape_ = (byte == '[' || byte == 'O') ? 2 : 0;
    return std::nullopt;
  }
  if (escape_ == 2) {
    escape_ = 0;
    switch (byte) {
      case 'A': return Key::kForward;
      case 'B': return Key::kBack;
      case 'C': return Key::kRight;
      case 'D': return Key::kLeft;
      default: return std::nullopt;
    }
  }
  switch (byte) {
    case 0x1b: escape_ = 1; return std::nullopt;
    case 'w': case 'W': return Key::kForward;
    case 's': case 'S': return Key::kBack;
    case 'a': case 'A': return Key::kLeft;
    case 'd': case 'D': return Key::kRight;
    case ' ': return Key::kStop;
    case 'q': case 'Q': case 0x03: return Key::kQuit;  // 0x03: Ctrl-C in raw mode
    default: return std::nullopt;
  }
}

namespace {
// `value` stepped by `step` within +-limit; crossing zero it stops at zero first.
double stepped(double value, double step, double limit) {
  const double next = value + step;
  if ((value > 0.0 && next < 0.0) || (value < 0.0 && next > 0.0)) return 0.0;
  const double out = std::clamp(next, -limit, limit);
  return std::abs(out) < 1e-9 ? 0.0 : out;
}
}  // namespace

Wish afterKey(Wish wish, Key key, const TeleopLimits& limits) {
  switch (key) {
    case Key::kForward: wish.linear_mps = stepped(wish.linear_mps, limits.linear_step_mps, limits.max_linear_mps); break;
    case Key::kBack: wish.linear_mps = stepped(wish.linear_mps, -limits.linear_step_mps, limits.max_linear_mps); break;
    case Key::kLeft:
      wish.angular_radps = stepped(wish.angular_radps, limits.angular_step_radps, limits.max_angular_radps);
      break;
    case Key::kRight:
      wish.angular_radps = stepped(wish.angular_radps, -limits.angular_step_radps, limits.max_angular_radps);
      break;
    case Key::kStop:
    case Key::kQuit: wish = {}; break;
  }
  return wish;
}

void JoystickState::apply(const JoystickEvent& event) {
  const int type = event.type & 0x7f;
  if (type == 1 && event.number == mapping_.deadman_button) deadman_ = event.value != 0;
  if (type != 2) return;
  const double share = std::clamp(event.value / 32767.0, -1.0, 1.0);
  if (event.number == mapping_.linear_axis) linear_ = -share;
  if (event.number == mapping_.angular_axis) angular_ = -share;
}

Wish JoystickState::wish(const TeleopLimits& limits) const {
  if (!deadman_) return {};
  // Beyond the dead zone, from zero to full over the rest of the stick's travel.
  auto shaped = [&](double s) {
    const double a = std::abs(s);
    return a <= mapping_.dead_zone ? 0.0 : std::copysign((a - mapping_.dead_zone) / (1.0 - mapping_.dead_zone), s);
  };
  return {shaped(linear_) * limits.max_linear_mps, shaped(angular_) * limits.max_angular_radps};
}

std::string verdictLine(const Wish& asked, double command_linear_mps, double command_angular_radps,
                        const std::string& reason_text, bool deadman_released) {
  char head[128];
  std::snprintf(head, sizeof head, "asked %+.2f m/s %+.2f rad/s | command %+.2f m/s %+.2f rad/s | ", asked.linear_mps,
                asked.angular_radps, command_linear_mps, command_angular_radps);
  return std::string(head) + (deadman_released ? "dead-man released: held at rest | " : "") + reason_text;
}

}  // namespace poleguard
