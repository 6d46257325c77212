#include "poleguard/controller/controller.hpp"

#include <algorithm>
#include <cmath>

#include "poleguard/controller/memory_guard.hpp"

namespace poleguard {

const char* toString(CommandReason reason) {
  switch (reason) {
    case CommandReason::kCruise: return "cruise";
    case CommandReason::kAvoid: return "avoid";
    case CommandReason::kBlindStop: return "blind stop";
    case CommandReason::kBlindTurn: return "blind turn";
    case CommandReason::kStale: return "stale input stop";
    case CommandReason::kStop: return "stop";
    case CommandReason::kRecover: return "recovering";
    case CommandReason::kRequested: return "as requested";
    case CommandReason::kGuardSlow: return "guard slows";
    case CommandReason::kGuardAround: return "guard steers";
    case CommandReason::kGuardStop: return "guard stops";
  }
  return "unknown";
}

void addDetail(VelocityCommand& command, const std::string& clause) {
  command.detail += (command.detail.empty() ? "" : "; ") + clause;
}

Motion motionBetween(const OdometryView& a, const OdometryView& b) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double c = std::cos(a.theta_rad), s = std::sin(a.theta_rad);
  return {c * dx + s * dy, -s * dx + c * dy, std::remainder(b.theta_rad - a.theta_rad, 2.0 * M_PI)};
}

Controller::Controller(ControllerParams params)
    : params_(params),
      inputs_(params.stale_after_s),
      recovery_(params),
      law_(params),
      map_guard_(params),
      limiter_({params.max_linear_mps, params.max_angular_radps, params.linear_accel_mps2, params.angular_accel_radps2,
                params.frame_period_s}),
      memory_(params.near_memory),
      arbiter_({params.max_linear_mps, params.max_angular_radps, params.request_max_hold_s}),
      map_(params.local_map, footprintOf(params.near_memory)) {}

std::optional<OdometryView> Controller::odometryFresh(std::int64_t at_us) const {
  if (odometry_ && at_us - odometry_->utime <= static_cast<std::int64_t>(params_.odometry_max_age_s * 1e6))
    return odometry_;
  return std::nullopt;
}

Motion Controller::motionSinceUpdate(std::int64_t frame_utime, std::int64_t now_us, double since_s) {
  // The odometry pose at the frame's capture time: the newest reading, carried on by its measured
  // speeds for the little time between them (base_driver reads the base 10 times a second).
  std::optional<OdometryView> at_frame = odometryFresh(now_us);
  if (at_frame) {
    OdometryView& o = *at_frame;
    const double dt = std::clamp((frame_utime - o.utime) * 1e-6, 0.0, 0.2);
    o.x_m += o.linear_mps * std::cos(o.theta_rad) * dt;
    o.y_m += o.linear_mps * std::sin(o.theta_rad) * dt;
    o.theta_rad += o.angular_radps * dt;
  }
  Motion moved;
  // The near memory alone goes by the commands, as the scenario suite was built on: moved by the
  // noisy odometry it collided in a suite world (lose_10_percent_of_depth.hanging_cables.high_speed).
  // The local map goes by the odometry.
  if (at_frame && odometry_at_update_ && params_.use_local_map) {
    moved = motionBetween(*odometry_at_update_, *at_frame);
  } else {
    moved = arcMotion(limiter_.linear(), limiter_.angular(), since_s);
  }
  odometry_at_update_ = at_frame;
  return moved;
}

void Controller::onSonar(SonarView sonar) {
  if (!params_.use_local_map || sonar.readings.empty()) return;
  if (sonar_since_update_.size() >= kSonarKept) sonar_since_update_.erase(sonar_since_update_.begin());
  sonar_since_update_.push_back(std::move(sonar));
}

void Controller::hearSonar() {
  // Each where the robot was when it was heard: the map's pose is the odometry's at the frame.
  for (const SonarView& s : sonar_since_update_) {
    const Pose2 at = odometry_at_update_ ? compose(pose_, motionBetween(*odometry_at_update_, s.at)) : pose_;
    map_.hear(s.readings, s.beam, at);
  }
  sonar_since_update_.clear();
}

VelocityCommand Controller::update(std::int64_t now_us) {
  if (const auto stale = inputs_.staleness(now_us)) {
    // Never drive on old data: zero at once, not ramped down (the base brakes at its own limit).
    limiter_.stopNow(now_us);
    law_.forgetBlindness();
    VelocityCommand command;
    command.reason = CommandReason::kStale;
    command.detail = describe(*stale);
    if (const auto& grid = inputs_.latestGrid()) {
      command.utime = grid->utime;
      command.seq = grid->seq;
    }
    return command;
  }
  const auto& [grid, validity] = inputs_.take();
  return commandFor(grid, validity, now_us);
}

VelocityCommand Controller::commandFor(const GridView& grid, const ValidityView& validity, std::int64_t now_us) {
  // Where the robot has gone since the last command, by its odometry (or that command); then what
  // is near now.
  const double since_s = limiter_.secondsSince(now_us);
  const Motion moved = motionSinceUpdate(grid.utime, now_us, since_s);
  memory_.update(grid, moved, now_us);
  pose_ = compose(pose_, moved);
  const bool blind = validity.invalid_ratio > params_.blind_invalid_ratio;
  if (params_.use_local_map) {
    map_.update(grid, pose_, blind);
    hearSonar();
    mapped_frame_ = {grid.utime, grid.seq};
  }
  // How the robot moves now, for the guard's sweeps: measured if the odometry was fresh at the last
  // command, else that command.
  const bool measured = limiter_.lastUpdate() && odometryFresh(*limiter_.lastUpdate());
  const GuardView view{map_, pose_, measured ? odometry_->linear_mps : limiter_.linear(),
                       measured ? odometry_->angular_radps : limiter_.angular(), blind};

  if (params_.mode == ControlMode::kGuard) return followRequest(grid, view, now_us);
  if (params_.mode == ControlMode::kGoal) return followGoal(grid, view, now_us);

  RecoveryInputs stuck;
  stuck.now_us = now_us;
  stuck.since_s = since_s;
  stuck.commanded_linear_mps = limiter_.linear();
  stuck.commanded_angular_radps = limiter_.angular();
  stuck.odometry = odometryFresh(now_us);
  stuck.backing_blocked = [&] {
    return params_.use_local_map ? !sweepOf(view, params_.motion_check, -params_.backoff_mps, 0.0).ok()
                                 : memory_.sweepHits(-params_.backoff_mps, 0.0);
  };
  stuck.turn_side = [&] { return turnSideAway(grid, params_, std::nullopt); };
  if (auto recovering = recovery_.step(stuck)) {
    recovering->utime = grid.utime;
    recovering->seq = grid.seq;
    const VelocityCommand safe = guarded(*recovering, view, now_us);
    if (!safe.still()) return limiter_.limit(safe, now_us);
    recovery_.abandon();  // no way out that touches nothing: the law decides again
  }

  // With the map the law looks at what it remembers too: an obstacle now nearer than the camera's
  // floor is still ahead (the check alone crept at it and backed off, again and again).
  const GridView seen = params_.guard_sweep && params_.use_local_map && params_.law_sees_map ? rememberedForLaw(grid) : grid;
  const bool map_guided = params_.guard_sweep && params_.use_local_map && params_.turn_side_open;
  law_.preferTurnSide(map_guided ? openSide(map_, pose_, params_.open_side) : 0);
  VelocityCommand wanted =
      law_.wish(seen, validity, now_us, std::abs(limiter_.angular()) * since_s, limiter_.linear() * since_s);
  if (wanted.reason == CommandReason::kBlindStop) {
    limiter_.stopNow(now_us);  // stop at once
    return wanted;
  }
  return limiter_.limit(guarded(std::move(wanted), view, now_us), now_us);
}

VelocityCommand Controller::followRequest(const GridView& grid, const GuardView& view, std::int64_t now_us) {
  const std::optional<MotionRequest> request = arbiter_.inForce(now_us);
  // The last command's turn off the request's, for as long as it was in force.
  if (!following_.empty()) around_offset_rad_ += (limiter_.angular() - followed_w_) * limiter_.secondsSince(now_us);
  if (!request || request->source != following_) {  // a new request: nothing of the last one's carries over
    around_offset_rad_ = 0.0;
    held_since_us_.reset();
    looking_again_.reset();
    looked_at_.reset();
    still_there_.clear();
  }
  following_ = request ? request->source : "";
  followed_w_ = request ? request->angular_radps : 0.0;
  if (!request) return restNow("no request in force", grid.utime, grid.seq, now_us);
  VelocityCommand safe = lookAgainOr(
      guardRequest(request->linear_mps, request->angular_radps, view, params_.guard, params_.motion_check, around_offset_rad_),
      *request, view, now_us);
  addDetail(safe, "request of " + request->source);
  return limitedGuarded(std::move(safe), grid, now_us);
}

VelocityCommand Controller::restNow(const std::string& why, std::int64_t utime, std::int64_t seq, std::int64_t now_us) {
  limiter_.stopNow(now_us);
  VelocityCommand rest;
  rest.reason = CommandReason::kStop;
  rest.detail = why;
  rest.utime = utime;
  rest.seq = seq;
  return rest;
}

VelocityCommand Controller::limitedGuarded(VelocityCommand safe, const GridView& grid, std::int64_t now_us) {
  safe.utime = grid.utime;
  safe.seq = grid.seq;
  if (safe.reason == CommandReason::kGuardStop && safe.still()) {
    limiter_.stopNow(now_us);  // the base brakes at its own limit: nothing to ramp
    return safe;
  }
  return limiter_.limit(std::move(safe), now_us);
}

VelocityCommand Controller::lookAgainOr(GuardedRequest guarded, const MotionRequest& request, const GuardView& view,
                                        std::int64_t now_us) {
  const GuardZones& z = params_.guard;
  auto near = [](const SweepVerdict& a, const SweepVerdict& b) { return std::hypot(a.x - b.x, a.y - b.y) < 0.2; };
  if (looking_again_) {
    const double backed = std::hypot(pose_.x - looking_again_->from.x, pose_.y - looking_again_->from.y);
    if (request.linear_mps > 0.0 && backed < z.look_back_m &&
        sweepOf(view, params_.motion_check, -z.look_back_mps, 0.0).ok()) {
      VelocityCommand back;
      back.reason = CommandReason::kGuardStop;
      back.linear_mps = -z.look_back_mps;
      back.detail = "looking again: backing through driven space to see the " + describe(looking_again_->at, looking_again_->from);
      return back;
    }
    looked_at_ = looking_again_->at;
    looking_again_.reset();
  }
  const VelocityCommand& c = guarded.command;
  const bool held = request.linear_mps > 0.0 && c.reason == CommandReason::kGuardStop && c.linear_mps == 0.0 &&
                    !guarded.blocker.ok();
  if (!held) {
    held_since_us_.reset();
    if (c.linear_mps > 0.0 && c.reason == CommandReason::kRequested) looked_at_.reset();  // passed
    return std::move(guarded.command);
  }
  if (looked_at_) {
    // Stopped again after looking: by the same thing, it is still there.
    if (near(*looked_at_, guarded.blocker) && still_there_.size() < 32) still_there_.push_back(guarded.blocker);
    looked_at_.reset();
  }
  if (!held_since_us_) held_since_us_ = now_us;
  const bool known = std::any_of(still_there_.begin(), still_there_.end(),
                                 [&](const SweepVerdict& v) { return near(v, guarded.blocker); });
  if (z.look_again_after_s > 0.0 && !known &&
      now_us - *held_since_us_ >= static_cast<std::int64_t>(z.look_again_after_s * 1e6)) {
    looking_again_ = LookingAgain{pose_, guarded.blocker};
    held_since_us_.reset();
  }
  return std::move(guarded.command);
}

std::optional<VelocityCommand> Controller::stopIfRequestLapsed(std::int64_t now_us) {
  if (params_.mode != ControlMode::kGuard || (limiter_.linear() == 0.0 && limiter_.angular() == 0.0)) return std::nullopt;
  if (arbiter_.inForce(now_us)) return std::nullopt;
  const auto& grid = inputs_.latestGrid();
  return restNow("the request lapsed (its source stopped sending)", grid ? grid->utime : 0, grid ? grid->seq : 0, now_us);
}

GridView Controller::rememberedForLaw(const GridView& grid) const {
  GridView seen = map_.withRemembered(grid, pose_);
  // Not on the box's flanks beside the robot's own lane: there the map's cells are a wall's grid cell
  // quantised twice (grid to map, map to grid), and a corridor's walls 0.2 m beside the robot, which
  // the frame never puts in the box, filled them; the robot turned on the spot for 30 s.
  const double lane = params_.near_memory.half_width_m;
  for (int ix = 0; ix < grid.num_x; ++ix)
    for (int iy = 0; iy < grid.num_y; ++iy) {
      const double x = grid.centreX(ix), y = grid.centreY(iy);
      const bool flank = x >= params_.box_x_min_m && x <= params_.box_x_max_m && std::abs(y) > lane &&
                         y >= params_.box_y_min_m && y <= params_.box_y_max_m;
      const auto k = grid.index(ix, iy);
      if (flank) seen.cells[k] = grid.cells[k];
    }
  return seen;
}

VelocityCommand Controller::guarded(VelocityCommand wanted, const GuardView& view, std::int64_t now_us) {
  if (!params_.guard_sweep) return wanted;
  if (!params_.use_local_map) return guardByMemory(memory_, std::move(wanted));
  Guarded checked = map_guard_.check(std::move(wanted), view, law_.turnDirection(), now_us);
  law_.setTurnDirection(checked.turn_direction);
  return std::move(checked.command);
}

}  // namespace poleguard
