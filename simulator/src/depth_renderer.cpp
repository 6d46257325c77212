#include "poleguard/simulator/depth_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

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

constexpr float kInfinity = std::numeric_limits<float>::infinity();
constexpr std::int32_t kNothing = -1;  // the ray leaves the scene
constexpr std::int32_t kFloor = 0;     // object ids: 0 the floor, 1 + i box i, 1 + boxes + j cylinder j
constexpr int kGaussianTableBits = 12;

// splitmix64: a small, fast generator whose output depends only on its state, on any machine.
struct Random {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
};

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

// Four lanes of floats and ints (GCC vector extensions: SSE2 on any x86-64, NEON elsewhere).
constexpr int kLanes = 4;
using Floats = float __attribute__((vector_size(16)));
using Ints = std::int32_t __attribute__((vector_size(16)));
inline Floats splat(float x) { return Floats{} + x; }
inline Ints splat(std::int32_t x) { return Ints{} + x; }
template <typename V>
inline V load(const void* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <typename V>
inline void store(void* p, V v) {
  std::memcpy(p, &v, sizeof v);
}
inline Floats pick(Ints mask, Floats a, Floats b) { return (Floats)(mask ? (Ints)a : (Ints)b); }
inline Ints pick(Ints mask, Ints a, Ints b) { return mask ? a : b; }
inline Floats min(Floats a, Floats b) { return pick(a < b, a, b); }
inline Floats max(Floats a, Floats b) { return pick(a > b, a, b); }
inline Floats abs(Floats a) { return (Floats)((Ints)a & 0x7fffffff); }
inline Floats sqrt(Floats a) {
#if defined(__SSE2__)
  return (Floats)_mm_sqrt_ps((__m128)a);
#else
  for (int i = 0; i < kLanes; ++i) a[i] = std::sqrt(a[i]);
  return a;
#endif
}
inline Floats columns(int u) { return Floats{0.0f, 1.0f, 2.0f, 3.0f} + static_cast<float>(u); }
// Lanes of the group at u that lie in [u0, u1].
inline Ints within(int u, int u0, int u1) {
  const Ints lane = Ints{0, 1, 2, 3} + u;
  return (lane >= u0) & (lane <= u1);
}

// One row's rays and what they hit so far, padded to whole groups. Directions have unit camera z, so
// the ray parameter is the depth along the optical axis.
struct RowBuffers {
  std::vector<float> dx, dy, dz, inv_x, inv_y, inv_z, inv_norm, depth, cosine;
  std::vector<std::int32_t> id;
  explicit RowBuffers(int width) {
    const std::size_t padded = (width + kLanes - 1) / kLanes * kLanes;
    for (auto* v : {&dx, &dy, &dz, &inv_x, &inv_y, &inv_z, &inv_norm, &depth, &cosine}) v->assign(padded, 0.0f);
    id.assign(padded, 0);
  }
};

// 1/d, with d kept at least 1e-20 from 0 (its sign kept) so that slab tests never see 0 * inf.
inline Floats safeInverse(Floats d) {
  const Floats tiny = (Floats)(((Ints)d & int(0x80000000u)) | (Ints)splat(1e-20f));
  return splat(1.0f) / pick(abs(d) < 1e-20f, tiny, d);
}

void startRow(RowBuffers& row, int width, const Eigen::Vector3f& start, const Eigen::Vector3f& step, float camera_height,
              std::int32_t floor_id, std::int32_t nothing_id) {
  const Floats x0 = splat(start.x()), y0 = splat(start.y()), z0 = splat(start.z());
  const Floats sx = splat(step.x()), sy = splat(step.y()), sz = splat(step.z());
  for (int u = 0; u < width; u += kLanes) {
    const Floats fu = columns(u);
    const Floats dx = x0 + sx * fu, dy = y0 + sy * fu, dz = z0 + sz * fu;
    store(&row.dx[u], dx);
    store(&row.dy[u], dy);
    store(&row.dz[u], dz);
    store(&row.inv_x[u], safeInverse(dx));
    store(&row.inv_y[u], safeInverse(dy));
    const Floats iz = safeInverse(dz);
    store(&row.inv_z[u], iz);
    const Floats inverse_norm = splat(1.0f) / sqrt(dx * dx + dy * dy + dz * dz);
    store(&row.inv_norm[u], inverse_norm);
    const Ints floor = dz < 0.0f;
    store(&row.depth[u], pick(floor, -camera_height * iz, splat(std::numeric_limits<float>::infinity())));
    store(&row.cosine[u], abs(dz) * inverse_norm);
    store(&row.id[u], pick(floor, splat(floor_id), splat(nothing_id)));
  }
}

// Keeps, in each pixel of [u0, u1], the nearer of what it saw and `t` where `hit`.
inline void keepNearer(RowBuffers& row, int u, Ints hit, Floats t, Floats cosine, std::int32_t id) {
  const Floats depth = load<Floats>(&row.depth[u]);
  hit &= t < depth;
  store(&row.depth[u], pick(hit, t, depth));
  store(&row.cosine[u], pick(hit, cosine, load<Floats>(&row.cosine[u])));
  store(&row.id[u], pick(hit, splat(id), load<Ints>(&row.id[u])));
}

void hitBox(RowBuffers& row, int u0, int u1, const Eigen::Vector3f& o, const Box& box, std::int32_t id) {
  const Floats lo_x = splat(float(box.min_corner.x()) - o.x()), hi_x = splat(float(box.max_corner.x()) - o.x());
  const Floats lo_y = splat(float(box.min_corner.y()) - o.y()), hi_y = splat(float(box.max_corner.y()) - o.y());
  const Floats lo_z = splat(float(box.min_corner.z()) - o.z()), hi_z = splat(float(box.max_corner.z()) - o.z());
  for (int u = u0 / kLanes * kLanes; u <= u1; u += kLanes) {
    const Floats ix = load<Floats>(&row.inv_x[u]), iy = load<Floats>(&row.inv_y[u]), iz = load<Floats>(&row.inv_z[u]);
    const Floats ax = lo_x * ix, bx = hi_x * ix, ay = lo_y * iy, by = hi_y * iy, az = lo_z * iz, bz = hi_z * iz;
    const Floats near_x = min(ax, bx), near_y = min(ay, by), near_z = min(az, bz);
    const Floats t_near = max(max(near_x, near_y), near_z);
    const Floats t_far = min(min(max(ax, bx), max(ay, by)), max(az, bz));
    const Ints hit = within(u, u0, u1) & (t_near <= t_far) & (t_near > 0.0f);
    // The face entered is the slab that was entered last.
    const Floats along = pick(t_near == near_x, load<Floats>(&row.dx[u]),
                              pick(t_near == near_y, load<Floats>(&row.dy[u]), load<Floats>(&row.dz[u])));
    keepNearer(row, u, hit, t_near, abs(along) * load<Floats>(&row.inv_norm[u]), id);
  }
}

void hitCylinder(RowBuffers& row, int u0, int u1, const Eigen::Vector3f& o, const Cylinder& c, float radius,
                 std::int32_t id) {
  const float ox_s = o.x() - float(c.centre.x()), oy_s = o.y() - float(c.centre.y());
  const float cc_s = ox_s * ox_s + oy_s * oy_s - radius * radius;
  const float z_lo_s = float(c.z_min) - o.z(), z_hi_s = float(c.z_max) - o.z();
  const Floats ox = splat(ox_s), oy = splat(oy_s), cc = splat(cc_s), z_lo = splat(z_lo_s), z_hi = splat(z_hi_s);
  const Floats inverse_radius = splat(1.0f / radius), radius_squared = splat(radius * radius);
  // The top seen from above, or the bottom from below; outside, the sides only.
  const bool has_cap = z_hi_s < 0.0f || z_lo_s > 0.0f;
  const Floats cap_z = splat(z_hi_s < 0.0f ? z_hi_s : z_lo_s);
  const bool outside = cc_s > 0.0f;
  for (int u = u0 / kLanes * kLanes; u <= u1; u += kLanes) {
    const Floats dx = load<Floats>(&row.dx[u]), dy = load<Floats>(&row.dy[u]), dz = load<Floats>(&row.dz[u]);
    const Floats a = dx * dx + dy * dy;
    const Floats b = dx * ox + dy * oy;
    const Floats disc = b * b - a * cc;
    const Floats t_side = (-b - sqrt(max(disc, splat(0.0f)))) / max(a, splat(1e-20f));
    const Floats z_side = t_side * dz;
    Ints side = (disc >= 0.0f) & (t_side > 0.0f) & (z_side >= z_lo) & (z_side <= z_hi);
    if (!outside) side = Ints{};
    const Floats t_cap = cap_z * load<Floats>(&row.inv_z[u]);
    const Floats cx = ox + t_cap * dx, cy = oy + t_cap * dy;
    Ints cap = (t_cap > 0.0f) & (cx * cx + cy * cy <= radius_squared);
    if (!has_cap) cap = Ints{};
    const Floats inv_norm = load<Floats>(&row.inv_norm[u]);
    const Floats nx = ox + t_side * dx, ny = oy + t_side * dy;
    const Floats cosine = pick(side, abs(nx * dx + ny * dy) * inv_norm * inverse_radius, abs(dz) * inv_norm);
    keepNearer(row, u, within(u, u0, u1) & (side | cap), pick(side, t_side, t_cap), cosine, id);
  }
}

}  // namespace

DepthRenderer::DepthRenderer(SensorModel model) : model_(model), gaussian_table_(1 << kGaussianTableBits) {
  for (std::size_t i = 0; i < gaussian_table_.size(); ++i)
    gaussian_table_[i] = static_cast<float>(normalQuantile((i + 0.5) / gaussian_table_.size()));
}

// Renders row by row; for each row calls sink(v, inverse depth (0: no return), gaussian draws).
template <typename Sink>
void DepthRenderer::renderRows(const Scene& scene, const CameraPose& pose, std::uint64_t seed, std::int64_t seq,
                               Sink&& sink) const {
  const auto& k = model_.intrinsics;
  const int width = model_.width, height = model_.height;
  const Eigen::Matrix3d r = pose.cameraToWorldRotation();
  const Eigen::Matrix3d world_to_camera = r.transpose();
  const Eigen::Vector3f origin = pose.position.cast<float>();
  const int num_boxes = static_cast<int>(scene.boxes.size());

  struct Placed {
    ScreenBounds bounds;
    int index;  // box index, or num_boxes + cylinder index
    float radius;
  };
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

  const Eigen::Vector3f step = (r * Eigen::Vector3d(1.0 / k.fx, 0.0, 0.0)).cast<float>();
  const float shadow_shift = static_cast<float>(k.fx * model_.projector_offset_m);
  const float min_range = static_cast<float>(model_.min_range_m), max_range = static_cast<float>(model_.max_range_m);
  const float grazing = static_cast<float>(model_.grazing_min_cos);
  const auto dropout_threshold = [](double share) {  // on 20-bit uniforms
    return static_cast<std::uint32_t>(std::llround(std::clamp(share, 0.0, 1.0) * (1 << 20)));
  };
  // A pixel keeps its return when its 20-bit uniform draw is at least its object's threshold, by
  // object id + 1: nothing and specular objects never return, the glossy floor and thin structures
  // drop out at their share, the rest always return.
  constexpr std::int32_t kNeverReturns = 1 << 21;
  std::vector<std::int32_t> drop_threshold(2 + num_boxes + scene.cylinders.size(), 0);
  drop_threshold[0] = kNeverReturns;
  drop_threshold[1 + kFloor] = static_cast<std::int32_t>(dropout_threshold(scene.floor_dropout));
  for (int i = 0; i < num_boxes; ++i) drop_threshold[2 + i] = scene.boxes[i].specular ? kNeverReturns : 0;
  for (std::size_t j = 0; j < scene.cylinders.size(); ++j) {
    const Cylinder& c = scene.cylinders[j];
    drop_threshold[2 + num_boxes + j] = c.specular                          ? kNeverReturns
                                        : c.radius < model_.thin_radius_m ? static_cast<std::int32_t>(dropout_threshold(model_.thin_dropout))
                                                                          : 0;
  }
  // Rows [v0, v1), with their own buffers; each row draws from its own stream (seed, frame, row), so
  // the frame is the same however the rows are shared among threads.
  auto renderRange = [&](int v0, int v1) {
  RowBuffers row(width);
  const std::size_t padded = row.depth.size();
  std::vector<std::int32_t> shadowed(padded), bits(padded), threshold(padded);
  std::vector<float> inverse_depth(padded), gaussian(padded);
  for (int v = v0; v < v1; ++v) {
    Random random{(seed * 0x2545F4914F6CDD1Dull ^ static_cast<std::uint64_t>(seq) * 0x9E3779B97F4A7C15ull) +
                  static_cast<std::uint64_t>(v) * 0xD1B54A32D192ED03ull};
    const Eigen::Vector3f start = (r * Eigen::Vector3d(-k.cx / k.fx, (v - k.cy) / k.fy, 1.0)).cast<float>();
    startRow(row, width, start, step, origin.z(), kFloor, kNothing);
    for (const Placed& p : placed) {
      if (v < p.bounds.v0 || v > p.bounds.v1) continue;
      if (p.index < num_boxes)
        hitBox(row, p.bounds.u0, p.bounds.u1, origin, scene.boxes[p.index], static_cast<std::int32_t>(1 + p.index));
      else
        hitCylinder(row, p.bounds.u0, p.bounds.u1, origin, scene.cylinders[p.index - num_boxes], p.radius,
                    static_cast<std::int32_t>(1 + p.index));
    }
    for (int u = 0; u < width; u += kLanes)  // 1 / inf = 0 where nothing was hit
      store(&inverse_depth[u], splat(1.0f) / load<Floats>(&row.depth[u]));
    // The projector's shadow: a point lights up only if no nearer surface lies on the projector's ray
    // to it. Along a row (an epipolar line) the projector sees column u - f b / z; walking away from
    // the projector's side, a point whose projector column is not beyond every one seen so far is
    // hidden from it.
    std::fill(shadowed.begin(), shadowed.end(), 0);
    if (shadow_shift > 0.0f) {
      float seen = kInfinity;
      for (int u = width - 1; u >= 0; --u) {
        if (row.id[u] == kNothing) continue;
        const float projector_u = u - shadow_shift * inverse_depth[u];
        if (projector_u >= seen) shadowed[u] = -1;
        else seen = projector_u;
      }
    } else if (shadow_shift < 0.0f) {
      float seen = -kInfinity;
      for (int u = 0; u < width; ++u) {
        if (row.id[u] == kNothing) continue;
        const float projector_u = u - shadow_shift * inverse_depth[u];
        if (projector_u <= seen) shadowed[u] = -1;
        else seen = projector_u;
      }
    }
    // One 64-bit draw for two pixels: for each, 12 bits pick a normal quantile, 20 a uniform.
    for (int u = 0; u < width; u += 2) {
      const std::uint64_t draw = random.next();
      bits[u] = static_cast<std::int32_t>(static_cast<std::uint32_t>(draw));
      bits[u + 1] = static_cast<std::int32_t>(static_cast<std::uint32_t>(draw >> 32));
    }
    for (int u = 0; u < width; ++u) {
      gaussian[u] = gaussian_table_[static_cast<std::uint32_t>(bits[u]) >> (32 - kGaussianTableBits)];
      threshold[u] = drop_threshold[row.id[u] + 1];
    }
    for (int u = 0; u < width; u += kLanes) {
      const Floats z = load<Floats>(&row.depth[u]);
      const Ints returned = (load<Ints>(&shadowed[u]) == 0) & (z >= min_range) & (z <= max_range) &
                            (load<Floats>(&row.cosine[u]) >= grazing) &
                            ((load<Ints>(&bits[u]) & 0xFFFFF) >= load<Ints>(&threshold[u]));
      store(&inverse_depth[u], pick(returned, load<Floats>(&inverse_depth[u]), splat(0.0f)));
    }
    sink(v, inverse_depth.data(), gaussian.data());
  }
  };
  workers_.run(std::clamp(model_.render_threads, 1, 16), height, renderRange);
}

std::vector<RenderedPixel> DepthRenderer::renderIdeal(const Scene& scene, const CameraPose& pose, std::uint64_t seed,
                                                      std::int64_t seq) const {
  const int width = model_.width;
  std::vector<RenderedPixel> pixels(static_cast<std::size_t>(width) * model_.height);
  renderRows(scene, pose, seed, seq, [&](int v, const float* inverse_depth, const float*) {
    for (int u = 0; u < width; ++u) {
      auto& px = pixels[static_cast<std::size_t>(v) * width + u];
      px.returned = inverse_depth[u] > 0.0f;
      px.depth_m = px.returned ? 1.0 / inverse_depth[u] : 0.0;
    }
  });
  return pixels;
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
  const auto& e = model_.encoding;
  const int width = model_.width;
  if (e.format == DepthFormat::kRaw11Bit) {
    // Noise is added to the disparity: sigma_z = k z^2 is a constant k / |slope| raw steps.
    const float inverse_slope = 1.0f / e.raw_inverse_depth_slope, offset = e.raw_inverse_depth_offset;
    const float sigma_raw = static_cast<float>(model_.noise_per_metre_squared / std::abs(e.raw_inverse_depth_slope));
    const float top = float(DepthEncoding::kRawNoReading - 1);
    renderRows(scene, pose, seed, seq, [&](int v, const float* inverse_depth, const float* gaussian) {
      std::uint16_t* out = frame.pixels.data() + static_cast<std::size_t>(v) * width;
      // As std::clamp((d - offset) / slope + sigma g, 0, top) rounded, a group of pixels at a time.
      int u = 0;
      for (; u + kLanes <= width; u += kLanes) {
        const Floats d = load<Floats>(&inverse_depth[u]);
        const Floats x = (d - offset) * inverse_slope + sigma_raw * load<Floats>(&gaussian[u]);
        const Floats raw = pick(x < 0.0f, splat(0.0f), pick(top < x, splat(top), x));
        const Ints sample = pick(d > 0.0f, __builtin_convertvector(raw + 0.5f, Ints), splat(std::int32_t{DepthEncoding::kRawNoReading}));
        for (int lane = 0; lane < kLanes; ++lane) out[u + lane] = static_cast<std::uint16_t>(sample[lane]);
      }
      for (; u < width; ++u) {
        const float raw = std::clamp((inverse_depth[u] - offset) * inverse_slope + sigma_raw * gaussian[u], 0.0f, top);
        const auto sample = static_cast<std::uint16_t>(static_cast<int>(raw + 0.5f));  // rounded, raw >= 0
        out[u] = inverse_depth[u] > 0.0f ? sample : DepthEncoding::kRawNoReading;
      }
    });
  } else {
    const float k = static_cast<float>(model_.noise_per_metre_squared);
    renderRows(scene, pose, seed, seq, [&](int v, const float* inverse_depth, const float* gaussian) {
      std::uint16_t* out = frame.pixels.data() + static_cast<std::size_t>(v) * width;
      for (int u = 0; u < width; ++u) {
        const float z = inverse_depth[u] > 0.0f ? 1.0f / inverse_depth[u] : 0.0f;
        const float millimetres = std::clamp((z + k * z * z * gaussian[u]) * 1000.0f, 1.0f, 65535.0f);
        out[u] = inverse_depth[u] > 0.0f ? static_cast<std::uint16_t>(static_cast<int>(millimetres + 0.5f)) : 0;
      }
    });
  }
}

}  // namespace poleguard
