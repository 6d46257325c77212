#include "poleguard/sensor_driver/sensor_driver_core.hpp"

#include <cmath>

namespace poleguard {

SensorDriverConfig loadSensorDriverConfig(ConfigReader r) {
  SensorDriverConfig c;
  c.device_index = r.getIntInRange("device_index", c.device_index, 0, 15);
  c.device_serial = r.get<std::string>("device_serial", "");
  c.publish_format = r.getChoice("format", DepthFormat::kRaw11Bit, depthFormatNames());
  c.compress = r.getChoice<bool>("compression", false, {{"none", false}, {"zstd", true}});
  {
    ConfigReader k = r.child("intrinsics");
    c.intrinsics.fx = k.getInRange("fx", c.intrinsics.fx, 100.0, 2000.0);
    c.intrinsics.fy = k.getInRange("fy", c.intrinsics.fy, 100.0, 2000.0);
    c.intrinsics.cx = k.getInRange("cx", c.intrinsics.cx, 0.0, 640.0);
    c.intrinsics.cy = k.getInRange("cy", c.intrinsics.cy, 0.0, 480.0);
    k.finish();
  }
  c.raw_encoding.raw_inverse_depth_slope = static_cast<float>(
      r.getInRange("raw_inverse_depth_slope", c.raw_encoding.raw_inverse_depth_slope, -1.0, -1e-6));
  c.raw_encoding.raw_inverse_depth_offset = static_cast<float>(
      r.getInRange("raw_inverse_depth_offset", c.raw_encoding.raw_inverse_depth_offset, 0.1, 100.0));
  if (r.has("tilt_deg")) c.tilt_deg = r.getInRange("tilt_deg", 0.0, -27.0, 27.0);
  c.led = r.get<std::string>("led", c.led);
  if (c.led != "keep" && c.led != "off" && c.led != "green" && c.led != "red" && c.led != "yellow" &&
      c.led != "blink_green" && c.led != "blink_red_yellow")
    r.fail("led", "must be keep, off, green, red, yellow, blink_green or blink_red_yellow, got '" + c.led + "'");
  c.read_accelerometer = r.get<bool>("read_accelerometer", c.read_accelerometer);
  c.retry_s = r.getInRange("retry_s", c.retry_s, 0.05, 60.0);
  c.frame_timeout_s = r.getInRange("frame_timeout_s", c.frame_timeout_s, 0.1, 60.0);
  c.lcm_url = r.get<std::string>("lcm_url", "");
  r.finish();
  return c;
}

DepthImage frameFromRaw(const std::uint16_t* raw, int width, int height, std::int64_t utime, std::int64_t seq,
                        const SensorDriverConfig& config) {
  DepthImage f;
  f.utime = utime;
  f.seq = seq;
  f.width = width;
  f.height = height;
  f.intrinsics = config.intrinsics;
  f.pixels.assign(raw, raw + static_cast<std::size_t>(width) * height);
  if (config.publish_format == DepthFormat::kRaw11Bit) {
    f.encoding = config.raw_encoding;
    return f;
  }
  f.encoding = DepthEncoding::millimetres();
  for (std::uint16_t& s : f.pixels) {
    const double z = config.raw_encoding.toMetres(s);
    s = z > 0.0 && z < 65.0 ? static_cast<std::uint16_t>(std::lround(z * 1000.0)) : 0;
  }
  return f;
}

std::int64_t DropCounter::onFrame(std::int64_t host_us) {
  std::int64_t lost = 0;
  if (last_us_ >= 0) {
    const double periods = (host_us - last_us_) / period_us_;
    lost = std::max<std::int64_t>(0, std::llround(periods) - 1);
  }
  last_us_ = host_us;
  dropped_ += lost;
  return lost;
}

}  // namespace poleguard
