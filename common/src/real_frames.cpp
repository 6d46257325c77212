#include "poleguard/common/real_frames.hpp"

#include <cstdlib>
#include <stdexcept>

namespace poleguard {

namespace {
DepthFileSpec millimetres() { return {}; }
DepthFileSpec unitsPerMetre(double units, std::uint16_t extra_no_reading = 0) {
  DepthFileSpec s;
  s.format = DepthFileFormat::kUnitsPerMetre;
  s.units_per_metre = units;
  s.extra_no_reading = extra_no_reading;
  return s;
}
DepthFileSpec sunRotated() {
  DepthFileSpec s;
  s.format = DepthFileFormat::kSunRotatedMillimetres;
  return s;
}
DepthFileSpec fakenectNyu() {
  DepthFileSpec s;
  s.format = DepthFileFormat::kFakenectRaw11Bit;
  s.raw_encoding = DepthEncoding::nyuRaw();
  return s;
}
}  // namespace

const std::vector<RealFrame>& realFrames() {
  static const CameraIntrinsics nyu_rgb{518.0, 519.0, 325.5, 253.5};
  static const CameraIntrinsics tum_fr2{520.9, 521.0, 325.1, 249.7};
  static const std::vector<RealFrame> frames = {
      {"nyu_dining_1", "slambook2_nyu_tum/ch5/rgbd/depth/1.pgm", millimetres(), nyu_rgb, true},
      {"nyu_dining_2", "slambook2_nyu_tum/ch5/rgbd/depth/2.pgm", millimetres(), nyu_rgb, true},
      {"nyu_dining_3", "slambook2_nyu_tum/ch5/rgbd/depth/3.pgm", millimetres(), nyu_rgb, true},
      {"nyu_dining_4", "slambook2_nyu_tum/ch5/rgbd/depth/4.pgm", millimetres(), nyu_rgb, true},
      {"nyu_dining_5", "slambook2_nyu_tum/ch5/rgbd/depth/5.pgm", millimetres(), nyu_rgb, true},
      {"tum_desk_1", "slambook2_nyu_tum/ch7/1_depth.png", unitsPerMetre(5000), tum_fr2, false},
      {"tum_desk_2", "slambook2_nyu_tum/ch7/2_depth.png", unitsPerMetre(5000), tum_fr2, false},
      {"nyu_raw_basement", "open3d_testdata/examples/TestData/RGBD/other_formats/NYU_depth.pgm", fakenectNyu(),
       {582.62, 582.69, 313.04, 238.44}, true},
      {"tum_office", "open3d_testdata/examples/TestData/RGBD/other_formats/TUM_depth.png", unitsPerMetre(5000),
       {525.0, 525.0, 319.5, 239.5}, true},
      {"sun_corridor", "open3d_testdata/examples/TestData/RGBD/other_formats/SUN_depth.png", sunRotated(),
       {570.0, 570.0, 320.0, 240.0}, true},
      {"cape_tunnel", "cape_tunnel/Data/seq_example/depth_0.png", millimetres(), {575.93, 576.41, 315.15, 230.59},
       true},
      {"esanet_kinect2", "esanet_kinect2_sample/samples/sample_depth.png", unitsPerMetre(10000, 65535),
       {365.0, 365.0, 256.0, 212.0}, true},
  };
  return frames;
}

const RealFrame& realFrame(const std::string& name) {
  for (const auto& f : realFrames())
    if (f.name == name) return f;
  throw std::invalid_argument("no real frame named '" + name + "'");
}

std::string realDataDirectory() {
  if (const char* env = std::getenv("POLEGUARD_REAL_DATA")) return env;
  return POLEGUARD_DEFAULT_REAL_DATA_DIR;
}

DepthImage loadRealFrame(const RealFrame& frame) {
  return readDepthFile(realDataDirectory() + "/" + frame.relative_path, frame.spec, frame.intrinsics);
}

}  // namespace poleguard
