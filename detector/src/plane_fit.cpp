#include "poleguard/detector/plane_fit.hpp"

#include <Eigen/QR>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <random>

namespace poleguard {

namespace {
constexpr double kRadToDeg = 180.0 / M_PI;

// Orients the plane so that its normal agrees with `up`.
GroundPlane orientedTowards(GroundPlane plane, const Eigen::Vector3d& up) {
  if (plane.normal.dot(up) < 0.0) plane = {-plane.normal, -plane.offset};
  return plane;
}
}  // namespace

std::optional<GroundPlane> fitPlaneExplicitLeastSquares(const PointList& points, int dependent_axis) {
  if (points.size() < 3 || dependent_axis < 0 || dependent_axis > 2) return std::nullopt;
  const int i = (dependent_axis + 1) % 3;
  const int j = (dependent_axis + 2) % 3;
  // p_k = -a p_i - b p_j - d  <=>  [p_i p_j 1] [a b d]^T = -p_k   (eq. 2), normal equations (eq. 3).
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d atb = Eigen::Vector3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d row(p[i], p[j], 1.0);
    ata += row * row.transpose();
    atb += row * (-p[dependent_axis]);
  }
  // Rank-deficient when the floor contains the dependent axis' direction (a level camera and axis z).
  Eigen::ColPivHouseholderQR<Eigen::Matrix3d> solver(ata);
  solver.setThreshold(1e-9);
  if (solver.rank() < 3) return std::nullopt;
  const Eigen::Vector3d abd = solver.solve(atb);
  // a p_i + b p_j + p_k + d = 0; the distance divides by sqrt(a^2 + b^2 + 1), not sqrt(a^2 + b^2).
  Eigen::Vector3d normal;
  normal[i] = abd[0];
  normal[j] = abd[1];
  normal[dependent_axis] = 1.0;
  return GroundPlane{normal, abd[2]}.normalised();
}

std::optional<GroundPlane> fitPlaneOrthogonalLeastSquares(const PointList& points) {
  if (points.size() < 3) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const auto& p : points) {
    const Eigen::Vector3d q = p - mean;
    scatter += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  if (eigen.info() != Eigen::Success) return std::nullopt;
  // Collinear points leave two eigenvalues near zero: no unique plane.
  if (eigen.eigenvalues()[1] <= 1e-9 * std::max(1.0, eigen.eigenvalues()[2])) return std::nullopt;
  const Eigen::Vector3d normal = eigen.eigenvectors().col(0);
  return GroundPlane{normal, -normal.dot(mean)}.normalised();
}

FloorFit fitFloor(const PointList& points, const FloorFitParams& params) {
  FloorFit fit;
  fit.quality.num_candidates = static_cast<int>(points.size());
  const Eigen::Vector3d up = params.limits.expected_up.normalized();
  const double cos_max_tilt = std::cos(params.limits.max_tilt_deg / kRadToDeg);
  if (points.size() < 3) {
    fit.problems.push_back("too few points to fit a plane (" + std::to_string(points.size()) + ")");
    return fit;
  }

  // Score candidates on at most this many points; the final fit uses them all.
  constexpr std::size_t kScoringPoints = 20000;
  std::mt19937 rng(params.seed);
  PointList scoring;
  if (points.size() <= kScoringPoints) {
    scoring = points;
  } else {
    scoring.reserve(kScoringPoints);
    std::uniform_int_distribution<std::size_t> pick(0, points.size() - 1);
    for (std::size_t n = 0; n < kScoringPoints; ++n) scoring.push_back(points[pick(rng)]);
  }

  auto score = [&](const GroundPlane& plane) {
    long inliers = 0, below = 0;
    for (const auto& p : scoring) {
      const double h = plane.height(p);
      if (std::abs(h) <= params.inlier_band_m) ++inliers;
      else if (h < -params.below_floor_margin_m) ++below;
    }
    return inliers - below;
  };

  std::uniform_int_distribution<std::size_t> pick(0, scoring.size() - 1);
  long best_score = 0;
  std::optional<GroundPlane> best;
  for (int iteration = 0; iteration < params.ransac_iterations; ++iteration) {
    const auto& a = scoring[pick(rng)];
    const auto& b = scoring[pick(rng)];
    const auto& c = scoring[pick(rng)];
    const Eigen::Vector3d normal = (b - a).cross(c - a);
    if (normal.norm() < 1e-9) continue;
    const GroundPlane candidate = orientedTowards(GroundPlane{normal.normalized(), -normal.normalized().dot(a)}, up);
    if (candidate.normal.dot(up) < cos_max_tilt || candidate.offset <= 0.0) continue;
    const long s = score(candidate);
    if (s > best_score) {
      best_score = s;
      best = candidate;
    }
  }
  if (!best) {
    fit.problems.push_back("no plane within " + std::to_string(int(params.limits.max_tilt_deg)) +
                           " deg of the expected up direction passes below the camera");
    return fit;
  }

  // Refine: least squares on the inliers, twice (the inlier set moves with the plane).
  GroundPlane plane = *best;
  PointList inliers;
  for (int pass = 0; pass < 3; ++pass) {
    inliers.clear();
    for (const auto& p : points)
      if (std::abs(plane.height(p)) <= params.inlier_band_m) inliers.push_back(p);
    if (pass == 2) break;
    const auto refined = fitPlaneOrthogonalLeastSquares(inliers);
    if (!refined) break;
    plane = orientedTowards(*refined, up);
  }
  fit.found = true;
  fit.plane = plane;

  double sum_sq = 0.0;
  for (const auto& p : inliers) sum_sq += plane.height(p) * plane.height(p);
  auto& q = fit.quality;
  q.num_inliers = static_cast<int>(inliers.size());
  q.inlier_ratio = static_cast<double>(inliers.size()) / static_cast<double>(points.size());
  q.rms_residual_m = inliers.empty() ? 0.0 : std::sqrt(sum_sq / static_cast<double>(inliers.size()));
  q.camera_height_m = plane.cameraHeight();
  q.pitch_deg = plane.pitch() * kRadToDeg;
  q.roll_deg = plane.roll() * kRadToDeg;
  q.tilt_from_expected_deg = std::acos(std::clamp(plane.normal.dot(up), -1.0, 1.0)) * kRadToDeg;

  auto complain = [&](bool bad, const std::string& what) {
    if (bad) fit.problems.push_back(what);
  };
  auto fmt = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.3f", v);
    return std::string(buf);
  };
  complain(q.num_inliers < params.min_inliers, "only " + std::to_string(q.num_inliers) +
                                                   " floor points (need " + std::to_string(params.min_inliers) + ")");
  complain(q.inlier_ratio < params.min_inlier_ratio,
           "floor covers only " + fmt(q.inlier_ratio) + " of the calibration region (need " +
               fmt(params.min_inlier_ratio) + "): is the region clear?");
  complain(q.rms_residual_m > params.max_rms_residual_m,
           "RMS residual " + fmt(q.rms_residual_m) + " m exceeds " + fmt(params.max_rms_residual_m) + " m");
  for (const std::string& problem : planeProblems(plane, params.limits)) fit.problems.push_back(problem);
  return fit;
}

}  // namespace poleguard
