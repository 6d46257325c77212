#pragma once
// poleguard_calibrate's work: DEPTH frames (live from the bus, or from files), the floor fitted,
// the plane file written and, if asked, the plane published on GROUND_PLANE, signed.
#include <string>
#include <vector>

#include "poleguard/detector/detector_config.hpp"

namespace poleguard {

inline constexpr int kExitRefused = 3;

struct CalibrationRequest {
  std::string output;              // the plane file (the mask goes beside it)
  std::vector<std::string> files;  // depth files instead of live capture
  std::string file_format = "mm";  // of the files: mm, units, sun, fakenect
  double units_per_metre = 1000.0;  // for units
  std::vector<double> intrinsics{594.2, 591.0, 339.3, 242.7};  // fx fy cx cy of the files
  bool publish = false;
};

// Returns 0, or kExitRefused when no frame came or the fit is refused (said why, no file written).
// Throws std::runtime_error or std::invalid_argument naming what is wrong (a key, a file, a format).
int calibrateAndWrite(const CalibrateConfig& config, const CalibrationRequest& request);

}  // namespace poleguard
