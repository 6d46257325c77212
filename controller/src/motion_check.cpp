#include "poleguard/controller/motion_check.hpp"

#include <algorithm>
#include <cmath>

#include "poleguard/common/speed_change.hpp"

namespace poleguard {

const char* toString(Blocker b) {
  switch (b) {
    case Blocker::kNone: return "clear";
    case Blocker::kOccupied: return "occupied";
    case Blocker::kUnknown: return "unseen";
    case Blocker::kNotDriven: return "not driven through";
    case Blocker::kMover: return "possibly walked into";
    case Blocker::kHeard: return "heard";
  }
  return "?";
}

SweepVerdict checkSweep(const LocalMap& map, const Pose2& centre, double v_now, double w_now, double v, double w,
                        const MotionCheckParams& p, bool unknown_ok) {
  const Footprint& f = map.footprint();
  const double res = map.params().resolution_m;
  const double hl = f.half_length_m + p.margin_m, hw = f.half_width_m + p.margin_m;
  // How deep an odometry-frame point lies inside the grown outline at a pose (negative: outside).
  auto depth = [&](double px, double py, const Pose2& pose) {
    const double dx = px - pose.x, dy = py - pose.y, c = std::cos(pose.theta), s = std::sin(pose.theta);
    const double bx = c * dx + s * dy, by = -s * dx + c * dy;
    return std::min(hl - std::abs(bx), hw - std::abs(by));
  };
  const double spacing = res * 0.7;
  const int nx = static_cast<int>(std::ceil(2 * hl / spacing)), ny = static_cast<int>(std::ceil(2 * hw / spacing));
  const bool backing = v < 0.0;
  auto blocking = [&](MapCell cell) {
    if (occupied(cell)) return Blocker::kOccupied;
    if (cell == MapCell::kUnknown && !unknown_ok) return Blocker::kUnknown;
    if (backing && cell != MapCell::kDriven) return Blocker::kNotDriven;
    return Blocker::kNone;
  };
  auto checkPose = [&](const Pose2& pose) -> SweepVerdict {
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    for (int a = 0; a <= nx; ++a)
      for (int b = 0; b <= ny; ++b) {
        const double bx = -hl + 2 * hl * a / nx, by = -hw + 2 * hw * b / ny;
        const double px = pose.x + c * bx - s * by, py = pose.y + s * bx + c * by;
        Blocker blocker = blocking(map.at(px, py));
        if (blocker == Blocker::kNone && !unknown_ok && map.mayHoldMover(px, py)) blocker = Blocker::kMover;
        if (blocker == Blocker::kNone && map.heard(px, py)) blocker = Blocker::kHeard;
        // Backing needs driven space under the outline itself; the margin is kept from obstacles only.
        const bool in_margin = std::abs(bx) > f.half_length_m || std::abs(by) > f.half_width_m;
        if (blocker == Blocker::kNotDriven && in_margin) blocker = Blocker::kNone;
        if (blocker == Blocker::kNone) continue;
        // The cell's centre: inside the outline already at the start, it may stay, no deeper.
        const double cx = (std::floor(px / res) + 0.5) * res, cy = (std::floor(py / res) + 0.5) * res;
        const double start_depth = depth(cx, cy, centre);
        if (start_depth > -res && depth(cx, cy, pose) <= start_depth + 1e-3) continue;
        return {blocker, px, py};
      }
    return {};
  };
  // Go on as now for the latency, follow the command for commit_s, then brake.
  Pose2 pose = centre, checked = centre;
  double lin = v_now, ang = w_now, t = 0.0;
  const double dt = p.step_s;
  for (int k = 0; k < 2000; ++k) {
    double target_v = lin, target_w = ang;
    if (t >= p.latency_s) {
      const bool braking = t >= p.latency_s + p.commit_s;
      target_v = braking ? 0.0 : v;
      target_w = braking ? 0.0 : w;
      // Braking at the base's deceleration; speeding up and reversing at the controller's limit.
      lin = speedToward(lin, target_v, {p.linear_accel_mps2, p.linear_decel_mps2, p.linear_accel_mps2}, dt);
      ang = speedToward(ang, target_w, {p.angular_accel_radps2, p.angular_accel_radps2, p.angular_accel_radps2}, dt);
      if (braking && lin == 0.0 && ang == 0.0) break;
    }
    pose = compose(pose, arcMotion(lin, ang, dt));
    t += dt;
    // A pose is looked at once it has moved a third of a cell (or turned as much at a corner).
    const double moved = std::hypot(pose.x - checked.x, pose.y - checked.y) +
                         std::abs(std::remainder(pose.theta - checked.theta, 2 * M_PI)) * std::hypot(hl, hw);
    if (moved < res / 3) continue;
    checked = pose;
    if (SweepVerdict verdict = checkPose(pose); !verdict.ok()) return verdict;
  }
  if (pose.x != checked.x || pose.y != checked.y || pose.theta != checked.theta) return checkPose(pose);
  return {};
}

double sweepReachM(const MotionCheckParams& p, double max_linear_mps, const Footprint& f) {
  const double v = max_linear_mps;
  return v * (p.latency_s + p.commit_s) + v * v / (2.0 * p.linear_decel_mps2) +
         std::hypot(f.half_length_m + p.margin_m, f.half_width_m + p.margin_m);
}

std::vector<Candidate> candidatesNear(double wish_v, double wish_w, double max_v, double max_w, double backoff_v,
                                      const CandidateChoice& choice) {
  const double creep_v = choice.creep_v;
  std::vector<Candidate> out;
  // A wish to turn in place that cannot be had may be had by creeping forward out of where it is.
  if (wish_v == 0.0 && creep_v > 0.0)
    for (double w : {wish_w, 0.0, 0.5, -0.5}) out.push_back({creep_v, w});
  const double turn_rates[] = {0.0, 0.5, 1.0, 1.5, 2.0, 3.0};
  const double speed_fractions[] = {1.0, 0.7, 0.4, 0.15, 0.0};
  const double v0 = std::max(0.0, wish_v);
  for (double fraction : speed_fractions) {
    const double v = v0 * fraction;
    // Creeping straight on, slower than this, makes no way: backing off and turning does.
    if (v > 0.0 && v < 0.05 && fraction < 1.0) continue;
    out.push_back({v, wish_w});
    for (double rate : turn_rates) {
      for (int side : {1, -1}) {
        const double w = side * std::min(rate, max_w);
        if (w == 0.0 && v > 0.0 && v < choice.straight_creep_min_mps) continue;
        if (w != wish_w && !(rate == 0.0 && side < 0)) out.push_back({v, w});
      }
    }
    if (v0 == 0.0) break;
  }
  out.push_back({-std::abs(backoff_v), 0.0});
  // Nearest first: speed lost weighs most, then turning the other way, then how much the turn changes.
  auto cost = [&](const Candidate& c) {
    double cost = 2.0 * std::abs(c.linear_mps - wish_v) / std::max(max_v, 1e-6) + std::abs(c.angular_radps - wish_w) / 2.0;
    if (wish_w != 0.0 && c.angular_radps * wish_w < 0.0) cost += choice.other_way_cost;
    if (c.linear_mps < 0.0) cost += 1.5;
    if (c.linear_mps == 0.0 && c.angular_radps == 0.0) cost += 4.0;  // holding still is the last resort
    if (wish_v == 0.0 && c.linear_mps > 0.0) cost += 0.75;           // after turning in place either way
    if (wish_w != 0.0 && c.linear_mps == 0.0 && c.angular_radps * wish_w > 0.0) cost -= choice.in_place_turn_discount;
    return cost;
  };
  std::stable_sort(out.begin(), out.end(), [&](const Candidate& a, const Candidate& b) { return cost(a) < cost(b); });
  return out;
}

}  // namespace poleguard
