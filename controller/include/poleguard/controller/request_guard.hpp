#pragma once
// Guard mode's safety layer on a request (issue 17): a person's or a planner's wish to move, made
// safe on the local map before it becomes the controller's command. As Nav2's collision monitor
// does, by zones along the requested arc: what the map holds within stop_m of the grown outline
// stops it; within slowdown_m it goes at slowdown_share; and it never goes faster than reaching the
// nearest of them in time_to_collision_s (the approach). The result must then pass the motion check
// (the same sweep the wander mode's guard uses); if it does not, a nearby arc that does is taken,
// turning at most steer_max_radps off the request (around), else forward motion stops and only the
// request's turn in place is kept, if that is clear. Pure: time does not enter.
#include <string>

#include "poleguard/controller/controller_views.hpp"
#include "poleguard/controller/guard_zones.hpp"
#include "poleguard/controller/map_guard.hpp"
#include "poleguard/controller/motion_check.hpp"

namespace poleguard {


// How far the grown outline (footprint plus margin_m) can follow the arc (v, w) from `pose` before
// it touches an occupied, heard or possibly walked-into cell: path length of the centre, or of the
// outline's corner turning in place; look_ahead_m when nothing is met. Unknown floor does not end
// it (the camera sees the floor ahead from 0.6 m; the motion check keeps out of unknown floor near).
struct ArcClearance {
  double distance_m = 0.0;
  SweepVerdict what;  // what ends it (kNone: nothing within look_ahead_m)
};
ArcClearance clearanceAlong(const LocalMap& map, const Pose2& pose, double v, double w, double margin_m,
                            double look_ahead_m);

// The command for a request (speeds already within the profile) as the robot is seen now. The
// reason is kRequested (as asked), kGuardSlow (slowdown zone or approach), kGuardAround or
// kGuardStop, with the detail saying what is where. `around_offset_rad`: how far the guard has
// turned the robot off the request's heading so far (left positive); going around turns it no
// farther than zones.around_max_rad either way (a wall is not followed: the robot stops at it).
struct GuardedRequest {
  VelocityCommand command;
  SweepVerdict blocker;  // what stopped or slowed it, where (kNone: nothing)
};
GuardedRequest guardRequest(double request_v, double request_w, const GuardView& view, const GuardZones& zones,
                            const MotionCheckParams& check, double around_offset_rad = 0.0);

}  // namespace poleguard
