// Goal mode (issue 17): the controller's way to a goal, its status, and when it is blocked.
#include <cmath>
#include <cstdio>
#include <algorithm>
#include <limits>
#include <vector>

#include "poleguard/controller/controller.hpp"

namespace poleguard {
namespace {
std::string metres(double d) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f m", d);
  return text;
}
}  // namespace

std::string Controller::onGoal(const GoalSpec& goal, std::int64_t now_us) {
  if (goal.source.empty()) return "no source name";
  if (!std::isfinite(goal.x_m) || !std::isfinite(goal.y_m) || (goal.heading_rad && !std::isfinite(*goal.heading_rad)))
    return "the goal is not finite";
  if (!(goal.tolerance_m >= 0.0 && goal.tolerance_m <= 2.0)) return "tolerance " + std::to_string(goal.tolerance_m) + " m is not in [0, 2]";
  if (std::hypot(goal.x_m - pose_.x, goal.y_m - pose_.y) > 100.0) return "the goal lies over 100 m away";
  const GoalSpec& now = goal_status_.goal;
  if (goal_status_.state != GoalStatus::State::kNone && goal.source == now.source && goal.seq == now.seq) return "";
  goal_status_ = {};
  goal_status_.state = GoalStatus::State::kActive;
  goal_status_.goal = goal;
  if (goal_status_.goal.tolerance_m == 0.0) goal_status_.goal.tolerance_m = params_.goal.tolerance_m;
  goal_since_us_ = best_path_at_us_ = now_us;
  start_distance_m_ = std::hypot(goal.x_m - pose_.x, goal.y_m - pose_.y);
  best_path_m_ = std::numeric_limits<double>::infinity();
  goal_closed_since_us_.reset();
  goal_status_.reason = "taken";
  return "";
}

std::optional<GuardedRequest> Controller::admissibleTowardTarget(const GuardView& view, const GoalWish& wish) const {
  // The way's wish cannot be had (the camera's narrow view leaves the floor beside the front corners
  // unseen, and the guard keeps out of unseen floor): of the motions it can have, the one that
  // brings the robot nearest the way's point in a second, turning toward it when none does.
  const double top = params_.max_linear_mps * params_.goal.speed_share;
  const double turn = std::min(params_.max_angular_radps, 1.0);
  auto gap = [&](const Pose2& at) {
    const double off = std::remainder(std::atan2(wish.target_y - at.y, wish.target_x - at.x) - at.theta, 2 * M_PI);
    return std::hypot(wish.target_x - at.x, wish.target_y - at.y) + 0.2 * std::abs(off);
  };
  const double now_gap = gap(pose_);
  // Nearest the way's point first (a stable sort: of equals, the faster, then the more right-turning),
  // and the guard asked only until one can be had as it is.
  struct Motion1s {
    double v, w, gap;
  };
  std::vector<Motion1s> motions;
  for (double share : {1.0, 0.6, 0.3, 0.0})
    for (double w = -turn; w <= turn + 1e-9; w += turn / 4) {
      const double v = top * share;
      if (v == 0.0 && w == 0.0) continue;
      const double after = gap(compose(pose_, arcMotion(v, w, 1.0)));
      if (after < now_gap - 0.02) motions.push_back({v, w, after});  // at least 2 cm better than standing still
    }
  std::stable_sort(motions.begin(), motions.end(), [](const Motion1s& a, const Motion1s& b) { return a.gap < b.gap; });
  for (const Motion1s& m : motions) {
    GuardedRequest c = guardRequest(m.v, m.w, view, params_.guard, params_.motion_check, 0.0);
    if (c.command.still() || c.command.linear_mps < m.v - 1e-9 || c.command.angular_radps != m.w) continue;
    addDetail(c.command, "goal: the way's wish cannot be had, the nearest of what can");
    return c;
  }
  return std::nullopt;
}

VelocityCommand Controller::followGoal(const GridView& grid, const GuardView& view, std::int64_t now_us) {
  GoalStatus& s = goal_status_;
  const GoalParams& p = params_.goal;
  auto rest = [&](const std::string& why) { return restNow(why, grid.utime, grid.seq, now_us); };

  if (s.state == GoalStatus::State::kNone) return rest("no goal");
  if (s.state == GoalStatus::State::kReached) return rest("goal reached");
  if (s.state == GoalStatus::State::kBlocked) return rest("goal blocked: " + s.reason);
  auto block = [&](const std::string& why) {
    s.state = GoalStatus::State::kBlocked;
    s.reason = why;
    return rest("goal blocked: " + why);
  };
  const GoalSpec& g = s.goal;
  s.elapsed_s = (now_us - goal_since_us_) * 1e-6;
  s.distance_m = std::hypot(g.x_m - pose_.x, g.y_m - pose_.y);
  s.progress = start_distance_m_ > 0.0 ? std::clamp(1.0 - s.distance_m / start_distance_m_, 0.0, 1.0) : 1.0;
  GoalWish wish;
  if (s.distance_m <= g.tolerance_m) {
    s.path_m = s.distance_m;
    const double off = g.heading_rad ? std::remainder(*g.heading_rad - pose_.theta, 2 * M_PI) : 0.0;
    if (std::abs(off) <= p.heading_tolerance_rad) {
      s.state = GoalStatus::State::kReached;
      s.progress = 1.0;
      s.reason = "reached in " + std::to_string(static_cast<int>(std::lround(s.elapsed_s))) + " s, " + metres(s.distance_m) + " from it";
      return rest("goal reached");
    }
    wish.angular_radps = std::clamp(p.turn_gain_per_s * off, -params_.max_angular_radps, params_.max_angular_radps);
  } else {
    // Judged only from near enough for the camera to be sure: from afar its noise makes obstacle
    // cells that are not there.
    if (s.distance_m <= p.goal_judged_within_m && goalClosed(map_, g.x_m, g.y_m, p)) {
      if (!goal_closed_since_us_) goal_closed_since_us_ = now_us;
      if (now_us - *goal_closed_since_us_ >= static_cast<std::int64_t>(p.goal_closed_after_s * 1e6))
        return block("the goal is in or within " + metres(p.goal_inflate_m) + " of something the map holds");
    } else {
      goal_closed_since_us_.reset();
    }
    const std::optional<GoalPath> path = planToGoal(map_, pose_, g.x_m, g.y_m, p);
    if (!path) return block("walled in: no way out of where the robot stands");
    s.path_m = path->reaches_goal ? path->length_m : -1.0;
    const double to_go = path->length_m + (path->reaches_goal ? 0.0 : std::hypot(g.x_m - path->points.back().first,
                                                                              g.y_m - path->points.back().second));
    // Progress: the way shorter by 0.1 m than the best so far; a way much longer than that (the map
    // showed what stands on the old one) is a new way, its progress counted from now.
    if (to_go < best_path_m_ - 0.1 || to_go > best_path_m_ + 0.5) {
      best_path_m_ = to_go;
      best_path_at_us_ = now_us;
    } else if (now_us - best_path_at_us_ >= static_cast<std::int64_t>(p.blocked_after_s * 1e6)) {
      return block("no way found shorter than " + metres(best_path_m_) + " for " +
                   std::to_string(static_cast<int>(p.blocked_after_s)) + " s; last: " + s.reason);
    }
    wish = followPath(*path, pose_, g.x_m, g.y_m, params_.max_linear_mps, params_.max_angular_radps, p);
  }
  GuardedRequest guarded = guardRequest(wish.linear_mps, wish.angular_radps, view, params_.guard, params_.motion_check, 0.0);
  if (guarded.command.still() && !view.blind && s.distance_m > g.tolerance_m)
    if (auto instead = admissibleTowardTarget(view, wish)) guarded = std::move(*instead);
  const MotionRequest request{"goal", 0, now_us, wish.linear_mps, wish.angular_radps, 0.0};
  VelocityCommand safe = lookAgainOr(std::move(guarded), request, view, now_us);
  addDetail(safe, "goal " + metres(s.distance_m) + " away");
  s.reason = toString(safe.reason) + std::string(": ") + safe.detail;
  return limitedGuarded(std::move(safe), grid, now_us);
}

}  // namespace poleguard
