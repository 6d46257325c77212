#pragma once
// poleguard_base_driver as a node on a bus (process_node.hpp): VELOCITY_COMMAND in, P2OS to the
// Pioneer over a serial port or TCP (a device the bus watches), BASE_STATE out. Live only.
#include <cstdint>
#include <memory>
#include <string>

#include "poleguard/base_driver/base_driver_config.hpp"
#include "poleguard/base_driver/base_link.hpp"
#include "poleguard/base_driver/command_intake.hpp"
#include "poleguard/common/process_node.hpp"

namespace poleguard {

class WarningLimiter;

// Where the robot is: a serial port, else a MobileSim-compatible TCP server.
struct Endpoint {
  std::string serial_port;
  int baud = 9600;
  std::string tcp_host = "127.0.0.1";
  int tcp_port = 8101;
  int open() const;  // throws std::runtime_error naming the port or address
  std::string describe() const;
};
// The config's endpoint with the flags' overrides (empty or 0: not given); `tcp` is host:port.
// Throws std::invalid_argument on a malformed --tcp.
Endpoint endpointOf(const BaseDriverConfig& config, const std::string& serial, int baud, const std::string& tcp);

class BaseDriverProcess : public ProcessNode {
 public:
  // Refuses to start without the bus key (auth::readKeyFile throws): nothing unauthenticated ever
  // reaches the wheels.
  BaseDriverProcess(const BaseDriverConfig& config, Endpoint endpoint);
  ~BaseDriverProcess() override;

  void attach(Bus& bus) override;
  // Connects when due, ticks the link (keep-alive, the command, the stale stop), publishes
  // BASE_STATE every state_period_s while the link is down.
  void tick(std::int64_t now_us) override;
  // No longer than the next thing due: a tick of the link, its stale stop, a state to publish.
  int tickPeriodMs() const override;
  std::string state(std::int64_t) const override { return p2os::toString(link_.state()); }
  ProcessCounters counters() const override { return counters_; }
  // Stops the robot, disables the motors and closes the session.
  void finish(std::int64_t now_us) override;

 private:
  void onCommand(const void* data, int size);
  void onRobotReadable();
  void dropLink(const std::string& why);
  void publishState();
  void warn(const std::string& what);

  Endpoint endpoint_;
  std::int64_t state_period_us_;
  p2os::BaseLink link_;
  CommandIntake intake_;
  ProcessCounters counters_;
  Bus* bus_ = nullptr;
  int fd_ = -1;
  bool announced_ = false;
  int accepted_this_delivery_ = 0;
  std::int64_t next_connect_us_ = 0, next_tick_us_ = 0, last_state_us_ = 0, last_sip_wall_us_ = 0;
  std::unique_ptr<WarningLimiter> warnings_;
};

}  // namespace poleguard
