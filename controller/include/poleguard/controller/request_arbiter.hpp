#pragma once
// Issue 17, first step: which motion request is in force. Joysticks, planners and scripts send
// VELOCITY_REQUEST, each under a source name with a priority (teleop over planner); the controller
// follows the one in force through its safety layer, and only its own command reaches the base.
// A request holds for its hold time and no longer: a source that stops sending stops counting, so
// a dead joystick stops the robot. Pure: time comes in as an argument.
#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace poleguard {

struct MotionRequest {
  std::string source;     // who asks: "teleop", "planner"
  int priority = 0;       // higher wins
  std::int64_t utime = 0; // when it was sent, microseconds
  double linear_mps = 0.0, angular_radps = 0.0;
  double hold_s = 0.0;    // it lapses this long after utime
};

struct ArbiterLimits {
  double max_linear_mps = 0.2, max_angular_radps = 2.8;  // the profile's: no request goes faster
  double max_hold_s = 0.5;                               // a longer hold is refused
  double max_future_s = 0.1;                             // a request stamped later than now + this is refused
};

class RequestArbiter {
 public:
  explicit RequestArbiter(ArbiterLimits limits) : limits_(limits) {}

  // Takes a request at now_us, or says why not ("" when taken): a name, finite speeds, a hold in
  // (0, max_hold_s], not from the future, not older than that source's last.
  std::string offer(const MotionRequest& request, std::int64_t now_us);
  // The request in force at now_us, its speeds within the limits: of those still holding, the
  // highest priority, and of equal ones the newest. None when every request has lapsed.
  std::optional<MotionRequest> inForce(std::int64_t now_us) const;

 private:
  ArbiterLimits limits_;
  std::map<std::string, MotionRequest> latest_;  // by source
};

}  // namespace poleguard
