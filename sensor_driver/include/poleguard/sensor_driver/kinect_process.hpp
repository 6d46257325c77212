#pragma once
// poleguard_sensor_driver as a node on a bus (process_node.hpp): the Kinect through libfreenect's
// asynchronous API to DEPTH, in one thread. The depth callback copies the frame (the buffer is
// libfreenect's only during the call) and publishes it. A device that fails, goes away, or a fakenect
// dump that ends (process_events returns -1) is closed and retried every retry_s. Its input is the
// device, not the bus: tick() waits for it.
#include <cstdint>
#include <string>

#include "poleguard/common/process_node.hpp"
#include "poleguard/sensor_driver/sensor_driver_core.hpp"

typedef struct _freenect_context freenect_context;
typedef struct _freenect_device freenect_device;

namespace poleguard {

class KinectProcess : public ProcessNode {
 public:
  explicit KinectProcess(SensorDriverConfig config);
  ~KinectProcess() override;
  KinectProcess(const KinectProcess&) = delete;
  KinectProcess& operator=(const KinectProcess&) = delete;

  void attach(Bus& bus) override { bus_ = &bus; }
  // Opens the device when due, or waits up to 50 ms for its frames and publishes them.
  void tick(std::int64_t now_us) override;
  // Streaming, the device's wait is the tick's: the bus is not waited on.
  int tickPeriodMs() const override { return isOpen() ? 0 : 50; }
  std::string state(std::int64_t) const override { return state_; }
  ProcessCounters counters() const override { return counters_; }
  // Closes the device and logs what it published.
  void finish(std::int64_t now_us) override;

 private:
  bool open();
  void close();
  bool isOpen() const { return device_ != nullptr; }
  static void onDepth(freenect_device* device, void* depth, std::uint32_t timestamp);
  void publish(const std::uint16_t* raw);

  SensorDriverConfig config_;
  std::string device_name_;
  DropCounter drops_;
  Bus* bus_ = nullptr;
  freenect_context* context_ = nullptr;
  freenect_device* device_ = nullptr;
  ProcessCounters counters_;
  std::string state_ = "no_device";
  std::int64_t seq_ = 0;
  std::int64_t last_frame_us_ = 0;
  std::int64_t next_attempt_us_ = 0;
  bool warned_ = false;
};

}  // namespace poleguard
