#pragma once
// The controller's core (paper section IV-D): from the obstacle grid and the validity ratio of one
// depth frame to a velocity command. No LCM, no clock: time comes in as an argument.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "poleguard/controller/local_map.hpp"
#include "poleguard/controller/motion_check.hpp"
#include "poleguard/controller/near_memory.hpp"

namespace poleguard {

// The grid as the controller needs it (OBSTACLE_GRID's fields).
struct GridView {
  double cell_size_m = 0.125;
  double x_min_m = 0.0;
  double y_min_m = -2.5;
  int num_x = 0;
  int num_y = 0;
  std::vector<std::uint8_t> cells;  // flags, index ix * num_y + iy
  std::int64_t utime = 0;           // source frame
  std::int64_t seq = 0;
};

// BASE_STATE as the controller needs it: the wheels' odometry (odometry frame) and whether they stall.
struct OdometryView {
  double x_m = 0.0, y_m = 0.0, theta_rad = 0.0;
  double linear_mps = 0.0, angular_radps = 0.0;  // measured
  bool stalled = false;
  std::int64_t utime = 0;  // when the base's status was read
};

// How the robot moved from odometry reading a to b, in a's frame (forward, left, turned the short way).
Motion motionBetween(const OdometryView& a, const OdometryView& b);

struct ValidityView {
  double invalid_ratio = 0.0;
  std::int64_t utime = 0;  // source frame
  std::int64_t seq = 0;
};

enum class CommandReason : std::int8_t {
  kCruise = 0,     // box clear
  kAvoid = 1,      // obstacle in the box: slow down and turn away
  kBlindStop = 2,  // too much invalid depth: stopping
  kBlindTurn = 3,  // too much invalid depth: turning in place
  kStale = 4,      // inputs missing, old or from different frames
  kStop = 5,       // stopped on request or at shutdown
  kRecover = 6,    // stuck (commanded motion, none measured): backing off, then turning away
};
const char* toString(CommandReason reason);

struct VelocityCommand {
  double linear_mps = 0.0;
  double angular_radps = 0.0;  // positive turns left
  CommandReason reason = CommandReason::kStop;
  std::int64_t utime = 0;  // source frame (0 when there is none)
  std::int64_t seq = 0;
  std::string detail;
};

struct ControllerParams {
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
  double min_avoid_angular_radps = 0.5;  // an obstacle dead ahead still turns the robot
  // Which way to turn, when a turn starts: away from the centroid of the occupied cells up to this far
  // ahead and to each side (the box included), so that the robot does not turn into a wall it drives
  // along; 0: away from the box's centroid only (the paper).
  double turn_side_look_m = 1.5;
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
  double stale_after_s = 0.2;
  // Before a command is given, its sweep is checked against the cells seen near the robot in the
  // last seconds (NearMemory): one that would touch one turns in place, or goes straight, or holds
  // still instead. false: the paper's law alone.
  bool guard_sweep = true;
  NearMemoryParams near_memory;
  // The guard's map and check: true, the local map on odometry with the braking sweep of the
  // footprint (MotionCheck); false, the near memory of the last seconds.
  bool use_local_map = false;
  LocalMapParams local_map;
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

// Occupied cells (obstacle or pole) whose centre lies in the box.
struct BoxOccupancy {
  int occupied_cells = 0;
  double nearest_m = 0.0;        // from the origin to the nearest point of the nearest occupied cell
  double centroid_angle_rad = 0.0;  // of the occupied cells' centres, positive to the left
};
BoxOccupancy occupancyInBox(const GridView& grid, const ControllerParams& params);

class Controller {
 public:
  explicit Controller(ControllerParams params)
      : params_(params),
        memory_(params.near_memory),
        map_(params.local_map, {params.near_memory.centre_behind_origin_m, params.near_memory.half_length_m,
                                params.near_memory.half_width_m}) {}
  const LocalMap& localMap() const { return map_; }
  const Pose2& pose() const { return pose_; }
  // The frame (utime, seq) the map and pose are as of.
  std::pair<std::int64_t, std::int64_t> mappedFrame() const { return mapped_frame_; }

  void onGrid(GridView grid, std::int64_t now_us);
  void onValidity(ValidityView validity, std::int64_t now_us);
  // The base's odometry: the robot's measured motion, and whether it moves at all.
  void onOdometry(const OdometryView& odometry);
  // The command for now: the control law on the newest frame whose grid and validity ratio have both
  // arrived, if that was within stale_after_s; otherwise a zero command with reason kStale.
  VelocityCommand update(std::int64_t now_us);
  // True when a frame's grid and validity have both arrived since the last update() (one command a frame).
  bool newFrameReady() const;
  // Why update() would give a stale-input stop now, or an empty string if the inputs are usable.
  std::string staleness(std::int64_t now_us) const;

  bool turning() const { return turn_direction_ != 0; }
  int turnDirection() const { return turn_direction_; }
  const ControllerParams& params() const { return params_; }

 private:
  VelocityCommand lawFor(const GridView& grid, const ValidityView& validity, std::int64_t now_us);
  VelocityCommand rateLimited(VelocityCommand wanted, std::int64_t now_us);
  // The wanted command, or the nearest one whose sweep touches nothing remembered.
  VelocityCommand guarded(VelocityCommand wanted, std::int64_t now_us);
  VelocityCommand guardedByMemory(VelocityCommand wanted) const;
  VelocityCommand guardedByMap(VelocityCommand wanted, std::int64_t now_us);
  // Whether (v, w) from here sweeps nothing the map holds.
  SweepVerdict sweepOf(double v, double w, bool unknown_ok = false) const;
  // The check of (v, w) as if the robot were already moving so: what holds once a switch is made
  // (a turn that opens only while the robot still backs would close again as soon as it turns).
  SweepVerdict sweepOnceMovingSo(double v, double w) const;
  // How the robot moved since the last update: by odometry when it is fresh, else by the commands.
  Motion motionSinceUpdate(std::int64_t frame_utime, std::int64_t now_us, double since_s);
  // The recovery's command while one is under way (stuck, or backing off, or turning away).
  std::optional<VelocityCommand> recovery(const GridView& grid, std::int64_t now_us, double since_s);

  ControllerParams params_;
  void matchInputs(std::int64_t now_us);

  std::optional<GridView> grid_;
  std::optional<ValidityView> validity_;
  std::int64_t grid_received_us_ = 0, validity_received_us_ = 0;
  // The newest frame with both inputs, and when its second input arrived.
  std::optional<std::pair<GridView, ValidityView>> matched_;
  std::int64_t matched_us_ = 0;
  std::int64_t last_commanded_seq_ = -1;
  // One bit of turning state: 0 none, +1 left, -1 right; kept until the box is clear.
  int turn_direction_ = 0;
  // Blind-spot handling: when the ratio first went above tau_v.
  std::optional<std::int64_t> blind_since_us_;
  bool blind_turn_begun_ = false;
  double blind_turned_rad_ = 0.0;  // since the blind turn began, integrating the commands given
  double last_linear_ = 0.0, last_angular_ = 0.0;
  // +1 (left) or -1: the way a turn starting now goes.
  int turnSide(const GridView& grid, const std::optional<BoxOccupancy>& box) const;
  std::optional<std::int64_t> last_update_us_;
  NearMemory memory_;
  LocalMap map_;
  Pose2 pose_;  // the robot's centre at the newest frame, odometry frame (by the commands without odometry)
  std::optional<std::int64_t> trapped_since_us_;
  std::pair<std::int64_t, std::int64_t> mapped_frame_{0, 0};
  // Once the check has had to back the robot off or turn it in place, it goes on doing so for a while
  // rather than taking the wish again each frame (creeping at an obstacle, then backing, by turns).
  enum class Escape { kNone, kBacking, kTurning } escape_ = Escape::kNone;
  std::int64_t escape_since_us_ = 0;
  int escape_direction_ = 1;
  std::optional<std::int64_t> escape_ended_us_;
  bool blind_now_ = false;  // the newest frame's validity ratio is over the limit
  std::optional<VelocityCommand> escaping(VelocityCommand wanted, std::int64_t now_us);
  std::optional<OdometryView> odometry_;            // the newest
  std::optional<OdometryView> odometry_at_update_;  // where the robot was, by odometry, at the last update
  std::optional<std::int64_t> stuck_since_us_;
  enum class Recovery { kNone, kBackingOff, kTurning } recovery_ = Recovery::kNone;
  std::int64_t recovery_since_us_ = 0;
  double recovery_turned_rad_ = 0.0;
  int recovery_direction_ = 1;
};

}  // namespace poleguard
