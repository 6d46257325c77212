#include "poleguard/sensor_driver/kinect_process.hpp"

#include <libfreenect.h>
#include <spdlog/spdlog.h>
#include <sys/time.h>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/process_shell.hpp"

namespace poleguard {
namespace {

constexpr int kWidth = 640, kHeight = 480;

freenect_led_options ledOption(const std::string& name) {
  if (name == "off") return LED_OFF;
  if (name == "red") return LED_RED;
  if (name == "yellow") return LED_YELLOW;
  if (name == "blink_green") return LED_BLINK_GREEN;
  if (name == "blink_red_yellow") return LED_BLINK_RED_YELLOW;
  return LED_GREEN;
}

}  // namespace

KinectProcess::KinectProcess(SensorDriverConfig config)
    : config_(std::move(config)),
      device_name_(config_.device_serial.empty() ? "at index " + std::to_string(config_.device_index)
                                                 : "with serial " + config_.device_serial),
      drops_(config_.frame_period_s) {}

KinectProcess::~KinectProcess() { close(); }

void KinectProcess::tick(std::int64_t now_us) {
  const auto retry_us = static_cast<std::int64_t>(config_.retry_s * 1e6);
  if (!isOpen()) {
    if (now_us < next_attempt_us_) return;
    if (open()) {
      spdlog::info("Kinect {} streaming", device_name_);
      warned_ = false;
      state_ = "streaming";
    } else {
      if (!warned_) spdlog::warn("no Kinect {}; retrying every {} s", device_name_, config_.retry_s);
      warned_ = true;
      next_attempt_us_ = now_us + retry_us;
      state_ = "no_device";
    }
    return;
  }
  timeval timeout{0, 50'000};
  if (freenect_process_events_timeout(context_, &timeout) < 0) {
    if (stopRequested()) return;  // the signal interrupted the wait
    spdlog::warn("Kinect {} stream ended or failed; retrying in {} s", device_name_, config_.retry_s);
    close();
    next_attempt_us_ = now_us + retry_us;
    state_ = "no_device";
  } else if (last_frame_us_ > 0 && bus_->now() - last_frame_us_ > static_cast<std::int64_t>(config_.frame_timeout_s * 1e6)) {
    state_ = "stalled";
  } else if (last_frame_us_ > 0) {
    state_ = "streaming";
  }
}

void KinectProcess::finish(std::int64_t) {
  close();
  spdlog::info("stopped: published {} frames, {} dropped", counters_.published, counters_.dropped);
}

bool KinectProcess::open() {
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
  freenect_set_depth_callback(device_, &KinectProcess::onDepth);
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

void KinectProcess::close() {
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

void KinectProcess::onDepth(freenect_device* device, void* depth, std::uint32_t) {
  auto* self = static_cast<KinectProcess*>(freenect_get_user(device));
  self->publish(static_cast<const std::uint16_t*>(depth));
}

void KinectProcess::publish(const std::uint16_t* raw) {
  const std::int64_t now = bus_->now();
  ++counters_.received;
  counters_.dropped += drops_.onFrame(now);
  last_frame_us_ = now;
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
  bus_->publish(channels::kDepth, msg);
  ++counters_.published;
}

}  // namespace poleguard
