#pragma once
// The plane file that calibration writes and the detector loads: YAML beside a PNG of the mask.
#include <string>

#include "poleguard/detector/calibration.hpp"

namespace poleguard {

// Writes `path` (YAML) and, beside it, the mask as <stem>_mask.png. Throws std::runtime_error.
void writePlaneFile(const std::string& path, const Calibration& calibration);

// Reads and validates a plane file. Throws ConfigError naming the file and the key at fault.
Calibration readPlaneFile(const std::string& path);

}  // namespace poleguard
