#pragma once
// The sensor driver's core: a raw Kinect frame to the DepthImage it publishes, and counting frames
// lost between deliveries. No libfreenect, no clock.
#include <cstdint>
#include <optional>
#include <string>

#include "poleguard/common/config_reader.hpp"
#include "poleguard/common/depth_image.hpp"

namespace poleguard {

// sensor_driver.yaml
struct SensorDriverConfig {
  int device_index = 0;
  std::string device_serial;  // set: open the Kinect with this camera serial number instead of by index
  DepthFormat publish_format = DepthFormat::kRaw11Bit;  // raw_11bit or millimetres (converted here)
  bool compress = false;                                 // zstd, for links that cannot carry 18 MB/s
  CameraIntrinsics intrinsics = CameraIntrinsics::kinectV1();
  DepthEncoding raw_encoding = DepthEncoding::kinectRaw();
  std::optional<double> tilt_deg;   // set once at start when given
  std::string led = "green";        // keep (leave it alone), off, green, red, yellow, blink_green, blink_red_yellow
  bool read_accelerometer = true;
  double retry_s = 1.0;             // after the device is gone or missing
  double frame_timeout_s = 2.0;     // no frame for this long: the device is taken as gone
  double frame_period_s = 1.0 / 30.0;
  std::string lcm_url;
};
SensorDriverConfig loadSensorDriverConfig(ConfigReader reader);  // throws ConfigError naming the key

// Builds the frame to publish from 640x480 raw 11-bit samples: raw as it came, or millimetres by
// the configured conversion (0 where there is no reading, as the DEPTH format says).
DepthImage frameFromRaw(const std::uint16_t* raw, int width, int height, std::int64_t utime, std::int64_t seq,
                        const SensorDriverConfig& config);

// Frames lost between deliveries, from the host arrival times: a gap of k frame periods (rounded)
// means k - 1 frames never arrived.
class DropCounter {
 public:
  explicit DropCounter(double frame_period_s) : period_us_(frame_period_s * 1e6) {}
  // Returns how many frames were lost just before this one.
  std::int64_t onFrame(std::int64_t host_us);
  std::int64_t dropped() const { return dropped_; }
  void restart() { last_us_ = -1; }

 private:
  double period_us_;
  std::int64_t last_us_ = -1;
  std::int64_t dropped_ = 0;
};

}  // namespace poleguard
