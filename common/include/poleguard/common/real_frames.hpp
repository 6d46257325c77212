#pragma once
// The real depth frames of shared/data/real, with how each is encoded and the intrinsics its
// PROVENANCE.txt gives, so that tests, benchmarks and the demo read them the same way.
#include <string>
#include <vector>

#include "poleguard/common/depth_file.hpp"

namespace poleguard {

struct RealFrame {
  std::string name;           // short id, e.g. "nyu_dining_1"
  std::string relative_path;  // below shared/data/real
  DepthFileSpec spec;
  CameraIntrinsics intrinsics;
  bool floor_visible_below;   // the floor fills part of the lower image (a calibration candidate)
};

const std::vector<RealFrame>& realFrames();
const RealFrame& realFrame(const std::string& name);

// shared/data/real: $POLEGUARD_REAL_DATA if set, else the path compiled in (../shared/data/real
// beside the source tree).
std::string realDataDirectory();

DepthImage loadRealFrame(const RealFrame& frame);

}  // namespace poleguard
