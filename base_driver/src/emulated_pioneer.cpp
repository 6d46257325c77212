#include "poleguard/base_driver/emulated_pioneer.hpp"

#include <algorithm>
#include <cmath>

#include "poleguard/common/speed_change.hpp"

namespace poleguard::p2os {

namespace {
constexpr double kPi = 3.14159265358979323846;

// An integer argument: type byte then uint16 magnitude.
bool intArgument(const Packet& p, int* value) {
  if (p.body.size() < 4) return false;
  const int magnitude = p.body[2] | (p.body[3] << 8);
  if (p.body[1] == kArgPositive) *value = magnitude;
  else if (p.body[1] == kArgNegative) *value = -magnitude;
  else return false;
  return true;
}

}  // namespace

EmulatedPioneer::EmulatedPioneer(EmulatorParams params) : params_(std::move(params)) {
  robot_ = builtInRobotParams(params_.subclass).value_or(*builtInRobotParams("p3at"));
}

Bytes EmulatedPioneer::receive(const std::uint8_t* data, std::size_t size, std::int64_t now_us) {
  Bytes reply;
  for (const Packet& packet : parser_.feed(data, size)) {
    const Bytes r = handle(packet, now_us);
    reply.insert(reply.end(), r.begin(), r.end());
  }
  return reply;
}

Bytes EmulatedPioneer::handle(const Packet& packet, std::int64_t now_us) {
  const auto cmd = static_cast<Command>(packet.type());
  if (!open_) {
    // The handshake: echo each SYNC in turn; SYNC2's echo names the robot.
    if (cmd == Command::kPulse) {
      sync_stage_ = 1;
      return command(Command::kPulse);
    }
    if (cmd == Command::kOpen && sync_stage_ == 1) {
      sync_stage_ = 2;
      return command(Command::kOpen);
    }
    if (cmd == Command::kClose && sync_stage_ == 2) {
      sync_stage_ = 3;
      Bytes body{static_cast<std::uint8_t>(Command::kClose)};
      for (const std::string* s : {&params_.name, &params_.robot_class, &params_.subclass}) {
        body.insert(body.end(), s->begin(), s->end());
        body.push_back(0);
      }
      return frame(body);
    }
    if (cmd == Command::kOpen && sync_stage_ == 3) {
      open_ = true;
      motors_enabled_ = false;
      last_command_us_ = now_us;
      next_sip_us_ = now_us;
      watchdog_expired_ = false;
      return {};
    }
    return {};
  }

  // Session open. SYNC0 and PULSE are the same bytes: a client starting over gets no echo, only
  // the SIPs that keep coming, and must CLOSE first (as with the real robot).
  ++commands_received_;
  last_command_us_ = now_us;
  watchdog_expired_ = false;
  int value = 0;
  switch (cmd) {
    case Command::kPulse:
      break;
    case Command::kClose:
      open_ = false;
      sync_stage_ = 0;
      motors_enabled_ = false;
      target_v_mps_ = target_w_radps_ = 0.0;
      break;
    case Command::kEnable:
      if (intArgument(packet, &value)) motors_enabled_ = value != 0;
      if (!motors_enabled_) target_v_mps_ = target_w_radps_ = 0.0;
      break;
    // Motion commands are dropped while the motors are off, as AMRISim and MobileSim do.
    case Command::kVel:
      if (motors_enabled_ && intArgument(packet, &value)) target_v_mps_ = value / 1000.0;
      else ++motion_commands_dropped_;
      break;
    case Command::kRotVel:
      if (motors_enabled_ && intArgument(packet, &value)) target_w_radps_ = value * kPi / 180.0;
      else ++motion_commands_dropped_;
      break;
    case Command::kVel2:
      if (!motors_enabled_) {
        ++motion_commands_dropped_;
      } else if (packet.body.size() >= 4) {
        const auto right = static_cast<std::int8_t>(packet.body[2]), left = static_cast<std::int8_t>(packet.body[3]);
        const double l = left * robot_.vel2_divisor / 1000.0, r = right * robot_.vel2_divisor / 1000.0;
        target_v_mps_ = (l + r) / 2.0;
        target_w_radps_ = (r - l) / 2.0 * 1000.0 * robot_.diff_conv;
      }
      break;
    case Command::kStop:
      target_v_mps_ = target_w_radps_ = 0.0;
      break;
    case Command::kEStop:
      target_v_mps_ = target_w_radps_ = 0.0;
      v_mps_ = w_radps_ = 0.0;
      break;
    case Command::kResetOdometry:
      x_mm_ = y_mm_ = theta_ = 0.0;
      break;
    case Command::kConfig: {
      RobotConfig c;
      c.type = params_.robot_class;
      c.subtype = params_.subclass;
      c.serial = "EMU-0001";
      c.name = params_.name;
      c.rot_vel_top_degps = static_cast<int>(std::lround(params_.max_angular_radps * 180.0 / kPi));
      c.trans_vel_top_mmps = static_cast<int>(std::lround(params_.max_linear_mps * 1000.0));
      c.rot_accel_top = 300;
      c.trans_accel_top = static_cast<int>(std::lround(params_.accel_mps2 * 1000.0));
      c.sip_cycle_ms = static_cast<int>(std::lround(params_.sip_period_s * 1000.0));
      c.watchdog_ms = static_cast<int>(std::lround(params_.watchdog_s * 1000.0));
      c.rot_vel_max_degps = c.rot_vel_top_degps;
      c.trans_vel_max_mmps = c.trans_vel_top_mmps;
      return frame(encodeConfig(c).body);
    }
    default:
      break;  // limits (SETA, SETV, ...), SONAR, CONFIG: accepted, not modelled
  }
  return {};
}

void EmulatedPioneer::integrate(double dt) {
  const bool halted = !open_ || !motors_enabled_ || watchdog_expired_ || stalled_;
  const double want_v = halted ? 0.0 : std::clamp(target_v_mps_, -params_.max_linear_mps, params_.max_linear_mps);
  const double want_w = halted ? 0.0 : std::clamp(target_w_radps_, -params_.max_angular_radps, params_.max_angular_radps);
  v_mps_ = speedToward(v_mps_, want_v, bodyRates(params_.accel_mps2, params_.decel_mps2), dt);
  w_radps_ = speedToward(w_radps_, want_w, bodyRates(params_.angular_accel_radps2, params_.angular_accel_radps2), dt);
  if (stalled_) v_mps_ = w_radps_ = 0.0;
  // Midpoint heading for the step.
  const double mid = theta_ + w_radps_ * dt / 2.0;
  x_mm_ += v_mps_ * 1000.0 * std::cos(mid) * dt;
  y_mm_ += v_mps_ * 1000.0 * std::sin(mid) * dt;
  theta_ = std::remainder(theta_ + w_radps_ * dt, 2.0 * kPi);
}

Bytes EmulatedPioneer::advance(std::int64_t now_us) {
  if (last_advance_us_ < 0) last_advance_us_ = now_us;
  // Integrate in steps of at most 10 ms so that the pose does not depend much on the call rate.
  while (last_advance_us_ < now_us) {
    const std::int64_t step_to = std::min(now_us, last_advance_us_ + 10'000);
    if (open_ && !watchdog_expired_ &&
        step_to - last_command_us_ > static_cast<std::int64_t>(params_.watchdog_s * 1e6))
      watchdog_expired_ = true;
    integrate((step_to - last_advance_us_) * 1e-6);
    last_advance_us_ = step_to;
  }
  if (!open_ || now_us < next_sip_us_) return {};
  next_sip_us_ = now_us + static_cast<std::int64_t>(params_.sip_period_s * 1e6);
  Bytes out = sip();
  sonar_.clear();
  return out;
}

void EmulatedPioneer::hearSonar(int index, double range_m) {
  const double units = std::clamp(range_m * 1000.0 / robot_.range_conv, 0.0, 65535.0);
  const std::pair<std::uint8_t, std::uint16_t> reading(static_cast<std::uint8_t>(index),
                                                       static_cast<std::uint16_t>(std::llround(units)));
  // As the robot does: a SIP holds each transducer once, its newest reading (before the session
  // opens, or between slow SIPs, readings would otherwise pile up past a packet's 195 bytes).
  for (auto& held : sonar_)
    if (held.first == reading.first) {
      held = reading;
      return;
    }
  if (sonar_.size() >= kMaxSonarPerSip) sonar_.erase(sonar_.begin());
  sonar_.push_back(reading);
}

Bytes EmulatedPioneer::sip() const {
  Sip s;
  s.moving = false;  // simulators always send 0x32
  const auto units = [&](double mm) {
    return static_cast<std::uint16_t>(static_cast<std::int64_t>(std::llround(mm / robot_.dist_conv_mm)) & 0x7FFF);
  };
  s.x_raw = units(x_mm_);
  s.y_raw = units(y_mm_);
  s.theta_raw = static_cast<std::int16_t>(std::llround(theta_ / robot_.angle_conv_rad));
  const double v_units = v_mps_ * 1000.0 / robot_.vel_conv;
  const double w_units = w_radps_ / robot_.diff_conv;
  s.left_vel_raw = static_cast<std::int16_t>(std::llround(v_units - w_units));
  s.right_vel_raw = static_cast<std::int16_t>(std::llround(v_units + w_units));
  s.battery_decivolts = static_cast<std::uint8_t>(std::llround(params_.battery_v * 10.0));
  s.left_stalled = s.right_stalled = stalled_;
  s.motors_enabled = motors_enabled_;
  s.rot_vel_decidegps = static_cast<std::int16_t>(std::llround(w_radps_ * 180.0 / kPi * 10.0));
  s.sonar = sonar_;
  return frame(encodeSip(s).body);
}

}  // namespace poleguard::p2os
