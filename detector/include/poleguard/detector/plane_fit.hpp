#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "poleguard/common/ground_plane.hpp"

namespace poleguard {

using PointList = std::vector<Eigen::Vector3d>;

// Least squares in the paper's explicit form (eq. 1-3): one coordinate, `dependent_axis`, as a linear
// function of the other two, solved through the normal equations, then normalised by sqrt(a^2+b^2+1)
// into a unit normal. Choose the axis the floor normal is closest to (camera y for a forward camera).
std::optional<GroundPlane> fitPlaneExplicitLeastSquares(const PointList& points, int dependent_axis);

// Total least squares: minimises orthogonal distances (the smallest eigenvector of the scatter matrix).
std::optional<GroundPlane> fitPlaneOrthogonalLeastSquares(const PointList& points);

struct FloorFitParams {
  PlaneLimits limits;               // candidates and the result must lie within these
  double inlier_band_m = 0.03;      // RANSAC inlier distance
  double below_floor_margin_m = 0.10;  // points farther than this below a candidate count against it
  int ransac_iterations = 300;
  std::uint32_t seed = 1;
  // Validation of the result (beside the limits).
  double min_inlier_ratio = 0.10;   // inliers / candidate points
  double max_rms_residual_m = 0.02;
  int min_inliers = 500;
};

struct FloorFitQuality {
  double rms_residual_m = 0.0;
  double inlier_ratio = 0.0;
  int num_inliers = 0;
  int num_candidates = 0;
  double camera_height_m = 0.0;
  double pitch_deg = 0.0;
  double roll_deg = 0.0;
  double tilt_from_expected_deg = 0.0;
  double below_share = 0.0;  // of the whole frames' points, those well below the plane (calibrate())
};

struct FloorFit {
  GroundPlane plane;
  FloorFitQuality quality;
  bool found = false;                 // a floor candidate exists at all
  std::vector<std::string> problems;  // why the fit is implausible; empty when acceptable
  bool acceptable() const { return found && problems.empty(); }
};

// Finds the floor among `points` (camera frame): RANSAC over planes whose normal is within
// limits.max_tilt_deg of limits.expected_up and that pass below the camera, scored by inliers minus points lying
// clearly below the plane (a table top or a wall has the floor below or beside it; the floor has
// nothing under it), then orthogonal least squares on the inliers. Deterministic for a given seed.
FloorFit fitFloor(const PointList& points, const FloorFitParams& params);

}  // namespace poleguard
