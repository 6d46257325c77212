#include "poleguard/detector/ground_plane.hpp"

#include <cmath>

namespace poleguard {

double GroundPlane::pitch() const { return std::asin(std::clamp(-normal.z(), -1.0, 1.0)); }

double GroundPlane::roll() const { return std::atan2(normal.x(), -normal.y()); }

GroundPlane GroundPlane::normalised() const {
  const double length = normal.norm();
  GroundPlane out{normal / length, offset / length};
  if (out.offset < 0.0) out = {-out.normal, -out.offset};
  return out;
}

GroundFrame::GroundFrame(const GroundPlane& plane) {
  up = plane.normal;
  origin = -plane.offset * plane.normal;
  const Eigen::Vector3d optical_axis = Eigen::Vector3d::UnitZ();
  forward = (optical_axis - optical_axis.dot(up) * up).normalized();
  left = up.cross(forward);
}

}  // namespace poleguard
