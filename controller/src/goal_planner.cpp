#include "poleguard/controller/goal_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

namespace poleguard {
namespace {

struct Window {
  const LocalMap& map;
  double res;
  int n;
  long rowOf(double x) const { return static_cast<long>(std::floor((x - map.originX()) / res)); }
  long colOf(double y) const { return static_cast<long>(std::floor((y - map.originY()) / res)); }
  double x(long i) const { return map.originX() + (i + 0.5) * res; }
  double y(long j) const { return map.originY() + (j + 0.5) * res; }
  bool inside(long i, long j) const { return i >= 0 && j >= 0 && i < n && j < n; }
};

bool holds(const LocalMap& map, std::size_t k) {
  return occupied(map.cells()[k]) || map.heardAt(k);
}

// Each cell's distance to the nearest held cell's centre, in metres (a chamfer transform, 1 and
// sqrt 2 steps), up to `cap`.
std::vector<float> distanceToHeld(const Window& w, double cap) {
  const auto n = static_cast<long>(w.n);
  std::vector<float> d(static_cast<std::size_t>(n * n), static_cast<float>(cap));
  for (long k = 0; k < n * n; ++k)
    if (holds(w.map, static_cast<std::size_t>(k))) d[k] = 0.0f;
  const float straight = static_cast<float>(w.res), diagonal = static_cast<float>(w.res * M_SQRT2);
  auto relax = [&](long i, long j, long di, long dj, float step) {
    if (i + di < 0 || j + dj < 0 || i + di >= n || j + dj >= n) return;
    float& here = d[i * n + j];
    here = std::min(here, d[(i + di) * n + (j + dj)] + step);
  };
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < n; ++j) {
      relax(i, j, -1, 0, straight), relax(i, j, 0, -1, straight);
      relax(i, j, -1, -1, diagonal), relax(i, j, -1, 1, diagonal);
    }
  for (long i = n - 1; i >= 0; --i)
    for (long j = n - 1; j >= 0; --j) {
      relax(i, j, 1, 0, straight), relax(i, j, 0, 1, straight);
      relax(i, j, 1, 1, diagonal), relax(i, j, 1, -1, diagonal);
    }
  return d;
}

}  // namespace

bool goalClosed(const LocalMap& map, double gx, double gy, const GoalParams& p) {
  const Window w{map, map.params().resolution_m, map.size()};
  const long gi = w.rowOf(gx), gj = w.colOf(gy);
  if (!w.inside(gi, gj)) return false;
  const double near = p.goal_inflate_m;
  const int r = static_cast<int>(std::ceil(near / w.res));
  for (int di = -r; di <= r; ++di)
    for (int dj = -r; dj <= r; ++dj)
      if ((di * di + dj * dj) * w.res * w.res <= near * near && w.inside(gi + di, gj + dj) &&
          holds(map, static_cast<std::size_t>((gi + di) * w.n + gj + dj)))
        return true;
  return false;
}

std::optional<GoalPath> planToGoal(const LocalMap& map, const Pose2& from, double gx, double gy, const GoalParams& p) {
  const Window w{map, map.params().resolution_m, map.size()};
  const long si = w.rowOf(from.x), sj = w.colOf(from.y);
  if (!w.inside(si, sj)) return std::nullopt;
  const std::vector<float> clearance = distanceToHeld(w, p.keep_off_m + w.res);
  const auto cells = static_cast<std::size_t>(w.n) * w.n;
  std::vector<double> cost(cells, std::numeric_limits<double>::infinity());
  std::vector<std::int32_t> parent(cells, -1);
  using Entry = std::pair<double, std::int32_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto start = static_cast<std::int32_t>(si * w.n + sj);
  cost[start] = 0.0;
  open.push({0.0, start});
  const long gi = w.rowOf(gx), gj = w.colOf(gy);
  const bool goal_inside = w.inside(gi, gj);
  // The robot's own footprint may stand in closed cells (beside a wall): it may leave them, not enter more.
  const double footprint_r2 = std::pow(map.footprint().cornerRadiusM(), 2);
  const double goal_r2 = std::pow(p.inflate_m + w.res, 2), unknown_r2 = std::pow(p.unknown_closed_within_m, 2);
  auto squared = [](double dx, double dy) { return dx * dx + dy * dy; };
  while (!open.empty()) {
    const auto [c, k] = open.top();
    open.pop();
    if (c > cost[k]) continue;
    if (goal_inside && k == gi * w.n + gj) break;
    const long i = k / w.n, j = k % w.n;
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        if ((di == 0 && dj == 0) || !w.inside(i + di, j + dj)) continue;
        const auto m = static_cast<std::int32_t>((i + di) * w.n + (j + dj));
        const double mx = w.x(i + di), my = w.y(j + dj);
        const double from_start2 = squared(mx - from.x, my - from.y);
        const bool near_start = from_start2 <= footprint_r2;
        // Near the goal the centre may come as near as the footprint's half width and the margin:
        // a goal beside a wall or a desk is reached, not refused.
        if (clearance[m] < p.inflate_m && !near_start &&
            !(clearance[m] >= p.goal_inflate_m && squared(mx - gx, my - gy) <= goal_r2))
          continue;
        // Unseen floor near the robot is not to be driven into: the guard keeps out of it, and the
        // camera sees no floor nearer than about 0.6 m; farther on it will be seen on the way.
        if (map.cells()[m] == MapCell::kUnknown && !near_start && from_start2 < unknown_r2) continue;
        const double step = (di != 0 && dj != 0 ? M_SQRT2 : 1.0) * w.res;
        double weight = map.cells()[m] == MapCell::kUnknown ? p.unknown_cost : 1.0;
        // Nearer than keep_off_m to something held: dearer, the nearer the dearer.
        if (clearance[m] < p.keep_off_m)
          weight += p.near_cost * (p.keep_off_m - clearance[m]) / std::max(p.keep_off_m - p.inflate_m, w.res);
        const double next = c + step * weight;
        if (next < cost[m]) {
          cost[m] = next;
          parent[m] = k;
          open.push({next, m});
        }
      }
  }
  // The end: the goal's cell if reached, else the reached cell leaving the least to go.
  std::int32_t end = -1;
  if (goal_inside && std::isfinite(cost[gi * w.n + gj])) {
    end = static_cast<std::int32_t>(gi * w.n + gj);
  } else {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < cells; ++k) {
      if (!std::isfinite(cost[k])) continue;
      const long i = static_cast<long>(k) / w.n, j = static_cast<long>(k) % w.n;
      const double left = cost[k] + std::hypot(gx - w.x(i), gy - w.y(j)) * p.unknown_cost;
      if (left < best) best = left, end = static_cast<std::int32_t>(k);
    }
  }
  if (end < 0) return std::nullopt;
  GoalPath path;
  path.reaches_goal = goal_inside && end == gi * w.n + gj;
  for (std::int32_t k = end; k >= 0; k = parent[k]) path.points.push_back({w.x(k / w.n), w.y(k % w.n)});
  std::reverse(path.points.begin(), path.points.end());
  for (std::size_t q = 1; q < path.points.size(); ++q)
    path.length_m += std::hypot(path.points[q].first - path.points[q - 1].first, path.points[q].second - path.points[q - 1].second);
  if (path.reaches_goal) {
    path.points.back() = {gx, gy};
  }
  return path;
}

GoalWish followPath(const GoalPath& path, const Pose2& robot, double gx, double gy, double max_linear_mps,
                    double max_angular_radps, const GoalParams& p) {
  // The point lookahead_m along the way (its end if nearer); the goal itself when the way reaches it
  // and it is nearer than that.
  double tx = gx, ty = gy;
  const double to_goal = std::hypot(gx - robot.x, gy - robot.y);
  if (!(path.reaches_goal && to_goal <= p.lookahead_m) && !path.points.empty()) {
    double along = 0.0;
    tx = path.points.back().first, ty = path.points.back().second;
    for (std::size_t q = 1; q < path.points.size(); ++q) {
      along += std::hypot(path.points[q].first - path.points[q - 1].first, path.points[q].second - path.points[q - 1].second);
      if (along >= p.lookahead_m) {
        tx = path.points[q].first, ty = path.points[q].second;
        break;
      }
    }
  }
  // A way that ends where the robot stands (nothing seen to drive on toward the goal): face the
  // goal, so that the camera sees that way.
  if (std::hypot(tx - robot.x, ty - robot.y) < 0.2) tx = gx, ty = gy;
  const double off = std::remainder(std::atan2(ty - robot.y, tx - robot.x) - robot.theta, 2 * M_PI);
  GoalWish wish;
  wish.target_x = tx;
  wish.target_y = ty;
  wish.angular_radps = std::clamp(p.turn_gain_per_s * off, -max_angular_radps, max_angular_radps);
  if (std::abs(off) >= p.turn_in_place_rad) return wish;  // turn toward the way first
  const double top = max_linear_mps * p.speed_share;
  // Slower as it turns, and within a metre of the goal (not below a creep).
  wish.linear_mps = top * (1.0 - std::abs(off) / p.turn_in_place_rad) * std::clamp(to_goal, 0.25, 1.0);
  return wish;
}

}  // namespace poleguard
