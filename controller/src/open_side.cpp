#include "poleguard/controller/open_side.hpp"

#include <cmath>

namespace poleguard {

double freeRunM(const LocalMap& map, const Pose2& from, double heading, double max_m) {
  const double step = map.params().resolution_m / 2.0;
  const double c = std::cos(heading), s = std::sin(heading);
  for (double r = step; r <= max_m; r += step) {
    const MapCell cell = map.at(from.x + c * r, from.y + s * r);
    if (cell != MapCell::kFree && cell != MapCell::kDriven) return r - step;
  }
  return max_m;
}

int openSide(const LocalMap& map, const Pose2& robot, const OpenSideParams& p) {
  double left = 0.0, right = 0.0;
  for (int k = 0; k < p.rays; ++k) {
    const double off = p.rays == 1 ? p.first_ray_rad
                                   : p.first_ray_rad + (p.last_ray_rad - p.first_ray_rad) * k / (p.rays - 1);
    left += freeRunM(map, robot, robot.theta + off, p.max_ray_m);
    right += freeRunM(map, robot, robot.theta - off, p.max_ray_m);
  }
  if (left > right * (1.0 + p.prefer_share)) return +1;
  if (right > left * (1.0 + p.prefer_share)) return -1;
  return 0;
}

}  // namespace poleguard
