#pragma once
// Renders depth frames of a scene as a Kinect v1 would deliver them (shared/KINECT.md): pinhole
// intrinsics, minimum and maximum range, 11-bit disparity quantisation, noise growing with distance,
// no return from specular surfaces, the projector's shadow, drop-out at grazing angles and on thin
// structures, and sparse drop-outs on a glossy floor. Deterministic: the same scene, pose, seed and
// sequence number give the same frame on any machine.
#include <cstdint>
#include <vector>

#include "poleguard/simulator/row_workers.hpp"

#include <Eigen/Core>

#include "poleguard/common/depth_image.hpp"
#include "poleguard/common/vector_path.hpp"

namespace poleguard {

// World frame: x, y on the floor (z = 0), z up.
struct Box {
  Eigen::Vector3d min_corner;
  Eigen::Vector3d max_corner;
  bool specular = false;  // glass or polished metal: the sensor gets no return
};

// Upright cylinder: people, table legs, cables.
struct Cylinder {
  Eigen::Vector2d centre{0.0, 0.0};
  double radius = 0.1;
  double z_min = 0.0;
  double z_max = 1.0;
  bool specular = false;
};

// A hole in the floor down to a lower one: a stairwell, the far side of a platform edge, a sunken
// area. Its walls go straight down from its rim (at top_m) to its bottom, which is flat at bottom_m or
// rises to the rim along a ramp. Openings nest: one whose top_m is another's bottom_m, inside it, is
// the next step of a stair (a ray that reaches the first one's bottom inside the second goes on down).
struct FloorOpening {
  Eigen::Vector2d min_corner{0.0, 0.0}, max_corner{1.0, 1.0};
  double top_m = 0.0;      // the rim: 0 for the floor, another opening's bottom_m for a step
  double bottom_m = -0.5;  // the lower floor
  // A ramp: the bottom rises from bottom_m toward the rim on side ramp_side at ramp_slope (rise over
  // run), reaching top_m at that side. 0: no ramp.
  enum class Side : std::int8_t { kMinX = 0, kMaxX = 1, kMinY = 2, kMaxY = 3 };
  double ramp_slope = 0.0;
  Side ramp_side = Side::kMinX;

  bool contains(const Eigen::Vector2d& p) const {
    return p.x() >= min_corner.x() && p.x() <= max_corner.x() && p.y() >= min_corner.y() && p.y() <= max_corner.y();
  }
  // How far p lies inside the ramp's side (negative outside it).
  double distanceFromRampSide(const Eigen::Vector2d& p) const;
  // The height of its bottom (or ramp) at p, for p inside it.
  double bottomAt(const Eigen::Vector2d& p) const;
};

struct Scene {
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  double floor_dropout = 0.0;  // glossy floor: share of floor pixels with no return
  std::vector<FloorOpening> openings;
};

// The height of the floor at p: 0, or the bottom of the deepest opening p lies in.
double floorHeightAt(const std::vector<FloorOpening>& openings, const Eigen::Vector2d& p);
// Indices of `openings` from the highest rim down (a step after the opening it lies in).
std::vector<int> openingsFromTheTop(const std::vector<FloorOpening>& openings);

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
  // The projector sits this far along the camera's x axis (right in the image); the Kinect's is
  // 7.5 cm to the IR camera's right, so its shadows lie left of foreground edges. 0 = no shadow.
  double projector_offset_m = 0.075;
  double grazing_min_cos = 0.1;   // surfaces seen more edge-on than this (about 84 deg) return nothing
  double thin_radius_m = 0.01;    // cylinders thinner than this are thin structures:
  double thin_dropout = 0.5;      // seen at least half a pixel wide, and this share of their pixels drop out
  int render_threads = 1;         // rows shared among this many threads; the frame is the same for any number
};

// What each pixel saw, before encoding: the depth along the optical axis and whether it returned.
struct RenderedPixel {
  double depth_m = 0.0;
  bool returned = false;
};

class DepthRenderer {
 public:
  explicit DepthRenderer(SensorModel model);

  // Depths without noise or quantisation; pixels with no return have returned = false. Drop-outs
  // drawn at random (thin structures, glossy floor) use `seed` and `seq` as render() does.
  std::vector<RenderedPixel> renderIdeal(const Scene& scene, const CameraPose& pose, std::uint64_t seed = 0,
                                         std::int64_t seq = 0) const;
  // A frame as the sensor would deliver it; `seed` and `seq` make the noise repeatable.
  DepthImage render(const Scene& scene, const CameraPose& pose, std::uint64_t seed, std::int64_t utime,
                    std::int64_t seq) const;
  // The same into an existing frame (reusing its storage).
  void renderInto(const Scene& scene, const CameraPose& pose, std::uint64_t seed, std::int64_t utime, std::int64_t seq,
                  DepthImage& frame) const;

  const SensorModel& model() const { return model_; }

  // The per-row work is compiled for baseline x86-64 (4 lanes), AVX2 (8) and AVX-512 (16); every
  // path renders the same bits. A renderer starts on the widest this CPU runs.
  using VectorPath = poleguard::VectorPath;
  static VectorPath bestVectorPath();
  static std::vector<VectorPath> availableVectorPaths();
  VectorPath vectorPath() const { return vector_path_; }
  // Throws std::invalid_argument for a path this CPU cannot run.
  void setVectorPath(VectorPath path);

  // Takes a rendered row: its index, inverse depths (0: no return) and gaussian draws.
  using RowSink = void (*)(void* context, int v, const float* inverse_depth, const float* gaussian);

 private:
  void renderRows(const Scene& scene, const CameraPose& pose, std::uint64_t seed, std::int64_t seq,
                  std::uint16_t* raw_out, RowSink sink, void* sink_context) const;

  SensorModel model_;
  VectorPath vector_path_ = bestVectorPath();
  std::vector<float> gaussian_table_;  // 4096 quantiles of N(0, 1)
  mutable RowWorkers workers_;         // the rows shared with render_threads - 1 helpers
};

// The floor plane in the camera frame for `pose` (what a perfect calibration would find).
struct GroundPlane;
GroundPlane floorInCameraFrame(const CameraPose& pose);

}  // namespace poleguard
