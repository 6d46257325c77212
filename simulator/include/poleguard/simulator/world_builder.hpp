#pragma once
// Building worlds in code: walls around free space, furniture, people. World files and the
// generated families (world_families.hpp) both go through it. Eigen and the standard library only.
#include <cstdint>
#include <random>
#include <vector>

#include "poleguard/simulator/simulation.hpp"

namespace poleguard {

// Uniform draws from the raw 64 bits of mt19937_64, so that a seed gives the same world with any
// standard library (std::uniform_real_distribution is not specified bit for bit).
class WorldRandom {
 public:
  explicit WorldRandom(std::uint64_t seed) : rng_(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * (static_cast<double>(rng_() >> 11) * 0x1.0p-53); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  int integer(int lo, int hi) { return lo + static_cast<int>(uniform(0.0, 1.0) * (hi - lo + 1) * 0.999999999); }

 private:
  std::mt19937_64 rng_;
};

// An axis-aligned rectangle of the floor, metres.
struct FloorRect {
  Eigen::Vector2d lo, hi;
  bool contains(const Eigen::Vector2d& p, double margin = 0.0) const {
    return p.x() >= lo.x() + margin && p.x() <= hi.x() - margin && p.y() >= lo.y() + margin && p.y() <= hi.y() - margin;
  }
  Eigen::Vector2d centre() const { return (lo + hi) / 2; }
  Eigen::Vector2d size() const { return hi - lo; }
};

class WorldBuilder {
 public:
  explicit WorldBuilder(World& world) : w_(world) {}

  static constexpr double kWallHeightM = 2.5;
  static constexpr double kWallThicknessM = 0.1;

  void box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, bool specular = false);
  // Four walls around [lo, hi]; the top-down view covers it.
  void room(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double height = kWallHeightM,
            double thickness = kWallThicknessM);
  // Walls around the union of free rectangles: every edge of each, except where another free
  // rectangle lies beyond it (so corridors, bends, doorways and rooms join). Rectangles must
  // overlap, share an edge, or lie at least a wall's thickness apart. The view covers them all.
  void wallsAround(const std::vector<FloorRect>& free);
  void post(const Eigen::Vector2d& at, double radius, double height, bool specular);
  // A top (box) on four legs (cylinders) inset by `leg` from its corners.
  void table(const Eigen::Vector2d& centre, const Eigen::Vector2d& size, double height, double top, double leg,
             bool specular_legs);
  // A walker on a loop of waypoints, or someone who steps in front of the robot.
  void walker(const Eigen::Vector2d& start, std::vector<Eigen::Vector2d> path, double speed_mps);
  // A hole in the floor at `top` (0: the floor) down to `top - depth`.
  void opening(const FloorRect& where, double depth, double top = 0.0);
  // Stairs down inside `well`, from its side `from` (their first step's rim) on: `steps` steps of
  // `rise` each `going` long, the last one the well's floor to its far end.
  void stairsDown(const FloorRect& well, FloorOpening::Side from, int steps, double rise, double going);
  // A sunken floor `depth` down over `where`, reached from its side `from` by a ramp at `slope` (rise
  // over run) as wide as that side.
  void rampDown(const FloorRect& where, FloorOpening::Side from, double depth, double slope, double top = 0.0);
  // A door threshold or cable cover: a strip `height` high (driven over when low enough).
  void threshold(const FloorRect& where, double height);
  void stepIn(const Eigen::Vector2d& at, const StepIn& step);

 private:
  World& w_;
};

}  // namespace poleguard
