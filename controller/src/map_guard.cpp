#include "poleguard/controller/map_guard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace poleguard {

std::string describe(const SweepVerdict& verdict, const Pose2& robot) {
  const double dx = verdict.x - robot.x, dy = verdict.y - robot.y;
  const double ahead = std::cos(robot.theta) * dx + std::sin(robot.theta) * dy;
  const double left = -std::sin(robot.theta) * dx + std::cos(robot.theta) * dy;
  char text[96];
  std::snprintf(text, sizeof text, "%s space at %.2f m ahead, %.2f m left", toString(verdict.blocker), ahead, left);
  return verdict.ok() ? std::string("clear") : std::string(text);
}

SweepVerdict sweepOf(const GuardView& view, const MotionCheckParams& check, double v, double w, bool unknown_ok) {
  return checkSweep(view.map, view.pose, view.v_now, view.w_now, v, w, check, unknown_ok);
}

SweepVerdict MapGuard::sweepOnceMovingSo(const GuardView& view, double v, double w) const {
  return checkSweep(view.map, view.pose, v, w, v, w, params_.motion_check, false);
}

std::optional<VelocityCommand> MapGuard::continueEscape(VelocityCommand wanted, const GuardView& view,
                                                        int& turn_direction, std::int64_t now_us) {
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
    const bool can_back = since_s < params_.escape_back_max_s && sweep(view, -params_.backoff_mps, 0.0).ok();
    for (int side : {escape_direction_, -escape_direction_}) {
      if (side != escape_direction_ && can_back) break;
      if (sweep(view, 0.0, side * turn).ok() && sweepOnceMovingSo(view, 0.0, side * turn).ok()) {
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
    const bool wish_ok =
        since_s >= params_.escape_turn_min_s && sweep(view, wanted.linear_mps, wanted.angular_radps).ok();
    if (!wish_ok && sweep(view, 0.0, escape_direction_ * turn).ok()) {
      wanted.linear_mps = 0.0;
      wanted.angular_radps = escape_direction_ * turn;
      if (turn_direction != 0) turn_direction = escape_direction_;
      addDetail(wanted, "turning in place until the way is open");
      return wanted;
    }
    if (!wish_ok && sweep(view, -params_.backoff_mps, 0.0).ok()) {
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

Guarded MapGuard::check(VelocityCommand wanted, const GuardView& view, int turn_direction, std::int64_t now_us) {
  if (auto escape = continueEscape(wanted, view, turn_direction, now_us)) return {*escape, turn_direction};
  const SweepVerdict first = sweep(view, wanted.linear_mps, wanted.angular_radps);
  if (first.ok()) {
    trapped_since_us_.reset();
    return {wanted, turn_direction};
  }
  const std::string why = describe(first, view.pose);
  auto say = [&](const char* what) { addDetail(wanted, std::string(what) + ": " + why); };
  const bool escaped_lately =
      escape_ended_us_ && now_us - *escape_ended_us_ < static_cast<std::int64_t>(params_.escape_turn_min_s * 3e6);
  CandidateChoice choice;
  choice.creep_v = view.blind ? 0.0 : std::min(0.1, params_.max_linear_mps);
  choice.in_place_turn_discount = params_.in_place_turn_discount;
  choice.straight_creep_min_mps = params_.straight_creep_min_share * params_.max_linear_mps;
  choice.other_way_cost = params_.other_way_cost;
  for (const Candidate& c : candidatesNear(wanted.linear_mps, wanted.angular_radps, params_.max_linear_mps,
                                           std::max(params_.max_angular_radps, params_.blind_turn_radps),
                                           params_.backoff_mps, choice)) {
    if (c.linear_mps == 0.0 && c.angular_radps == 0.0) continue;
    // Just out of a turn in place that way, turning in place back the other way is dithering: back off.
    if (escaped_lately && c.linear_mps == 0.0 && c.angular_radps * escape_direction_ < 0.0) continue;
    if (!sweep(view, c.linear_mps, c.angular_radps).ok()) continue;
    trapped_since_us_.reset();
    if (c.angular_radps != 0.0 && turn_direction != 0 && c.angular_radps * turn_direction < 0.0)
      turn_direction = -turn_direction;  // the way the check found open is the way the turn goes on
    wanted.linear_mps = c.linear_mps;
    wanted.angular_radps = c.angular_radps;
    if (c.linear_mps < 0.0 || (c.linear_mps == 0.0 && c.angular_radps != 0.0)) {
      escape_ = c.linear_mps < 0.0 ? Escape::kBacking : Escape::kTurning;
      escape_since_us_ = now_us;
      escape_direction_ = c.angular_radps > 0.0   ? 1
                          : c.angular_radps < 0.0 ? -1
                                                  : (turn_direction != 0 ? turn_direction : 1);
    }
    char what[96];
    std::snprintf(what, sizeof what, "instead %.2f m/s, %.2f rad/s", c.linear_mps, c.angular_radps);
    say(what);
    return {wanted, turn_direction};
  }
  if (!trapped_since_us_) trapped_since_us_ = now_us;
  if (now_us - *trapped_since_us_ >= static_cast<std::int64_t>(params_.trapped_after_s * 1e6)) {
    for (int side : {turn_direction != 0 ? turn_direction : 1, turn_direction != 0 ? -turn_direction : -1}) {
      const double w = side * params_.blind_turn_radps * 0.5;
      if (!sweep(view, 0.0, w, true).ok()) continue;
      wanted.linear_mps = 0.0;
      wanted.angular_radps = w;
      say("trapped: turning in place through unseen space");
      return {wanted, turn_direction};
    }
  }
  wanted.linear_mps = wanted.angular_radps = 0.0;
  wanted.detail += "; backing: " + describe(sweep(view, -params_.backoff_mps, 0.0), view.pose) +
                   "; turning left: " + describe(sweep(view, 0.0, 1.0), view.pose) +
                   "; turning right: " + describe(sweep(view, 0.0, -1.0), view.pose);
  say("holding still: every motion would touch");
  return {wanted, turn_direction};
}

}  // namespace poleguard
