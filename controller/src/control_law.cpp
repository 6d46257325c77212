#include "poleguard/controller/control_law.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

namespace poleguard {

namespace {
constexpr std::uint8_t kOccupiedFlags = 1 | 2;  // CELL_OBSTACLE | CELL_POLE

// A clause added to a command's reason text: "avoid: ...; turning in place until the way is open".
void addDetail(VelocityCommand& command, const std::string& clause) {
  command.detail += (command.detail.empty() ? "" : "; ") + clause;
}

// What stopped a sweep and where, from the robot: "occupied space at 0.30 m ahead, -0.05 m left".
std::string describe(const SweepVerdict& verdict, const Pose2& robot) {
  const double dx = verdict.x - robot.x, dy = verdict.y - robot.y;
  const double ahead = std::cos(robot.theta) * dx + std::sin(robot.theta) * dy;
  const double left = -std::sin(robot.theta) * dx + std::cos(robot.theta) * dy;
  char text[96];
  std::snprintf(text, sizeof text, "%s space at %.2f m ahead, %.2f m left", toString(verdict.blocker), ahead, left);
  return verdict.ok() ? std::string("clear") : std::string(text);
}
}  // namespace

const char* toString(CommandReason reason) {
  switch (reason) {
    case CommandReason::kCruise: return "cruise";
    case CommandReason::kAvoid: return "avoid";
    case CommandReason::kBlindStop: return "blind stop";
    case CommandReason::kBlindTurn: return "blind turn";
    case CommandReason::kStale: return "stale input stop";
    case CommandReason::kStop: return "stop";
    case CommandReason::kRecover: return "recovering";
  }
  return "unknown";
}

BoxOccupancy occupancyInBox(const GridView& grid, const ControllerParams& p) {
  BoxOccupancy box;
  double sum_x = 0.0, sum_y = 0.0;
  double nearest = std::numeric_limits<double>::infinity();
  const double half = grid.cell_size_m / 2.0;
  for (int ix = 0; ix < grid.num_x; ++ix)
    for (int iy = 0; iy < grid.num_y; ++iy) {
      if (!(grid.cells[static_cast<std::size_t>(ix) * grid.num_y + iy] & kOccupiedFlags)) continue;
      const double x = grid.x_min_m + (ix + 0.5) * grid.cell_size_m;
      const double y = grid.y_min_m + (iy + 0.5) * grid.cell_size_m;
      if (x < p.box_x_min_m || x > p.box_x_max_m || y < p.box_y_min_m || y > p.box_y_max_m) continue;
      ++box.occupied_cells;
      sum_x += x;
      sum_y += y;
      // Nearest point of the cell to the origin.
      const double dx = std::max(0.0, std::abs(x) - half), dy = std::max(0.0, std::abs(y) - half);
      nearest = std::min(nearest, std::hypot(dx, dy));
    }
  if (box.occupied_cells > 0) {
    box.nearest_m = nearest;
    box.centroid_angle_rad = std::atan2(sum_y / box.occupied_cells, sum_x / box.occupied_cells);
  }
  return box;
}

void Controller::onGrid(GridView grid, std::int64_t now_us) {
  grid_ = std::move(grid);
  grid_received_us_ = now_us;
  matchInputs(now_us);
}

void Controller::onValidity(ValidityView validity, std::int64_t now_us) {
  validity_ = validity;
  validity_received_us_ = now_us;
  matchInputs(now_us);
}

void Controller::onOdometry(const OdometryView& odometry) { odometry_ = odometry; }

Motion motionBetween(const OdometryView& a, const OdometryView& b) {
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  const double c = std::cos(a.theta_rad), s = std::sin(a.theta_rad);
  return {c * dx + s * dy, -s * dx + c * dy, std::remainder(b.theta_rad - a.theta_rad, 2.0 * M_PI)};
}

Motion Controller::motionSinceUpdate(std::int64_t frame_utime, std::int64_t now_us, double since_s) {
  // The odometry pose at the frame's capture time: the newest reading, carried on by its measured
  // speeds for the little time between them (base_driver reads the base 10 times a second).
  std::optional<OdometryView> at_frame;
  const auto max_age_us = static_cast<std::int64_t>(params_.odometry_max_age_s * 1e6);
  if (odometry_ && now_us - odometry_->utime <= max_age_us) {
    OdometryView o = *odometry_;
    const double dt = std::clamp((frame_utime - o.utime) * 1e-6, 0.0, 0.2);
    o.x_m += o.linear_mps * std::cos(o.theta_rad) * dt;
    o.y_m += o.linear_mps * std::sin(o.theta_rad) * dt;
    o.theta_rad += o.angular_radps * dt;
    at_frame = o;
  }
  Motion moved;
  // The near memory alone goes by the commands, as the scenario suite was built on: moved by the
  // noisy odometry it collided in a suite world (lose_10_percent_of_depth.hanging_cables.high_speed).
  // The local map goes by the odometry.
  if (at_frame && odometry_at_update_ && params_.use_local_map) {
    moved = motionBetween(*odometry_at_update_, *at_frame);
  } else {
    moved = arcMotion(last_linear_, last_angular_, since_s);
  }
  odometry_at_update_ = at_frame;
  return moved;
}

std::optional<VelocityCommand> Controller::recovery(const GridView& grid, std::int64_t now_us, double since_s) {
  if (!params_.recover_when_stuck) return std::nullopt;
  VelocityCommand c;
  c.reason = CommandReason::kRecover;
  c.utime = grid.utime;
  c.seq = grid.seq;
  if (recovery_ == Recovery::kNone) {
    // Stuck: motion commanded, the wheels still (or stalled), for stuck_after_s.
    const bool fresh = odometry_ && now_us - odometry_->utime <= static_cast<std::int64_t>(params_.odometry_max_age_s * 1e6);
    const bool commanding = std::abs(last_linear_) >= params_.stuck_min_command_mps;
    const bool still = fresh && (std::abs(odometry_->linear_mps) <= params_.stuck_max_speed_mps || odometry_->stalled);
    if (!(commanding && still)) {
      stuck_since_us_.reset();
      return std::nullopt;
    }
    if (!stuck_since_us_) stuck_since_us_ = now_us;
    if (now_us - *stuck_since_us_ < static_cast<std::int64_t>(params_.stuck_after_s * 1e6)) return std::nullopt;
    stuck_since_us_.reset();
    recovery_ = Recovery::kBackingOff;
    recovery_since_us_ = now_us;
    recovery_direction_ = turnSide(grid, std::nullopt);
    recovery_turned_rad_ = 0.0;
  }
  if (recovery_ == Recovery::kBackingOff) {
    const bool done = now_us - recovery_since_us_ >= static_cast<std::int64_t>(params_.backoff_s * 1e6);
    const bool blocked = params_.use_local_map ? !sweepOf(-params_.backoff_mps, 0.0).ok()
                                               : memory_.sweepHits(-params_.backoff_mps, 0.0);
    if (!done && !blocked) {
      c.linear_mps = -params_.backoff_mps;
      c.detail = "stuck: commanded motion, none measured: backing off the way it came";
      return c;
    }
    recovery_ = Recovery::kTurning;
    recovery_since_us_ = now_us;
  }
  recovery_turned_rad_ += std::abs(last_angular_) * since_s;
  if (recovery_turned_rad_ >= params_.recover_turn_rad) {
    recovery_ = Recovery::kNone;
    return std::nullopt;
  }
  c.angular_radps = recovery_direction_ * params_.blind_turn_radps;
  char detail[96];
  std::snprintf(detail, sizeof detail, "stuck: turning away, %.0f of %.0f deg", recovery_turned_rad_ * 180 / M_PI,
                params_.recover_turn_rad * 180 / M_PI);
  c.detail = detail;
  return c;
}

void Controller::matchInputs(std::int64_t now_us) {
  if (!grid_ || !validity_ || grid_->seq != validity_->seq || grid_->utime != validity_->utime) return;
  if (matched_ && matched_->first.seq == grid_->seq) return;
  matched_.emplace(*grid_, *validity_);
  matched_us_ = now_us;
}

bool Controller::newFrameReady() const { return matched_ && matched_->first.seq != last_commanded_seq_; }

std::string Controller::staleness(std::int64_t now_us) const {
  const auto stale_us = static_cast<std::int64_t>(params_.stale_after_s * 1e6);
  const std::string limit = std::to_string(stale_us / 1000) + " ms";
  if (!matched_) return "no grid and validity of one frame yet";
  if (now_us - matched_us_ > stale_us) {
    // Say which input is missing.
    if (now_us - grid_received_us_ > stale_us) return "no grid for over " + limit;
    if (now_us - validity_received_us_ > stale_us) return "no validity for over " + limit;
    return "grid and validity come from different frames for over " + limit;
  }
  // Fresh by the frame's own capture time too, not only by when its messages arrived: a path that
  // stalled and then delivered a backlog must not steer the robot.
  if (now_us - matched_->first.utime > stale_us)
    return "the newest frame was captured " + std::to_string((now_us - matched_->first.utime) / 1000) + " ms ago (over " +
           limit + ")";
  return {};
}

VelocityCommand Controller::update(std::int64_t now_us) {
  VelocityCommand stale;
  stale.reason = CommandReason::kStale;
  stale.detail = staleness(now_us);
  if (!stale.detail.empty()) {
    // Never drive on old data: zero at once, not ramped down (the base brakes at its own limit).
    last_linear_ = last_angular_ = 0.0;
    last_update_us_ = now_us;
    blind_since_us_.reset();
    blind_turn_begun_ = false;
    blind_turned_rad_ = 0.0;
    if (grid_) {
      stale.utime = grid_->utime;
      stale.seq = grid_->seq;
    }
    return stale;
  }
  last_commanded_seq_ = matched_->first.seq;
  return lawFor(matched_->first, matched_->second, now_us);
}

VelocityCommand Controller::lawFor(const GridView& grid, const ValidityView& validity, std::int64_t now_us) {
  VelocityCommand wanted;
  wanted.utime = grid.utime;
  wanted.seq = grid.seq;
  // Where the robot has gone since the last command, by its odometry (or that command); then what
  // is near now.
  const double since_s = last_update_us_ ? std::max<std::int64_t>(0, now_us - *last_update_us_) * 1e-6 : 0.0;
  const Motion moved = motionSinceUpdate(grid.utime, now_us, since_s);
  memory_.update(grid, moved, now_us);
  pose_ = compose(pose_, moved);
  if (params_.use_local_map) {
    map_.update(grid, pose_, validity.invalid_ratio > params_.blind_invalid_ratio);
    mapped_frame_ = {grid.utime, grid.seq};
  }
  if (auto recovering = recovery(grid, now_us, since_s)) {
    const VelocityCommand safe = guarded(*recovering, now_us);
    if (safe.linear_mps != 0.0 || safe.angular_radps != 0.0) return rateLimited(safe, now_us);
    recovery_ = Recovery::kNone;  // no way out that touches nothing: the law decides again
  }

  const bool blind = validity.invalid_ratio > params_.blind_invalid_ratio;
  blind_now_ = blind;
  if (blind_turn_begun_) blind_turned_rad_ += std::abs(last_angular_) * since_s;
  const bool finishing_turn = !blind && blind_turn_begun_ && blind_turned_rad_ < params_.blind_turn_min_rad;
  if (blind || finishing_turn) {
    // Something inside the blind spot: stop, then turn in place until the ratio falls back and the
    // turn is long enough.
    char detail[96];
    if (blind) {
      if (!blind_since_us_) blind_since_us_ = now_us;
      std::snprintf(detail, sizeof detail, "%.0f %% of the image invalid", validity.invalid_ratio * 100);
    } else {
      std::snprintf(detail, sizeof detail, "%.0f %% invalid, turned %.0f of %.0f deg", validity.invalid_ratio * 100,
                    blind_turned_rad_ * 180 / M_PI, params_.blind_turn_min_rad * 180 / M_PI);
    }
    wanted.detail = detail;
    if (!blind_turn_begun_ && now_us - *blind_since_us_ < static_cast<std::int64_t>(params_.blind_stop_s * 1e6)) {
      wanted.reason = CommandReason::kBlindStop;
      last_linear_ = last_angular_ = 0.0;  // stop at once
      last_update_us_ = now_us;
      return wanted;
    }
    if (turn_direction_ == 0) turn_direction_ = turnSide(grid, std::nullopt);
    blind_turn_begun_ = true;
    wanted.reason = CommandReason::kBlindTurn;
    wanted.angular_radps = turn_direction_ * params_.blind_turn_radps;
    return rateLimited(guarded(wanted, now_us), now_us);
  }
  blind_since_us_.reset();
  blind_turn_begun_ = false;
  blind_turned_rad_ = 0.0;

  const BoxOccupancy box = occupancyInBox(grid, params_);
  if (box.occupied_cells == 0) {
    turn_direction_ = 0;
    wanted.reason = CommandReason::kCruise;
    wanted.linear_mps = params_.max_linear_mps;
    return rateLimited(guarded(wanted, now_us), now_us);
  }
  // Turn away from the centroid; once turning, keep the direction until the box is clear.
  if (turn_direction_ == 0) turn_direction_ = turnSide(grid, box);
  wanted.reason = CommandReason::kAvoid;
  wanted.linear_mps =
      std::clamp(params_.linear_gain_per_s * (box.nearest_m - params_.stop_distance_m), 0.0, params_.max_linear_mps);
  const double turn = std::clamp(params_.angular_gain_per_s * std::abs(box.centroid_angle_rad),
                                 params_.min_avoid_angular_radps, params_.max_angular_radps);
  wanted.angular_radps = turn_direction_ * turn;
  char detail[120];
  std::snprintf(detail, sizeof detail, "%d cells in the box, nearest %.2f m, centroid %.0f deg", box.occupied_cells,
                box.nearest_m, box.centroid_angle_rad * 180.0 / M_PI);
  wanted.detail = detail;
  return rateLimited(guarded(wanted, now_us), now_us);
}

VelocityCommand Controller::guarded(VelocityCommand wanted, std::int64_t now_us) {
  if (!params_.guard_sweep) return wanted;
  return params_.use_local_map ? guardedByMap(std::move(wanted), now_us) : guardedByMemory(std::move(wanted));
}

SweepVerdict Controller::sweepOf(double v, double w, bool unknown_ok) const {
  const bool fresh = odometry_ && last_update_us_ &&
                     *last_update_us_ - odometry_->utime <= static_cast<std::int64_t>(params_.odometry_max_age_s * 1e6);
  const double v_now = fresh ? odometry_->linear_mps : last_linear_;
  const double w_now = fresh ? odometry_->angular_radps : last_angular_;
  return checkSweep(map_, pose_, v_now, w_now, v, w, params_.motion_check, unknown_ok);
}

SweepVerdict Controller::sweepOnceMovingSo(double v, double w) const {
  return checkSweep(map_, pose_, v, w, v, w, params_.motion_check, false);
}

std::optional<VelocityCommand> Controller::escaping(VelocityCommand wanted, std::int64_t now_us) {
  auto backingOff = [&](VelocityCommand c) {
    c.linear_mps = -params_.backoff_mps;
    c.angular_radps = 0.0;
    addDetail(c, "backing off until it can turn");
    return c;
  };
  const double since_s = (now_us - escape_since_us_) * 1e-6;
  const double turn = params_.escape_turn_radps;
  if (escape_ == Escape::kBacking) {
    // Back until the turn it was making opens again; only when backing is done or blocked, the other way.
    const bool can_back = since_s < params_.escape_back_max_s && sweepOf(-params_.backoff_mps, 0.0).ok();
    for (int side : {escape_direction_, -escape_direction_}) {
      if (side != escape_direction_ && can_back) break;
      if (sweepOf(0.0, side * turn).ok() && sweepOnceMovingSo(0.0, side * turn).ok()) {
        escape_ = Escape::kTurning;
        escape_since_us_ = now_us;
        escape_direction_ = side;
        break;
      }
    }
    if (escape_ == Escape::kBacking) {
      if (can_back) return backingOff(wanted);
      escape_ = Escape::kNone;
      escape_ended_us_ = now_us;
      return std::nullopt;
    }
  }
  if (escape_ == Escape::kTurning) {
    const bool wish_ok = since_s >= params_.escape_turn_min_s && sweepOf(wanted.linear_mps, wanted.angular_radps).ok();
    if (!wish_ok && sweepOf(0.0, escape_direction_ * turn).ok()) {
      wanted.linear_mps = 0.0;
      wanted.angular_radps = escape_direction_ * turn;
      if (turn_direction_ != 0) turn_direction_ = escape_direction_;
      addDetail(wanted, "turning in place until the way is open");
      return wanted;
    }
    if (!wish_ok && sweepOf(-params_.backoff_mps, 0.0).ok()) {
      // Turned as far as it can this way and the wish is still closed: a nook. Back out the way it
      // came rather than turn back the other way (which, in a nook, closes as well).
      escape_ = Escape::kBacking;
      escape_since_us_ = now_us;
      return backingOff(wanted);
    }
    escape_ = Escape::kNone;
    escape_ended_us_ = now_us;
  }
  return std::nullopt;
}

VelocityCommand Controller::guardedByMap(VelocityCommand wanted, std::int64_t now_us) {
  if (auto escape = escaping(wanted, now_us)) return *escape;
  const SweepVerdict first = sweepOf(wanted.linear_mps, wanted.angular_radps);
  if (first.ok()) {
    trapped_since_us_.reset();
    return wanted;
  }
  const std::string why = describe(first, pose_);
  auto say = [&](const char* what) {
    addDetail(wanted, std::string(what) + ": " + why);
  };
  const bool escaped_lately = escape_ended_us_ && now_us - *escape_ended_us_ < static_cast<std::int64_t>(params_.escape_turn_min_s * 3e6);
  for (const Candidate& c : candidatesNear(wanted.linear_mps, wanted.angular_radps, params_.max_linear_mps,
                                           std::max(params_.max_angular_radps, params_.blind_turn_radps), params_.backoff_mps,
                                           blind_now_ ? 0.0 : std::min(0.1, params_.max_linear_mps))) {
    if (c.linear_mps == 0.0 && c.angular_radps == 0.0) continue;
    // Just out of a turn in place that way, turning in place back the other way is dithering: back off.
    if (escaped_lately && c.linear_mps == 0.0 && c.angular_radps * escape_direction_ < 0.0) continue;
    if (!sweepOf(c.linear_mps, c.angular_radps).ok()) continue;
    trapped_since_us_.reset();
    if (c.angular_radps != 0.0 && turn_direction_ != 0 && c.angular_radps * turn_direction_ < 0.0)
      turn_direction_ = -turn_direction_;  // the way the check found open is the way the turn goes on
    wanted.linear_mps = c.linear_mps;
    wanted.angular_radps = c.angular_radps;
    if (c.linear_mps < 0.0 || (c.linear_mps == 0.0 && c.angular_radps != 0.0)) {
      escape_ = c.linear_mps < 0.0 ? Escape::kBacking : Escape::kTurning;
      escape_since_us_ = now_us;
      escape_direction_ = c.angular_radps > 0.0 ? 1 : c.angular_radps < 0.0 ? -1 : (turn_direction_ != 0 ? turn_direction_ : 1);
    }
    char what[96];
    std::snprintf(what, sizeof what, "instead %.2f m/s, %.2f rad/s", c.linear_mps, c.angular_radps);
    say(what);
    return wanted;
  }
  if (!trapped_since_us_) trapped_since_us_ = now_us;
  if (now_us - *trapped_since_us_ >= static_cast<std::int64_t>(params_.trapped_after_s * 1e6)) {
    for (int side : {turn_direction_ != 0 ? turn_direction_ : 1, turn_direction_ != 0 ? -turn_direction_ : -1}) {
      const double w = side * params_.blind_turn_radps * 0.5;
      if (!sweepOf(0.0, w, true).ok()) continue;
      wanted.linear_mps = 0.0;
      wanted.angular_radps = w;
      say("trapped: turning in place through unseen space");
      return wanted;
    }
  }
  wanted.linear_mps = wanted.angular_radps = 0.0;
  wanted.detail += "; backing: " + describe(sweepOf(-params_.backoff_mps, 0.0), pose_) +
                   "; turning left: " + describe(sweepOf(0.0, 1.0), pose_) + "; turning right: " + describe(sweepOf(0.0, -1.0), pose_);
  say("holding still: every motion would touch");
  return wanted;
}

VelocityCommand Controller::guardedByMemory(VelocityCommand wanted) const {
  if (!memory_.sweepHits(wanted.linear_mps, wanted.angular_radps)) return wanted;
  auto say = [&](const char* what) {
    addDetail(wanted, std::string(what) + " one of " +
                          std::to_string(memory_.size()) + " cells near");
  };
  if (wanted.linear_mps != 0.0 && wanted.angular_radps != 0.0 && !memory_.sweepHits(0.0, wanted.angular_radps)) {
    wanted.linear_mps = 0.0;
    say("turning in place: ahead would touch");
  } else if (wanted.angular_radps != 0.0 && !memory_.sweepHits(wanted.linear_mps, 0.0)) {
    wanted.angular_radps = 0.0;
    say("straight on: turning would touch");
  } else {
    wanted.linear_mps = wanted.angular_radps = 0.0;
    say("holding still: moving would touch");
  }
  return wanted;
}

int Controller::turnSide(const GridView& grid, const std::optional<BoxOccupancy>& box) const {
  auto away = [](const BoxOccupancy& b) { return b.centroid_angle_rad > 0.0 ? -1 : +1; };
  if (params_.turn_side_look_m > 0.0) {
    ControllerParams wide = params_;
    wide.box_x_max_m = std::max(params_.box_x_max_m, params_.turn_side_look_m);
    wide.box_y_min_m = std::min(params_.box_y_min_m, -params_.turn_side_look_m);
    wide.box_y_max_m = std::max(params_.box_y_max_m, params_.turn_side_look_m);
    const BoxOccupancy around = occupancyInBox(grid, wide);
    if (around.occupied_cells > 0) return away(around);
  }
  return box && box->occupied_cells > 0 ? away(*box) : +1;
}

VelocityCommand Controller::rateLimited(VelocityCommand wanted, std::int64_t now_us) {
  // From rest, the first command may change as much as one frame period allows.
  const double dt = last_update_us_ ? std::max(0.0, (now_us - *last_update_us_) * 1e-6) : params_.frame_period_s;
  auto approach = [](double from, double to, double max_step) {
    return from + std::clamp(to - from, -max_step, max_step);
  };
  // Speeding up is limited; slowing down (or easing a turn) is not: the base brakes at its own
  // limit, and an obstacle that appears close must not wait for a ramp.
  const double target_linear = std::clamp(wanted.linear_mps, -params_.max_linear_mps, params_.max_linear_mps);
  const bool slowing = std::abs(target_linear) < std::abs(last_linear_) && target_linear * last_linear_ >= 0.0;
  wanted.linear_mps = slowing ? target_linear : approach(last_linear_, target_linear, params_.linear_accel_mps2 * dt);
  const double target_angular = std::clamp(wanted.angular_radps, -params_.max_angular_radps, params_.max_angular_radps);
  const bool easing = std::abs(target_angular) < std::abs(last_angular_) && target_angular * last_angular_ >= 0.0;
  wanted.angular_radps =
      easing ? target_angular : approach(last_angular_, target_angular, params_.angular_accel_radps2 * dt);
  last_linear_ = wanted.linear_mps;
  last_angular_ = wanted.angular_radps;
  last_update_us_ = now_us;
  return wanted;
}

}  // namespace poleguard
