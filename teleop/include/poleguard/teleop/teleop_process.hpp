#pragma once
// poleguard_teleop as a node on a bus (process_node.hpp): keys from a terminal (or any stream of
// bytes on stdin) and a Linux joystick in; VELOCITY_REQUEST (signed) out every 1/rate_hz, each
// holding hold_s; VELOCITY_COMMAND heard for the verdict line. A teleop that dies stops sending:
// its request lapses hold_s later and the controller stops the robot.
#include <functional>
#include <optional>
#include <string>

#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/process_node.hpp"
#include "poleguard/teleop/teleop_core.hpp"

namespace poleguard {

struct TeleopConfig {
  std::string source = "teleop";
  int priority = 10;       // over a planner's (1) and a script's
  double rate_hz = 20.0;
  double hold_s = 0.15;    // three requests' time: one lost does not stop the robot, a dead teleop soon does
  TeleopLimits limits;
  int keys_fd = 0;         // -1: no keyboard
  int joystick_fd = -1;    // an open /dev/input/js*, or -1
  JoystickMapping joystick;
};

class TeleopProcess : public ProcessNode {
 public:
  // `show`: where the verdict line goes (a terminal's status line), called when it changes.
  TeleopProcess(TeleopConfig config, auth::Signer signer, std::function<void(const std::string&)> show);

  void attach(Bus& bus) override;
  void tick(std::int64_t now_us) override;
  int tickPeriodMs() const override;
  std::string state(std::int64_t now_us) const override;
  ProcessCounters counters() const override { return counters_; }
  bool done() const override { return quit_; }
  // A zero request as the last word: the robot stops at once rather than when the request lapses.
  void finish(std::int64_t now_us) override;

 private:
  void readKeys();
  void readJoystick();
  void onCommand(const void* data, int size);
  void publish(const Wish& wish, double hold_s, std::int64_t now_us);
  Wish wish() const;

  TeleopConfig config_;
  auth::Signer signer_;
  std::function<void(const std::string&)> show_;
  Bus* bus_ = nullptr;
  KeyDecoder keys_;
  Wish key_wish_;
  std::optional<JoystickState> joystick_;
  bool quit_ = false, keys_closed_ = false;
  std::int64_t next_send_us_ = 0, seq_ = 0;
  ProcessCounters counters_;
  std::string last_line_;
};

}  // namespace poleguard
