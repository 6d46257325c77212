#pragma once
// Goal mode's planner (issue 17): a way from the robot to a goal through the local map, and the wish
// that follows it. The way is the cheapest through the map's cells (8-connected) for the robot's
// centre: cells within inflate_m of anything occupied or heard are closed, unseen floor costs
// unknown_cost times as much as seen floor. When the goal lies outside the window, or where the way
// cannot reach, the way goes to the reachable cell that leaves the least (the way so far plus the
// straight line on). The wish turns toward a point lookahead_m along the way and slows as it turns;
// the guard then makes it safe, as any request. Pure: no clock.
#include <optional>
#include <vector>

#include "poleguard/controller/local_map.hpp"

namespace poleguard {

struct GoalParams {
  double tolerance_m = 0.25;            // reached within this of the goal (a goal may ask for its own)
  double heading_tolerance_rad = 0.15;  // and turned to its heading within this, if it has one
  // The centre keeps inflate_m off anything held: half the footprint's width, the guard's margin and
  // its stop zone, and 5 cm (nearer, the guard stops it); and prefers keep_off_m, a metre nearer
  // costing up to near_cost more.
  double inflate_m = 0.45;
  double goal_inflate_m = 0.30;  // within inflate_m of the goal, only this: the footprint's half width and margin
  double keep_off_m = 0.8;
  double near_cost = 3.0;
  double unknown_cost = 1.5;            // a metre through unseen floor counts this many
  double unknown_closed_within_m = 1.0;  // and unseen floor this near the robot's centre is closed
  double lookahead_m = 0.6;
  double speed_share = 1.0;             // of the profile's top speed
  double turn_in_place_rad = 0.9;       // the way's direction this far off the heading: turn in place first
  double turn_gain_per_s = 2.0;         // turning toward it at this rate a radian off (at most the profile's)
  double blocked_after_s = 15.0;        // the way no shorter by 0.1 m for this long: blocked
  double goal_closed_after_s = 2.0;     // the goal itself closed (occupied or next to it) this long: blocked,
  double goal_judged_within_m = 2.0;    // judged so only from this near (the camera's noise grows with range)
};

struct GoalPath {
  std::vector<std::pair<double, double>> points;  // odometry frame, from the robot's cell to the end
  double length_m = 0.0;                          // along the cells, unknown counted as seen
  bool reaches_goal = false;                      // ends at the goal's cell (else nearest the goal)
};

// The way from `from` toward (gx, gy); none when the robot's own cell is walled in all round.
std::optional<GoalPath> planToGoal(const LocalMap& map, const Pose2& from, double gx, double gy, const GoalParams& p);

// Whether the goal's cell is closed to the robot's centre (within goal_inflate_m of something held).
bool goalClosed(const LocalMap& map, double gx, double gy, const GoalParams& p);

struct GoalWish {
  double linear_mps = 0.0, angular_radps = 0.0;
  double target_x = 0.0, target_y = 0.0;  // the point on the way it turns toward
};
// Along the way at up to max_linear_mps; slower within a metre of the goal, turning in place when
// the way's direction is far off the heading.
GoalWish followPath(const GoalPath& path, const Pose2& robot, double gx, double gy, double max_linear_mps,
                    double max_angular_radps, const GoalParams& p);

}  // namespace poleguard
