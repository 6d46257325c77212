#pragma once
// Calibration: the floor plane and the mask of pixels that see nothing even in the clear scene.
#include <cstdint>
#include <vector>

#include "poleguard/detector/obstacle_detector.hpp"
#include "poleguard/detector/plane_fit.hpp"

namespace poleguard {

struct CalibrationParams {
  FloorFitParams fit;
  double region_top_fraction = 0.5;  // fit points come from image rows below this fraction of the height
  int point_stride = 2;              // take every n-th pixel in both directions
  int max_points = 150000;           // across all frames; the stride grows to stay under it
  int mask_dilation_px = 1;          // grow the no-reading mask by this much (its edge flickers)
  double mask_min_invalid_share = 0.5;  // mask what has no reading in this share of the frames
  double min_depth_m = 0.3;
  double max_depth_m = 10.0;
  // Nothing is seen below the floor (but for a drop): a fit with more than this share of the whole
  // frames' points farther than below_floor_m below it is a table or desk top, not the floor.
  double below_floor_m = 0.15;
  double max_below_share = 0.05;
};

struct Calibration {
  GroundPlane plane;
  FloorFitQuality quality;
  CalibrationMask mask;
  std::int64_t utime = 0;  // newest frame used
  int num_frames = 0;
};

struct CalibrationResult {
  FloorFit fit;
  Calibration calibration;  // meaningful when fit.acceptable()
};

// Camera-frame points of the valid pixels of the calibration region of `frames`.
PointList calibrationPoints(const std::vector<DepthImage>& frames, const CalibrationParams& params);

// Fits the floor over the frames (all of one camera, all the same size) and builds the mask. A fit
// with too much of the frames below it (max_below_share) is refused, saying so.
CalibrationResult calibrate(const std::vector<DepthImage>& frames, const CalibrationParams& params);

}  // namespace poleguard
