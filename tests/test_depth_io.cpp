#include <gtest/gtest.h>

#include <filesystem>

#include "poleguard/common/depth_compression.hpp"
#include "poleguard/common/depth_file.hpp"
#include "poleguard/common/real_frames.hpp"
#include "poleguard/common/ground_plane.hpp"
#include "poleguard/simulator/fixture_scene.hpp"

namespace poleguard {
namespace {

TEST(DepthCompression, ExactRoundTripOnRealAndSimulatedFrames) {
  for (const DepthImage& f : {loadRealFrame(realFrame("nyu_raw_basement")), loadRealFrame(realFrame("cape_tunnel")),
                              DepthRenderer{SensorModel{}}.render(fixtureScene(), fixturePose(3), 7, 0, 0)}) {
    const auto packed = compressDepthSamples(f.pixels.data(), f.pixels.size());
    EXPECT_LT(packed.size(), f.pixels.size() * 2 / 2);  // at least 2:1 on these frames
    std::vector<std::uint16_t> back(f.pixels.size());
    EXPECT_EQ(decompressDepthSamples(packed.data(), packed.size(), back.data(), back.size()), "");
    EXPECT_EQ(back, f.pixels);
  }
}

TEST(DepthCompression, CorruptOrMisSizedFramesAreReported) {
  std::vector<std::uint16_t> samples(1000, 1234);
  auto packed = compressDepthSamples(samples.data(), samples.size());
  std::vector<std::uint16_t> out(2000);
  EXPECT_NE(decompressDepthSamples(packed.data(), packed.size(), out.data(), 2000).find("expected 4000"),
            std::string::npos);
  std::vector<std::uint8_t> garbage(100, 0x5a);
  EXPECT_EQ(decompressDepthSamples(garbage.data(), garbage.size(), out.data(), 1000), "not a zstd frame");
  packed.resize(packed.size() / 2);
  EXPECT_FALSE(decompressDepthSamples(packed.data(), packed.size(), out.data(), 1000).empty());
}

TEST(FakenectDump, WrittenFramesReadBackIdentically) {
  const DepthImage original = loadRealFrame(realFrame("nyu_raw_basement"));
  const auto path = std::filesystem::temp_directory_path() / "poleguard_test_d-0.pgm";
  writeFakenectDepth(path.string(), original);
  EXPECT_EQ(std::filesystem::file_size(path), 17u + 640u * 480u * 2u);  // "P5 640 480 65535\n" + samples
  DepthFileSpec spec;
  spec.format = DepthFileFormat::kFakenectRaw11Bit;
  spec.raw_encoding = original.encoding;
  const DepthImage back = readDepthFile(path.string(), spec, original.intrinsics);
  EXPECT_EQ(back.pixels, original.pixels);
  std::filesystem::remove(path);
  EXPECT_THROW(writeFakenectDepth(path.string(), loadRealFrame(realFrame("cape_tunnel"))), std::runtime_error);
}

TEST(DepthRenderer, FlatFloorRendersToTheExpectedDepthsWithinAQuantisationStep) {
  SensorModel model;
  model.noise_per_metre_squared = 0.0;
  const DepthRenderer renderer(model);
  CameraPose pose;
  pose.position = {0, 0, 0.5};
  pose.pitch = 10.0 * M_PI / 180;
  const DepthImage f = renderer.render(Scene{}, pose, 1, 0, 0);
  const GroundPlane floor = floorInCameraFrame(pose);
  EXPECT_NEAR(floor.offset, 0.5, 1e-12);
  EXPECT_NEAR(floor.pitch(), 10.0 * M_PI / 180, 1e-12);
  const auto& k = model.intrinsics;
  int checked = 0;
  for (int v = 300; v < 480; v += 20)
    for (int u = 0; u < 640; u += 40) {
      // The floor's depth along pixel (u, v)'s ray: z = -d / (n . ray).
      const Eigen::Vector3d ray((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      const double expected = -floor.offset / floor.normal.dot(ray);
      const double step = 0.0031 * expected * expected;
      ASSERT_TRUE(f.validAt(u, v));
      EXPECT_NEAR(f.metresAt(u, v), expected, step) << u << "," << v;
      ++checked;
    }
  EXPECT_GT(checked, 100);
}

TEST(DepthRenderer, SpecularAndTooNearSurfacesGiveNoReturn) {
  SensorModel model;
  const DepthRenderer renderer(model);
  CameraPose pose;
  pose.position = {0, 0, 0.5};
  // A wall 0.3 m ahead fills the view: inside the minimum range.
  const DepthImage near = renderer.render(Scene{{Box{{0.3, -5, 0}, {0.4, 5, 3}, false}}, {}, 0.0, {}}, pose, 1, 0, 0);
  for (auto s : near.pixels) ASSERT_EQ(s, DepthEncoding::kRawNoReading);
  // A specular box straight ahead 2 m away: its pixels have no reading, the floor around it does.
  const DepthImage glass = renderer.render(Scene{{Box{{2.0, -0.3, 0}, {2.3, 0.3, 0.6}, true}}, {}, 0.0, {}}, pose, 1, 0, 0);
  EXPECT_FALSE(glass.validAt(340, 260));
  EXPECT_TRUE(glass.validAt(340, 470));
}

}  // namespace
}  // namespace poleguard
