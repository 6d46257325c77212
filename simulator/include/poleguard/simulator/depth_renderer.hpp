#pragma once
// Renders depth frames of a scene of boxes on a floor as a Kinect v1 would deliver them: pinhole
// intrinsics, minimum and maximum range, 11-bit disparity quantisation, noise growing with distance,
// and no return from specular surfaces. (The full sensor model of the simulator builds on this.)
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "poleguard/common/depth_image.hpp"

namespace poleguard {

// World frame: x, y on the floor (z = 0), z up.
struct Box {
  Eigen::Vector3d min_corner;
  Eigen::Vector3d max_corner;
  bool specular = false;  // glass or polished metal: the sensor gets no return
};

struct Scene {
  std::vector<Box> boxes;
};

// Where the camera is: position in the world, heading about z (radians, counter-clockwise from x) and
// downward pitch (radians, positive looking down).
struct CameraPose {
  Eigen::Vector3d position{0.0, 0.0, 0.5};
  double yaw = 0.0;
  double pitch = 0.0;

  // Camera axes (x right, y down, z forward) in world coordinates, as columns.
  Eigen::Matrix3d cameraToWorldRotation() const;
};

struct SensorModel {
  CameraIntrinsics intrinsics = CameraIntrinsics::kinectV1();
  int width = 640;
  int height = 480;
  DepthEncoding encoding = DepthEncoding::kinectRaw();
  double min_range_m = 0.45;
  double max_range_m = 8.0;
  double noise_per_metre_squared = 0.0014;  // sigma = k * z^2 (Khoshelham & Elberink); 0 = no noise
};

// What each pixel saw, before encoding: the depth along the optical axis and whether it returned.
struct RenderedPixel {
  double depth_m = 0.0;
  bool returned = false;
};

class DepthRenderer {
 public:
  explicit DepthRenderer(SensorModel model) : model_(model) {}

  // The ideal depths (no noise, no quantisation); pixels with no return have returned = false.
  std::vector<RenderedPixel> renderIdeal(const Scene& scene, const CameraPose& pose) const;
  // A frame as the sensor would deliver it; `seed` makes the noise repeatable.
  DepthImage render(const Scene& scene, const CameraPose& pose, std::uint64_t seed, std::int64_t utime,
                    std::int64_t seq) const;

  const SensorModel& model() const { return model_; }

 private:
  SensorModel model_;
};

// The floor plane in the camera frame for `pose` (what a perfect calibration would find).
struct GroundPlane;
GroundPlane floorInCameraFrame(const CameraPose& pose);

}  // namespace poleguard
