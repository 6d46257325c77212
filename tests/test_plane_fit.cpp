#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "poleguard/detector/plane_fit.hpp"

namespace poleguard {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Camera-frame points on the floor seen by a camera `height` above it, pitched down by `pitch` and
// rolled by `roll`, with Gaussian noise along the floor normal.
struct FloorSample {
  GroundPlane truth;
  PointList points;
};

FloorSample noisyFloor(double height, double pitch, double roll, double noise_m, int count, std::uint32_t seed) {
  // Up in the camera frame: start from a level camera (up = -y), pitch about x, roll about z.
  const Eigen::Vector3d level_up(0.0, -1.0, 0.0);
  const Eigen::Matrix3d pitch_rotation = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d roll_rotation = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Vector3d up = (roll_rotation * pitch_rotation * level_up).normalized();
  FloorSample s{GroundPlane{up, height}, {}};
  // Two directions in the floor.
  const Eigen::Vector3d forward = (Eigen::Vector3d::UnitZ() - up.z() * up).normalized();
  const Eigen::Vector3d left = up.cross(forward);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> ahead(0.8, 4.0), side(-1.5, 1.5);
  std::normal_distribution<double> noise(0.0, noise_m);
  const Eigen::Vector3d foot = -height * up;
  for (int i = 0; i < count; ++i)
    s.points.push_back(foot + ahead(rng) * forward + side(rng) * left + noise(rng) * up);
  return s;
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) / kDeg;
}

TEST(PlaneFit, OrthogonalLeastSquaresRecoversANoisyTiltedFloor) {
  const auto s = noisyFloor(0.52, 14.0 * kDeg, 2.5 * kDeg, 0.005, 5000, 7);
  const auto plane = fitPlaneOrthogonalLeastSquares(s.points);
  ASSERT_TRUE(plane);
  EXPECT_NEAR(plane->cameraHeight(), 0.52, 0.002);
  EXPECT_LT(angleDeg(plane->normal, s.truth.normal), 0.2);
  EXPECT_NEAR(plane->pitch() / kDeg, 14.0, 0.2);
  EXPECT_NEAR(plane->roll() / kDeg, 2.5, 0.2);
}

TEST(PlaneFit, PaperExplicitFormWithTheRightAxisRecoversTheSameFloor) {
  const auto s = noisyFloor(0.52, 14.0 * kDeg, 2.5 * kDeg, 0.005, 5000, 8);
  const auto plane = fitPlaneExplicitLeastSquares(s.points, /*dependent_axis=*/1);
  ASSERT_TRUE(plane);
  EXPECT_NEAR(plane->cameraHeight(), 0.52, 0.002);
  EXPECT_LT(angleDeg(plane->normal, s.truth.normal), 0.2);
}

TEST(PlaneFit, PaperExplicitFormInZDegeneratesForALevelCamera) {
  // A level camera's floor y = h contains the optical axis: z is no function of x and y.
  const auto s = noisyFloor(0.5, 0.0, 0.0, 0.0, 500, 9);
  EXPECT_FALSE(fitPlaneExplicitLeastSquares(s.points, /*dependent_axis=*/2));
  const auto plane = fitPlaneExplicitLeastSquares(s.points, /*dependent_axis=*/1);
  ASSERT_TRUE(plane);
  EXPECT_NEAR(plane->cameraHeight(), 0.5, 1e-9);
  EXPECT_NEAR(plane->normal.y(), -1.0, 1e-9);
}

TEST(PlaneFit, DistanceDividesBySqrtOfAllThreeSquaredCoefficients) {
  // Points exactly on z + 0.5 x + 0.25 y + 2 = 0 (paper form with alpha 0.5, beta 0.25, delta 2).
  PointList points;
  for (double x = -1; x <= 1; x += 0.5)
    for (double y = -1; y <= 1; y += 0.5) points.push_back({x, y, -0.5 * x - 0.25 * y - 2.0});
  const auto plane = fitPlaneExplicitLeastSquares(points, 2);
  ASSERT_TRUE(plane);
  // The point (0, 0, 0) is |delta| / sqrt(0.5^2 + 0.25^2 + 1) = 2 / 1.145644 = 1.745743 m from the plane;
  // the paper's sqrt(alpha^2 + beta^2) would give 3.577709.
  EXPECT_NEAR(std::abs(plane->height({0, 0, 0})), 1.745743, 1e-6);
  // And (1, 1, 1): |1 + 0.5 + 0.25 + 2| / 1.145644 = 3.273268.
  EXPECT_NEAR(std::abs(plane->height({1, 1, 1})), 3.273268, 1e-6);
}

TEST(PlaneFit, CollinearPointsGiveNoPlane) {
  PointList points;
  for (int i = 0; i < 10; ++i) points.push_back({0.1 * i, 0.2 * i, 0.3 * i});
  EXPECT_FALSE(fitPlaneOrthogonalLeastSquares(points));
  EXPECT_FALSE(fitPlaneOrthogonalLeastSquares({}));
}

TEST(FloorFit, FindsTheFloorNotTheLargerWallOrTableTop) {
  auto s = noisyFloor(1.2, 20.0 * kDeg, 0.0, 0.004, 3000, 11);
  const Eigen::Vector3d up = s.truth.normal;
  const Eigen::Vector3d forward = (Eigen::Vector3d::UnitZ() - up.z() * up).normalized();
  const Eigen::Vector3d left = up.cross(forward);
  const Eigen::Vector3d foot = -1.2 * up;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  // A wall 3 m ahead, larger than the floor sample.
  for (int i = 0; i < 6000; ++i)
    s.points.push_back(foot + 3.0 * forward + (unit(rng) * 3 - 1.5) * left + unit(rng) * 2.0 * up);
  // A table top 0.75 m above the floor, also larger than the floor sample.
  for (int i = 0; i < 5000; ++i)
    s.points.push_back(foot + (1.5 + unit(rng)) * forward + (unit(rng) * 2 - 1) * left + 0.75 * up);
  FloorFitParams params;
  params.min_inlier_ratio = 0.1;
  const FloorFit fit = fitFloor(s.points, params);
  ASSERT_TRUE(fit.acceptable()) << (fit.problems.empty() ? "" : fit.problems.front());
  EXPECT_NEAR(fit.quality.camera_height_m, 1.2, 0.002);
  EXPECT_LT(angleDeg(fit.plane.normal, up), 0.2);
  EXPECT_NEAR(fit.quality.pitch_deg, 20.0, 0.2);
  EXPECT_NEAR(fit.quality.rms_residual_m, 0.004, 0.001);
}

TEST(FloorFit, IsDeterministicForASeed) {
  const auto s = noisyFloor(0.5, 10.0 * kDeg, 1.0 * kDeg, 0.01, 30000, 5);
  const FloorFit a = fitFloor(s.points, FloorFitParams{});
  const FloorFit b = fitFloor(s.points, FloorFitParams{});
  EXPECT_EQ(a.plane.normal, b.plane.normal);
  EXPECT_EQ(a.plane.offset, b.plane.offset);
}

TEST(FloorFit, RefusesAnImplausibleFitAndSaysWhy) {
  // A floor 3 m below the camera: outside the default [0.1, 2.5] m.
  const auto s = noisyFloor(3.0, 30.0 * kDeg, 0.0, 0.003, 4000, 2);
  const FloorFit fit = fitFloor(s.points, FloorFitParams{});
  EXPECT_TRUE(fit.found);
  ASSERT_FALSE(fit.acceptable());
  EXPECT_NE(fit.problems.front().find("camera height 3.0"), std::string::npos) << fit.problems.front();

  // Only a wall in view: no plane is close enough to horizontal.
  PointList wall;
  for (int i = 0; i < 2000; ++i) wall.push_back({(i % 50) * 0.05 - 1.0, (i / 50) * 0.03 - 0.5, 2.0});
  const FloorFit none = fitFloor(wall, FloorFitParams{});
  EXPECT_FALSE(none.found);
  ASSERT_FALSE(none.problems.empty());
  EXPECT_NE(none.problems.front().find("expected up"), std::string::npos) << none.problems.front();
}

}  // namespace
}  // namespace poleguard
