#pragma once
// poleguard_teleop's core (issue 17): a person's wish to move, from the keyboard of a terminal or a
// Linux joystick, as the speeds of a VELOCITY_REQUEST. Only the controller turns it into a command,
// through its safety layer. Pure: bytes and joystick events in, speeds out; no clock, no LCM.
//
// The keyboard (a terminal gives no key releases, so keys set the wish, which stays until changed):
//   w or up: forward faster (or back slower)   s or down: back faster (or forward slower)
//   a or left: turn more left                   d or right: turn more right
//   space: stop (the wish zero: the robot is held at rest while teleop runs)   q: quit (teleop lets go)
// The joystick: the wish from two axes while the dead-man button is held; released, zero.
#include <cstdint>
#include <optional>
#include <string>

namespace poleguard {

struct TeleopLimits {
  double max_linear_mps = 0.2, max_angular_radps = 1.0;  // the wish never exceeds these
  double linear_step_mps = 0.05, angular_step_radps = 0.25;  // one key press changes it this much
};

struct Wish {
  double linear_mps = 0.0, angular_radps = 0.0;
};

enum class Key : std::int8_t { kForward, kBack, kLeft, kRight, kStop, kQuit };

// Bytes from a terminal in raw mode to keys: letters (either case), space, and the arrows' escape
// sequences (ESC [ A..D, or ESC O A..D). Anything else is ignored.
class KeyDecoder {
 public:
  std::optional<Key> feed(std::uint8_t byte);

 private:
  int escape_ = 0;  // 0: none; 1: ESC seen; 2: ESC [ or ESC O seen
};

// The keyboard's wish after `key`; each step within the limits, and a step across zero stops at zero.
Wish afterKey(Wish wish, Key key, const TeleopLimits& limits);

// A Linux joystick (linux/joystick.h's js_event, without the header): axes -32767..32767, buttons
// 0/1. Axis up (negative) is forward, left (negative) turns left.
struct JoystickEvent {
  std::uint8_t type = 0;  // 1 button, 2 axis; | 0x80 for the initial state the driver reports
  std::uint8_t number = 0;
  std::int16_t value = 0;
};

struct JoystickMapping {
  int linear_axis = 1, angular_axis = 0;  // a gamepad's left stick
  int deadman_button = 4;                 // the left shoulder button of common gamepads
  double dead_zone = 0.1;                 // a stick this near its centre (share of full) is at rest
};

class JoystickState {
 public:
  explicit JoystickState(JoystickMapping mapping) : mapping_(mapping) {}
  void apply(const JoystickEvent& event);
  bool deadmanHeld() const { return deadman_; }
  // The stick's wish while the dead-man button is held, zero otherwise.
  Wish wish(const TeleopLimits& limits) const;

 private:
  JoystickMapping mapping_;
  double linear_ = 0.0, angular_ = 0.0;  // -1..1, forward and left positive
  bool deadman_ = false;
};

// The line shown under the keys: what was asked, what the controller commands, and why.
std::string verdictLine(const Wish& asked, double command_linear_mps, double command_angular_radps,
                        const std::string& reason_text, bool deadman_released);

}  // namespace poleguard
