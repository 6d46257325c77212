#pragma once
// A scripted operator for guard-mode scenarios (issue 17): what a person on a joystick or a planner
// would ask, step by step in simulated time. The simulator publishes it as VELOCITY_REQUEST before
// each frame, stamped and signed on the simulated clock, so that a lockstep run is the same every
// time; the controller follows it through its safety layer. A YAML file:
//   source: script        # the request's source name
//   priority: 1
//   hold_s: 0.2           # each request holds this long (it is renewed every frame)
//   steps:                # in order; after the last, nothing is asked (the operator lets go)
//     - {until_s: 25, linear_mps: 0.2, angular_radps: 0.0}
//   goal: {x_m: 4.0, y_m: 1.0, heading_deg: 90, tolerance_m: 0.25}   # or instead: GOAL, in the
//                         # odometry frame (the start pose's: x ahead, y left), sent every frame
#include <optional>
#include <string>
#include <vector>

namespace poleguard {

struct RequestStep {
  double until_s = 0.0;  // this step's wish holds until then (from the last step's until_s)
  double linear_mps = 0.0, angular_radps = 0.0;
};

struct ScriptedGoal {
  double x_m = 0.0, y_m = 0.0;
  std::optional<double> heading_rad;
  double tolerance_m = 0.0;  // 0: the controller's
};

struct OperatorScript {
  std::string source = "script";
  int priority = 1;
  double hold_s = 0.2;
  std::vector<RequestStep> steps;
  std::optional<ScriptedGoal> goal;
  // The wish at t seconds into the run; none after the last step.
  std::optional<RequestStep> at(double t_s) const;
};

// Throws ConfigError naming the file and the key: neither steps nor a goal, until_s not increasing,
// speeds not finite or over 2 m/s and 10 rad/s, hold_s outside (0, 2] s.
OperatorScript loadOperatorScript(const std::string& path);

}  // namespace poleguard
