#include "poleguard/controller/local_map.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "poleguard/controller/controller_views.hpp"

namespace poleguard {

namespace {
// Where a frame's grid lies in the odometry frame: its ground frame (x forward, y left) has its
// origin under the sensor, centre_behind_origin_m ahead of the robot's centre at `centre`.
struct GridPlacement {
  GridPlacement(const GridView& grid, const Pose2& centre, double centre_behind_origin_m, double map_resolution_m)
      : grid(grid),
        c(std::cos(centre.theta)),
        s(std::sin(centre.theta)),
        ox(centre.x + c * centre_behind_origin_m),
        oy(centre.y + s * centre_behind_origin_m),
        // Each grid cell is sampled at the map's resolution, so that every map cell under it is reached.
        per_side(std::max(1, static_cast<int>(std::ceil(grid.cell_size_m / map_resolution_m * 1.5)))) {}
  // The odometry-frame point of ground point (gx, gy).
  double odometryX(double gx, double gy) const { return ox + c * gx - s * gy; }
  double odometryY(double gx, double gy) const { return oy + s * gx + c * gy; }
  // visit(x, y) at the odometry-frame sample points of grid cell (ix, iy).
  template <class Visit>
  void forEachSample(int ix, int iy, Visit&& visit) const {
    for (int a = 0; a < per_side; ++a)
      for (int b = 0; b < per_side; ++b) {
        const double gx = grid.x_min_m + (ix + (a + 0.5) / per_side) * grid.cell_size_m;
        const double gy = grid.y_min_m + (iy + (b + 0.5) / per_side) * grid.cell_size_m;
        visit(odometryX(gx, gy), odometryY(gx, gy));
      }
  }
  // The flags of the grid cell holding odometry point (x, y); nothing outside the grid.
  std::optional<std::uint8_t> flagsAt(double x, double y) const {
    const double gx = c * (x - ox) + s * (y - oy), gy = -s * (x - ox) + c * (y - oy);
    const auto at = grid.cellAt(gx, gy);
    if (!at) return std::nullopt;
    return grid.cells[grid.index(at->ix, at->iy)];
  }
  const GridView& grid;
  double c, s, ox, oy;
  int per_side;
};
}  // namespace

GridView withoutFloorBehindObstacles(GridView grid, double share) {
  if (!(share > 0.0)) return grid;
  const std::vector<std::uint8_t> seen = grid.cells;
  const double step = grid.cell_size_m / 2;
  for (int ix = 0; ix < grid.num_x; ++ix)
    for (int iy = 0; iy < grid.num_y; ++iy) {
      std::uint8_t& flags = grid.cells[grid.index(ix, iy)];
      if (!(flags & kCellFloor) || (flags & kCellOccupied)) continue;
      // Back along the line of sight from the cell's centre toward the sensor.
      const double x = grid.centreX(ix), y = grid.centreY(iy), range = std::hypot(x, y);
      if (!(range > 0.0)) continue;
      const double behind = std::min(range, share * range + grid.cell_size_m), ux = x / range, uy = y / range;
      for (double d = step;; d += step) {
        const double back = std::min(d, behind);  // in half cells, and the reach's end itself
        const auto at = grid.cellAt(x - ux * back, y - uy * back);
        // An obstacle's face, or an opening's far wall seen across it (drop points and points a
        // little below the floor before it): the bottom tau of the face, the top tau of the wall,
        // is floor to the detector and lands behind them.
        if (at && (seen[grid.index(at->ix, at->iy)] & (kCellObstacle | kCellDrop | kCellBelowFloor))) {
          flags = static_cast<std::uint8_t>(flags & ~kCellFloor);
          break;
        }
        if (back == behind) break;
      }
    }
  return grid;
}

Pose2 compose(const Pose2& from, const Motion& m) {
  const double c = std::cos(from.theta), s = std::sin(from.theta);
  return {from.x + c * m.x - s * m.y, from.y + s * m.x + c * m.y, std::remainder(from.theta + m.theta, 2.0 * M_PI)};
}

LocalMap::LocalMap(LocalMapParams params, Footprint footprint) : params_(params), footprint_(footprint) {
  if (!(params_.resolution_m > 0.0) || params_.size_cells < 8)
    throw std::invalid_argument("local map: resolution must be positive and the window at least 8 cells");
  const auto n = static_cast<std::size_t>(params_.size_cells) * params_.size_cells;
  cells_.assign(n, MapCell::kUnknown);
  confidence_.assign(n, 0);
  touched_.assign(n, 0);
  floor_seen_us_.assign(n, kNever);
  may_hold_mover_.assign(n, 0);
  heard_.assign(n, 0);
  below_floor_.assign(n, 0);
}

long LocalMap::indexOf(double x, double y) const {
  const double fi = std::floor(x / params_.resolution_m) - origin_i_, fj = std::floor(y / params_.resolution_m) - origin_j_;
  if (!(fi >= 0.0 && fj >= 0.0 && fi < params_.size_cells && fj < params_.size_cells)) return -1;
  return static_cast<long>(fi) * params_.size_cells + static_cast<long>(fj);
}

MapCell LocalMap::at(double x, double y) const {
  const long k = indexOf(x, y);
  return k < 0 ? MapCell::kUnknown : cells_[static_cast<std::size_t>(k)];
}

bool LocalMap::heard(double x, double y) const {
  const long k = indexOf(x, y);
  return k >= 0 && heard_[static_cast<std::size_t>(k)] != 0;
}

void LocalMap::hear(const std::vector<SonarReading>& readings, const SonarBeam& beam, const Pose2& centre) {
  const double use_within = params_.sonar_use_within_m, res = params_.resolution_m;
  if (!started_ || !(use_within > 0.0)) return;
  const double c = std::cos(centre.theta), s = std::sin(centre.theta);
  for (const SonarReading& r : readings) {
    if (std::abs(std::remainder(r.at.bearing_rad, 2 * M_PI)) < params_.sonar_min_bearing_rad) continue;
    const double tx = centre.x + c * r.at.x_m - s * r.at.y_m, ty = centre.y + s * r.at.x_m + c * r.at.y_m;
    const double bearing = centre.theta + r.at.bearing_rad;
    const bool echo = r.range_m < beam.max_range_m && r.range_m <= use_within;
    const double clear_to = std::min(r.range_m, use_within) - (echo ? res : 0.0);
    auto mark = [&](double d, double a, std::uint8_t value) {
      const long k = indexOf(tx + d * std::cos(a), ty + d * std::sin(a));
      if (k >= 0) heard_[static_cast<std::size_t>(k)] = value;
    };
    // Nothing echoed nearer than the range: what was heard there has gone (or was never there).
    const double far = std::max(clear_to, res);
    const int sides = std::max(1, static_cast<int>(std::ceil(2 * beam.half_angle_rad * far / (res / 2))));
    for (int i = 0; i <= sides; ++i) {
      const double a = bearing + beam.half_angle_rad * (2.0 * i / sides - 1.0);
      for (double d = beam.min_range_m; d < clear_to; d += res / 2) mark(d, a, 0);
      if (echo) mark(r.range_m, a, 1);
    }
  }
}

bool LocalMap::mayHoldMover(double x, double y) const {
  const long k = indexOf(x, y);
  return k >= 0 && may_hold_mover_[static_cast<std::size_t>(k)] != 0;
}

std::size_t LocalMap::count(MapCell kind) const { return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), kind)); }

void LocalMap::recentre(const Pose2& centre) {
  const int n = params_.size_cells;
  const double res = params_.resolution_m;
  const long want_i = static_cast<long>(std::floor(centre.x / res)) - n / 2;
  const long want_j = static_cast<long>(std::floor(centre.y / res)) - n / 2;
  if (started_) {
    const double cx = (origin_i_ + n / 2) * res, cy = (origin_j_ + n / 2) * res;
    if (std::hypot(centre.x - cx, centre.y - cy) <= params_.recentre_after_m) return;
  }
  const long di = want_i - origin_i_, dj = want_j - origin_j_;
  std::vector<MapCell> cells(cells_.size(), MapCell::kUnknown);
  std::vector<std::uint8_t> confidence(cells_.size(), 0);
  std::vector<std::int64_t> floor_seen(cells_.size(), kNever);
  std::vector<std::uint8_t> heard(cells_.size(), 0), below_floor(cells_.size(), 0);
  if (started_)
    for (int i = 0; i < n; ++i) {
      const long oi = i + di;
      if (oi < 0 || oi >= n) continue;
      for (int j = 0; j < n; ++j) {
        const long oj = j + dj;
        if (oj < 0 || oj >= n) continue;
        const auto from = static_cast<std::size_t>(oi * n + oj), to = static_cast<std::size_t>(i) * n + j;
        cells[to] = cells_[from];
        confidence[to] = confidence_[from];
        floor_seen[to] = floor_seen_us_[from];
        heard[to] = heard_[from];
        below_floor[to] = below_floor_[from];
      }
    }
  cells_.swap(cells);
  confidence_.swap(confidence);
  floor_seen_us_.swap(floor_seen);
  heard_.swap(heard);
  below_floor_.swap(below_floor);
  std::fill(touched_.begin(), touched_.end(), 0u);
  origin_i_ = want_i;
  origin_j_ = want_j;
}

void LocalMap::markDisc(const Pose2& centre, double radius, MapCell kind, bool only_unknown, double max_ahead_m) {
  const double res = params_.resolution_m, c = std::cos(centre.theta), s = std::sin(centre.theta);
  for (double x = -radius; x <= radius; x += res / 2)
    for (double y = -radius; y <= radius; y += res / 2) {
      if (x * x + y * y > radius * radius || c * x + s * y > max_ahead_m) continue;
      const long k = indexOf(centre.x + x, centre.y + y);
      if (k < 0) continue;
      auto& cell = cells_[static_cast<std::size_t>(k)];
      if (!only_unknown || (cell == MapCell::kUnknown && !below_floor_[static_cast<std::size_t>(k)])) cell = kind;
    }
}

void LocalMap::markFootprint(const Pose2& centre, std::int64_t now_us) {
  const double res = params_.resolution_m, c = std::cos(centre.theta), s = std::sin(centre.theta);
  for (double bx = -footprint_.half_length_m; bx <= footprint_.half_length_m; bx += res / 2)
    for (double by = -footprint_.half_width_m; by <= footprint_.half_width_m; by += res / 2) {
      const long k = indexOf(centre.x + c * bx - s * by, centre.y + s * bx + c * by);
      if (k < 0) continue;
      cells_[static_cast<std::size_t>(k)] = MapCell::kDriven;
      confidence_[static_cast<std::size_t>(k)] = 0;
      floor_seen_us_[static_cast<std::size_t>(k)] = now_us;  // nothing else stands where the robot does
      heard_[static_cast<std::size_t>(k)] = 0;
      below_floor_[static_cast<std::size_t>(k)] = 0;
    }
}

const GridView& LocalMap::evidenceOf(const GridView& grid, GridView& scratch) const {
  const bool last = grid.cells == evidence_from_ && grid.num_x == evidence_.num_x && grid.num_y == evidence_.num_y &&
                    grid.cell_size_m == evidence_.cell_size_m && grid.x_min_m == evidence_.x_min_m &&
                    grid.y_min_m == evidence_.y_min_m;
  if (last) return evidence_;
  scratch = withoutFloorBehindObstacles(grid, params_.floor_behind_obstacle_share);
  return scratch;
}

GridView LocalMap::withRemembered(GridView grid, const Pose2& centre) const {
  if (!started_) return grid;
  const GridPlacement placed(grid, centre, footprint_.centre_behind_origin_m, params_.resolution_m);
  GridView scratch;
  const GridView& evidence = evidenceOf(grid, scratch);
  for (int ix = 0; ix < grid.num_x; ++ix)
    for (int iy = 0; iy < grid.num_y; ++iy) {
      std::uint8_t& flags = grid.cells[grid.index(ix, iy)];
      if (evidence.cells[grid.index(ix, iy)] != 0) continue;  // the frame saw this cell: what it saw stands
      placed.forEachSample(ix, iy, [&](double x, double y) {
        const MapCell cell = at(x, y);
        if (cell == MapCell::kObstacle) flags |= kCellObstacle;
        else if (cell == MapCell::kPole) flags |= kCellPole;
        else if (cell == MapCell::kDrop) flags |= kCellDrop;
      });
    }
  return grid;
}

void LocalMap::update(const GridView& seen_grid, const Pose2& centre, bool blind) {
  recentre(centre);
  evidence_ = withoutFloorBehindObstacles(seen_grid, params_.floor_behind_obstacle_share);
  evidence_from_ = seen_grid.cells;
  const GridView& grid = evidence_;
  const bool first_frame = !started_;
  if (!started_) {
    started_ = true;
    if (params_.start_disc_free) {
      const double r = footprint_.cornerRadiusM() + 2 * params_.resolution_m;
      markDisc(centre, r, MapCell::kFree, true);
    }
  }
  ++frame_;
  const std::int64_t now_us = grid.utime;
  const bool movers = params_.mover_speed_mps > 0.0;
  const GridPlacement placed(grid, centre, footprint_.centre_behind_origin_m, params_.resolution_m);
  auto forEachPoint = [&](int ix, int iy, auto&& visit) {
    placed.forEachSample(ix, iy, [&](double x, double y) {
      const long k = indexOf(x, y);
      if (k >= 0) visit(static_cast<std::size_t>(k));
    });
  };
  // Whether the whole of map cell k lies on grid cells that saw floor and nothing on it: only then is
  // its floor seen. A cell on the edge of an obstacle's grid cell, or of space the grid did not see,
  // is neither freed nor cleared by the floor beside it (that eroded the near face of a box).
  auto wholeCellIs = [&](std::size_t k, bool floor) {
    const double res = params_.resolution_m, inset = 0.01 * res;
    const auto n = static_cast<std::size_t>(params_.size_cells);
    const double x0 = (origin_i_ + static_cast<long>(k / n)) * res, y0 = (origin_j_ + static_cast<long>(k % n)) * res;
    for (const double x : {x0 + inset, x0 + res - inset})
      for (const double y : {y0 + inset, y0 + res - inset}) {
        const auto flags = placed.flagsAt(x, y);
        if (!flags) return false;
        if (floor ? (!(*flags & kCellFloor) || (*flags & kCellOccupied)) : !(*flags & kCellObstacle)) return false;
      }
    return true;
  };
  auto wholeCellIsPoints = [&](std::size_t k) { return wholeCellIs(k, false); };
  auto isFloor = [&](int ix, int iy) {
    if (ix < 0 || iy < 0 || ix >= grid.num_x || iy >= grid.num_y) return false;
    const std::uint8_t flags = grid.cells[grid.index(ix, iy)];
    return (flags & kCellFloor) && !(flags & kCellOccupied);
  };
  // A map cell with a point in a grid cell whose eight neighbours are floor too lies wholly on floor
  // (its corners are at most a map cell's diagonal from that point): no need to look.
  const bool small_cells = params_.resolution_m * M_SQRT2 < grid.cell_size_m;
  // Floor first, obstacles second: a map cell that straddles both in one frame stays occupied.
  for (int ix = 0; ix < grid.num_x; ++ix)
    for (int iy = 0; iy < grid.num_y; ++iy) {
      if (!isFloor(ix, iy)) continue;
      bool interior = small_cells;
      for (int dx = -1; dx <= 1 && interior; ++dx)
        for (int dy = -1; dy <= 1 && interior; ++dy) interior = isFloor(ix + dx, iy + dy);
      auto wholeCellIsFloor = [&](std::size_t k) { return interior || wholeCellIs(k, true); };
      forEachPoint(ix, iy, [&](std::size_t k) {
        MapCell& cell = cells_[k];
        if (heard_[k] && wholeCellIsFloor(k)) heard_[k] = 0;  // its floor seen, with nothing on it
        if (cell == MapCell::kUnknown) {
          if (wholeCellIsFloor(k)) {
            cell = MapCell::kFree;
            floor_seen_us_[k] = now_us;
            below_floor_[k] = 0;
          }
        } else if (occupied(cell) && touched_[k] != frame_ && wholeCellIsFloor(k)) {
          touched_[k] = frame_;
          if (confidence_[k] > 0) --confidence_[k];
          if (confidence_[k] == 0) cell = MapCell::kFree;
        } else if (movers && !occupied(cell) && floor_seen_us_[k] != now_us && wholeCellIsFloor(k)) {
          floor_seen_us_[k] = now_us;
        }
      });
    }
  // Unknown cells with points a little below the floor in them stay unknown to the blind spot's
  // rules below: a stair's first step seen from afar is such a point, not yet a drop.
  for (int ix = 0; ix < grid.num_x; ++ix)
    for (int iy = 0; iy < grid.num_y; ++iy)
      if (grid.cells[grid.index(ix, iy)] & kCellBelowFloor)
        forEachPoint(ix, iy, [&](std::size_t k) {
          if (cells_[k] == MapCell::kUnknown) below_floor_[k] = 1;
        });
  std::vector<std::size_t> arrivals;
  const auto full = static_cast<std::uint8_t>(std::clamp(params_.clear_after_frames, 1, 255));
  for (int ix = 0; ix < grid.num_x; ++ix)
    for (int iy = 0; iy < grid.num_y; ++iy) {
      const std::uint8_t flags = grid.cells[grid.index(ix, iy)];
      if (!(flags & kCellOccupied)) continue;
      // A blind frame's poles are what fills the view, just ahead (the 40 % rule's), not a specular
      // object where the invalid pixels meet the floor.
      if (blind && !params_.poles_when_blind && !(flags & (kCellObstacle | kCellDrop))) continue;
      const MapCell kind = (flags & kCellObstacle) ? MapCell::kObstacle
                           : (flags & kCellDrop)   ? MapCell::kDrop
                                                   : MapCell::kPole;
      forEachPoint(ix, iy, [&](std::size_t k) {
        // Wholly on grid cells with obstacle points: not the edge of a grid cell that also holds the
        // floor beside an obstacle (seen from a step further on, a wall's cell takes in floor seen
        // before), nor a pole (drop-out on the floor raises them where its floor was seen).
        if (movers && !occupied(cells_[k]) && floor_seen_us_[k] != kNever && floor_seen_us_[k] < now_us &&
            wholeCellIsPoints(k))
          arrivals.push_back(k);
        // An obstacle or a drop seen is not downgraded to a pole.
        if (kind != MapCell::kPole || !occupied(cells_[k])) cells_[k] = kind;
        confidence_[k] = full;
        touched_[k] = frame_;
      });
    }
  if (!blind && params_.turning_disc_free) {
    // With the image mostly valid nothing stands in the blind spot ahead; what is beside the robot
    // was mostly in view on the way here, and what was seen there is kept (only unknown cells change).
    // Ahead of the front edge only if so configured: outside the view there, nothing says it is free.
    const double r = footprint_.cornerRadiusM() + 2 * params_.resolution_m;
    markDisc(centre, r, MapCell::kFree, true,
             params_.turning_disc_ahead_free ? std::numeric_limits<double>::infinity() : footprint_.half_length_m);
  }
  if (!blind) {
    // Unknown floor just ahead, in view or in front of the footprint, nearer than the camera's floor.
    const double r = params_.near_clear_range_m, res = params_.resolution_m;
    const double half_w = footprint_.half_width_m + 2 * res;
    for (double gx = res / 2; gx <= r; gx += res / 2)
      for (double gy = -r; gy <= r; gy += res / 2) {
        const bool in_view = std::abs(std::atan2(gy, gx)) <= params_.view_half_angle_rad;
        const bool in_front = (params_.near_clear_in_front || (first_frame && params_.start_disc_free)) && std::abs(gy) <= half_w;
        if (!(in_view || in_front) || gx * gx + gy * gy > r * r) continue;
        const long k = indexOf(placed.odometryX(gx, gy), placed.odometryY(gx, gy));
        if (k < 0) continue;
        MapCell& cell = cells_[static_cast<std::size_t>(k)];
        if (below_floor_[static_cast<std::size_t>(k)]) continue;  // a lower floor or a drop, not yet told apart
        if (cell == MapCell::kUnknown) cell = MapCell::kFree;
        // In view and nearer than the camera's floor: what stood there would be in the image.
        if (in_view && !occupied(cell)) floor_seen_us_[static_cast<std::size_t>(k)] = now_us;
      }
  }
  markFootprint(centre, now_us);
  if (movers) {
    noteSightings(arrivals, now_us);
    markMoverReach(centre, now_us);
  }
}

void LocalMap::noteSightings(const std::vector<std::size_t>& arrivals, std::int64_t now_us) {
  const auto keep_us = static_cast<std::int64_t>(params_.mover_memory_s * 1e6);
  sightings_.erase(std::remove_if(sightings_.begin(), sightings_.end(),
                                  [&](const MoverSighting& s) { return now_us - s.utime > keep_us; }),
                   sightings_.end());
  // Arrivals binned in squares of mover_bin_m: a bin with enough of them is a sighting at their mean.
  struct Bin {
    long bx, by;
    double sx = 0.0, sy = 0.0;
    int n = 0;
  };
  std::vector<Bin> bins;
  const double bin = params_.mover_bin_m;
  const auto n = static_cast<std::size_t>(params_.size_cells);
  for (const std::size_t k : arrivals) {
    const double x = centreX(static_cast<long>(k / n)), y = centreY(static_cast<long>(k % n));
    const long bx = static_cast<long>(std::floor(x / bin)), by = static_cast<long>(std::floor(y / bin));
    auto it = std::find_if(bins.begin(), bins.end(), [&](const Bin& b) { return b.bx == bx && b.by == by; });
    if (it == bins.end()) it = bins.insert(bins.end(), Bin{bx, by});
    it->sx += x;
    it->sy += y;
    ++it->n;
  }
  for (const Bin& b : bins)
    if (b.n >= params_.mover_min_cells) sightings_.push_back({b.sx / b.n, b.sy / b.n, now_us});
  constexpr std::size_t kMostSightings = 64;  // the oldest go first (crowd runs held at most 7)
  if (sightings_.size() > kMostSightings)
    sightings_.erase(sightings_.begin(), sightings_.begin() + static_cast<long>(sightings_.size() - kMostSightings));
}

void LocalMap::markMoverReach(const Pose2& centre, std::int64_t now_us) {
  std::fill(may_hold_mover_.begin(), may_hold_mover_.end(), 0);
  const long n = params_.size_cells;
  const double w = params_.mover_window_m;  // only near the robot, where a sweep can reach
  const long lo_i = std::max(0L, rowOf(centre.x - w)), hi_i = std::min(n - 1, rowOf(centre.x + w));
  const long lo_j = std::max(0L, columnOf(centre.y - w)), hi_j = std::min(n - 1, columnOf(centre.y + w));
  const auto fresh_us = static_cast<std::int64_t>(params_.mover_fresh_s * 1e6);
  for (const MoverSighting& s : sightings_) {
    const double age_s = (now_us - s.utime) * 1e-6;
    const double r = std::min(params_.mover_reach_max_m, params_.mover_reach_m + params_.mover_speed_mps * age_s);
    // Floor seen at or after this holds nobody: seen since the sighting, and lately.
    const std::int64_t cleared_before = std::max(s.utime, now_us - fresh_us);
    const long i0 = std::max(lo_i, rowOf(s.x - r)), i1 = std::min(hi_i, rowOf(s.x + r));
    for (long i = i0; i <= i1; ++i) {
      const double dx = centreX(i) - s.x;
      if (dx * dx > r * r) continue;
      // The cells of the row whose centres lie in the disc: the chord's ends from the square root,
      // then moved to where the exact test says.
      auto inside = [&](long j) {
        const double dy = centreY(j) - s.y;
        return dx * dx + dy * dy <= r * r;
      };
      const double half = std::sqrt(r * r - dx * dx);
      long j0 = columnOf(s.y - half), j1 = columnOf(s.y + half);
      while (!inside(j0) && j0 <= j1) ++j0;
      while (inside(j0 - 1)) --j0;
      while (!inside(j1) && j1 >= j0) --j1;
      while (inside(j1 + 1)) ++j1;
      const std::int64_t* seen = floor_seen_us_.data() + i * n;
      std::uint8_t* mark = may_hold_mover_.data() + i * n;
      for (long j = std::max(lo_j, j0); j <= std::min(hi_j, j1); ++j) mark[j] |= static_cast<std::uint8_t>(seen[j] < cleared_before);
    }
  }
}

}  // namespace poleguard
