#include "poleguard/simulator/sonar_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace poleguard {

namespace {

struct Echo {
  double distance = std::numeric_limits<double>::infinity();
  Eigen::Vector2d normal{0.0, 0.0};
};

Echo hitCylinder(const Cylinder& c, const Eigen::Vector2d& o, const Eigen::Vector2d& u) {
  const Eigen::Vector2d d = o - c.centre;
  const double b = d.dot(u), q = d.squaredNorm() - c.radius * c.radius;
  const double disc = b * b - q;
  if (disc < 0.0) return {};
  const double t = -b - std::sqrt(disc);
  if (t < 0.0) return {};
  return {t, (o + t * u - c.centre) / c.radius};
}

// The ray's entry into the box's footprint (slabs), with the normal of the face it enters.
Echo hitBox(const Box& box, const Eigen::Vector2d& o, const Eigen::Vector2d& u) {
  double t_in = 0.0, t_out = std::numeric_limits<double>::infinity();
  Eigen::Vector2d normal{0.0, 0.0};
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = box.min_corner[axis], hi = box.max_corner[axis];
    if (std::abs(u[axis]) < 1e-12) {
      if (o[axis] < lo || o[axis] > hi) return {};
      continue;
    }
    double t0 = (lo - o[axis]) / u[axis], t1 = (hi - o[axis]) / u[axis];
    if (t0 > t1) std::swap(t0, t1);
    if (t0 > t_in) {
      t_in = t0;
      normal = Eigen::Vector2d::Zero();
      normal[axis] = u[axis] > 0.0 ? -1.0 : 1.0;
    }
    t_out = std::min(t_out, t1);
  }
  if (t_in > t_out || t_in <= 0.0) return {};  // missed, or the transducer is inside it
  return {t_in, normal};
}

}  // namespace

double sonarRange(const Scene& scene, const Eigen::Vector2d& origin, double bearing_rad, const SonarModelParams& p,
                  double noise) {
  const double h = p.height_m, min_cos = std::cos(p.max_incidence_rad);
  double best = std::numeric_limits<double>::infinity();
  const int rays = std::max(1, p.rays);
  for (int k = 0; k < rays; ++k) {
    const double a = bearing_rad + (rays == 1 ? 0.0 : p.beam.half_angle_rad * (2.0 * k / (rays - 1) - 1.0));
    const Eigen::Vector2d u(std::cos(a), std::sin(a));
    Echo nearest;
    for (const Cylinder& c : scene.cylinders)
      if (c.z_min <= h && c.z_max >= h)
        if (Echo e = hitCylinder(c, origin, u); e.distance < nearest.distance) nearest = e;
    for (const Box& b : scene.boxes)
      if (b.min_corner.z() <= h && b.max_corner.z() >= h)
        if (Echo e = hitBox(b, origin, u); e.distance < nearest.distance) nearest = e;
    // The nearest surface along the ray shadows what is behind it, whether or not it echoes.
    if (nearest.distance < p.beam.min_range_m || nearest.distance >= p.beam.max_range_m) continue;
    if (std::abs(nearest.normal.dot(u)) < min_cos) continue;
    best = std::min(best, nearest.distance);
  }
  if (!std::isfinite(best)) return p.beam.max_range_m;
  return std::clamp(best + noise * p.noise_m, p.beam.min_range_m, p.beam.max_range_m);
}

}  // namespace poleguard
