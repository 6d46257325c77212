#pragma once
// The controller's core: from the obstacle grid and validity ratio of each depth frame, and the base's
// odometry, to a velocity command, through a chain of units each in its own file:
//   FrameInputs (pairs a frame's grid and ratio; staleness as a value)
//   → StuckRecovery (commanded motion, none measured: back off, turn away; opt-in)
//   → PaperLaw (the wish: cruise, avoid, blind stop, blind turn)
//   → the guard: MapGuard on the LocalMap (use_local_map) or guardByMemory on the NearMemory
//   → RateLimiter.
// In guard mode (issue 17) the request in force (RequestArbiter) stands in for the law's wish, and
// guardRequest (the zones, the motion check, around or stop) for the guard.
// No LCM, no clock: time comes in as an argument.
#include <cstdint>
#include <optional>
#include <utility>

#include "poleguard/controller/controller_params.hpp"
#include "poleguard/controller/controller_views.hpp"
#include "poleguard/controller/frame_inputs.hpp"
#include "poleguard/controller/goal_planner.hpp"
#include "poleguard/controller/local_map.hpp"
#include "poleguard/controller/map_guard.hpp"
#include "poleguard/controller/near_memory.hpp"
#include "poleguard/controller/paper_law.hpp"
#include "poleguard/controller/rate_limiter.hpp"
#include "poleguard/controller/request_arbiter.hpp"
#include "poleguard/controller/request_guard.hpp"
#include "poleguard/controller/stuck_recovery.hpp"

namespace poleguard {

// A goal (GOAL's fields): a point in the odometry frame, optionally a heading there.
struct GoalSpec {
  std::string source;
  std::int64_t seq = 0;
  double x_m = 0.0, y_m = 0.0;
  std::optional<double> heading_rad;
  double tolerance_m = 0.0;  // 0: GoalParams::tolerance_m
};

// How the goal goes (GOAL_STATUS's fields).
struct GoalStatus {
  enum class State : std::int8_t { kNone = 0, kActive = 1, kReached = 2, kBlocked = 3 } state = State::kNone;
  GoalSpec goal;
  double distance_m = 0.0, path_m = -1.0, progress = 0.0, elapsed_s = 0.0;
  std::string reason;
};

class Controller {
 public:
  explicit Controller(ControllerParams params);
  const LocalMap& localMap() const { return map_; }
  const Pose2& pose() const { return pose_; }
  // The frame (utime, seq) the map and pose are as of.
  std::pair<std::int64_t, std::int64_t> mappedFrame() const { return mapped_frame_; }

  void onGrid(GridView grid, std::int64_t now_us) { inputs_.onGrid(std::move(grid), now_us); }
  void onValidity(ValidityView validity, std::int64_t now_us) { inputs_.onValidity(validity, now_us); }
  // The base's odometry: the robot's measured motion, and whether it moves at all.
  void onOdometry(const OdometryView& odometry) { odometry_ = odometry; }
  // The base's sonar: heard into the local map at the next update, placed by their odometry.
  void onSonar(SonarView sonar);
  // A VELOCITY_REQUEST's wish (guard mode follows the one in force); "" when taken, else why not.
  std::string onRequest(const MotionRequest& request, std::int64_t now_us) { return arbiter_.offer(request, now_us); }
  std::optional<MotionRequest> requestInForce(std::int64_t now_us) const { return arbiter_.inForce(now_us); }
  // Guard mode, between frames: a stop at once when the robot was commanded to move and no request
  // is in force any more (its source stopped sending); nothing otherwise.
  std::optional<VelocityCommand> stopIfRequestLapsed(std::int64_t now_us);
  // A GOAL (goal mode drives to it): "" when taken (or the same again, which changes nothing), else
  // why not.
  std::string onGoal(const GoalSpec& goal, std::int64_t now_us);
  const GoalStatus& goalStatus() const { return goal_status_; }
  // The command for now: the chain on the newest frame whose grid and validity ratio have both
  // arrived, if that was within stale_after_s; otherwise a zero command with reason kStale.
  VelocityCommand update(std::int64_t now_us);
  // True when a frame's grid and validity have both arrived since the last update() (one command a frame).
  bool newFrameReady() const { return inputs_.newFrameReady(); }
  // Why update() would give a stale-input stop now; nothing when the inputs are usable.
  std::optional<Staleness> staleness(std::int64_t now_us) const { return inputs_.staleness(now_us); }

  bool turning() const { return law_.turnDirection() != 0; }
  int turnDirection() const { return law_.turnDirection(); }
  const ControllerParams& params() const { return params_; }

 private:
  VelocityCommand commandFor(const GridView& grid, const ValidityView& validity, std::int64_t now_us);
  // What the law looks at: the frame's grid and, where the frame saw nothing, what the map remembers
  // (not on the box's flanks beside the robot's lane).
  GridView rememberedForLaw(const GridView& grid) const;
  // The wanted command, or the nearest one whose sweep touches nothing remembered.
  VelocityCommand guarded(VelocityCommand wanted, const GuardView& view, std::int64_t now_us);
  // Guard mode's command: the request in force made safe, or rest when there is none.
  VelocityCommand followRequest(const GridView& grid, const GuardView& view, std::int64_t now_us);
  // How the robot moved since the last update: by odometry when it is fresh, else by the commands.
  Motion motionSinceUpdate(std::int64_t frame_utime, std::int64_t now_us, double since_s);
  // The newest odometry if it was read within odometry_max_age_s before at_us.
  std::optional<OdometryView> odometryFresh(std::int64_t at_us) const;

  ControllerParams params_;
  FrameInputs inputs_;
  StuckRecovery recovery_;
  PaperLaw law_;
  MapGuard map_guard_;
  RateLimiter limiter_;
  NearMemory memory_;
  RequestArbiter arbiter_;
  // How far the guard has turned the robot off the request's heading (left positive), by the
  // commands since the request in force began (its source's first, or after none was in force).
  double around_offset_rad_ = 0.0;
  std::string following_;  // the source of the request followed at the last command ("" none)
  double followed_w_ = 0.0;  // and its turn rate
  // Looking again (GuardZones::look_again_after_s): since when the stop zone has held the robot,
  // the backing under way (from where, to see what), and what was looked at again and still there.
  std::optional<std::int64_t> held_since_us_;
  struct LookingAgain {
    Pose2 from;
    SweepVerdict at;
  };
  std::optional<LookingAgain> looking_again_;
  std::optional<SweepVerdict> looked_at_;        // the last looked at again, until stopped again or passed
  std::vector<SweepVerdict> still_there_;        // looked at again and stopped by again: not again
  GoalStatus goal_status_;
  std::int64_t goal_since_us_ = 0, best_path_at_us_ = 0;
  double start_distance_m_ = 0.0, best_path_m_ = 0.0;
  std::optional<std::int64_t> goal_closed_since_us_;
  // Guard mode's command for the request in force: looking again, or the guarded request.
  // Goal mode's command: toward the goal by the planner, through the guard; rest when there is none,
  // it is reached or blocked.
  VelocityCommand followGoal(const GridView& grid, const GuardView& view, std::int64_t now_us);
  // A zero command at once (not ramped), with its reason's detail and the frame it is of.
  VelocityCommand restNow(const std::string& why, std::int64_t utime, std::int64_t seq, std::int64_t now_us);
  // A guarded command of `grid`'s frame: a stop of the guard at once, anything else rate-limited.
  VelocityCommand limitedGuarded(VelocityCommand safe, const GridView& grid, std::int64_t now_us);
  std::optional<GuardedRequest> admissibleTowardTarget(const GuardView& view, const GoalWish& wish) const;
  VelocityCommand lookAgainOr(GuardedRequest guarded, const MotionRequest& request, const GuardView& view,
                              std::int64_t now_us);
  LocalMap map_;
  Pose2 pose_;  // the robot's centre at the newest frame, odometry frame (by the commands without odometry)
  std::pair<std::int64_t, std::int64_t> mapped_frame_{0, 0};
  std::optional<OdometryView> odometry_;            // the newest
  std::optional<OdometryView> odometry_at_update_;  // where the robot was, by odometry, at the last update
  std::vector<SonarView> sonar_since_update_;       // at most kSonarKept, the newest
  static constexpr std::size_t kSonarKept = 16;
  void hearSonar();
};

}  // namespace poleguard
