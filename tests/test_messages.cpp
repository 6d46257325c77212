#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/sonar_message.hpp"
#include "poleguard/common/real_frames.hpp"
#include "poleguard/detector/detector_messages.hpp"
#include "poleguard/detector/detector_node.hpp"
#include "poleguard/detector/plane_file.hpp"
#include "poleguard/process_status_t.hpp"
#include "poleguard/velocity_command_t.hpp"
#include "poleguard/simulator/fixture_scene.hpp"

namespace poleguard {
namespace {

template <typename Message>
std::vector<std::uint8_t> encode(const Message& msg) {
  return encodeMessage(msg);
}

TEST(DepthMessage, RoundTripUncompressedAndZstd) {
  DepthImage frame = loadRealFrame(realFrame("nyu_raw_basement"));
  frame.utime = 123456789;
  frame.seq = 42;
  for (auto compression : {depth_image_t::COMPRESSION_NONE, depth_image_t::COMPRESSION_ZSTD}) {
    const depth_image_t msg = depthToMessage(frame, compression);
    depth_image_t decoded;
    const auto bytes = encode(msg);
    ASSERT_GT(decoded.decode(bytes.data(), 0, static_cast<int>(bytes.size())), 0);
    DepthImage back;
    ASSERT_EQ(depthFromMessage(decoded, back), "");
    EXPECT_EQ(back.pixels, frame.pixels);
    EXPECT_EQ(back.utime, frame.utime);
    EXPECT_EQ(back.seq, frame.seq);
    EXPECT_EQ(back.encoding.format, DepthFormat::kRaw11Bit);
    EXPECT_FLOAT_EQ(back.encoding.raw_inverse_depth_slope, frame.encoding.raw_inverse_depth_slope);
    EXPECT_FLOAT_EQ(static_cast<float>(back.intrinsics.fx), static_cast<float>(frame.intrinsics.fx));
  }
}

TEST(DepthMessage, MalformedFramesAreRejectedWithTheReason) {
  const DepthImage frame = DepthRenderer{SensorModel{}}.render(fixtureScene(), fixturePose(0), 1, 0, 0);
  DepthImage out;
  auto reason = [&](auto mutate) {
    depth_image_t msg = depthToMessage(frame);
    mutate(msg);
    return depthFromMessage(msg, out);
  };
  EXPECT_NE(reason([](depth_image_t& m) { m.data.resize(100); m.data_size = 100; }).find("needs 614400"), std::string::npos);
  EXPECT_NE(reason([](depth_image_t& m) { m.format = 7; }).find("unknown depth format 7"), std::string::npos);
  EXPECT_NE(reason([](depth_image_t& m) { m.compression = 9; }).find("unknown compression 9"), std::string::npos);
  EXPECT_NE(reason([](depth_image_t& m) { m.width = -3; }).find("out of range"), std::string::npos);
  EXPECT_NE(reason([](depth_image_t& m) { m.fx = std::numeric_limits<float>::quiet_NaN(); }).find("intrinsics"),
            std::string::npos);
  EXPECT_NE(reason([](depth_image_t& m) { m.raw_inverse_depth_slope = 0; }).find("raw-to-depth"), std::string::npos);
  EXPECT_NE(reason([](depth_image_t& m) { m.compression = depth_image_t::COMPRESSION_ZSTD; }).find("zstd"),
            std::string::npos);
}

DetectorParams paramsWith(int min_obstacle_points, int min_drop_points) {
  DetectorParams p;
  p.min_obstacle_points = min_obstacle_points;
  p.min_drop_points = min_drop_points;
  return p;
}

TEST(GridMessage, CarriesTheFlagsAndTheSourceFrame) {
  FrameDetection d;
  d.grid = GridGeometry::paper();
  d.num_cells = d.grid.numCells();
  d.counts.assign((d.num_cells + 1) * kNumPixelClassSlots, 0);
  d.counts[5 * kNumPixelClassSlots + int(PixelClass::kObstacle)] = 3;
  d.counts[7 * kNumPixelClassSlots + int(PixelClass::kPoleFloor)] = 1;
  d.counts[7 * kNumPixelClassSlots + int(PixelClass::kObstacle)] = 1;
  d.counts[9 * kNumPixelClassSlots + int(PixelClass::kFloor)] = 10;
  const obstacle_grid_t one = gridToMessage(d, 77, 5, paramsWith(1, 1));
  EXPECT_EQ(one.utime, 77);
  EXPECT_EQ(one.seq, 5);
  EXPECT_EQ(one.num_x, 40);
  EXPECT_EQ(one.num_cells, 1600);
  EXPECT_EQ(one.cells[5], obstacle_grid_t::CELL_OBSTACLE);
  EXPECT_EQ(one.cells[7], obstacle_grid_t::CELL_OBSTACLE | obstacle_grid_t::CELL_POLE | obstacle_grid_t::CELL_FLOOR);
  EXPECT_EQ(one.cells[9], obstacle_grid_t::CELL_FLOOR);
  EXPECT_EQ(one.num_obstacle_cells, 2);
  EXPECT_EQ(one.num_pole_cells, 1);
  EXPECT_EQ(one.num_pass_under_pixels, 0);
  // With two points needed, the single point of cell 7 is not an obstacle.
  const obstacle_grid_t two = gridToMessage(d, 77, 5, paramsWith(2, 1));
  EXPECT_EQ(two.num_obstacle_cells, 1);
}

TEST(PlaneMessage, RoundTripAndRejection) {
  Calibration c;
  c.plane = GroundPlane{Eigen::Vector3d(0.1, -0.9, -0.3).normalized(), 0.55};
  const ground_plane_t msg = planeToMessage(c);
  GroundPlane back;
  ASSERT_EQ(planeFromMessage(msg, back), "");
  EXPECT_NEAR((back.normal - c.plane.normal).norm(), 0.0, 1e-6);
  EXPECT_NEAR(back.offset, 0.55, 1e-6);
  ground_plane_t bad = msg;
  bad.normal[0] = std::numeric_limits<float>::infinity();
  EXPECT_NE(planeFromMessage(bad, back), "");
  bad = msg;
  bad.offset_m = -1;
  EXPECT_NE(planeFromMessage(bad, back), "");
}

TEST(PlaneFile, RoundTripWithMask) {
  Calibration c;
  c.plane = GroundPlane{Eigen::Vector3d(0.02, -0.97, -0.24).normalized(), 0.61};
  c.quality.rms_residual_m = 0.004;
  c.quality.inlier_ratio = 0.7;
  c.num_frames = 30;
  c.utime = 99;
  c.mask = CalibrationMask::none(64, 48);
  c.mask.masked[10] = c.mask.masked[64 * 47 + 63] = 1;
  const auto dir = std::filesystem::temp_directory_path() / "poleguard_plane_test";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "plane.yaml").string();
  writePlaneFile(path, c);
  EXPECT_TRUE(std::filesystem::exists(dir / "plane_mask.png"));
  const Calibration back = readPlaneFile(path);
  EXPECT_NEAR((back.plane.normal - c.plane.normal).norm(), 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(back.plane.offset, 0.61);
  EXPECT_EQ(back.mask.masked, c.mask.masked);
  EXPECT_EQ(back.num_frames, 30);
  EXPECT_EQ(back.utime, 99);
  std::filesystem::remove_all(dir);
}

TEST(PlaneFile, BadFilesAreErrorsNamingTheKey) {
  const auto dir = std::filesystem::temp_directory_path() / "poleguard_plane_bad";
  std::filesystem::create_directories(dir);
  auto errorOf = [&](const std::string& text) -> std::string {
    const std::string path = (dir / "plane.yaml").string();
    std::ofstream(path) << text;
    try {
      readPlaneFile(path);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  const std::string good = "format_version: 1\nnormal: [0, -1, 0]\noffset_m: 0.5\nimage_width: 4\nimage_height: 3\n";
  EXPECT_EQ(errorOf(good), "");
  EXPECT_NE(errorOf(good + "colour: red\n").find("unknown key 'colour'"), std::string::npos);
  EXPECT_NE(errorOf("format_version: 1\nnormal: [0, -2, 0]\noffset_m: 0.5\nimage_width: 4\nimage_height: 3\n")
                .find("'normal'"),
            std::string::npos);
  EXPECT_NE(errorOf("format_version: 1\nnormal: [0, -1, 0]\noffset_m: -0.5\nimage_width: 4\nimage_height: 3\n")
                .find("'offset_m'"),
            std::string::npos);
  EXPECT_NE(errorOf(good + "mask_file: missing.png\n").find("'mask_file'"), std::string::npos);
  EXPECT_NE(errorOf("format_version: 2\n").find("'format_version'"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(MessageDecoding, MalformedLengthsAreRejectedNotThrown) {
  // A velocity command whose reason_text length field is 0: lcm-gen's decode would throw, or with
  // a negative length read past the buffer.
  velocity_command_t command{};
  command.reason_text = "x";
  auto bytes = encode(command);
  // The string's int32 length follows the fixed fields (fingerprint, utime, seq, two floats, reason).
  const std::size_t length_at = 8 + 8 + 8 + 4 + 4 + 1;
  ASSERT_EQ(bytes[length_at + 3], 2);  // "x\0" is 2 bytes
  bytes[length_at] = bytes[length_at + 1] = bytes[length_at + 2] = bytes[length_at + 3] = 0;
  velocity_command_t decoded;
  EXPECT_FALSE(decodeMessage(decoded, bytes.data(), static_cast<int>(bytes.size())));
  bytes[length_at] = 0x80;  // INT_MIN
  EXPECT_FALSE(decodeMessage(decoded, bytes.data(), static_cast<int>(bytes.size())));
  // A whole one decodes, and so does a process status; a status with a too-long name does not.
  EXPECT_TRUE(decodeMessage(decoded, encode(command).data(), static_cast<int>(encode(command).size())));
  process_status_t status{};
  status.name = "detector";
  status.state = "running";
  auto status_bytes = encode(status);
  process_status_t status_decoded;
  EXPECT_TRUE(decodeMessage(status_decoded, status_bytes.data(), static_cast<int>(status_bytes.size())));
  EXPECT_EQ(status_decoded.state, "running");
  status_bytes[16 + 3] = 100;  // name length 100 > what follows
  EXPECT_FALSE(decodeMessage(status_decoded, status_bytes.data(), static_cast<int>(status_bytes.size())));
  // A grid, whole and cut short.
  obstacle_grid_t grid{};
  grid.num_cells = 0;
  auto grid_bytes = encode(grid);
  obstacle_grid_t grid_decoded;
  EXPECT_TRUE(decodeMessage(grid_decoded, grid_bytes.data(), static_cast<int>(grid_bytes.size())));
  EXPECT_FALSE(decodeMessage(grid_decoded, grid_bytes.data(), 3));
  EXPECT_FALSE(decodeMessage(grid_decoded, nullptr, 10));
}

TEST(MessageDecoding, ClaimedArrayLengthsBeyondTheBytesAreRejectedBeforeAllocating) {
  const DepthImage frame = DepthRenderer{SensorModel{}}.render(fixtureScene(), fixturePose(0), 1, 0, 0);
  auto bytes = encode(depthToMessage(frame, depth_image_t::COMPRESSION_ZSTD));
  depth_image_t depth;
  ASSERT_TRUE(decodeMessage(depth, bytes.data(), static_cast<int>(bytes.size())));
  // data_size is the int32 just before the data: claim 2 GB.
  const std::size_t at = bytes.size() - depth.data.size() - 4;
  bytes[at] = 0x7f;
  EXPECT_FALSE(plausibleLengths<depth_image_t>(bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_FALSE(decodeMessage(depth, bytes.data(), static_cast<int>(bytes.size())));

  obstacle_grid_t grid{};
  grid.num_x = grid.num_y = 2;
  grid.num_cells = 4;
  grid.cells = {1, 2, 3, 4};
  auto grid_bytes = encode(grid);
  obstacle_grid_t decoded;
  ASSERT_TRUE(decodeMessage(decoded, grid_bytes.data(), static_cast<int>(grid_bytes.size())));
  EXPECT_EQ(decoded.cells, grid.cells);
  grid_bytes[grid_bytes.size() - 16 - 4 - 4] = 0x40;  // num_cells' top byte: a billion cells
  EXPECT_FALSE(decodeMessage(decoded, grid_bytes.data(), static_cast<int>(grid_bytes.size())));

  local_map_t map{};
  map.num_x = map.num_y = 2;
  map.num_cells = 4;
  map.cells = {0, 1, 2, 3};
  auto map_bytes = encode(map);
  local_map_t map_decoded;
  ASSERT_TRUE(decodeMessage(map_decoded, map_bytes.data(), static_cast<int>(map_bytes.size())));
  EXPECT_EQ(map_decoded.cells, map.cells);
  map_bytes[map_bytes.size() - 4 - 4] = 0x40;  // num_cells' top byte: a billion cells
  EXPECT_FALSE(plausibleLengths<local_map_t>(map_bytes.data(), static_cast<int>(map_bytes.size())));
  EXPECT_FALSE(decodeMessage(map_decoded, map_bytes.data(), static_cast<int>(map_bytes.size())));
}

// BASE_STATE's sonar readings: each of a fixed size, so the message is exactly its fixed part and
// sonar_count of them; a count the bytes do not hold is refused before decode allocates it. What the
// readings say is checked after: a range that is not a distance, a beam that is no beam.
TEST(MessageDecoding, BaseStateHoldsExactlyItsSonarReadingsAndTheyAreChecked) {
  base_state_t state{};
  state.sonar = sonarMessages({{7, p3atSonarRing()[7], 0.41}, {9, p3atSonarRing()[9], 5.0}});
  state.sonar_count = 2;
  state.sonar_half_angle_rad = 0.2f;
  state.sonar_min_range_m = 0.15f;
  state.sonar_max_range_m = 5.0f;
  auto bytes = encode(state);
  base_state_t decoded;
  ASSERT_TRUE(decodeMessage(decoded, bytes.data(), static_cast<int>(bytes.size())));
  SonarBeam beam;
  std::vector<SonarReading> readings;
  EXPECT_EQ(sonarFromMessage(decoded, beam, readings), "");
  ASSERT_EQ(readings.size(), 2u);
  EXPECT_EQ(readings[0].index, 7);
  EXPECT_NEAR(readings[0].range_m, 0.41, 1e-6);
  EXPECT_NEAR(readings[1].at.bearing_rad, p3atSonarRing()[9].bearing_rad, 1e-6);
  EXPECT_NEAR(beam.half_angle_rad, 0.2, 1e-6);
  EXPECT_FALSE(decodeMessage(decoded, bytes.data(), static_cast<int>(bytes.size()) - 1));
  auto more = bytes;
  more[more.size() - 2 * 17 - 1] = 3;  // sonar_count's low byte: three readings in the bytes of two
  EXPECT_FALSE(plausibleLengths<base_state_t>(more.data(), static_cast<int>(more.size())));
  more[more.size() - 2 * 17 - 4] = 0x80;  // negative
  EXPECT_FALSE(plausibleLengths<base_state_t>(more.data(), static_cast<int>(more.size())));

  base_state_t bad = decoded;
  bad.sonar[1].range_m = std::nanf("");
  EXPECT_NE(sonarFromMessage(bad, beam, readings).find("sonar 9 range"), std::string::npos);
  bad = decoded;
  bad.sonar_half_angle_rad = 0.0f;
  EXPECT_NE(sonarFromMessage(bad, beam, readings).find("sonar_half_angle_rad"), std::string::npos);
  bad = decoded;
  bad.sonar[0].x_m = 40.0f;
  EXPECT_NE(sonarFromMessage(bad, beam, readings).find("sonar 7 sits"), std::string::npos);
  EXPECT_TRUE(readings.empty());
}

// A type with no strings or arrays is exactly its encoded size: a byte more or less is not one
// (LCM's own decode would take the longer one and leave the byte unread). BASE_STATE with no sonar
// readings too.
TEST(MessageDecoding, FixedSizeTypesAreExactlyTheirSize) {
  base_state_t state{};
  state.x_m = 1.5;
  auto bytes = encode(state);
  base_state_t decoded;
  ASSERT_TRUE(decodeMessage(decoded, bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_EQ(decoded.x_m, 1.5);
  EXPECT_FALSE(decodeMessage(decoded, bytes.data(), static_cast<int>(bytes.size()) - 1));
  bytes.push_back(0);
  EXPECT_FALSE(decodeMessage(decoded, bytes.data(), static_cast<int>(bytes.size())));

  const auto validity = encode(depth_validity_t{});
  depth_validity_t v;
  EXPECT_TRUE(decodeMessage(v, validity.data(), static_cast<int>(validity.size())));
  EXPECT_FALSE(plausibleLengths<depth_validity_t>(validity.data(), static_cast<int>(validity.size()) + 1));
  const auto truth = encode(sim_truth_t{});
  EXPECT_TRUE(plausibleLengths<sim_truth_t>(truth.data(), static_cast<int>(truth.size())));
  EXPECT_FALSE(plausibleLengths<sim_truth_t>(truth.data(), static_cast<int>(truth.size()) - 8));
}

TEST(DetectorNode, CountsAndNeverThrowsOnBadInput) {
  DetectorNode node(loadDetectorConfig(ConfigReader::fromString("{}")), std::nullopt);
  std::string problem;
  const DepthImage frame = DepthRenderer{SensorModel{}}.render(fixtureScene(), fixturePose(0), 1, 5, 0);
  const auto depth_bytes = encode(depthToMessage(frame));
  // No plane yet: dropped.
  EXPECT_FALSE(node.onDepth(depth_bytes.data(), static_cast<int>(depth_bytes.size()), 0, &problem));
  EXPECT_NE(problem.find("no ground plane"), std::string::npos);
  EXPECT_EQ(node.state(), "waiting_for_plane");
  // Garbage on both channels: rejected.
  std::vector<std::uint8_t> garbage(300, 0xab);
  EXPECT_FALSE(node.onDepth(garbage.data(), static_cast<int>(garbage.size()), 0, &problem));
  EXPECT_FALSE(node.onGroundPlane(garbage.data(), static_cast<int>(garbage.size()), &problem));
  EXPECT_FALSE(node.onDepth(nullptr, 0, 0, &problem));
  Calibration c;
  c.plane = floorInCameraFrame(fixturePose(0));
  const auto plane_bytes = encode(planeToMessage(c));
  ASSERT_TRUE(node.onGroundPlane(plane_bytes.data(), static_cast<int>(plane_bytes.size()), &problem));
  // The next frame (its own noise, a later utime) is detected.
  const DepthImage next = DepthRenderer{SensorModel{}}.render(fixtureScene(), fixturePose(0), 2, 6, 1);
  const auto next_bytes = encode(depthToMessage(next));
  const auto out = node.onDepth(next_bytes.data(), static_cast<int>(next_bytes.size()), 0, &problem);
  ASSERT_TRUE(out) << problem;
  EXPECT_EQ(node.state(), "running");
  EXPECT_EQ(out->grid.utime, 6);
  EXPECT_EQ(out->validity.utime, 6);
  // A frame of another size than the first one is rejected.
  DepthImage small = frame;
  small.utime = 7;
  small.width = 320;
  small.height = 240;
  small.pixels.resize(320 * 240);
  const auto small_bytes = encode(depthToMessage(small));
  EXPECT_FALSE(node.onDepth(small_bytes.data(), static_cast<int>(small_bytes.size()), 0, &problem));
  EXPECT_NE(problem.find("calibration is for 640x480"), std::string::npos) << problem;
  const auto& k = node.counters();
  EXPECT_EQ(k.received, 7);
  EXPECT_EQ(k.dropped, 1);
  EXPECT_EQ(k.rejected, 4);
  EXPECT_EQ(k.published, 2);
}

}  // namespace
}  // namespace poleguard
