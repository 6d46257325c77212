# poleguard_controller. Every key is optional; these are the defaults (the paper's normal speeds).
profile: normal                # normal: 0.2 m/s, 2.8 rad/s; high_speed: 0.8 m/s, 5.6 rad/s
mode: wander                   # wander: the paper's law drives; guard: the request in force (VELOCITY_REQUEST) drives, made safe;
                               # goal: to GOAL's point by the local map, through the same guard, how it goes on GOAL_STATUS
guard:                         # guard mode: zones along the requested arc, from the footprint grown by motion_check.margin_m
  stop_m: 0.10                 # something this near on the arc: forward motion stops (a turn in place asked for is kept if clear)
  slowdown_m: 0.40             # this near: at slowdown_share of the request's speed
  slowdown_share: 0.5
  time_to_collision_s: 1.5     # and never faster than reaching it in this long (the approach)
  look_ahead_m: 2.5            # the arc is followed this far
  steer_max_radps: 1.0         # the request's arc would touch something: a nearby one turning at most this much more or less (around), else stop
  around_max_deg: 34           # around turns the heading at most this far off the request's, all told (a wall is not followed)
  heading_back_per_s: 1.0      # gone around and clear: back toward the request's heading at this rate per radian off (0: stay)
  look_again_after_s: 1.0      # held by the stop zone this long: back off through driven space to see there again (0: never);
  look_back_m: 0.45            #   this far (the camera sees the floor from 0.6 m), at look_back_mps; what is still there is not looked at again
  look_back_mps: 0.1
  request_max_hold_s: 0.5      # a request asking to hold longer than this is refused (a dead source must stop the robot soon)
goal:                          # goal mode: the cheapest way through the local map for the robot's centre
  tolerance_m: 0.25            # reached within this (a GOAL may ask for its own)
  heading_tolerance_deg: 8.6   # and turned to its heading within this, if it has one
  inflate_m: 0.45              # the centre keeps this far from anything the map holds (half the width, margin, stop zone, 5 cm)
  goal_inflate_m: 0.30         # near the goal only this (the half width and margin): a goal beside a wall is reached
  keep_off_m: 0.8              # and prefers this far: nearer costs up to near_cost more a metre
  near_cost: 3.0
  unknown_cost: 1.5            # a metre through unseen floor counts this many
  unknown_closed_within_m: 1.0 # and unseen floor this near the robot is closed (the guard keeps out of it; farther, it is seen on the way)
  lookahead_m: 0.6             # the wish turns toward the way this far on
  speed_share: 1.0             # of the profile's top speed
  turn_in_place_deg: 51.6      # the way this far off the heading: turn in place first
  turn_gain_per_s: 2.0
  blocked_after_s: 15.0        # the way no shorter by 0.1 m this long: blocked (said why on GOAL_STATUS), at rest
  goal_closed_after_s: 2.0     # the goal itself in or next to something held this long: blocked...
  goal_judged_within_m: 2.0    # ...judged only from this near (far off, the camera's noise makes cells that are not there)
box:                           # the box looked at, ground frame (x forward, y left)
  x_min_m: 0.0
  x_max_m: 1.0
  y_min_m: -0.35               # the paper: -0.25, the robot's width exactly (it then brushes what is beside it)
  y_max_m: 0.35
# The profile sets these; a key given here overrides it.
# max_linear_mps: 0.2
# max_angular_radps: 2.8
# linear_gain_per_s: 0.2       # c1: v = c1 * distance to the nearest occupied cell
# linear_accel_mps2: 0.6
# angular_accel_radps2: 6.0
# min_avoid_angular_radps: 0.5 # an obstacle dead ahead still turns the robot (high_speed: 1.5)
angular_gain_per_s: 6.0        # c2: |w| = c2 * |angle of the occupied cells' centroid|, away from it
stop_distance_m: 0.3           # v = c1 (d - this): at rest this far from the nearest cell (0: the paper's v = c1 d)
turn_side_look_m: 1.5          # a turn goes away from the occupied cells this far around (0: the box's, the paper)
turn_side_open: true           # with the map: a turn starts toward the side whose free floor reaches clearly farther, else as above
open_side:                     # rays from the robot's centre over free and driven floor, ending at anything else
  max_ray_m: 3.0
  first_ray_rad: 0.26          # fanned from 15 deg off the heading...
  last_ray_rad: 1.57           # ...to 90 deg, each side
  rays: 6
  prefer_share: 0.25           # one side is open when its rays reach this share farther in all
blind_invalid_ratio: 0.4       # tau_v: above it, stop and turn in place
blind_stop_s: 0.3
blind_turn_radps: 1.0
blind_turn_min_rad: 1.3        # a blind turn, once begun, turns at least this far (75 deg): then what was ahead is beside
blind_back_off: true           # with the guard on the map: first back off (driven space) until the turning circle clears the front (0.15 m)
guard_sweep: true              # no command may sweep the footprint into what the map (or memory) holds
local_map:                     # what was seen around the robot, in the odometry frame (LOCAL_MAP)
  enabled: true                # false: the near memory of the last seconds instead (what shipped before the map)
  resolution_m: 0.05
  size_cells: 160              # an 8 m window, rolling with the robot
  recentre_after_m: 1.0
  clear_after_frames: 4        # an obstacle cell needs its floor seen this many frames to clear
  near_clear_range_m: 0.8      # not blind: unknown floor in view nearer than this is free (the 40 % rule)
  near_clear_in_front: false   # and the strip in front of the footprint outside the view (collided: off)
  law_sees_map: true           # the law's box and turn side also hold what the map remembers (nearer than the camera's floor, beside its view)
  start_disc_free: true        # the turning circle where the robot was put down is free
  turning_disc_free: true      # not blind: unknown cells of the turning circle are free
  turning_disc_ahead_free: false # not its crescent ahead of the front edge outside the view (in no image)
  mover_speed_mps: 1.0         # an obstacle seen on floor seen before came there: the floor out of view it could
  mover_reach_m: 0.15          #   walk to since (this + speed x age, at most reach_max) and not seen since
  mover_reach_max_m: 0.8       #   blocks the sweep check for memory_s; 0 speed: off
  mover_memory_s: 3.0
  mover_min_cells: 3           # arrivals wholly on obstacle grid cells in one bin_m square that make a sighting
  mover_bin_m: 0.25
  mover_fresh_s: 0.3           # within reach, floor seen since a sighting holds nobody for this long after (>= memory_s: for good)
  sonar_use_within_m: 1.2      # BASE_STATE's sonar: an echo nearer than this is kept out of until heard clear or seen; 0: off
  sonar_min_bearing_deg: 0     # transducers pointing less than this off ahead are not used (ahead is the camera's)
  poles_when_blind: false      # a blind frame's poles are what fills the view just ahead (the 40 % rule's), not mapped
  floor_behind_obstacle_share: 0.12 # floor this share of its range behind an obstacle on the line of sight is not seen (a face's bottom tau is floor to the detector: tau / sensor height); 0: off
motion_check:                  # a command's sweep: as now for the latency, the command for commit_s, then braking
  margin_m: 0.05
  latency_s: 0.15
  commit_s: 0.3
  linear_decel_mps2: 1.0
trapped_after_s: 1.5           # nothing admissible this long: turn in place through unseen (never occupied) space
in_place_turn_discount: 0.0    # a turning wish the guard refuses: turning in place its way comes this much nearer (1.0: faster, met more people)
straight_creep_min_share: 0.25 # instead of a refused wish, straight on no slower than this share of the top speed (slower makes no way)
other_way_cost: 0.5            # instead of a refused turning wish, turning the other way counts this much farther (2.5: no faster)
escape_turn_radps: 1.5         # the check's turns in place (out of a nook: back off, then turn) go this fast
near_memory:                   # the footprint (also the map's); without the map: cells seen near the robot lately
  centre_behind_sensor_m: 0.22 # the robot's turning centre, behind the sensor (the simulator's robot)
  robot_length_m: 0.5          # the footprint swept (a real P3-AT body: 0.63 x 0.51)
  robot_width_m: 0.5
  margin_m: 0.03               # kept clear beyond half a cell
  keep_s: 3.0                  # forgotten after this long unseen (at once where floor is seen)
  region_m: 1.2                # remembered this close to the robot's centre
  horizon_s: 0.4               # a command's arc is checked this far ahead
odometry_max_age_s: 0.5        # BASE_STATE moves the local map by the measured motion; older or none: the commands do (the near memory always goes by them)
recovery:                      # stuck: motion commanded, none measured (or stalled wheels)
  enabled: false               # off: measured worse on the tuning seeds so far
  stuck_after_s: 0.6           # that long, commanding at least...
  stuck_min_command_mps: 0.05  # ...this, while the wheels measure under...
  stuck_max_speed_mps: 0.02    # ...this: then
  backoff_mps: 0.1             # back off at this speed...
  backoff_s: 0.8               # ...for this long, the way it came (unless something is remembered there)
  turn_rad: 1.0                # and turn in place this far, away from what it remembers
stale_after_s: 0.2             # no grid or validity for this long: zero command
frame_period_s: 0.0333
lcm_url: ""
key_file: ""                   # the bus key commands are signed with; "" = $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key
stale_check_period_s: 0.05
status_period_s: 1.0
map_period_s: 0.2              # LOCAL_MAP this often (0: never)
clock: wall                    # wall, or message: time is the inputs' utime (lockstep simulation)
