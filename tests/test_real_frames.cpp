// The real frames of shared/data/real: every encoding decodes as its PROVENANCE.txt describes, and
// calibration finds the floor in them.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "poleguard/common/real_frames.hpp"
#include "poleguard/detector/calibration.hpp"

namespace poleguard {
namespace {

struct FrameStats {
  double invalid_share = 0;
  double min_m = 1e9, max_m = 0;
};

FrameStats stats(const DepthImage& f) {
  FrameStats s;
  long invalid = 0;
  for (int v = 0; v < f.height; ++v)
    for (int u = 0; u < f.width; ++u) {
      const double z = f.metresAt(u, v);
      if (z <= 0) {
        ++invalid;
        continue;
      }
      s.min_m = std::min(s.min_m, z);
      s.max_m = std::max(s.max_m, z);
    }
  s.invalid_share = double(invalid) / f.pixelCount();
  return s;
}

// Figures from each PROVENANCE.txt.
TEST(RealFrameReaders, FakenectRawDumpIsLittleEndianElevenBit) {
  const DepthImage f = loadRealFrame(realFrame("nyu_raw_basement"));
  ASSERT_EQ(f.width, 640);
  ASSERT_EQ(f.height, 480);
  EXPECT_EQ(f.encoding.format, DepthFormat::kRaw11Bit);
  std::uint16_t lo = 65535, hi = 0;
  long no_reading = 0;
  for (auto s : f.pixels) {
    if (s == DepthEncoding::kRawNoReading) {
      ++no_reading;
      continue;
    }
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  // PROVENANCE.txt gives 839..2046 but also 1.39..6.69 m, which is 839..1040: the samples say 1040.
  EXPECT_EQ(lo, 839);
  EXPECT_EQ(hi, 1040);
  EXPECT_NEAR(f.encoding.toMetres(1040), 6.69, 0.01);
  EXPECT_NEAR(double(no_reading) / f.pixelCount(), 0.072, 0.001);
  // NYU toolbox: 351.3 / (1092.5 - raw): 1.39 m at 839.
  EXPECT_NEAR(f.encoding.toMetres(839), 351.3 / (1092.5 - 839), 1e-4);
  EXPECT_NEAR(f.encoding.toMetres(839), 1.386, 0.001);
}

TEST(RealFrameReaders, BigEndianMillimetrePgm) {
  for (int i = 1; i <= 5; ++i) {
    const DepthImage f = loadRealFrame(realFrame("nyu_dining_" + std::to_string(i)));
    const FrameStats s = stats(f);
    EXPECT_GT(s.invalid_share, 0.26) << i;
    EXPECT_LT(s.invalid_share, 0.33) << i;
    EXPECT_GT(s.min_m, 0.69) << i;
    EXPECT_LT(s.max_m, 9.9) << i;
  }
}

TEST(RealFrameReaders, MillimetrePng) {
  const FrameStats s = stats(loadRealFrame(realFrame("cape_tunnel")));
  EXPECT_NEAR(s.invalid_share, 0.147, 0.002);
  EXPECT_NEAR(s.min_m, 0.83, 0.01);
  EXPECT_NEAR(s.max_m, 6.99, 0.01);
}

TEST(RealFrameReaders, FiveThousandUnitsPerMetrePng) {
  const FrameStats office = stats(loadRealFrame(realFrame("tum_office")));
  EXPECT_NEAR(office.invalid_share, 0.192, 0.002);
  EXPECT_NEAR(office.min_m, 1.46, 0.01);
  EXPECT_NEAR(office.max_m, 9.3, 0.05);
  for (const char* name : {"tum_desk_1", "tum_desk_2"}) {
    const FrameStats desk = stats(loadRealFrame(realFrame(name)));
    EXPECT_GT(desk.invalid_share, 0.32) << name;
    EXPECT_LT(desk.invalid_share, 0.35) << name;
  }
}

TEST(RealFrameReaders, SunBitRotatedMillimetres) {
  const FrameStats s = stats(loadRealFrame(realFrame("sun_corridor")));
  EXPECT_NEAR(s.invalid_share, 0.182, 0.002);
  EXPECT_NEAR(s.min_m, 1.06, 0.01);
  EXPECT_NEAR(s.max_m, 9.87, 0.01);
}

TEST(RealFrameReaders, KinectTwoTenthMillimetrePngWithTwoNoReadingValues) {
  const DepthImage f = loadRealFrame(realFrame("esanet_kinect2"));
  EXPECT_EQ(f.width, 512);
  EXPECT_EQ(f.height, 424);
  // 11.4 % zeros plus 1491 pixels of 65535.
  const FrameStats s = stats(f);
  EXPECT_NEAR(s.invalid_share, 0.114 + 1491.0 / (512 * 424), 0.002);
  EXPECT_LT(s.max_m, 6.5535);
}

TEST(RealFrameReaders, ErrorsNameTheFileAndTheProblem) {
  try {
    readDepthFile("/nonexistent/depth.png", DepthFileSpec{}, CameraIntrinsics::kinectV1());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/depth.png"), std::string::npos);
  }
  // The colour image of a frame is not a depth image.
  const std::string colour = realDataDirectory() + "/cape_tunnel/Data/seq_example/rgb_0.png";
  try {
    readDepthFile(colour, DepthFileSpec{}, CameraIntrinsics::kinectV1());
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(colour + ": a colour image (3 channels) of 8-bit samples, not a depth image"),
              std::string::npos)
        << e.what();
  }
  // A big-endian millimetre PGM read as a fakenect raw dump has samples above 11 bits.
  DepthFileSpec raw;
  raw.format = DepthFileFormat::kFakenectRaw11Bit;
  EXPECT_THROW(readDepthFile(realDataDirectory() + "/" + realFrame("nyu_dining_1").relative_path, raw,
                             CameraIntrinsics::kinectV1()),
               std::runtime_error);
}

CalibrationResult calibrateOne(const std::string& name) {
  return calibrate({loadRealFrame(realFrame(name))}, CalibrationParams{});
}

// The frame table says which frames show the floor below: exactly those are accepted. The TUM desk
// frames' fit is the desk top, with the floor beyond its edge well below it.
TEST(RealFrameCalibration, AFrameIsTakenAsFloorExactlyWhenTheTableSaysItShowsOne) {
  for (const auto& frame : realFrames()) {
    const CalibrationResult c = calibrateOne(frame.name);
    EXPECT_EQ(c.fit.acceptable(), frame.floor_visible_below) << frame.name;
    if (!frame.floor_visible_below) {
      ASSERT_FALSE(c.fit.problems.empty()) << frame.name;
      EXPECT_NE(c.fit.problems.back().find("it is not the floor (a table or desk top?)"), std::string::npos)
          << frame.name << ": " << c.fit.problems.back();
      EXPECT_GT(c.fit.quality.below_share, 0.15) << frame.name;
    } else {
      EXPECT_LT(c.fit.quality.below_share, 0.03) << frame.name;
    }
  }
}

TEST(RealFrameCalibration, CapeTunnelFloor) {
  const CalibrationResult c = calibrateOne("cape_tunnel");
  ASSERT_TRUE(c.fit.acceptable());
  const auto& q = c.fit.quality;
  // A hand-held sensor at chest height looking down the tunnel.
  EXPECT_GT(q.camera_height_m, 1.0);
  EXPECT_LT(q.camera_height_m, 1.7);
  EXPECT_GT(q.pitch_deg, 5.0);
  EXPECT_LT(q.pitch_deg, 35.0);
  EXPECT_LT(std::abs(q.roll_deg), 10.0);
  EXPECT_LT(q.rms_residual_m, 0.02);
  // The floor fills much of the lower half; the curved wall on the left does not win.
  EXPECT_GT(q.inlier_ratio, 0.3);
  EXPECT_GT(c.fit.plane.normal.dot(Eigen::Vector3d(0, -1, 0)), std::cos(35.0 * M_PI / 180));
}

// Camera-to-world poses of the five NYU dining-room frames: tx ty tz qx qy qz qw a line.
std::vector<Eigen::Isometry3d> nyuPoses() {
  std::ifstream in(realDataDirectory() + "/slambook2_nyu_tum/ch5/rgbd/pose.txt");
  std::vector<Eigen::Isometry3d> poses;
  double tx, ty, tz, qx, qy, qz, qw;
  while (in >> tx >> ty >> tz >> qx >> qy >> qz >> qw) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
    pose.translation() = Eigen::Vector3d(tx, ty, tz);
    poses.push_back(pose);
  }
  return poses;
}

TEST(RealFrameCalibration, NyuDiningRoomFloorsAgreeThroughTheirPoses) {
  const auto poses = nyuPoses();
  ASSERT_EQ(poses.size(), 5u);
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets;
  for (int i = 0; i < 5; ++i) {
    SCOPED_TRACE(i + 1);
    const CalibrationResult c = calibrateOne("nyu_dining_" + std::to_string(i + 1));
    ASSERT_TRUE(c.fit.acceptable()) << c.fit.problems.front();
    const auto& q = c.fit.quality;
    // Hand-held at about eye level, looking down at the table.
    EXPECT_GT(q.camera_height_m, 1.0);
    EXPECT_LT(q.camera_height_m, 1.8);
    EXPECT_GT(q.pitch_deg, 5.0);
    EXPECT_LT(q.pitch_deg, 40.0);
    EXPECT_LT(std::abs(q.roll_deg), 15.0);
    // The plane in the world frame: n_w = R n_c, d_w = d_c - n_w . t.
    const Eigen::Vector3d n_world = poses[i].linear() * c.fit.plane.normal;
    normals.push_back(n_world);
    offsets.push_back(c.fit.plane.offset - n_world.dot(poses[i].translation()));
  }
  for (int i = 0; i < 5; ++i)
    for (int j = i + 1; j < 5; ++j) {
      const double angle = std::acos(std::clamp(normals[i].dot(normals[j]), -1.0, 1.0)) * 180 / M_PI;
      EXPECT_LT(angle, 3.0) << "frames " << i + 1 << " and " << j + 1;
      EXPECT_LT(std::abs(offsets[i] - offsets[j]), 0.10) << "frames " << i + 1 << " and " << j + 1;
    }
}

TEST(RealFrameCalibration, NyuChairLegsGiveOccupiedCells) {
  // In frame 1 the chairs stand in the lower middle of the image; their legs are obstacle points
  // (between 5 cm and 0.5 m above the floor) in the grid within 3 m of the camera.
  const DepthImage frame = loadRealFrame(realFrame("nyu_dining_1"));
  const CalibrationResult c = calibrate({frame}, CalibrationParams{});
  ASSERT_TRUE(c.fit.acceptable());
  ObstacleDetector detector(DetectorParams{}, c.calibration.plane,
                            CalibrationMask::borderFromFrames({frame}, 0.95, 0.3, 10.0));
  FrameDetection d;
  std::vector<PixelClass> classes;
  detector.detect(frame, d, &classes);
  long leg_pixels = 0;
  for (int v = 360; v < 480; ++v)
    for (int u = 200; u < 450; ++u) leg_pixels += classes[v * 640 + u] == PixelClass::kObstacle;
  EXPECT_GT(leg_pixels, 2000);
  const auto flags = cellFlags(d, 1, 1, 1000000);
  int near_obstacle_cells = 0;
  for (int cell = 0; cell < d.num_cells; ++cell)
    if ((flags[cell] & kCellObstacle) && d.grid.cellCentre(cell).x() < 3.0) ++near_obstacle_cells;
  EXPECT_GT(near_obstacle_cells, 10);
}

}  // namespace
}  // namespace poleguard
