// The grid: cell index and centre (GridLayout's, in the detector's terms), and each cell's flags
// from a frame's counts (the rule OBSTACLE_GRID carries).
#include "poleguard/detector/obstacle_detector.hpp"

#include <algorithm>
#include <cmath>

namespace poleguard {

int GridGeometry::numX() const { return static_cast<int>(std::lround((x_max_m - x_min_m) / cell_size_m)); }
int GridGeometry::numY() const { return static_cast<int>(std::lround((y_max_m - y_min_m) / cell_size_m)); }

GridLayout GridGeometry::layout() const { return {cell_size_m, x_min_m, y_min_m, numX(), numY()}; }

std::optional<int> GridGeometry::cellIndex(double x, double y) const {
  const GridLayout cells = layout();
  const auto at = cells.cellAt(x, y);
  if (!at) return std::nullopt;
  return static_cast<int>(cells.index(at->ix, at->iy));
}

Eigen::Vector2d GridGeometry::cellCentre(int index) const {
  const GridLayout cells = layout();
  return {cells.centreX(index / cells.num_y), cells.centreY(index % cells.num_y)};
}

std::vector<std::uint8_t> cellFlags(const FrameDetection& d, int min_obstacle_points, int min_drop_points,
                                    int min_suspect_points) {
  std::vector<std::uint8_t> flags(static_cast<std::size_t>(d.num_cells), 0);
  const auto threshold = static_cast<std::uint32_t>(std::max(1, min_obstacle_points));
  const auto drop_threshold = static_cast<std::uint32_t>(std::max(1, min_drop_points));
  const auto suspect_threshold = static_cast<std::uint32_t>(std::max(1, min_suspect_points));
  for (int cell = 0; cell < d.num_cells; ++cell) {
    std::uint8_t f = 0;
    if (d.count(cell, PixelClass::kObstacle) >= threshold) f |= kCellObstacle;
    if (d.count(cell, PixelClass::kPoleFloor) > 0) f |= kCellPole;
    if (d.count(cell, PixelClass::kDrop) >= drop_threshold) f |= kCellDrop;
    if (d.count(cell, PixelClass::kFloor) + d.count(cell, PixelClass::kPoleFloor) > 0) f |= kCellFloor;
    else {
      if (d.count(cell, PixelClass::kNoReading) >= suspect_threshold) f |= kCellSuspect;
      if (!(f & kCellDrop) && d.count(cell, PixelClass::kBelowFloor) >= drop_threshold) f |= kCellBelowFloor;
    }
    flags[cell] = f;
  }
  return flags;
}

std::vector<std::uint8_t> cellFlags(const FrameDetection& d, const DetectorParams& params) {
  return cellFlags(d, params.min_obstacle_points, params.min_drop_points, params.min_suspect_points);
}

}  // namespace poleguard
