#include "poleguard/teleop/teleop_process.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/velocity_command_t.hpp"
#include "poleguard/velocity_request_t.hpp"

namespace poleguard {

TeleopProcess::TeleopProcess(TeleopConfig config, auth::Signer signer, std::function<void(const std::string&)> show)
    : config_(std::move(config)), signer_(std::move(signer)), show_(std::move(show)) {
  if (config_.joystick_fd >= 0) joystick_.emplace(config_.joystick);
}

void TeleopProcess::attach(Bus& bus) {
  bus_ = &bus;
  bus.subscribe(channels::kVelocityCommand, [this](const void* d, int n) { onCommand(d, n); });
  if (config_.keys_fd >= 0) bus.watch(config_.keys_fd, [this] { readKeys(); });
  if (config_.joystick_fd >= 0) bus.watch(config_.joystick_fd, [this] { readJoystick(); });
  next_send_us_ = bus.now();
}

Wish TeleopProcess::wish() const {
  // The joystick while its dead-man button is held, else the keys (zero with a joystick: released).
  if (joystick_) return joystick_->wish(config_.limits);
  return key_wish_;
}

void TeleopProcess::readKeys() {
  std::uint8_t bytes[64];
  const ssize_t n = ::read(config_.keys_fd, bytes, sizeof bytes);
  if (n <= 0) {
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) return;
    // The keys' stream ended (a pipe closed): the last wish stays, as a terminal's would.
    bus_->unwatch(config_.keys_fd);
    keys_closed_ = true;
    return;
  }
  for (ssize_t i = 0; i < n; ++i)
    if (const auto key = keys_.feed(bytes[i])) {
      key_wish_ = afterKey(key_wish_, *key, config_.limits);
      if (*key == Key::kQuit) quit_ = true;
    }
  next_send_us_ = bus_->now();  // a change goes out at once
}

void TeleopProcess::readJoystick() {
  unsigned char raw[8];  // struct js_event: u32 time, s16 value, u8 type, u8 number
  const ssize_t n = ::read(config_.joystick_fd, raw, sizeof raw);
  if (n != static_cast<ssize_t>(sizeof raw)) {
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) return;
    // Unplugged: no dead-man any more, so the wish is zero from now on.
    bus_->unwatch(config_.joystick_fd);
    joystick_.emplace(config_.joystick);
    ++counters_.rejected;
    return;
  }
  JoystickEvent e;
  std::int16_t value;
  std::memcpy(&value, raw + 4, sizeof value);
  e.value = value;
  e.type = raw[6];
  e.number = raw[7];
  joystick_->apply(e);
  ++counters_.received;
}

void TeleopProcess::onCommand(const void* data, int size) {
  velocity_command_t msg;
  if (!decodeMessage(msg, data, size)) return;
  const bool released = joystick_ && !joystick_->deadmanHeld();
  const std::string line = verdictLine(wish(), msg.linear_mps, msg.angular_radps, msg.reason_text, released);
  if (line != last_line_ && show_) show_(line);
  last_line_ = line;
}

void TeleopProcess::publish(const Wish& w, double hold_s, std::int64_t now_us) {
  velocity_request_t msg{};
  msg.utime = now_us;
  msg.seq = seq_++;
  msg.source = config_.source;
  msg.priority = config_.priority;
  msg.linear_mps = static_cast<float>(w.linear_mps);
  msg.angular_radps = static_cast<float>(w.angular_radps);
  msg.hold_s = static_cast<float>(hold_s);
  signer_.sign(msg, now_us);
  bus_->publish(channels::kVelocityRequest, msg);
  ++counters_.published;
}

void TeleopProcess::tick(std::int64_t now_us) {
  if (quit_ || now_us < next_send_us_) return;
  publish(wish(), config_.hold_s, now_us);
  next_send_us_ = now_us + static_cast<std::int64_t>(1e6 / config_.rate_hz);
}

int TeleopProcess::tickPeriodMs() const {
  return std::max(1, static_cast<int>(1000.0 / config_.rate_hz / 2));
}

std::string TeleopProcess::state(std::int64_t) const {
  if (joystick_) return joystick_->deadmanHeld() ? "joystick" : "joystick_released";
  return keys_closed_ ? "keys_closed" : "keyboard";
}

void TeleopProcess::finish(std::int64_t now_us) { publish({}, config_.hold_s, now_us); }

}  // namespace poleguard
