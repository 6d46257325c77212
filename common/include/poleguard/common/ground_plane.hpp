#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

#include "poleguard/common/depth_image.hpp"

namespace poleguard {

// The floor in the camera frame (x right, y down, z forward) as a unit normal n pointing up and an
// offset d: height(p) = n . p + d. Unlike the paper's p_z = -a p_x - b p_y - d this does not degenerate
// for a level camera, whose floor contains the optical axis direction.
struct GroundPlane {
  Eigen::Vector3d normal{0.0, -1.0, 0.0};
  double offset = 0.0;

  double height(const Eigen::Vector3d& p) const { return normal.dot(p) + offset; }
  double cameraHeight() const { return offset; }
  // Downward tilt of the optical axis, radians (positive: looking down at the floor).
  double pitch() const;
  // Roll about the optical axis, radians (positive: the floor's up direction leans toward image +x).
  double roll() const;
  // Returns the plane scaled so that the normal is unit length and points to the camera's side.
  GroundPlane normalised() const;
};

// Where the floor can be for this robot's camera: a plane outside these limits is refused, whether
// it comes from a fit, a plane file or the bus (a normal pointing down, a floor tilted 60 deg, a
// camera 3 m up are mistakes or forgeries, never the floor).
struct PlaneLimits {
  Eigen::Vector3d expected_up{0.0, -1.0, 0.0};  // camera frame, roughly where "up" is
  double max_tilt_deg = 40.0;                   // allowed angle between the normal and expected_up
  double min_camera_height_m = 0.10;
  double max_camera_height_m = 2.50;
};
// Angle between the plane's normal and the expected up, degrees.
double tiltFromExpectedDeg(const GroundPlane& plane, const PlaneLimits& limits);
// Why `plane` is implausible (a non-finite or non-unit normal, a tilt or height outside the
// limits); empty when it is plausible.
std::vector<std::string> planeProblems(const GroundPlane& plane, const PlaneLimits& limits);

// The ground frame: origin at the floor point under the camera, x forward (the optical axis projected
// onto the floor), y left, z up (the plane normal).
struct GroundFrame {
  Eigen::Vector3d origin;   // camera frame
  Eigen::Vector3d forward;  // camera frame, unit
  Eigen::Vector3d left;     // camera frame, unit
  Eigen::Vector3d up;       // camera frame, unit

  explicit GroundFrame(const GroundPlane& plane);
  // Camera-frame point to ground-frame coordinates (x, y, z = height).
  Eigen::Vector3d fromCamera(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d r = p - origin;
    return {forward.dot(r), left.dot(r), up.dot(r)};
  }
};

// Back-projects pixel (u, v) with depth z (metres along the optical axis) to the camera frame.
inline Eigen::Vector3d deproject(double u, double v, double z, const CameraIntrinsics& k) {
  return {(u - k.cx) / k.fx * z, (v - k.cy) / k.fy * z, z};
}

}  // namespace poleguard
