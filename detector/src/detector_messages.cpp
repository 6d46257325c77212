#include "poleguard/detector/detector_messages.hpp"

#include <cmath>

namespace poleguard {

obstacle_grid_t gridToMessage(const FrameDetection& d, std::int64_t utime, std::int64_t seq, const DetectorParams& params) {
  obstacle_grid_t msg{};
  msg.utime = utime;
  msg.seq = seq;
  msg.cell_size_m = static_cast<float>(d.grid.cell_size_m);
  msg.x_min_m = static_cast<float>(d.grid.x_min_m);
  msg.y_min_m = static_cast<float>(d.grid.y_min_m);
  msg.num_x = static_cast<std::int16_t>(d.grid.numX());
  msg.num_y = static_cast<std::int16_t>(d.grid.numY());
  const auto flags = cellFlags(d, params);
  msg.num_cells = static_cast<std::int32_t>(flags.size());
  msg.cells.assign(flags.begin(), flags.end());
  msg.num_obstacle_cells = 0;
  msg.num_pole_cells = 0;
  for (std::uint8_t f : flags) {
    msg.num_obstacle_cells += (f & kCellObstacle) != 0;
    msg.num_pole_cells += (f & kCellPole) != 0;
  }
  static_assert(kCellObstacle == obstacle_grid_t::CELL_OBSTACLE && kCellPole == obstacle_grid_t::CELL_POLE &&
                kCellFloor == obstacle_grid_t::CELL_FLOOR && kCellDrop == obstacle_grid_t::CELL_DROP &&
                kCellSuspect == obstacle_grid_t::CELL_SUSPECT && kCellBelowFloor == obstacle_grid_t::CELL_BELOW_FLOOR);
  msg.num_pass_under_pixels = static_cast<std::int32_t>(d.countOutsideGrid(PixelClass::kPassUnder));
  msg.num_below_floor_pixels = static_cast<std::int32_t>(d.countOutsideGrid(PixelClass::kBelowFloor));
  return msg;
}

depth_validity_t validityToMessage(const FrameDetection& d, std::int64_t utime, std::int64_t seq) {
  depth_validity_t msg{};
  msg.utime = utime;
  msg.seq = seq;
  msg.invalid_ratio = static_cast<float>(d.invalidRatio());
  msg.invalid_ratio_unmasked = static_cast<float>(d.invalidRatioUnmasked());
  msg.num_pixels = d.num_pixels;
  msg.num_invalid = d.num_invalid;
  return msg;
}

ground_plane_t planeToMessage(const Calibration& c) {
  ground_plane_t msg{};
  msg.utime = c.utime;
  for (int i = 0; i < 3; ++i) msg.normal[i] = static_cast<float>(c.plane.normal[i]);
  msg.offset_m = static_cast<float>(c.plane.offset);
  msg.camera_height_m = static_cast<float>(c.quality.camera_height_m);
  msg.pitch_deg = static_cast<float>(c.quality.pitch_deg);
  msg.roll_deg = static_cast<float>(c.quality.roll_deg);
  msg.rms_residual_m = static_cast<float>(c.quality.rms_residual_m);
  msg.inlier_ratio = static_cast<float>(c.quality.inlier_ratio);
  msg.num_points = c.quality.num_inliers;
  msg.num_frames = c.num_frames;
  return msg;
}

std::string planeFromMessage(const ground_plane_t& msg, GroundPlane& plane) {
  const Eigen::Vector3d normal(msg.normal[0], msg.normal[1], msg.normal[2]);
  if (!normal.allFinite() || std::abs(normal.norm() - 1.0) > 1e-3) return "normal is not a finite unit vector";
  if (!std::isfinite(msg.offset_m) || msg.offset_m <= 0.0f || msg.offset_m > 10.0f)
    return "offset_m " + std::to_string(msg.offset_m) + " is not a camera height in (0, 10] m";
  plane = GroundPlane{normal.normalized(), msg.offset_m};
  return {};
}

}  // namespace poleguard
