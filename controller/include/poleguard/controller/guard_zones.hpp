#pragma once
// Guard mode's zones along a request's arc (request_guard.hpp; controller.yaml's guard section).
#include <cstdint>

namespace poleguard {

struct GuardZones {
  double stop_m = 0.10;               // clearance along the arc under which forward motion stops
  double slowdown_m = 0.40;           // under which the request goes at slowdown_share of its speed
  double slowdown_share = 0.5;
  double time_to_collision_s = 1.5;   // never faster than reaching what is ahead in this long
  double look_ahead_m = 2.5;          // the arc is followed this far (path length)
  double steer_max_radps = 1.0;       // around: at most this much turn off the request
  double around_max_rad = 0.6;        // and the heading at most this far off the request's, all told
  // Gone around and clear again: turned back toward the request's heading at this rate a radian off
  // (at most steer_max_radps), until within heading_back_within_rad, where that way is as clear.
  double heading_back_per_s = 1.0;
  double heading_back_within_rad = 0.05;
  // Looking again: held in the stop zone this long by something the camera cannot see from where
  // the robot stands (nearer than its floor: someone who stepped in front and has gone leaves cells
  // only the camera clears), it backs off through space it drove, look_back_m at look_back_mps, to
  // see there again; stopped again by what is still there, it does not look again at it.
  double look_again_after_s = 1.0;    // 0: never look again
  double look_back_m = 0.45;          // the camera sees the floor from about 0.6 m ahead
  double look_back_mps = 0.1;
};

// What the controller follows: the paper's law (wander), or the request in force through the guard.
// goal: to a point (GOAL) by the goal planner, its wish through the same guard.
enum class ControlMode : std::int8_t { kWander, kGuard, kGoal };

}  // namespace poleguard
