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
  std::string file_format;         // of the files: mm, units, sun, fakenect ("": mm, or a known frame's)
  double units_per_metre = 0.0;     // for units: required with it
  std::vector<double> intrinsics;   // fx fy cx cy of the files: required, unless they are known real frames
  bool publish = false;
};

// Returns 0, or kExitRefused when no frame came or the fit is refused (said why, no file written).
// Files need their camera's intrinsics and, for `units`, the units per metre: nothing is guessed,
// but a file of shared/data/real's frame table (real_frames.hpp) is read as the table says.
// Throws std::runtime_error or std::invalid_argument naming what is wrong (a key, a file, a format).
int calibrateAndWrite(const CalibrateConfig& config, const CalibrationRequest& request);

}  // namespace poleguard
