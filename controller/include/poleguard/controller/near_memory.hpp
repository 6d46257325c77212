#pragma once
// What the camera saw close by, carried along by the robot's own commands for a few seconds, and a
// check of the footprint's sweep against it. The reactive law sees only the camera's 57 degree view
// beyond 0.45 m: something beside a front corner, or that stepped into the blind spot, has left the
// view, and a turn or a creep forward takes a corner into it. The controller holds a command that
// would, before it is given. Pure: no clock, motion from the commands given, time as arguments.
#include <cstdint>
#include <vector>

namespace poleguard {

struct GridView;

// How the robot's centre moved between two frames, in its old frame: forward x, left y, turned theta.
struct Motion {
  double x = 0.0, y = 0.0, theta = 0.0;
  bool none() const { return x == 0.0 && y == 0.0 && theta == 0.0; }
};
// Driving (v, w) for t: an arc, or a line.
Motion arcMotion(double linear_mps, double angular_radps, double t_s);

struct NearMemoryParams {
  // The footprint, in the grid's frame (origin on the floor under the sensor, x forward, y left).
  double centre_behind_origin_m = 0.22;  // the robot's centre (its turning point) is this far behind
  double half_length_m = 0.25;
  double half_width_m = 0.25;
  double margin_m = 0.03;     // kept clear of a remembered cell's centre, beyond half a cell
  double keep_s = 3.0;        // a cell not seen again is forgotten after this long
  double region_m = 1.2;      // only cells this close to the robot's centre are remembered
  double horizon_s = 0.4;     // a command is checked over this much of its arc
  double step_s = 0.05;
};

class NearMemory {
 public:
  explicit NearMemory(NearMemoryParams params) : params_(params) {}

  // The robot moved by `moved` (by its odometry, or by its commands when it has none): remembered
  // cells move the other way. Then the grid of now: its occupied cells (obstacles, poles) near the
  // robot are remembered as of now_us, and cells older than keep_s or farther than region_m are dropped.
  void update(const GridView& grid, const Motion& moved, std::int64_t now_us);
  // Whether driving (linear, angular) for horizon_s brings the footprint, grown by half a cell and
  // the margin, over a remembered cell's centre.
  bool sweepHits(double linear_mps, double angular_radps) const;
  std::size_t size() const { return cells_.size(); }

 private:
  struct Cell {
    double x, y;  // centre, grid frame of now
    std::int64_t seen_us;
  };
  NearMemoryParams params_;
  std::vector<Cell> cells_;
  double half_cell_m_ = 0.0625;
};

}  // namespace poleguard
