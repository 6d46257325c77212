#include "poleguard/controller/near_memory.hpp"

#include <algorithm>
#include <cmath>

#include "poleguard/controller/controller_views.hpp"

namespace poleguard {

namespace {
// The pose after driving (v, w) for t from the centre's origin, heading x: an arc, or a line.
void arcPose(double v, double w, double t, double& x, double& y, double& theta) {
  theta = w * t;
  if (std::abs(w) < 1e-9) {
    x = v * t;
    y = 0.0;
  } else {
    x = v / w * std::sin(theta);
    y = v / w * (1.0 - std::cos(theta));
  }
}
}  // namespace

Motion arcMotion(double linear_mps, double angular_radps, double t_s) {
  Motion m;
  if (t_s > 0.0) arcPose(linear_mps, angular_radps, t_s, m.x, m.y, m.theta);
  return m;
}

void NearMemory::update(const GridView& grid, const Motion& moved, std::int64_t now_us) {
  half_cell_m_ = grid.cell_size_m / 2.0;
  const double c = params_.centre_behind_origin_m;
  if (!moved.none()) {
    const double mx = moved.x, my = moved.y, mt = moved.theta;
    const double cos_t = std::cos(mt), sin_t = std::sin(mt);
    for (Cell& cell : cells_) {
      // Into the centre's old frame, then into its new one: p' = R(-theta) (p - m).
      const double px = cell.x + c - mx, py = cell.y - my;
      cell.x = cos_t * px + sin_t * py - c;
      cell.y = -sin_t * px + cos_t * py;
    }
  }
  const auto keep_us = static_cast<std::int64_t>(params_.keep_s * 1e6);
  // Forgotten: too old, too far, or seen again now (then remembered afresh below). Floor seen in a
  // remembered cell does not clear it: a thin table leg leaves most of its cell's floor in view.
  cells_.erase(std::remove_if(cells_.begin(), cells_.end(),
                              [&](const Cell& cell) {
                                if (now_us - cell.seen_us > keep_us) return true;
                                if (std::hypot(cell.x + c, cell.y) > params_.region_m) return true;
                                const auto at = grid.cellAt(cell.x, cell.y);
                                return at && (grid.cells[grid.index(at->ix, at->iy)] & kCellOccupied) != 0;
                              }),
               cells_.end());
  for (int ix = 0; ix < grid.num_x; ++ix) {
    const double x = grid.centreX(ix);
    if (x + c - half_cell_m_ > params_.region_m) break;
    for (int iy = 0; iy < grid.num_y; ++iy) {
      if (!(grid.cells[grid.index(ix, iy)] & kCellOccupied)) continue;
      const double y = grid.centreY(iy);
      if (std::hypot(x + c, y) <= params_.region_m) cells_.push_back({x, y, now_us});
    }
  }
}

bool NearMemory::sweepHits(double linear_mps, double angular_radps) const {
  if (cells_.empty() || (linear_mps == 0.0 && angular_radps == 0.0)) return false;
  const double grow = half_cell_m_ + params_.margin_m;
  const double hl = params_.half_length_m + grow, hw = params_.half_width_m + grow;
  const double c = params_.centre_behind_origin_m;
  // How deep a cell lies inside the grown footprint at a pose (negative: outside).
  auto depth = [&](const Cell& cell, double px, double py, double cos_t, double sin_t) {
    const double dx = cell.x + c - px, dy = cell.y - py;
    const double bx = cos_t * dx + sin_t * dy, by = -sin_t * dx + cos_t * dy;
    return std::min(hl - std::abs(bx), hw - std::abs(by));
  };
  const int steps = std::max(1, static_cast<int>(std::ceil(params_.horizon_s / params_.step_s)));
  for (const Cell& cell : cells_) {
    // A cell already within the margin may stay there, as long as the motion does not go deeper.
    const double allowed = std::max(0.0, depth(cell, 0.0, 0.0, 1.0, 0.0)) + 1e-3;
    for (int k = 1; k <= steps; ++k) {
      double px, py, theta;
      arcPose(linear_mps, angular_radps, params_.horizon_s * k / steps, px, py, theta);
      if (depth(cell, px, py, std::cos(theta), std::sin(theta)) > allowed) return true;
    }
  }
  return false;
}

}  // namespace poleguard
