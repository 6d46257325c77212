#pragma once
// The robot's side of P2OS, for tests and the simulator: the handshake with name, class and
// subclass, SIPs every 100 ms (with the rotational velocity after the sonar fields), motion within
// the model's top speeds and acceleration limits, motion commands dropped while the motors are off
// (as AMRISim and MobileSim do), stall flags, and the real robot's watchdog (it halts when no
// command has come for 2 s). Bytes in and out; time is an argument.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "poleguard/base_driver/p2os.hpp"

namespace poleguard::p2os {

struct EmulatorParams {
  std::string name = "poleguard-emulator";
  std::string robot_class = "Pioneer";
  std::string subclass = "p3at";
  double max_linear_mps = 0.6;  // MobileSim's p3at model
  double max_angular_radps = 0.75 * 3.0;
  double accel_mps2 = 0.3;
  double decel_mps2 = 0.6;
  double angular_accel_radps2 = 3.0;
  double watchdog_s = 2.0;
  double sip_period_s = 0.1;
  double battery_v = 12.5;
};

class EmulatedPioneer {
 public:
  explicit EmulatedPioneer(EmulatorParams params = {});

  // Bytes from the client; returns the bytes the robot answers with (handshake replies).
  Bytes receive(const std::uint8_t* data, std::size_t size, std::int64_t now_us);
  Bytes receive(const Bytes& data, std::int64_t now_us) { return receive(data.data(), data.size(), now_us); }
  // Moves the robot up to now; returns a SIP when one is due (session open).
  Bytes advance(std::int64_t now_us);

  // Told of a collision by the simulator: the wheels stall and the robot does not move.
  void setStalled(bool stalled) { stalled_ = stalled; }
  // Sonar fired (transducer index, range in metres), sent with the next SIP: each transducer's
  // newest reading, at most kMaxSonarPerSip of them (the oldest go).
  void hearSonar(int index, double range_m);
  static constexpr std::size_t kMaxSonarPerSip = 32;

  bool sessionOpen() const { return open_; }
  bool motorsEnabled() const { return motors_enabled_; }
  bool watchdogExpired() const { return watchdog_expired_; }
  // The truth, for tests: pose in metres and radians from the start, speeds as moving now.
  double xMetres() const { return x_mm_ / 1000.0; }
  double yMetres() const { return y_mm_ / 1000.0; }
  double thetaRadians() const { return theta_; }
  double linearMps() const { return v_mps_; }
  double angularRadps() const { return w_radps_; }
  const RobotParams& robotParams() const { return robot_; }
  const ParserCounters& parserCounters() const { return parser_.counters(); }
  int commandsReceived() const { return commands_received_; }
  // VEL, RVEL and VEL2 that came while the motors were off.
  int motionCommandsDropped() const { return motion_commands_dropped_; }

 private:
  Bytes handle(const Packet& packet, std::int64_t now_us);
  Bytes sip() const;
  void integrate(double dt_s);

  EmulatorParams params_;
  RobotParams robot_;
  PacketParser parser_;
  int sync_stage_ = 0;  // next SYNC expected: 0, 1, 2; 3 = handshake done
  bool open_ = false;
  bool motors_enabled_ = false;
  bool stalled_ = false;
  bool watchdog_expired_ = false;
  double target_v_mps_ = 0.0, target_w_radps_ = 0.0;
  double v_mps_ = 0.0, w_radps_ = 0.0;
  double x_mm_ = 0.0, y_mm_ = 0.0, theta_ = 0.0;
  std::int64_t last_command_us_ = 0;
  std::int64_t last_advance_us_ = -1;
  std::int64_t next_sip_us_ = 0;
  int commands_received_ = 0;
  int motion_commands_dropped_ = 0;
  std::vector<std::pair<std::uint8_t, std::uint16_t>> sonar_;  // heard since the last SIP, in range units
};

}  // namespace poleguard::p2os
