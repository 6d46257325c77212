#include "poleguard/controller/request_guard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <utility>
#include <vector>

namespace poleguard {
namespace {

std::string number(double value, const char* unit) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f %s", value, unit);
  return text;
}

bool blocksAhead(const LocalMap& map, double x, double y) {
  return occupied(map.at(x, y)) || map.heard(x, y) || map.mayHoldMover(x, y);
}

}  // namespace

ArcClearance clearanceAlong(const LocalMap& map, const Pose2& pose, double v, double w, double margin_m,
                            double look_ahead_m) {
  if (v == 0.0) return {look_ahead_m, {}};
  const Footprint& f = map.footprint();
  const double res = map.params().resolution_m;
  const double hl = f.half_length_m + margin_m, hw = f.half_width_m + margin_m;
  const double spacing = res * 0.7;
  const int nx = static_cast<int>(std::ceil(2 * hl / spacing)), ny = static_cast<int>(std::ceil(2 * hw / spacing));
  auto inside = [&](double px, double py, const Pose2& at) {
    const double dx = px - at.x, dy = py - at.y, c = std::cos(at.theta), s = std::sin(at.theta);
    return std::abs(c * dx + s * dy) <= hl && std::abs(-s * dx + c * dy) <= hw;
  };
  const double step = res / 2;
  const double curvature = w / std::abs(v);  // turn per metre driven
  const double sign = v > 0.0 ? 1.0 : -1.0;
  for (double travelled = step; travelled <= look_ahead_m + 1e-9; travelled += step) {
    const Pose2 at = compose(pose, arcMotion(sign, curvature, travelled));
    const double c = std::cos(at.theta), s = std::sin(at.theta);
    for (int a = 0; a <= nx; ++a)
      for (int b = 0; b <= ny; ++b) {
        const double bx = -hl + 2 * hl * a / nx, by = -hw + 2 * hw * b / ny;
        const double px = at.x + c * bx - s * by, py = at.y + s * bx + c * by;
        if (!blocksAhead(map, px, py)) continue;
        // What the outline covers at the start is the motion check's to judge (it may be left).
        const double cx = (std::floor(px / res) + 0.5) * res, cy = (std::floor(py / res) + 0.5) * res;
        if (inside(cx, cy, pose)) continue;
        const MapCell cell = map.at(px, py);
        const Blocker blocker = occupied(cell) ? Blocker::kOccupied : map.heard(px, py) ? Blocker::kHeard : Blocker::kMover;
        return {travelled - step, {blocker, px, py}};
      }
  }
  return {look_ahead_m, {}};
}

GuardedRequest guardRequest(double request_v, double request_w, const GuardView& view, const GuardZones& zones,
                            const MotionCheckParams& check, double around_offset_rad) {
  // Which ways around are left: turning more left while the heading is not yet around_max_rad
  // left of the request's, more right likewise.
  auto mayTurn = [&](double side) { return side * around_offset_rad < zones.around_max_rad; };
  VelocityCommand out;
  SweepVerdict blocker;
  out.reason = CommandReason::kRequested;
  double v = request_v, w = request_w;
  auto stopForward = [&](const std::string& why) {
    out.reason = CommandReason::kGuardStop;
    addDetail(out, why);
    v = 0.0;
  };
  if (view.blind && v > 0.0) stopForward("blind: too much of the image gives no depth (something within 0.4 m)");
  if (v != 0.0) {
    ArcClearance ahead = clearanceAlong(view.map, view.pose, v, w, check.margin_m, zones.look_ahead_m);
    if (v > 0.0 && ahead.distance_m < zones.slowdown_m) {
      // Around: the nearest arc, turning at most steer_max_radps more or less, that keeps clear of
      // the slowdown zone; of two as near, the one with more room.
      for (double off = 0.25; off <= zones.steer_max_radps + 1e-9; off += 0.25) {
        std::optional<std::pair<double, ArcClearance>> best;
        for (double side : {1.0, -1.0}) {
          if (!mayTurn(side)) continue;
          const ArcClearance c = clearanceAlong(view.map, view.pose, v, w + side * off, check.margin_m, zones.look_ahead_m);
          if (c.distance_m >= zones.slowdown_m && (!best || c.distance_m > best->second.distance_m))
            best = {w + side * off, c};
        }
        if (!best) continue;
        out.reason = CommandReason::kGuardAround;
        addDetail(out, "around: the request's arc meets " + describe(ahead.what, view.pose) + " in " +
                           number(ahead.distance_m, "m"));
        w = best->first;
        ahead = best->second;
        break;
      }
    } else if (v > 0.0 && std::abs(around_offset_rad) > zones.heading_back_within_rad) {
      // Clear as asked, having gone around: back toward the request's heading, if that way is clear too.
      const double back = std::clamp(-around_offset_rad * zones.heading_back_per_s, -zones.steer_max_radps,
                                     zones.steer_max_radps);
      const ArcClearance c = clearanceAlong(view.map, view.pose, v, w + back, check.margin_m, zones.look_ahead_m);
      if (c.distance_m >= std::min(ahead.distance_m, zones.look_ahead_m) - 1e-9 || c.distance_m >= zones.slowdown_m * 2) {
        out.reason = CommandReason::kGuardAround;
        addDetail(out, "around: back toward the request's heading, " + number(around_offset_rad * 180.0 / M_PI, "deg") + " off");
        w += back;
        ahead = c;
      }
    }
    const std::string where = ahead.what.ok() ? "" : describe(ahead.what, view.pose);
    if (ahead.distance_m < zones.slowdown_m || ahead.distance_m / zones.time_to_collision_s < std::abs(v)) blocker = ahead.what;
    double share = 1.0;
    if (ahead.distance_m < zones.stop_m) {
      stopForward("stop zone, " + where);
    } else {
      if (ahead.distance_m < zones.slowdown_m) {
        share = zones.slowdown_share;
        out.reason = CommandReason::kGuardSlow;
        addDetail(out, "slowdown zone, " + where);
      }
      const double approach = ahead.distance_m / zones.time_to_collision_s;
      if (!ahead.what.ok() && approach < std::abs(v) * share) {
        share = approach / std::abs(v);
        if (out.reason != CommandReason::kGuardAround) out.reason = CommandReason::kGuardSlow;
        addDetail(out, "approach, " + number(ahead.distance_m, "m") + " to go, kept " +
                           number(zones.time_to_collision_s, "s") + " from collision, " + where);
      }
      v *= share;
      w *= share;  // the arc kept
    }
  }
  if (v == 0.0 && request_v != 0.0) w = request_w;  // stopped short: the request's turn in place, if clear
  SweepVerdict verdict = sweepOf(view, check, v, w);
  if (verdict.ok()) {
    out.linear_mps = v;
    out.angular_radps = w;
    return {out, blocker};
  }
  const std::string refused = describe(verdict, view.pose);
  // The motion check refuses it (unseen floor near, someone who may have walked there): as fast or
  // slower, turning up to steer_max_radps more or less, nearest first.
  if (v > 0.0) {
    std::vector<Candidate> around;
    for (double share : {1.0, 0.7, 0.4})
      for (double off = 0.25; off <= zones.steer_max_radps + 1e-9; off += 0.25)
        for (double side : {1.0, -1.0})
          if (mayTurn(side)) around.push_back({v * share, w + side * off});
    std::stable_sort(around.begin(), around.end(), [&](const Candidate& a, const Candidate& b) {
      const auto cost = [&](const Candidate& c) { return 2.0 * (v - c.linear_mps) / v + std::abs(c.angular_radps - w); };
      return cost(a) < cost(b);
    });
    for (const Candidate& c : around) {
      if (!sweepOf(view, check, c.linear_mps, c.angular_radps).ok()) continue;
      out.reason = CommandReason::kGuardAround;
      addDetail(out, "around: the request meets " + refused);
      out.linear_mps = c.linear_mps;
      out.angular_radps = c.angular_radps;
      return {out, verdict};
    }
  }
  out.reason = CommandReason::kGuardStop;
  addDetail(out, "stop: the request meets " + refused);
  if (request_w != 0.0 && sweepOf(view, check, 0.0, request_w).ok()) {
    out.angular_radps = request_w;
    addDetail(out, "turning in place as asked");
  }
  return {out, verdict};
}

}  // namespace poleguard
