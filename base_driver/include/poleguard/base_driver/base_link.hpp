#pragma once
// The client side of a P2OS session, as a state machine over bytes and time (no I/O): the handshake
// (with CLOSE and retry when an old session is still open), OPEN and ENABLE, then a stop after every
// (re)connection (motion commands sent before ENABLE are dropped by the robot), VEL and RVEL within
// the robot's limits, a command or PULSE at least every 500 ms, a stop once the command has expired
// (200 ms after its source frame), odometry from the SIPs, and an orderly close.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

#include "poleguard/base_driver/p2os.hpp"
#include "poleguard/common/sonar_ring.hpp"

namespace poleguard::p2os {

struct BaseLinkParams {
  double max_linear_mps = 0.8;     // commands are clamped to these
  double max_angular_radps = 300.0 * 3.14159265358979323846 / 180.0;  // the P3-AT's absolute cap
  double command_timeout_s = 0.2;  // no fresh command for this long: stop (DESIGN: within 250 ms)
  double keepalive_s = 0.5;         // the robot hears from us at least this often (its watchdog is 2 s)
  double handshake_retry_s = 1.0;   // resend the handshake step after this long without an answer
  double sip_timeout_s = 2.0;       // no SIP for this long with the session open: the link is lost
  // Conversion factors by the subclass the robot names, beside the built-in p3at and p3at-sh.
  std::map<std::string, RobotParams> robots;
};

// The conversion factors for `subclass`: from `robots`, else built in; nullopt if neither knows it.
std::optional<RobotParams> robotParamsFor(const std::string& subclass, const std::map<std::string, RobotParams>& robots);

enum class LinkState { kDisconnected, kSync0, kSync1, kSync2, kOpen };
const char* toString(LinkState state);

struct BaseReport {
  LinkState link = LinkState::kDisconnected;
  std::string robot_name, robot_subclass;
  bool robot_known = true;  // false: the subclass has no conversion factors, p3at's are used
  double x_m = 0.0, y_m = 0.0, theta_rad = 0.0;
  double linear_mps = 0.0, angular_radps = 0.0;
  double battery_v = 0.0;
  bool left_stalled = false, right_stalled = false, motors_enabled = false;
  // The newest SIP's sonar readings (the transducers fired since the one before), placed on the
  // P3-AT's rings; readings of transducers it does not have are left out.
  std::vector<SonarReading> sonar;
  std::int64_t sips = 0;
  std::optional<RobotConfig> config;  // once the robot has answered CONFIG
};

class BaseLink {
 public:
  explicit BaseLink(BaseLinkParams params)
      : params_(std::move(params)), top_linear_mps_(params_.max_linear_mps), top_angular_radps_(params_.max_angular_radps) {}

  // The transport is up (again): starts the handshake.
  Bytes connected(std::int64_t now_us);
  // The transport went down.
  void disconnected();
  // Bytes from the robot; returns what to send. Sets *sip_received when a SIP was decoded.
  Bytes receive(const std::uint8_t* data, std::size_t size, std::int64_t now_us, bool* sip_received = nullptr);
  Bytes receive(const Bytes& data, std::int64_t now_us, bool* sip_received = nullptr) {
    return receive(data.data(), data.size(), now_us, sip_received);
  }
  // Call often (every 50 ms or so): handshake retries, motion commands, keep-alive, the stale stop.
  Bytes tick(std::int64_t now_us);
  // A velocity command, acted on for `valid_for_us` from now (the rest of its life: the timeout less
  // its age), then a stop; negative: command_timeout_s. Returns false, and changes nothing, for NaN
  // or infinite values; clamps the rest.
  bool setCommand(double linear_mps, double angular_radps, std::int64_t now_us, std::int64_t valid_for_us = -1);
  // Stop, motors off, CLOSE.
  Bytes shutdown();

  LinkState state() const { return state_; }
  const BaseLinkParams& params() const { return params_; }
  const BaseReport& report() const { return report_; }
  bool linkLost(std::int64_t now_us) const;
  // When tick() must run for the stop on stale commands to go out on time: the caller ticks at its
  // own pace, and also as soon as this comes. None while no command is pending.
  std::optional<std::int64_t> staleStopDueUs() const;
  const ParserCounters& parserCounters() const { return parser_.counters(); }
  std::int64_t rejectedCommands() const { return rejected_commands_; }

 private:
  Bytes send(Bytes bytes, std::int64_t now_us);
  Bytes motionCommands(double linear_mps, double angular_radps, std::int64_t now_us);

  BaseLinkParams params_;
  PacketParser parser_;
  LinkState state_ = LinkState::kDisconnected;
  std::int64_t state_since_us_ = 0;
  std::int64_t last_sent_us_ = 0;
  std::int64_t last_sip_us_ = 0;
  std::optional<RobotParams> robot_;
  std::optional<OdometryIntegrator> odometry_;
  double commanded_v_ = 0.0, commanded_w_ = 0.0;
  std::int64_t command_until_us_ = -1;  // the command is acted on up to this time
  bool stopped_for_staleness_ = true;
  std::int64_t rejected_commands_ = 0;
  double top_linear_mps_, top_angular_radps_;  // the configured limits, lowered to the robot's own
  BaseReport report_;
};

}  // namespace poleguard::p2os
