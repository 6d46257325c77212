#include "poleguard/controller/paper_law.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace poleguard {

BoxOccupancy occupancyInBox(const GridView& grid, const ControllerParams& p) {
  BoxOccupancy box;
  double sum_x = 0.0, sum_y = 0.0;
  double nearest = std::numeric_limits<double>::infinity();
  const double half = grid.cell_size_m / 2.0;
  for (int ix = 0; ix < grid.num_x; ++ix)
    for (int iy = 0; iy < grid.num_y; ++iy) {
      if (!(grid.cells[grid.index(ix, iy)] & kCellOccupied)) continue;
      const double x = grid.centreX(ix), y = grid.centreY(iy);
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

int turnSideAway(const GridView& grid, const ControllerParams& params, const std::optional<BoxOccupancy>& box) {
  auto away = [](const BoxOccupancy& b) { return b.centroid_angle_rad > 0.0 ? -1 : +1; };
  if (params.turn_side_look_m > 0.0) {
    ControllerParams wide = params;
    wide.box_x_max_m = std::max(params.box_x_max_m, params.turn_side_look_m);
    wide.box_y_min_m = std::min(params.box_y_min_m, -params.turn_side_look_m);
    wide.box_y_max_m = std::max(params.box_y_max_m, params.turn_side_look_m);
    const BoxOccupancy around = occupancyInBox(grid, wide);
    if (around.occupied_cells > 0) return away(around);
  }
  return box && box->occupied_cells > 0 ? away(*box) : +1;
}

double blindBackOffM(const ControllerParams& params) {
  const Footprint f = footprintOf(params.near_memory);
  return f.cornerRadiusM() + params.motion_check.margin_m - f.half_length_m;
}

bool backsOffWhenBlind(const ControllerParams& params) {
  return params.blind_back_off && params.guard_sweep && params.use_local_map && params.backoff_mps > 0.0;
}

void PaperLaw::forgetBlindness() {
  blind_since_us_.reset();
  blind_turn_begun_ = false;
  blind_turned_rad_ = 0.0;
  backing_since_us_.reset();
  blind_backed_m_ = 0.0;
}

VelocityCommand PaperLaw::wish(const GridView& grid, const ValidityView& validity, std::int64_t now_us,
                               double turned_rad, double travelled_m) {
  VelocityCommand wanted;
  wanted.utime = grid.utime;
  wanted.seq = grid.seq;
  const bool blind = validity.invalid_ratio > params_.blind_invalid_ratio;
  if (blind_turn_begun_) blind_turned_rad_ += turned_rad;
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
      mode_ = LawMode::kBlindStop;
      wanted.reason = CommandReason::kBlindStop;
      return wanted;
    }
    if (turn_direction_ == 0) turn_direction_ = startingTurnSide(grid, std::nullopt);
    if (!blind_turn_begun_ && backsOffWhenBlind(params_)) {
      // Back off first, so that the turn's corners clear what fills the view; by the commands, and
      // at most twice as long as that takes (the guard may refuse the backing: it then turns).
      if (backing_since_us_) blind_backed_m_ += std::max(0.0, -travelled_m);
      else backing_since_us_ = now_us;
      const double distance = blindBackOffM(params_);
      const double most_s = 2.0 * distance / params_.backoff_mps;
      if (blind_backed_m_ < distance && now_us - *backing_since_us_ < static_cast<std::int64_t>(most_s * 1e6)) {
        mode_ = LawMode::kBlindBackOff;
        wanted.reason = CommandReason::kBlindTurn;
        wanted.linear_mps = -params_.backoff_mps;
        char backing[64];
        std::snprintf(backing, sizeof backing, "; backing off %.2f of %.2f m before turning", blind_backed_m_, distance);
        wanted.detail += backing;
        return wanted;
      }
    }
    blind_turn_begun_ = true;
    mode_ = LawMode::kBlindTurn;
    wanted.reason = CommandReason::kBlindTurn;
    wanted.angular_radps = turn_direction_ * params_.blind_turn_radps;
    return wanted;
  }
  forgetBlindness();

  const BoxOccupancy box = occupancyInBox(grid, params_);
  if (box.occupied_cells == 0) {
    turn_direction_ = 0;
    mode_ = LawMode::kCruise;
    wanted.reason = CommandReason::kCruise;
    wanted.linear_mps = params_.max_linear_mps;
    return wanted;
  }
  // Turn away from the centroid; once turning, keep the direction until the box is clear.
  if (turn_direction_ == 0) turn_direction_ = startingTurnSide(grid, box);
  mode_ = LawMode::kAvoid;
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
  return wanted;
}

}  // namespace poleguard
