// The detector spelled out pixel by pixel from the paper, the reference the fast path is tested against.
#include "poleguard/detector/obstacle_detector.hpp"

#include <algorithm>
#include <cmath>

namespace poleguard {

FrameDetection detectObstaclesLiteral(const DepthImage& frame, const DetectorParams& params,
                                      const GroundPlane& plane, const CalibrationMask& mask,
                                      FloorCellRule floor_rule) {
  const int w = frame.width, h = frame.height;
  const auto& g = params.grid;
  FrameDetection out;
  out.grid = g;
  out.num_cells = g.numCells();
  out.counts.assign(static_cast<std::size_t>(out.num_cells + 1) * kNumPixelClassSlots, 0);
  out.num_pixels = w * h;
  out.num_masked = mask.maskedCount();

  // Plane as n . p + d = 0 with n not necessarily unit: eq. 4 divides by |n|.
  const Eigen::Vector3d n = plane.normal;
  const double d = plane.offset;
  const GroundFrame ground(plane.normalised());
  std::vector<PixelClass> classes(static_cast<std::size_t>(w) * h);
  std::vector<Eigen::Vector3d> projected(static_cast<std::size_t>(w) * h, Eigen::Vector3d::Zero());

  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const double z = frame.metresAt(u, v);
      if (!(z >= params.min_depth_m && z <= params.max_depth_m)) {
        classes[i] = mask.masked[i] ? PixelClass::kNoReadingMasked : PixelClass::kNoReading;
        continue;
      }
      const Eigen::Vector3d p = deproject(u, v, z, frame.intrinsics);
      const double height = (n.dot(p) + d) / n.norm();                   // eq. 4, corrected
      const Eigen::Vector3d on_floor = p - height * n / n.norm();        // eq. 5-7
      projected[i] = on_floor;
      if (std::abs(height) <= params.floor_tolerance_m) classes[i] = PixelClass::kFloor;
      else if (height > params.max_obstacle_height_m) classes[i] = PixelClass::kPassUnder;
      else if (height > params.floor_tolerance_m) classes[i] = PixelClass::kObstacle;
      else if (height < -(params.drop_depth_m + params.drop_depth_per_m * z)) classes[i] = PixelClass::kDrop;
      else classes[i] = PixelClass::kBelowFloor;
    }

  // Infinite poles: every pole source turns its floor neighbours into pole pixels. A source is an
  // unmasked invalid pixel, and with pole_min_block_px 3 one in the bottom row of a 3 x 3 block of them.
  auto unmasked_invalid = [&](int u, int v) {
    return u >= 0 && u < w && v >= 0 && v < h && classes[static_cast<std::size_t>(v) * w + u] == PixelClass::kNoReading;
  };
  auto block_above_left_of = [&](int right, int bottom) {
    for (int v = bottom - 2; v <= bottom; ++v)
      for (int u = right - 2; u <= right; ++u)
        if (!unmasked_invalid(u, v)) return false;
    return true;
  };
  auto pole_source = [&](int u, int v) {
    if (!unmasked_invalid(u, v)) return false;
    if (params.pole_min_block_px == 1) return true;
    return block_above_left_of(u, v) || block_above_left_of(u + 1, v) || block_above_left_of(u + 2, v);
  };
  std::vector<PixelClass> final_classes = classes;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      if (!params.infinite_poles) break;
      if (!pole_source(u, v)) continue;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < 0 || uu >= w || vv < 0 || vv >= h) continue;
          const std::size_t j = static_cast<std::size_t>(vv) * w + uu;
          if (classes[j] == PixelClass::kFloor) final_classes[j] = PixelClass::kPoleFloor;
        }
    }

  for (std::size_t i = 0; i < final_classes.size(); ++i) {
    const PixelClass c = final_classes[i];
    int cell = out.num_cells;
    // Drop points go where floor pixels would: into the opening their rays cross the floor in.
    const bool floor_like = c == PixelClass::kFloor || c == PixelClass::kPoleFloor || c == PixelClass::kDrop;
    if (floor_like && floor_rule == FloorCellRule::kRayFloorIntersection) {
      const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
      const Eigen::Vector3d ray = deproject(u, v, 1.0, frame.intrinsics);
      const Eigen::Vector3d unit_normal = n / n.norm();
      const double toward_floor = unit_normal.dot(ray);
      if (toward_floor < 0.0) {
        const Eigen::Vector3d q = ground.fromCamera(ray * (-(d / n.norm()) / toward_floor));
        cell = g.cellIndex(q.x(), q.y()).value_or(out.num_cells);
      }
    } else if (floor_like || c == PixelClass::kObstacle) {
      const Eigen::Vector3d q = ground.fromCamera(projected[i]);
      cell = g.cellIndex(q.x(), q.y()).value_or(out.num_cells);
    }
    ++out.counts[static_cast<std::size_t>(cell) * kNumPixelClassSlots + static_cast<int>(c)];
    // An unmasked pixel of no reading (missing floor) and a point below the floor but not a drop are
    // counted outside the grid (the frame's totals) and in the cell their rays cross the floor in.
    if (c == PixelClass::kNoReading || c == PixelClass::kBelowFloor) {
      const int u = static_cast<int>(i % w), v = static_cast<int>(i / w);
      const Eigen::Vector3d ray = deproject(u, v, 1.0, frame.intrinsics);
      const double toward_floor = (n / n.norm()).dot(ray);
      if (toward_floor < 0.0) {
        const Eigen::Vector3d q = ground.fromCamera(ray * (-(d / n.norm()) / toward_floor));
        if (const auto missing = g.cellIndex(q.x(), q.y()))
          ++out.counts[static_cast<std::size_t>(*missing) * kNumPixelClassSlots + static_cast<int>(c)];
      }
    }
  }
  out.num_invalid_unmasked = static_cast<int>(out.countOutsideGrid(PixelClass::kNoReading));
  out.num_invalid = out.num_invalid_unmasked + static_cast<int>(out.countOutsideGrid(PixelClass::kNoReadingMasked));
  return out;
}

}  // namespace poleguard
