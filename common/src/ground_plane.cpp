#include "poleguard/common/ground_plane.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace poleguard {

double GroundPlane::pitch() const { return std::asin(std::clamp(-normal.z(), -1.0, 1.0)); }

double GroundPlane::roll() const { return std::atan2(normal.x(), -normal.y()); }

GroundPlane GroundPlane::normalised() const {
  const double length = normal.norm();
  GroundPlane out{normal / length, offset / length};
  if (out.offset < 0.0) out = {-out.normal, -out.offset};
  return out;
}

double tiltFromExpectedDeg(const GroundPlane& plane, const PlaneLimits& limits) {
  const Eigen::Vector3d up = limits.expected_up.normalized();
  return std::acos(std::clamp(plane.normal.normalized().dot(up), -1.0, 1.0)) * 180.0 / M_PI;
}

std::vector<std::string> planeProblems(const GroundPlane& plane, const PlaneLimits& limits) {
  auto fmt = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return std::string(buf);
  };
  std::vector<std::string> problems;
  if (!plane.normal.allFinite() || !std::isfinite(plane.offset)) return {"the plane holds NaN or an infinite value"};
  if (std::abs(plane.normal.norm() - 1.0) > 1e-3) problems.push_back("the normal is not unit length (" + fmt(plane.normal.norm()) + ")");
  const double tilt = tiltFromExpectedDeg(plane, limits);
  if (tilt > limits.max_tilt_deg)
    problems.push_back("the floor normal is " + fmt(tilt) + " deg from the expected up direction (at most " +
                       fmt(limits.max_tilt_deg) + ")" + (tilt > 90.0 ? ": it points down" : ""));
  if (plane.cameraHeight() < limits.min_camera_height_m || plane.cameraHeight() > limits.max_camera_height_m)
    problems.push_back("camera height " + fmt(plane.cameraHeight()) + " m is outside [" + fmt(limits.min_camera_height_m) +
                       ", " + fmt(limits.max_camera_height_m) + "] m");
  return problems;
}

GroundFrame::GroundFrame(const GroundPlane& plane) {
  up = plane.normal;
  origin = -plane.offset * plane.normal;
  const Eigen::Vector3d optical_axis = Eigen::Vector3d::UnitZ();
  forward = (optical_axis - optical_axis.dot(up) * up).normalized();
  left = up.cross(forward);
}

}  // namespace poleguard
