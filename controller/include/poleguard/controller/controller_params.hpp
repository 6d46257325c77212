#pragma once
// Every parameter of the controller's chain (controller.yaml's keys, controller_config.cpp): the
// paper's law, the guard (near memory or local map with the motion check), the stuck recovery and
// the rate limits.
#include "poleguard/controller/goal_planner.hpp"
#include "poleguard/controller/guard_zones.hpp"
#include "poleguard/controller/local_map.hpp"
#include "poleguard/controller/motion_check.hpp"
#include "poleguard/controller/near_memory.hpp"
#include "poleguard/controller/open_side.hpp"

namespace poleguard {

struct ControllerParams {
  // wander: the paper's law drives. guard: the request in force (VELOCITY_REQUEST, by priority, each
  // holding for its hold time) drives, through the zones and the motion check; none in force: rest.
  ControlMode mode = ControlMode::kWander;
  GuardZones guard;
  GoalParams goal;
  double request_max_hold_s = 0.5;  // a request asking to hold longer is refused
  // The box looked at, ground frame (x forward, y left), metres.
  // The paper's box is y in [-0.25, 0.25]: exactly the robot's width, so that an object just beside
  // its path is never in it and the robot brushes it; 10 cm of margin on each side.
  double box_x_min_m = 0.0, box_x_max_m = 1.0, box_y_min_m = -0.35, box_y_max_m = 0.35;
  double max_linear_mps = 0.2;       // the paper's normal speed (high-speed test: 0.8)
  double max_angular_radps = 2.8;    // (high-speed test: 5.6)
  double linear_gain_per_s = 0.2;    // c1: v = c1 * (distance to the nearest occupied cell - stop_distance_m)
  // Where v reaches 0: the nearest cells the camera still sees are about 0.4 m off, and a robot still
  // doing c1 * 0.4 there (0.32 m/s at high speed) cannot turn away in time. 0: the paper's v = c1 d.
  double stop_distance_m = 0.3;
  double angular_gain_per_s = 6.0;   // c2: |w| = c2 * |angle of the occupied cells' centroid|
  double min_avoid_angular_radps = 0.5;  // an obstacle dead ahead still turns the robot (high_speed: 1.5)
  // The guard's choice instead of a turning wish it cannot have: turning in place the wish's way
  // counts as this much nearer to the wish (0, the default: speed lost weighs as much as anything;
  // 1.0: before anything that still drives on). At high_speed 1.0 was faster (60.6 % of the top
  // speed on seeds 2400-2499) but met more people (crowd and mixed: 15 contacts against 9 at 0).
  double in_place_turn_discount = 0.0;
  // Instead of a wish it cannot have, the guard creeps straight on no slower than this share of the
  // top speed (slower makes no way: backing off and turning does).
  double straight_creep_min_share = 0.25;
  // Instead of a turning wish it cannot have, turning the other way counts this much farther from the
  // wish (speed lost: 2 for the whole top speed; backing off: 1.5 more).
  double other_way_cost = 0.5;
  // Which way to turn, when a turn starts: away from the centroid of the occupied cells up to this far
  // ahead and to each side (the box included), so that the robot does not turn into a wall it drives
  // along; 0: away from the box's centroid only (the paper).
  double turn_side_look_m = 1.5;
  // With the map: a turn starts toward the side whose free floor reaches clearly farther (openSide),
  // and only where neither does, away from the centroid as above. false: the centroid alone.
  bool turn_side_open = true;
  OpenSideParams open_side;
  double linear_accel_mps2 = 0.6;    // rate limits on the command
  double angular_accel_radps2 = 6.0;
  double blind_invalid_ratio = 0.4;  // tau_v
  double blind_stop_s = 0.3;         // stand still this long before turning blind
  double blind_turn_radps = 1.0;
  // A blind turn, once begun, goes on until the ratio has fallen back and it has turned this far (by
  // the commands it gave): what filled the blind spot was just ahead, and only once it is beside the
  // robot does driving forward not take a front corner into it; the camera cannot see it there
  // (closer than 0.45 m, outside the 57 degree view). 0: stop turning as the ratio falls (the paper).
  double blind_turn_min_rad = 1.3;
  // With the guard on the map: after the blind stop, back off first (into space the robot drove
  // through, at backoff_mps) by blindBackOffM, so that the turn in place does not sweep a front corner
  // into what fills the view: it may stand anywhere beyond the front, and the corners reach farther
  // (a person standing 0.1 m ahead was hit 40 deg into the turn). false: turn at once (the paper).
  bool blind_back_off = true;
  double stale_after_s = 0.2;
  // Before a command is given, its sweep is checked against the cells seen near the robot in the
  // last seconds (NearMemory): one that would touch one turns in place, or goes straight, or holds
  // still instead. false: the paper's law alone.
  bool guard_sweep = true;
  NearMemoryParams near_memory;
  // The guard's map and check: true, the local map on odometry with the braking sweep of the
  // footprint (MotionCheck); false, the near memory of the last seconds (what shipped before the map).
  bool use_local_map = true;
  LocalMapParams local_map;
  // The law's box and turn side over the current grid and, where the frame saw nothing, what the map
  // remembers (true; with the guard and the map on), or over the current grid alone.
  bool law_sees_map = true;
  MotionCheckParams motion_check;
  // Held still by the check this long with nothing admissible: turning in place through unseen (never
  // occupied) space is allowed, the robot's last resort.
  double trapped_after_s = 1.5;
  double escape_back_max_s = 1.5;   // backing goes on until a turn in place is admissible, at most this long
  double escape_turn_min_s = 0.6;   // a turn in place chosen by the check goes on at least this long
  double escape_turn_radps = 1.5;   // and turns this fast
  double frame_period_s = 1.0 / 30.0;  // the step the rate limits allow before any earlier command
  // Odometry (BASE_STATE) moves the local map by the robot's measured motion; older than this, or
  // none, and the commands given stand in for it.
  double odometry_max_age_s = 0.5;
  // Stuck: commanded at least stuck_min_command_mps for stuck_after_s while the wheels measure under
  // stuck_max_speed_mps (or stall). Then back off along the way it came for backoff_s (unless the
  // memory holds something behind), and turn in place recover_turn_rad away from what it remembers.
  bool recover_when_stuck = false;
  double stuck_after_s = 0.6;
  double stuck_min_command_mps = 0.05;
  double stuck_max_speed_mps = 0.02;
  double backoff_mps = 0.1;
  double backoff_s = 0.8;
  double recover_turn_rad = 1.0;
};

// How far a blind back-off goes: from the footprint's front to its corners' turning circle, grown by
// the check's margin (0.15 m for the 0.5 x 0.5 m footprint).
double blindBackOffM(const ControllerParams& params);
// Whether the law backs off before a blind turn: only with the guard on the map, which lets it back
// only into driven space.
bool backsOffWhenBlind(const ControllerParams& params);

}  // namespace poleguard
