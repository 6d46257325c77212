#include "poleguard/simulator/depth_renderer.hpp"

#include <cmath>
#include <limits>
#include <random>

#include "poleguard/detector/ground_plane.hpp"

namespace poleguard {

Eigen::Matrix3d CameraPose::cameraToWorldRotation() const {
  const Eigen::Vector3d forward(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), -std::sin(pitch));
  const Eigen::Vector3d right(std::sin(yaw), -std::cos(yaw), 0.0);
  const Eigen::Vector3d down = forward.cross(right);
  Eigen::Matrix3d r;
  r.col(0) = right;
  r.col(1) = down;
  r.col(2) = forward;
  return r;
}

GroundPlane floorInCameraFrame(const CameraPose& pose) {
  const Eigen::Matrix3d r = pose.cameraToWorldRotation();
  // A camera-frame point p is at world r p + position; its height is up . (r p + position).
  const Eigen::Vector3d up_in_camera = r.transpose() * Eigen::Vector3d::UnitZ();
  return GroundPlane{up_in_camera, pose.position.z()};
}

namespace {

// Distance t along the ray origin + t dir to where it enters the box, or infinity.
double rayBoxEntry(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir, const Box& box) {
  double t_near = 0.0, t_far = std::numeric_limits<double>::infinity();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(dir[axis]) < 1e-12) {
      if (origin[axis] < box.min_corner[axis] || origin[axis] > box.max_corner[axis])
        return std::numeric_limits<double>::infinity();
      continue;
    }
    double t0 = (box.min_corner[axis] - origin[axis]) / dir[axis];
    double t1 = (box.max_corner[axis] - origin[axis]) / dir[axis];
    if (t0 > t1) std::swap(t0, t1);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
    if (t_near > t_far) return std::numeric_limits<double>::infinity();
  }
  return t_near;
}

}  // namespace

std::vector<RenderedPixel> DepthRenderer::renderIdeal(const Scene& scene, const CameraPose& pose) const {
  const auto& k = model_.intrinsics;
  const Eigen::Matrix3d r = pose.cameraToWorldRotation();
  const Eigen::Vector3d& origin = pose.position;
  std::vector<RenderedPixel> pixels(static_cast<std::size_t>(model_.width) * model_.height);
  for (int v = 0; v < model_.height; ++v)
    for (int u = 0; u < model_.width; ++u) {
      // Camera-frame ray with unit z: the ray parameter is the depth along the optical axis.
      const Eigen::Vector3d dir = r * Eigen::Vector3d((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      double nearest = std::numeric_limits<double>::infinity();
      bool specular = false;
      if (dir.z() < 0.0) nearest = -origin.z() / dir.z();
      for (const Box& box : scene.boxes) {
        const double t = rayBoxEntry(origin, dir, box);
        if (t < nearest) {
          nearest = t;
          specular = box.specular;
        }
      }
      auto& px = pixels[static_cast<std::size_t>(v) * model_.width + u];
      px.depth_m = std::isfinite(nearest) ? nearest : 0.0;
      px.returned = std::isfinite(nearest) && !specular && nearest >= model_.min_range_m && nearest <= model_.max_range_m;
    }
  return pixels;
}

DepthImage DepthRenderer::render(const Scene& scene, const CameraPose& pose, std::uint64_t seed, std::int64_t utime,
                                 std::int64_t seq) const {
  const auto ideal = renderIdeal(scene, pose);
  DepthImage frame;
  frame.utime = utime;
  frame.seq = seq;
  frame.width = model_.width;
  frame.height = model_.height;
  frame.intrinsics = model_.intrinsics;
  frame.encoding = model_.encoding;
  frame.pixels.resize(ideal.size());
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> unit_noise(0.0, 1.0);
  const auto& e = model_.encoding;
  for (std::size_t i = 0; i < ideal.size(); ++i) {
    const double noise = unit_noise(rng);  // drawn for every pixel so that the sequence does not depend on the scene
    if (!ideal[i].returned) {
      frame.pixels[i] = e.format == DepthFormat::kRaw11Bit ? DepthEncoding::kRawNoReading : 0;
      continue;
    }
    const double z = ideal[i].depth_m;
    const double noisy = z + noise * model_.noise_per_metre_squared * z * z;
    if (e.format == DepthFormat::kRaw11Bit) {
      const double raw = std::round((1.0 / noisy - e.raw_inverse_depth_offset) / e.raw_inverse_depth_slope);
      frame.pixels[i] = static_cast<std::uint16_t>(std::clamp(raw, 0.0, double(DepthEncoding::kRawNoReading - 1)));
    } else {
      frame.pixels[i] = static_cast<std::uint16_t>(std::clamp(std::round(noisy * 1000.0), 1.0, 65535.0));
    }
  }
  return frame;
}

}  // namespace poleguard
