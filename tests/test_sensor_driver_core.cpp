#include <gtest/gtest.h>

#include "poleguard/sensor_driver/sensor_driver_core.hpp"

namespace poleguard {
namespace {

TEST(SensorDriverCore, RawFramesPassThroughAndMillimetresFollowTheKinectFormula) {
  // 1 / (759 * -0.0030711016 + 3.3309495161) = 1.00002 m; 2047 has no reading; 1084 is past the range.
  const std::vector<std::uint16_t> raw = {759, 2047, 500, 0};
  SensorDriverConfig config = loadSensorDriverConfig(ConfigReader::fromString("{}"));
  const DepthImage as_raw = frameFromRaw(raw.data(), 2, 2, 77, 3, config);
  EXPECT_EQ(as_raw.pixels, raw);
  EXPECT_EQ(as_raw.encoding.format, DepthFormat::kRaw11Bit);
  EXPECT_EQ(as_raw.utime, 77);
  EXPECT_EQ(as_raw.seq, 3);
  EXPECT_DOUBLE_EQ(as_raw.intrinsics.fx, 594.2);
  config = loadSensorDriverConfig(ConfigReader::fromString("format: millimetres\n"));
  const DepthImage mm = frameFromRaw(raw.data(), 2, 2, 77, 3, config);
  EXPECT_EQ(mm.encoding.format, DepthFormat::kMillimetres);
  EXPECT_EQ(mm.pixels[0], 1000);
  EXPECT_EQ(mm.pixels[1], 0);
  // 500: 1 / (3.3309495161 - 1.5355508) = 0.55697 m.
  EXPECT_EQ(mm.pixels[2], 557);
  // 0: 1 / 3.33095 = 0.30022 m (the formula's nearest value).
  EXPECT_EQ(mm.pixels[3], 300);
}

TEST(SensorDriverCore, DropCounterCountsMissingFramePeriods) {
  DropCounter drops(1.0 / 30.0);
  EXPECT_EQ(drops.onFrame(1'000'000), 0);
  EXPECT_EQ(drops.onFrame(1'033'333), 0);  // on time
  EXPECT_EQ(drops.onFrame(1'070'000), 0);  // a little late
  EXPECT_EQ(drops.onFrame(1'170'000), 2);  // three periods: two frames lost
  EXPECT_EQ(drops.dropped(), 2);
  drops.restart();                          // the device came back: no gap to count
  EXPECT_EQ(drops.onFrame(9'000'000), 0);
  EXPECT_EQ(drops.dropped(), 2);
}

TEST(SensorDriverCore, ConfigErrorsNameTheKey) {
  auto errorOf = [](const std::string& yaml) -> std::string {
    try {
      loadSensorDriverConfig(ConfigReader::fromString(yaml, "sensor_driver.yaml"));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(errorOf("{}"), "");
  EXPECT_NE(errorOf("format: metres\n").find("'format' must be raw_11bit or millimetres"), std::string::npos);
  EXPECT_NE(errorOf("compression: lz4\n").find("'compression'"), std::string::npos);
  EXPECT_NE(errorOf("tilt_deg: 40\n").find("'tilt_deg' must be in"), std::string::npos);
  EXPECT_NE(errorOf("intrinsics:\n  f: 500\n").find("unknown key 'intrinsics.f'"), std::string::npos);
  EXPECT_NE(errorOf("led: purple\n").find("'led'"), std::string::npos);
  const SensorDriverConfig c = loadSensorDriverConfig(ConfigReader::fromString("tilt_deg: -10\ncompression: zstd\n"));
  ASSERT_TRUE(c.tilt_deg);
  EXPECT_EQ(*c.tilt_deg, -10.0);
  EXPECT_TRUE(c.compress);
}

}  // namespace
}  // namespace poleguard
