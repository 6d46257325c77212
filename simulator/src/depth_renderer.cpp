#include "poleguard/simulator/depth_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
constexpr std::int16_t kNothing = -1;  // the ray leaves the scene
constexpr std::int16_t kFloor = 0;     // object ids: 0 the floor, 1 + i box i, 1 + boxes + j cylinder j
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

// One row's rays and what they hit so far. Directions have unit camera z, so the ray parameter is
// the depth along the optical axis.
struct RowBuffers {
  std::vector<float> dx, dy, dz, inv_x, inv_y, inv_z, norm, depth, cosine;
  std::vector<std::int16_t> id;
  explicit RowBuffers(int width)
      : dx(width), dy(width), dz(width), inv_x(width), inv_y(width), inv_z(width), norm(width), depth(width),
        cosine(width), id(width) {}
};

float safeInverse(float d) { return 1.0f / (std::abs(d) < 1e-20f ? (d < 0 ? -1e-20f : 1e-20f) : d); }

void hitBox(RowBuffers& row, int u0, int u1, const Eigen::Vector3f& o, const Box& box, std::int16_t id) {
  const float lo_x = float(box.min_corner.x()) - o.x(), hi_x = float(box.max_corner.x()) - o.x();
  const float lo_y = float(box.min_corner.y()) - o.y(), hi_y = float(box.max_corner.y()) - o.y();
  const float lo_z = float(box.min_corner.z()) - o.z(), hi_z = float(box.max_corner.z()) - o.z();
  float* depth = row.depth.data();
  float* cosine = row.cosine.data();
  std::int16_t* ids = row.id.data();
  for (int u = u0; u <= u1; ++u) {
    const float ax = lo_x * row.inv_x[u], bx = hi_x * row.inv_x[u];
    const float ay = lo_y * row.inv_y[u], by = hi_y * row.inv_y[u];
    const float az = lo_z * row.inv_z[u], bz = hi_z * row.inv_z[u];
    const float near_x = std::min(ax, bx), near_y = std::min(ay, by), near_z = std::min(az, bz);
    const float t_near = std::max(std::max(near_x, near_y), near_z);
    const float t_far = std::min(std::min(std::max(ax, bx), std::max(ay, by)), std::max(az, bz));
    const bool hit = t_near <= t_far && t_near > 0.0f && t_near < depth[u];
    // The face entered is the slab that was entered last.
    const float along = t_near == near_x ? row.dx[u] : t_near == near_y ? row.dy[u] : row.dz[u];
    depth[u] = hit ? t_near : depth[u];
    cosine[u] = hit ? std::abs(along) / row.norm[u] : cosine[u];
    ids[u] = hit ? id : ids[u];
  }
}

void hitCylinder(RowBuffers& row, int u0, int u1, const Eigen::Vector3f& o, const Cylinder& c, float radius,
                 std::int16_t id) {
  const float ox = o.x() - float(c.centre.x()), oy = o.y() - float(c.centre.y());
  const float cc = ox * ox + oy * oy - radius * radius;
  const float z_lo = float(c.z_min) - o.z(), z_hi = float(c.z_max) - o.z();
  float* depth = row.depth.data();
  float* cosine = row.cosine.data();
  std::int16_t* ids = row.id.data();
  for (int u = u0; u <= u1; ++u) {
    const float dx = row.dx[u], dy = row.dy[u], dz = row.dz[u];
    const float a = dx * dx + dy * dy;
    const float b = dx * ox + dy * oy;
    const float disc = b * b - a * cc;
    // The side, entered from outside.
    const float t_side = (-b - std::sqrt(std::max(disc, 0.0f))) / std::max(a, 1e-20f);
    const float z_side = t_side * dz;
    const bool side = disc >= 0.0f && cc > 0.0f && t_side > 0.0f && z_side >= z_lo && z_side <= z_hi;
    // The top, seen from above (or the bottom from below).
    const float t_cap = (z_hi < 0.0f ? z_hi : z_lo) * row.inv_z[u];
    const float cx = ox + t_cap * dx, cy = oy + t_cap * dy;
    const bool cap = (z_hi < 0.0f || z_lo > 0.0f) && t_cap > 0.0f && cx * cx + cy * cy <= radius * radius;
    const float t = side ? t_side : t_cap;
    const bool hit = (side || cap) && t < depth[u];
    const float nx = ox + t_side * dx, ny = oy + t_side * dy;
    const float side_cosine = std::abs(nx * dx + ny * dy) / (radius * row.norm[u]);
    const float hit_cosine = side ? side_cosine : std::abs(dz) / row.norm[u];
    depth[u] = hit ? t : depth[u];
    cosine[u] = hit ? hit_cosine : cosine[u];
    ids[u] = hit ? id : ids[u];
  }
}

}  // namespace

DepthRenderer::DepthRenderer(SensorModel model) : model_(model), gaussian_table_(1 << kGaussianTableBits) {
  for (std::size_t i = 0; i < gaussian_table_.size(); ++i)
    gaussian_table_[i] = static_cast<float>(normalQuantile((i + 0.5) / gaussian_table_.size()));
}

// Renders row by row; for each pixel calls sink(index, depth_m or 0 when no return, gaussian draw).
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

  RowBuffers row(width);
  Random random{seed * 0x2545F4914F6CDD1Dull ^ static_cast<std::uint64_t>(seq) * 0x9E3779B97F4A7C15ull};
  const Eigen::Vector3f step = (r * Eigen::Vector3d(1.0 / k.fx, 0.0, 0.0)).cast<float>();
  const float shadow_shift = static_cast<float>(k.fx * model_.projector_offset_m);
  const float min_range = static_cast<float>(model_.min_range_m), max_range = static_cast<float>(model_.max_range_m);
  const float grazing = static_cast<float>(model_.grazing_min_cos);
  const auto dropout_threshold = [](double share) {
    return static_cast<std::uint32_t>(std::clamp(share, 0.0, 1.0) * 4294967295.0);
  };
  const std::uint32_t floor_drop = dropout_threshold(scene.floor_dropout);
  const std::uint32_t thin_drop = dropout_threshold(model_.thin_dropout);
  std::vector<std::uint8_t> object_thin(1 + num_boxes + scene.cylinders.size(), 0);
  std::vector<std::uint8_t> object_specular(object_thin.size(), 0);
  for (int i = 0; i < num_boxes; ++i) object_specular[1 + i] = scene.boxes[i].specular;
  for (std::size_t j = 0; j < scene.cylinders.size(); ++j) {
    object_specular[1 + num_boxes + j] = scene.cylinders[j].specular;
    object_thin[1 + num_boxes + j] = scene.cylinders[j].radius < model_.thin_radius_m;
  }
  std::vector<std::uint8_t> shadowed(width);

  for (int v = 0; v < height; ++v) {
    const Eigen::Vector3f start = (r * Eigen::Vector3d(-k.cx / k.fx, (v - k.cy) / k.fy, 1.0)).cast<float>();
    for (int u = 0; u < width; ++u) {
      const float dx = start.x() + step.x() * u, dy = start.y() + step.y() * u, dz = start.z() + step.z() * u;
      row.dx[u] = dx;
      row.dy[u] = dy;
      row.dz[u] = dz;
      row.inv_x[u] = safeInverse(dx);
      row.inv_y[u] = safeInverse(dy);
      row.inv_z[u] = safeInverse(dz);
      row.norm[u] = std::sqrt(dx * dx + dy * dy + dz * dz);
      const float t_floor = -origin.z() * row.inv_z[u];
      const bool floor = dz < 0.0f;
      row.depth[u] = floor ? t_floor : kInfinity;
      row.cosine[u] = std::abs(dz) / row.norm[u];
      row.id[u] = floor ? kFloor : kNothing;
    }
    for (const Placed& p : placed) {
      if (v < p.bounds.v0 || v > p.bounds.v1) continue;
      if (p.index < num_boxes)
        hitBox(row, p.bounds.u0, p.bounds.u1, origin, scene.boxes[p.index], static_cast<std::int16_t>(1 + p.index));
      else
        hitCylinder(row, p.bounds.u0, p.bounds.u1, origin, scene.cylinders[p.index - num_boxes], p.radius,
                    static_cast<std::int16_t>(1 + p.index));
    }
    // The projector's shadow: a point lights up only if no nearer surface lies on the projector's ray
    // to it. Along a row (an epipolar line) the projector sees column u - f b / z; walking away from
    // the projector's side, a point whose projector column is not beyond every one seen so far is
    // hidden from it.
    std::fill(shadowed.begin(), shadowed.end(), 0);
    if (shadow_shift > 0.0f) {
      float seen = kInfinity;
      for (int u = width - 1; u >= 0; --u) {
        if (row.id[u] == kNothing) continue;
        const float projector_u = u - shadow_shift / row.depth[u];
        if (projector_u >= seen) shadowed[u] = 1;
        else seen = projector_u;
      }
    } else if (shadow_shift < 0.0f) {
      float seen = -kInfinity;
      for (int u = 0; u < width; ++u) {
        if (row.id[u] == kNothing) continue;
        const float projector_u = u - shadow_shift / row.depth[u];
        if (projector_u <= seen) shadowed[u] = 1;
        else seen = projector_u;
      }
    }
    for (int u = 0; u < width; ++u) {
      const std::uint64_t draw = random.next();
      const float gaussian = gaussian_table_[draw >> (64 - kGaussianTableBits)];
      const auto uniform = static_cast<std::uint32_t>(draw);
      const std::int16_t id = row.id[u];
      const float z = row.depth[u];
      bool returned = id != kNothing && !shadowed[u] && !object_specular[id] && z >= min_range && z <= max_range &&
                      row.cosine[u] >= grazing;
      if (returned && id == kFloor && uniform < floor_drop) returned = false;
      if (returned && object_thin[id] && uniform < thin_drop) returned = false;
      sink(static_cast<std::size_t>(v) * width + u, returned ? z : 0.0f, gaussian);
    }
  }
}

std::vector<RenderedPixel> DepthRenderer::renderIdeal(const Scene& scene, const CameraPose& pose, std::uint64_t seed,
                                                      std::int64_t seq) const {
  std::vector<RenderedPixel> pixels(static_cast<std::size_t>(model_.width) * model_.height);
  renderRows(scene, pose, seed, seq, [&](std::size_t i, float z, float) {
    pixels[i].depth_m = z;
    pixels[i].returned = z > 0.0f;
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
  std::uint16_t* out = frame.pixels.data();
  if (e.format == DepthFormat::kRaw11Bit) {
    // Noise is added to the disparity: sigma_z = k z^2 is a constant k / |slope| raw steps.
    const float inverse_slope = 1.0f / e.raw_inverse_depth_slope, offset = e.raw_inverse_depth_offset;
    const float sigma_raw = static_cast<float>(model_.noise_per_metre_squared / std::abs(e.raw_inverse_depth_slope));
    renderRows(scene, pose, seed, seq, [&](std::size_t i, float z, float gaussian) {
      if (z <= 0.0f) {
        out[i] = DepthEncoding::kRawNoReading;
        return;
      }
      const float raw = (1.0f / z - offset) * inverse_slope + sigma_raw * gaussian;
      out[i] = static_cast<std::uint16_t>(std::clamp(std::nearbyint(raw), 0.0f, float(DepthEncoding::kRawNoReading - 1)));
    });
  } else {
    const float k = static_cast<float>(model_.noise_per_metre_squared);
    renderRows(scene, pose, seed, seq, [&](std::size_t i, float z, float gaussian) {
      if (z <= 0.0f) {
        out[i] = 0;
        return;
      }
      const float noisy = z + k * z * z * gaussian;
      out[i] = static_cast<std::uint16_t>(std::clamp(std::nearbyint(noisy * 1000.0f), 1.0f, 65535.0f));
    });
  }
}

}  // namespace poleguard
