#include "poleguard/simulator/world_builder.hpp"

#include <algorithm>

namespace poleguard {

namespace {
constexpr double kEps = 1e-9;

// [lo, hi] minus the given intervals, as the intervals that remain.
std::vector<std::pair<double, double>> subtract(double lo, double hi, std::vector<std::pair<double, double>> cuts) {
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::pair<double, double>> out;
  double at = lo;
  for (const auto& [a, b] : cuts) {
    if (b <= at + kEps) continue;
    if (a > at + kEps) out.emplace_back(at, std::min(a, hi));
    at = std::max(at, b);
    if (at >= hi - kEps) break;
  }
  if (at < hi - kEps) out.emplace_back(at, hi);
  return out;
}
}  // namespace

void WorldBuilder::box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, bool specular) {
  w_.boxes.push_back({lo.cwiseMin(hi), lo.cwiseMax(hi), specular});
}

void WorldBuilder::room(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double height, double thickness) {
  box({lo.x() - thickness, lo.y() - thickness, 0}, {hi.x() + thickness, lo.y(), height});
  box({lo.x() - thickness, hi.y(), 0}, {hi.x() + thickness, hi.y() + thickness, height});
  box({lo.x() - thickness, lo.y(), 0}, {lo.x(), hi.y(), height});
  box({hi.x(), lo.y(), 0}, {hi.x() + thickness, hi.y(), height});
  w_.view_min = lo - Eigen::Vector2d(0.3, 0.3);
  w_.view_max = hi + Eigen::Vector2d(0.3, 0.3);
}

void WorldBuilder::wallsAround(const std::vector<FloorRect>& free) {
  const double t = kWallThicknessM, h = kWallHeightM;
  Eigen::Vector2d view_lo = free.front().lo, view_hi = free.front().hi;
  for (std::size_t i = 0; i < free.size(); ++i) {
    const FloorRect& a = free[i];
    view_lo = view_lo.cwiseMin(a.lo);
    view_hi = view_hi.cwiseMax(a.hi);
    // Each edge: along axis `along`, at `fixed` on the other axis, outward `sign`.
    for (int axis = 0; axis < 2; ++axis) {
      const int along = 1 - axis;  // an edge at x = const runs along y
      for (const double sign : {-1.0, 1.0}) {
        const double fixed = sign < 0 ? a.lo[axis] : a.hi[axis];
        std::vector<std::pair<double, double>> open;
        for (std::size_t j = 0; j < free.size(); ++j) {
          if (j == i) continue;
          const FloorRect& b = free[j];
          // b lies beyond this edge (it reaches past it, and starts at or before it).
          const bool beyond = sign > 0 ? (b.hi[axis] > fixed + kEps && b.lo[axis] <= fixed + kEps)
                                       : (b.lo[axis] < fixed - kEps && b.hi[axis] >= fixed - kEps);
          if (beyond) open.emplace_back(std::max(a.lo[along], b.lo[along]), std::min(a.hi[along], b.hi[along]));
        }
        // The wall runs a thickness past an end that is the rectangle's corner, so that outer corners
        // close, unless that would put it into free space (a doorway's jamb beside a corridor).
        auto inFree = [&](const Eigen::Vector2d& lo2, const Eigen::Vector2d& hi2) {
          for (const FloorRect& b : free)
            if (lo2.x() < b.hi.x() - kEps && hi2.x() > b.lo.x() + kEps && lo2.y() < b.hi.y() - kEps && hi2.y() > b.lo.y() + kEps)
              return true;
          return false;
        };
        for (const auto& [from, to] : subtract(a.lo[along], a.hi[along], open)) {
          Eigen::Vector2d lo2, hi2;
          lo2[axis] = sign < 0 ? fixed - t : fixed;
          hi2[axis] = sign < 0 ? fixed : fixed + t;
          lo2[along] = from;
          hi2[along] = to;
          Eigen::Vector2d ext_lo = lo2, ext_hi = hi2;
          ext_lo[along] -= t;
          ext_hi[along] = lo2[along];
          if (from <= a.lo[along] + kEps && !inFree(ext_lo, ext_hi)) lo2[along] -= t;
          ext_lo = lo2;
          ext_lo[along] = hi2[along];
          ext_hi = hi2;
          ext_hi[along] += t;
          if (to >= a.hi[along] - kEps && !inFree(ext_lo, ext_hi)) hi2[along] += t;
          box({lo2.x(), lo2.y(), 0.0}, {hi2.x(), hi2.y(), h});
        }
      }
    }
  }
  w_.view_min = view_lo - Eigen::Vector2d(0.3, 0.3);
  w_.view_max = view_hi + Eigen::Vector2d(0.3, 0.3);
}

void WorldBuilder::post(const Eigen::Vector2d& at, double radius, double height, bool specular) {
  w_.cylinders.push_back({at, radius, 0.0, height, specular});
}

void WorldBuilder::table(const Eigen::Vector2d& centre, const Eigen::Vector2d& size, double height, double top,
                         double leg, bool specular_legs) {
  const Eigen::Vector2d half = size / 2;
  box({centre.x() - half.x(), centre.y() - half.y(), height - top}, {centre.x() + half.x(), centre.y() + half.y(), height});
  for (int i = 0; i < 4; ++i) {
    const double sx = (i & 1) ? 1 : -1, sy = (i & 2) ? 1 : -1;
    const Eigen::Vector2d at(centre.x() + sx * (half.x() - leg), centre.y() + sy * (half.y() - leg));
    w_.cylinders.push_back({at, leg / 2, 0.0, height - top, specular_legs});
  }
}

void WorldBuilder::walker(const Eigen::Vector2d& start, std::vector<Eigen::Vector2d> path, double speed_mps) {
  Person p;
  p.start = start;
  p.path = std::move(path);
  p.speed_mps = speed_mps;
  w_.people.push_back(p);
}

void WorldBuilder::stepIn(const Eigen::Vector2d& at, const StepIn& step) {
  Person p;
  p.start = at;
  p.step_in = step;
  w_.people.push_back(p);
}

void WorldBuilder::opening(const FloorRect& where, double depth, double top) {
  FloorOpening o;
  o.min_corner = where.lo;
  o.max_corner = where.hi;
  o.top_m = top;
  o.bottom_m = top - depth;
  w_.openings.push_back(o);
}

void WorldBuilder::stairsDown(const FloorRect& well, FloorOpening::Side from, int steps, double rise, double going) {
  for (int k = 0; k < steps; ++k) {
    FloorRect step = well;
    const double in = k * going;  // this step's rim, from the well's side `from`
    switch (from) {
      case FloorOpening::Side::kMinX: step.lo.x() += in; break;
      case FloorOpening::Side::kMaxX: step.hi.x() -= in; break;
      case FloorOpening::Side::kMinY: step.lo.y() += in; break;
      case FloorOpening::Side::kMaxY: step.hi.y() -= in; break;
    }
    if (step.lo.x() >= step.hi.x() || step.lo.y() >= step.hi.y()) break;
    opening(step, rise, -k * rise);
  }
}

void WorldBuilder::rampDown(const FloorRect& where, FloorOpening::Side from, double depth, double slope, double top) {
  opening(where, depth, top);
  w_.openings.back().ramp_slope = slope;
  w_.openings.back().ramp_side = from;
}

void WorldBuilder::threshold(const FloorRect& where, double height) {
  box({where.lo.x(), where.lo.y(), 0.0}, {where.hi.x(), where.hi.y(), height});
}

}  // namespace poleguard
