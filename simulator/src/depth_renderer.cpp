#include "poleguard/simulator/depth_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

#include "poleguard/common/ground_plane.hpp"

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

double FloorOpening::distanceFromRampSide(const Eigen::Vector2d& p) const {
  switch (ramp_side) {
    case Side::kMinX: return p.x() - min_corner.x();
    case Side::kMaxX: return max_corner.x() - p.x();
    case Side::kMinY: return p.y() - min_corner.y();
    case Side::kMaxY: return max_corner.y() - p.y();
  }
  return 0.0;
}

double FloorOpening::bottomAt(const Eigen::Vector2d& p) const {
  return ramp_slope > 0.0 ? std::max(bottom_m, top_m - ramp_slope * distanceFromRampSide(p)) : bottom_m;
}

std::vector<int> openingsFromTheTop(const std::vector<FloorOpening>& openings) {
  std::vector<int> order(openings.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return openings[a].top_m > openings[b].top_m; });
  return order;
}

double floorHeightAt(const std::vector<FloorOpening>& openings, const Eigen::Vector2d& p) {
  // Down from the floor through each opening whose rim is the height reached so far, in any order
  // (no sorting, no allocation: the simulation asks this for 25 points of the footprint a substep).
  double height = 0.0;
  for (bool deeper = true; deeper;) {
    deeper = false;
    for (const FloorOpening& h : openings) {
      if (!h.contains(p) || std::abs(height - h.top_m) >= 1e-6) continue;
      const double bottom = h.bottomAt(p);
      if (bottom < height) {
        height = bottom;
        deeper = true;
      }
    }
  }
  return height;
}

namespace {

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr std::int32_t kNothing = -1;  // the ray leaves the scene
constexpr std::int32_t kFloor = 0;     // object ids: 0 the floor, 1 + i box i, 1 + boxes + j cylinder j,
                                       // 1 + boxes + cylinders + k opening k
constexpr int kGaussianTableBits = 12;

// Standard normal quantile by bisection on the complementary error function.
double normalQuantile(double p) {
  double lo = -10.0, hi = 10.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    if (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

// The part of the image an object can cover: its corners (and where its edges cross the near plane)
// projected, grown by a pixel. Returns false when the object is wholly behind the camera.
struct ScreenBounds {
  int u0, u1, v0, v1;  // inclusive
};

bool screenBounds(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const Eigen::Matrix3d& world_to_camera,
                  const Eigen::Vector3d& origin, const CameraIntrinsics& k, int width, int height, int grow_px,
                  ScreenBounds* out) {
  constexpr double kNear = 0.02;
  Eigen::Vector3d corners[8];
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d w((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(), (i & 4) ? hi.z() : lo.z());
    corners[i] = world_to_camera * (w - origin);
  }
  double u_min = 1e18, u_max = -1e18, v_min = 1e18, v_max = -1e18;
  bool any = false;
  auto add = [&](const Eigen::Vector3d& p) {
    const double u = k.fx * p.x() / p.z() + k.cx, v = k.fy * p.y() / p.z() + k.cy;
    u_min = std::min(u_min, u);
    u_max = std::max(u_max, u);
    v_min = std::min(v_min, v);
    v_max = std::max(v_max, v);
    any = true;
  };
  for (int i = 0; i < 8; ++i)
    if (corners[i].z() >= kNear) add(corners[i]);
  // Edges join corners that differ in one bit.
  for (int i = 0; i < 8; ++i)
    for (int bit = 1; bit < 8; bit <<= 1) {
      const int j = i | bit;
      if (j == i) continue;
      const Eigen::Vector3d &a = corners[i], &b = corners[j];
      if ((a.z() < kNear) != (b.z() < kNear)) add(a + (b - a) * ((kNear - a.z()) / (b.z() - a.z())));
    }
  if (!any) return false;
  // Clamp before converting: far off-screen corners project to huge numbers.
  auto clampTo = [](double x, int lo_i, int hi_i) {
    return static_cast<int>(std::clamp(x, double(lo_i) - 1.0, double(hi_i) + 1.0));
  };
  out->u0 = std::max(0, clampTo(std::floor(u_min), 0, width) - grow_px);
  out->u1 = std::min(width - 1, clampTo(std::ceil(u_max), 0, width) + grow_px);
  out->v0 = std::max(0, clampTo(std::floor(v_min), 0, height) - grow_px);
  out->v1 = std::min(height - 1, clampTo(std::ceil(v_max), 0, height) + grow_px);
  return out->u0 <= out->u1 && out->v0 <= out->v1;
}

// What the kernels need of a frame, in plain values and pointers.
struct Placed {
  ScreenBounds bounds;
  int index;  // box index, or num_boxes + cylinder index
  float radius;
};
struct FrameJob {
  int width = 0;
  const Scene* scene = nullptr;
  int num_boxes = 0;
  const Placed* placed = nullptr;
  std::size_t num_placed = 0;
  const Placed* openings = nullptr;  // index: into scene->openings; in the order they are cut
  std::size_t num_openings = 0;
  std::int32_t first_opening_id = 0;
  const Eigen::Vector3f* row_start = nullptr;  // per row, the ray through column 0
  Eigen::Vector3f step, origin;                // the ray's change a column; the camera
  float shadow_shift = 0, min_range = 0, max_range = 0, grazing = 0;
  const std::int32_t* drop_threshold = nullptr;  // by object id + 1
  const float* gaussian_table = nullptr;
  std::uint64_t seed = 0;
  std::int64_t seq = 0;
  // Raw 11-bit frames are encoded by the kernels into raw_out (width x height); otherwise each row
  // goes to sink.
  std::uint16_t* raw_out = nullptr;
  float raw_offset = 0, raw_inverse_slope = 0, raw_sigma = 0, raw_top = 0;
  DepthRenderer::RowSink sink = nullptr;
  void* sink_context = nullptr;
};

// One row's rays and what they hit so far, padded to whole groups of the widest path. Directions
// have unit camera z, so the ray parameter is the depth along the optical axis.
constexpr int kMaxLanes = 16;
struct RowBuffers {
  std::vector<float> dx, dy, dz, inv_x, inv_y, inv_z, inv_norm, depth, cosine;
  std::vector<std::int32_t> id;
  explicit RowBuffers(int width) {
    const std::size_t padded = (width + kMaxLanes - 1) / kMaxLanes * kMaxLanes;
    for (auto* v : {&dx, &dy, &dz, &inv_x, &inv_y, &inv_z, &inv_norm, &depth, &cosine}) v->assign(padded, 0.0f);
    id.assign(padded, 0);
  }
};

// splitmix64 (a small, fast generator whose output depends only on its state, on any machine): the
// output for a state.
constexpr std::uint64_t kSplitmixGamma = 0x9E3779B97F4A7C15ull;
inline std::uint64_t splitmix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}
// A row's stream: its draws are splitmix64 at this state plus 1, 2, 3 ... gammas.
inline std::uint64_t rowStream(std::uint64_t seed, std::int64_t seq, int v) {
  return (seed * 0x2545F4914F6CDD1Dull ^ static_cast<std::uint64_t>(seq) * kSplitmixGamma) +
         static_cast<std::uint64_t>(v) * 0xD1B54A32D192ED03ull;
}

namespace kernels {

// Baseline x86-64 (SSE2), or the generic 4 lanes elsewhere.
namespace baseline {
constexpr int N = 4;
using Floats = float __attribute__((vector_size(16)));
using Ints = std::int32_t __attribute__((vector_size(16)));
using Shorts = std::uint16_t __attribute__((vector_size(8)));
inline Ints laneIndex() { return Ints{0, 1, 2, 3}; }
inline Floats sqrt(Floats a) {
#if defined(__SSE2__)
  return (Floats)_mm_sqrt_ps((__m128)a);
#else
  for (int i = 0; i < N; ++i) a[i] = std::sqrt(a[i]);
  return a;
#endif
}
#include "renderer_kernels.inl"
}  // namespace baseline

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define POLEGUARD_HAVE_WIDE_RENDERER 1
POLEGUARD_TARGET_BEGIN("avx2")
namespace avx2 {
constexpr int N = 8;
using Floats = float __attribute__((vector_size(32)));
using Ints = std::int32_t __attribute__((vector_size(32)));
using Shorts = std::uint16_t __attribute__((vector_size(16)));
inline Ints laneIndex() { return Ints{0, 1, 2, 3, 4, 5, 6, 7}; }
inline Floats sqrt(Floats a) { return (Floats)_mm256_sqrt_ps((__m256)a); }
#include "renderer_kernels.inl"
}  // namespace avx2
POLEGUARD_TARGET_END

POLEGUARD_TARGET_BEGIN("avx512f,avx512dq")
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"  // GCC 12's own AVX-512 headers (PR 105593)
namespace avx512 {
constexpr int N = 16;
using Floats = float __attribute__((vector_size(64)));
using Ints = std::int32_t __attribute__((vector_size(64)));
using Shorts = std::uint16_t __attribute__((vector_size(32)));
inline Ints laneIndex() { return Ints{0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15}; }
inline Floats sqrt(Floats a) { return (Floats)_mm512_sqrt_ps((__m512)a); }
#include "renderer_kernels.inl"
}  // namespace avx512
#pragma GCC diagnostic pop
POLEGUARD_TARGET_END
#endif

void renderRange(DepthRenderer::VectorPath path, const FrameJob& job, int v0, int v1) {
  switch (path) {
#ifdef POLEGUARD_HAVE_WIDE_RENDERER
    case DepthRenderer::VectorPath::kAvx512: avx512::renderRange(job, v0, v1); return;
    case DepthRenderer::VectorPath::kAvx2: avx2::renderRange(job, v0, v1); return;
#endif
    default: baseline::renderRange(job, v0, v1); return;
  }
}

}  // namespace kernels

}  // namespace

DepthRenderer::DepthRenderer(SensorModel model) : model_(model), gaussian_table_(1 << kGaussianTableBits) {
  for (std::size_t i = 0; i < gaussian_table_.size(); ++i)
    gaussian_table_[i] = static_cast<float>(normalQuantile((i + 0.5) / gaussian_table_.size()));
}

DepthRenderer::VectorPath DepthRenderer::bestVectorPath() {
#ifdef POLEGUARD_HAVE_WIDE_RENDERER
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512dq")) return VectorPath::kAvx512;
  if (__builtin_cpu_supports("avx2")) return VectorPath::kAvx2;
#endif
  return VectorPath::kBaseline;
}

std::vector<DepthRenderer::VectorPath> DepthRenderer::availableVectorPaths() { return pathsUpTo(bestVectorPath()); }

void DepthRenderer::setVectorPath(VectorPath path) {
  requireRunnable(path, bestVectorPath());
  vector_path_ = path;
}

// Renders row by row: raw 11-bit frames into raw_out, anything else row by row into sink(context,
// v, inverse depth (0: no return), gaussian draws).
void DepthRenderer::renderRows(const Scene& scene, const CameraPose& pose, std::uint64_t seed, std::int64_t seq,
                               std::uint16_t* raw_out, RowSink sink, void* sink_context) const {
  const auto& k = model_.intrinsics;
  const int width = model_.width, height = model_.height;
  const Eigen::Matrix3d r = pose.cameraToWorldRotation();
  const Eigen::Matrix3d world_to_camera = r.transpose();
  const int num_boxes = static_cast<int>(scene.boxes.size());

  std::vector<Placed> placed;
  for (int i = 0; i < num_boxes; ++i) {
    const Box& b = scene.boxes[i];
    ScreenBounds s;
    if (screenBounds(b.min_corner, b.max_corner, world_to_camera, pose.position, k, width, height, 1, &s))
      placed.push_back({s, i, 0.0f});
  }
  for (std::size_t j = 0; j < scene.cylinders.size(); ++j) {
    const Cylinder& c = scene.cylinders[j];
    double radius = c.radius;
    if (radius < model_.thin_radius_m) {
      // A thin structure is seen at least half a pixel wide (the sensor's window spreads it).
      const double distance = std::max(0.1, (c.centre - pose.position.head<2>()).norm());
      radius = std::max(radius, 0.5 * distance / k.fx);
    }
    const Eigen::Vector3d lo(c.centre.x() - radius, c.centre.y() - radius, c.z_min);
    const Eigen::Vector3d hi(c.centre.x() + radius, c.centre.y() + radius, c.z_max);
    ScreenBounds s;
    if (screenBounds(lo, hi, world_to_camera, pose.position, k, width, height, 2, &s))
      placed.push_back({s, num_boxes + static_cast<int>(j), static_cast<float>(radius)});
  }
  // Openings from the highest rim down, so that a step is cut after the opening it lies in.
  std::vector<Placed> openings;
  for (int index : openingsFromTheTop(scene.openings)) {
    const FloorOpening& h = scene.openings[index];
    ScreenBounds s;
    if (screenBounds({h.min_corner.x(), h.min_corner.y(), h.bottom_m}, {h.max_corner.x(), h.max_corner.y(), h.top_m},
                     world_to_camera, pose.position, k, width, height, 1, &s))
      openings.push_back({s, index, 0.0f});
  }
  std::vector<Eigen::Vector3f> row_start(height);
  for (int v = 0; v < height; ++v) row_start[v] = (r * Eigen::Vector3d(-k.cx / k.fx, (v - k.cy) / k.fy, 1.0)).cast<float>();

  const auto dropout_threshold = [](double share) {  // on 20-bit uniforms
    return static_cast<std::uint32_t>(std::llround(std::clamp(share, 0.0, 1.0) * (1 << 20)));
  };
  // A pixel keeps its return when its 20-bit uniform draw is at least its object's threshold, by
  // object id + 1: nothing and specular objects never return, the glossy floor and thin structures
  // drop out at their share, the rest always return.
  constexpr std::int32_t kNeverReturns = 1 << 21;
  const auto first_opening_id = static_cast<std::int32_t>(1 + num_boxes + scene.cylinders.size());
  std::vector<std::int32_t> drop_threshold(1 + first_opening_id + scene.openings.size(), 0);
  drop_threshold[0] = kNeverReturns;
  drop_threshold[1 + kFloor] = static_cast<std::int32_t>(dropout_threshold(scene.floor_dropout));
  for (int i = 0; i < num_boxes; ++i) drop_threshold[2 + i] = scene.boxes[i].specular ? kNeverReturns : 0;
  for (std::size_t j = 0; j < scene.cylinders.size(); ++j) {
    const Cylinder& c = scene.cylinders[j];
    drop_threshold[2 + num_boxes + j] = c.specular                          ? kNeverReturns
                                        : c.radius < model_.thin_radius_m ? static_cast<std::int32_t>(dropout_threshold(model_.thin_dropout))
                                                                          : 0;
  }
  for (std::size_t k = 0; k < scene.openings.size(); ++k) drop_threshold[1 + first_opening_id + k] = drop_threshold[1 + kFloor];

  FrameJob job;
  job.width = width;
  job.scene = &scene;
  job.num_boxes = num_boxes;
  job.placed = placed.data();
  job.num_placed = placed.size();
  job.openings = openings.data();
  job.num_openings = openings.size();
  job.first_opening_id = first_opening_id;
  job.row_start = row_start.data();
  job.step = (r * Eigen::Vector3d(1.0 / k.fx, 0.0, 0.0)).cast<float>();
  job.origin = pose.position.cast<float>();
  job.shadow_shift = static_cast<float>(k.fx * model_.projector_offset_m);
  job.min_range = static_cast<float>(model_.min_range_m);
  job.max_range = static_cast<float>(model_.max_range_m);
  job.grazing = static_cast<float>(model_.grazing_min_cos);
  job.drop_threshold = drop_threshold.data();
  job.gaussian_table = gaussian_table_.data();
  job.seed = seed;
  job.seq = seq;
  if (raw_out != nullptr) {
    // Noise is added to the disparity: sigma_z = k z^2 is a constant k / |slope| raw steps.
    const auto& e = model_.encoding;
    job.raw_out = raw_out;
    job.raw_offset = e.raw_inverse_depth_offset;
    job.raw_inverse_slope = 1.0f / e.raw_inverse_depth_slope;
    job.raw_sigma = static_cast<float>(model_.noise_per_metre_squared / std::abs(e.raw_inverse_depth_slope));
    job.raw_top = float(DepthEncoding::kRawNoReading - 1);
  }
  job.sink = sink;
  job.sink_context = sink_context;
  const VectorPath path = vector_path_;
  workers_.run(std::clamp(model_.render_threads, 1, 16), height,
               [&](int v0, int v1) { kernels::renderRange(path, job, v0, v1); });
}

std::vector<RenderedPixel> DepthRenderer::renderIdeal(const Scene& scene, const CameraPose& pose, std::uint64_t seed,
                                                      std::int64_t seq) const {
  struct Out {
    int width;
    std::vector<RenderedPixel> pixels;
  } out{model_.width, std::vector<RenderedPixel>(static_cast<std::size_t>(model_.width) * model_.height)};
  renderRows(scene, pose, seed, seq, nullptr, [](void* context, int v, const float* inverse_depth, const float*) {
    auto& o = *static_cast<Out*>(context);
    for (int u = 0; u < o.width; ++u) {
      auto& px = o.pixels[static_cast<std::size_t>(v) * o.width + u];
      px.returned = inverse_depth[u] > 0.0f;
      px.depth_m = px.returned ? 1.0 / inverse_depth[u] : 0.0;
    }
  }, &out);
  return std::move(out.pixels);
}

DepthImage DepthRenderer::render(const Scene& scene, const CameraPose& pose, std::uint64_t seed, std::int64_t utime,
                                 std::int64_t seq) const {
  DepthImage frame;
  renderInto(scene, pose, seed, utime, seq, frame);
  return frame;
}

void DepthRenderer::renderInto(const Scene& scene, const CameraPose& pose, std::uint64_t seed, std::int64_t utime,
                               std::int64_t seq, DepthImage& frame) const {
  frame.utime = utime;
  frame.seq = seq;
  frame.width = model_.width;
  frame.height = model_.height;
  frame.intrinsics = model_.intrinsics;
  frame.encoding = model_.encoding;
  frame.pixels.resize(static_cast<std::size_t>(model_.width) * model_.height);
  if (model_.encoding.format == DepthFormat::kRaw11Bit) {
    renderRows(scene, pose, seed, seq, frame.pixels.data(), nullptr, nullptr);
    return;
  }
  struct Out {
    int width;
    float k;
    std::uint16_t* pixels;
  } out{model_.width, static_cast<float>(model_.noise_per_metre_squared), frame.pixels.data()};
  renderRows(scene, pose, seed, seq, nullptr, [](void* context, int v, const float* inverse_depth, const float* gaussian) {
    const auto& o = *static_cast<const Out*>(context);
    std::uint16_t* row = o.pixels + static_cast<std::size_t>(v) * o.width;
    for (int u = 0; u < o.width; ++u) {
      const float z = inverse_depth[u] > 0.0f ? 1.0f / inverse_depth[u] : 0.0f;
      const float millimetres = std::clamp((z + o.k * z * z * gaussian[u]) * 1000.0f, 1.0f, 65535.0f);
      row[u] = inverse_depth[u] > 0.0f ? static_cast<std::uint16_t>(static_cast<int>(millimetres + 0.5f)) : 0;
    }
  }, &out);
}

}  // namespace poleguard
