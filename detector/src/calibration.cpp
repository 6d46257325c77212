#include "poleguard/detector/calibration.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace poleguard {

PointList calibrationPoints(const std::vector<DepthImage>& frames, const CalibrationParams& params) {
  PointList points;
  if (frames.empty()) return points;
  const int width = frames.front().width, height = frames.front().height;
  const int first_row = std::clamp(static_cast<int>(params.region_top_fraction * height), 0, height - 1);
  const std::size_t region = static_cast<std::size_t>(height - first_row) * width * frames.size();
  int stride = std::max(1, params.point_stride);
  while (region / (static_cast<std::size_t>(stride) * stride) > static_cast<std::size_t>(params.max_points)) ++stride;
  for (const auto& frame : frames)
    for (int v = first_row; v < frame.height; v += stride)
      for (int u = 0; u < frame.width; u += stride) {
        const double z = frame.metresAt(u, v);
        if (z >= params.min_depth_m && z <= params.max_depth_m) points.push_back(deproject(u, v, z, frame.intrinsics));
      }
  return points;
}

CalibrationResult calibrate(const std::vector<DepthImage>& frames, const CalibrationParams& params) {
  if (frames.empty()) throw std::invalid_argument("calibration needs at least one depth frame");
  for (const auto& f : frames)
    if (f.width != frames.front().width || f.height != frames.front().height)
      throw std::invalid_argument("calibration frames differ in size");
  CalibrationResult result;
  result.fit = fitFloor(calibrationPoints(frames, params), params.fit);
  if (result.fit.found) {
    CalibrationParams whole = params;
    whole.region_top_fraction = 0.0;
    const PointList all = calibrationPoints(frames, whole);
    const auto below = std::count_if(all.begin(), all.end(),
                                     [&](const auto& p) { return result.fit.plane.height(p) < -params.below_floor_m; });
    const double share = all.empty() ? 0.0 : static_cast<double>(below) / static_cast<double>(all.size());
    result.fit.quality.below_share = share;
    if (share > params.max_below_share) {
      char problem[200];
      std::snprintf(problem, sizeof problem,
                    "%.1f %% of what the camera sees lies more than %.2f m below this plane (at most %.1f %%): "
                    "it is not the floor (a table or desk top?)",
                    100.0 * share, params.below_floor_m, 100.0 * params.max_below_share);
      result.fit.problems.push_back(problem);
    }
  }
  auto& c = result.calibration;
  c.plane = result.fit.plane;
  c.quality = result.fit.quality;
  c.mask = CalibrationMask::fromFrames(frames, params.mask_dilation_px, params.min_depth_m, params.max_depth_m,
                                      params.mask_min_invalid_share);
  c.num_frames = static_cast<int>(frames.size());
  for (const auto& f : frames) c.utime = std::max(c.utime, f.utime);
  return result;
}

}  // namespace poleguard
