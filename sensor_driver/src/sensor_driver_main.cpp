// poleguard_sensor_driver: the Kinect through libfreenect's asynchronous API to DEPTH, in one thread:
// the depth callback copies the frame (the buffer is libfreenect's only during the call) and
// publishes it. A device that fails, goes away, or a fakenect dump that ends (process_events
// returns -1) is closed and retried every retry_s.
#include <CLI/CLI.hpp>
#include <libfreenect.h>
#include <spdlog/spdlog.h>
#include <sys/time.h>

#include <exception>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/sensor_driver/sensor_driver_core.hpp"

namespace {
using namespace poleguard;

constexpr int kWidth = 640, kHeight = 480;

freenect_led_options ledOption(const std::string& name) {
  if (name == "off") return LED_OFF;
  if (name == "red") return LED_RED;
  if (name == "yellow") return LED_YELLOW;
  if (name == "blink_green") return LED_BLINK_GREEN;
  if (name == "blink_red_yellow") return LED_BLINK_RED_YELLOW;
  return LED_GREEN;
}

class KinectDriver {
 public:
  KinectDriver(lcm::LCM& lcm, SensorDriverConfig config) : lcm_(lcm), config_(std::move(config)), drops_(config_.frame_period_s) {}
  ~KinectDriver() { close(); }

  // Opens the device and starts depth; false (and everything released) when there is none.
  bool open() {
    if (freenect_init(&context_, nullptr) < 0) {
      context_ = nullptr;
      return false;
    }
    freenect_set_log_level(context_, FREENECT_LOG_FATAL);
    freenect_select_subdevices(context_, static_cast<freenect_device_flags>(FREENECT_DEVICE_CAMERA | FREENECT_DEVICE_MOTOR));
    const int opened = config_.device_serial.empty()
                           ? freenect_open_device(context_, &device_, config_.device_index)
                           : freenect_open_device_by_camera_serial(context_, &device_, config_.device_serial.c_str());
    if (opened < 0) {
      device_ = nullptr;
      close();
      return false;
    }
    freenect_set_user(device_, this);
    freenect_set_depth_callback(device_, &KinectDriver::onDepth);
    if (freenect_set_depth_mode(device_, freenect_find_depth_mode(FREENECT_RESOLUTION_MEDIUM, FREENECT_DEPTH_11BIT)) < 0 ||
        freenect_start_depth(device_) < 0) {
      close();
      return false;
    }
    if (config_.led != "keep") freenect_set_led(device_, ledOption(config_.led));
    if (config_.tilt_deg) freenect_set_tilt_degs(device_, *config_.tilt_deg);
    drops_.restart();
    return true;
  }

  void close() {
    if (device_) {
      freenect_stop_depth(device_);
      freenect_close_device(device_);
      device_ = nullptr;
    }
    if (context_) {
      freenect_shutdown(context_);
      context_ = nullptr;
    }
  }

  bool isOpen() const { return device_ != nullptr; }
  // Waits up to 50 ms for the device; false when its stream has ended or failed.
  bool processEvents() {
    timeval timeout{0, 50'000};
    return freenect_process_events_timeout(context_, &timeout) >= 0;
  }

  ProcessCounters counters;
  std::int64_t last_frame_us = 0;

 private:
  static void onDepth(freenect_device* device, void* depth, std::uint32_t) {
    auto* self = static_cast<KinectDriver*>(freenect_get_user(device));
    self->publish(static_cast<const std::uint16_t*>(depth));
  }

  void publish(const std::uint16_t* raw) {
    const std::int64_t now = wallClockMicros();
    ++counters.received;
    counters.dropped += drops_.onFrame(now);
    last_frame_us = now;
    const DepthImage image = frameFromRaw(raw, kWidth, kHeight, now, seq_++, config_);
    depth_image_t msg =
        depthToMessage(image, config_.compress ? depth_image_t::COMPRESSION_ZSTD : depth_image_t::COMPRESSION_NONE);
    if (config_.read_accelerometer && freenect_update_tilt_state(device_) >= 0) {
      if (freenect_raw_tilt_state* tilt = freenect_get_tilt_state(device_)) {
        double x = 0, y = 0, z = 0;
        freenect_get_mks_accel(tilt, &x, &y, &z);
        msg.accel_mps2[0] = static_cast<float>(x);
        msg.accel_mps2[1] = static_cast<float>(y);
        msg.accel_mps2[2] = static_cast<float>(z);
      }
    }
    msg.tilt_deg = static_cast<float>(config_.tilt_deg.value_or(0.0));
    lcm_.publish(channels::kDepth, &msg);
    ++counters.published;
  }

  lcm::LCM& lcm_;
  SensorDriverConfig config_;
  DropCounter drops_;
  freenect_context* context_ = nullptr;
  freenect_device* device_ = nullptr;
  std::int64_t seq_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poleguard sensor driver: Kinect depth frames to DEPTH"};
  std::string config_path, lcm_url;
  app.add_option("-c,--config", config_path, "sensor_driver YAML config")->check(CLI::ExistingFile);
  app.add_option("--lcm-url", lcm_url, "LCM URL (overrides the config)");
  CLI11_PARSE(app, argc, argv);
  try {
    SensorDriverConfig config = config_path.empty() ? loadSensorDriverConfig(ConfigReader::fromString("{}"))
                                                    : loadSensorDriverConfig(ConfigReader::fromFile(config_path));
    if (!lcm_url.empty()) config.lcm_url = lcm_url;
    keepFreedMemoryForFrames();
    LcmBus bus(config.lcm_url);
    lcm::LCM* lcm = &bus.lcm();
    StatusReporter status(bus, "sensor_driver");
    KinectDriver driver(*lcm, config);
    installStopSignalHandlers();
    const std::string device_name = config.device_serial.empty() ? "at index " + std::to_string(config.device_index)
                                                                  : "with serial " + config.device_serial;
    std::int64_t next_attempt_us = 0;
    bool warned = false;
    std::string state = "no_device";
    while (!stopRequested()) {
      const std::int64_t now = wallClockMicros();
      if (!driver.isOpen()) {
        if (now >= next_attempt_us) {
          if (driver.open()) {
            spdlog::info("Kinect {} streaming", device_name);
            warned = false;
            state = "streaming";
          } else {
            if (!warned) spdlog::warn("no Kinect {}; retrying every {} s", device_name, config.retry_s);
            warned = true;
            next_attempt_us = now + static_cast<std::int64_t>(config.retry_s * 1e6);
            state = "no_device";
          }
        }
        lcm->handleTimeout(50);
      } else if (!driver.processEvents()) {
        if (!stopRequested()) {
          spdlog::warn("Kinect {} stream ended or failed; retrying in {} s", device_name, config.retry_s);
          driver.close();
          next_attempt_us = now + static_cast<std::int64_t>(config.retry_s * 1e6);
          state = "no_device";
        }
      } else if (driver.last_frame_us > 0 &&
                 now - driver.last_frame_us > static_cast<std::int64_t>(config.frame_timeout_s * 1e6)) {
        state = "stalled";
      } else if (driver.last_frame_us > 0) {
        state = "streaming";
      }
      status.update(wallClockMicros(), state, driver.counters);
    }
    driver.close();
    status.update(wallClockMicros(), "stopped", driver.counters, true);
    spdlog::info("stopped: published {} frames, {} dropped", driver.counters.published, driver.counters.dropped);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
