#include "poleguard/base_driver/base_link.hpp"

#include <algorithm>
#include <cmath>

namespace poleguard::p2os {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::optional<RobotParams> robotParamsFor(const std::string& subclass, const std::map<std::string, RobotParams>& robots) {
  if (const auto it = robots.find(subclass); it != robots.end()) return it->second;
  return builtInRobotParams(subclass);
}

const char* toString(LinkState state) {
  switch (state) {
    case LinkState::kDisconnected: return "disconnected";
    case LinkState::kSync0: return "sync0";
    case LinkState::kSync1: return "sync1";
    case LinkState::kSync2: return "sync2";
    case LinkState::kOpen: return "open";
  }
  return "unknown";
}

Bytes BaseLink::send(Bytes bytes, std::int64_t now_us) {
  if (!bytes.empty()) last_sent_us_ = now_us;
  return bytes;
}

Bytes BaseLink::connected(std::int64_t now_us) {
  parser_ = PacketParser{};
  state_ = LinkState::kSync0;
  state_since_us_ = now_us;
  report_.link = state_;
  return send(command(Command::kPulse), now_us);  // SYNC0
}

void BaseLink::disconnected() {
  state_ = LinkState::kDisconnected;
  report_.link = state_;
  odometry_.reset();
}

bool BaseLink::linkLost(std::int64_t now_us) const {
  return state_ == LinkState::kOpen && now_us - last_sip_us_ > static_cast<std::int64_t>(params_.sip_timeout_s * 1e6);
}

Bytes BaseLink::receive(const std::uint8_t* data, std::size_t size, std::int64_t now_us, bool* sip_received) {
  Bytes out;
  auto append = [&](const Bytes& b) { out.insert(out.end(), b.begin(), b.end()); };
  for (const Packet& packet : parser_.feed(data, size)) {
    const std::uint8_t type = packet.type();
    if (type == kSipStopped || type == kSipMoving) {
      if (state_ == LinkState::kSync0) {
        // An old session is still open: close it and start again.
        append(command(Command::kClose));
        append(command(Command::kPulse));
        state_since_us_ = now_us;
        continue;
      }
      if (state_ != LinkState::kOpen || !odometry_) continue;
      const auto sip = decodeSip(packet);
      if (!sip) continue;
      odometry_->update(*sip);
      last_sip_us_ = now_us;
      ++report_.sips;
      report_.x_m = odometry_->xMetres();
      report_.y_m = odometry_->yMetres();
      report_.theta_rad = odometry_->thetaRadians();
      report_.linear_mps = odometry_->linearMps(*sip);
      report_.angular_radps = odometry_->angularRadps(*sip);
      report_.battery_v = sip->battery_decivolts / 10.0;
      report_.left_stalled = sip->left_stalled;
      report_.right_stalled = sip->right_stalled;
      report_.motors_enabled = sip->motors_enabled;
      report_.sonar.clear();
      const double range_conv = robot_ ? robot_->range_conv : RobotParams{}.range_conv;
      for (const auto& [index, units] : sip->sonar)
        if (index < kP3atSonarCount)
          report_.sonar.push_back({index, p3atSonarRing()[index], units * range_conv / 1000.0});
      if (sip_received) *sip_received = true;
      continue;
    }
    if (state_ == LinkState::kSync0 && type == 0) {
      state_ = LinkState::kSync1;
      state_since_us_ = now_us;
      append(command(Command::kOpen));  // SYNC1
    } else if (state_ == LinkState::kSync1 && type == 1) {
      state_ = LinkState::kSync2;
      state_since_us_ = now_us;
      append(command(Command::kClose));  // SYNC2
    } else if (state_ == LinkState::kSync2 && type == 2) {
      const auto identity = parseSync2Reply(packet);
      report_.robot_name = identity ? identity->name : "";
      report_.robot_subclass = identity ? identity->subclass : "";
      robot_ = robotParamsFor(report_.robot_subclass, params_.robots);
      report_.robot_known = robot_.has_value();
      if (!robot_) robot_ = builtInRobotParams("p3at");  // unknown subclass: the driver warns
      odometry_.emplace(*robot_);
      state_ = LinkState::kOpen;
      state_since_us_ = now_us;
      last_sip_us_ = now_us;
      append(command(Command::kOpen));
      // After any (re)connection the robot may resume an old motion: power the motors, then stop
      // (a robot drops motion commands while its motors are off).
      append(command(Command::kEnable, 1));
      append(motionCommands(0.0, 0.0, now_us));
      append(command(Command::kConfig));  // for the robot's own speed limits and watchdog
      stopped_for_staleness_ = true;
    } else if (type == kConfigPacket) {
      if (const auto config = decodeConfig(packet)) {
        report_.config = *config;
        // Never command more than the robot's firmware allows.
        if (config->trans_vel_top_mmps > 0)
          top_linear_mps_ = std::min(params_.max_linear_mps, config->trans_vel_top_mmps / 1000.0);
        if (config->rot_vel_top_degps > 0)
          top_angular_radps_ = std::min(params_.max_angular_radps, config->rot_vel_top_degps * kPi / 180.0);
        commanded_v_ = std::clamp(commanded_v_, -top_linear_mps_, top_linear_mps_);
        commanded_w_ = std::clamp(commanded_w_, -top_angular_radps_, top_angular_radps_);
      }
    }
  }
  report_.link = state_;
  return send(out, now_us);
}

bool BaseLink::setCommand(double linear_mps, double angular_radps, std::int64_t now_us, std::int64_t valid_for_us) {
  if (!std::isfinite(linear_mps) || !std::isfinite(angular_radps)) {
    ++rejected_commands_;
    return false;
  }
  commanded_v_ = std::clamp(linear_mps, -top_linear_mps_, top_linear_mps_);
  commanded_w_ = std::clamp(angular_radps, -top_angular_radps_, top_angular_radps_);
  command_until_us_ = now_us + (valid_for_us < 0 ? static_cast<std::int64_t>(params_.command_timeout_s * 1e6) : valid_for_us);
  return true;
}

Bytes BaseLink::motionCommands(double linear_mps, double angular_radps, std::int64_t now_us) {
  Bytes out = command(Command::kVel, static_cast<int>(std::lround(linear_mps * 1000.0)));
  const Bytes rot = command(Command::kRotVel, static_cast<int>(std::lround(angular_radps * 180.0 / kPi)));
  out.insert(out.end(), rot.begin(), rot.end());
  last_sent_us_ = now_us;
  return out;
}

std::optional<std::int64_t> BaseLink::staleStopDueUs() const {
  if (state_ != LinkState::kOpen || stopped_for_staleness_ || command_until_us_ < 0) return std::nullopt;
  return command_until_us_ + 1;
}

Bytes BaseLink::tick(std::int64_t now_us) {
  const auto retry_us = static_cast<std::int64_t>(params_.handshake_retry_s * 1e6);
  switch (state_) {
    case LinkState::kDisconnected:
      return {};
    case LinkState::kSync0:
    case LinkState::kSync1:
    case LinkState::kSync2:
      if (now_us - state_since_us_ > retry_us) return connected(now_us);  // start over
      return {};
    case LinkState::kOpen:
      break;
  }
  const bool fresh = command_until_us_ >= 0 && now_us <= command_until_us_;
  if (fresh) {
    stopped_for_staleness_ = false;
    return motionCommands(commanded_v_, commanded_w_, now_us);
  }
  if (!stopped_for_staleness_) {
    stopped_for_staleness_ = true;
    commanded_v_ = commanded_w_ = 0.0;
    return motionCommands(0.0, 0.0, now_us);
  }
  if (now_us - last_sent_us_ >= static_cast<std::int64_t>(params_.keepalive_s * 1e6))
    return send(command(Command::kPulse), now_us);
  return {};
}

Bytes BaseLink::shutdown() {
  if (state_ != LinkState::kOpen) return {};
  Bytes out = command(Command::kVel, 0);
  for (const Bytes& b : {command(Command::kRotVel, 0), command(Command::kEnable, 0), command(Command::kClose)})
    out.insert(out.end(), b.begin(), b.end());
  state_ = LinkState::kDisconnected;
  report_.link = state_;
  return out;
}

}  // namespace poleguard::p2os
