#pragma once
// Where the obstacle grid's cells are (OBSTACLE_GRID, ground frame: x forward, y left): the detector
// fills cells by it, the controller, the viewer and the tests read them by it. Cell (ix, iy) covers
// [x_min + ix s, x_min + (ix + 1) s) x [y_min + iy s, y_min + (iy + 1) s); its flags are at
// ix * num_y + iy (grid_cell_flags.hpp).
#include <cmath>
#include <cstddef>
#include <optional>

namespace poleguard {

struct GridLayout {
  double cell_size_m = 0.125;
  double x_min_m = 0.0;
  double y_min_m = -2.5;
  int num_x = 0;
  int num_y = 0;

  int numCells() const { return num_x * num_y; }
  std::size_t index(int ix, int iy) const { return static_cast<std::size_t>(ix) * num_y + iy; }
  double centreX(int ix) const { return x_min_m + (ix + 0.5) * cell_size_m; }
  double centreY(int iy) const { return y_min_m + (iy + 0.5) * cell_size_m; }

  struct Cell {
    int ix, iy;
  };
  // The cell holding (x, y), if any (range-checked before the conversion, so that a point far outside
  // cannot overflow an int).
  std::optional<Cell> cellAt(double x, double y) const {
    const double fx = std::floor((x - x_min_m) / cell_size_m), fy = std::floor((y - y_min_m) / cell_size_m);
    if (!(fx >= 0.0 && fx < num_x && fy >= 0.0 && fy < num_y)) return std::nullopt;
    return Cell{static_cast<int>(fx), static_cast<int>(fy)};
  }
};

}  // namespace poleguard
