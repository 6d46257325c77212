#pragma once
// The bus a process node talks on: raw message bytes by channel, and a clock. Live it is LCM (LcmBus,
// the wall clock); in a replay it is an lcm-logger file (LogBus, the log's time). A node written
// against this runs unchanged on either. No LCM here: the implementations are in lcm_bus.hpp.
#include <cstdint>
#include <functional>
#include <string>

#include "poleguard/common/message_bytes.hpp"

namespace poleguard {

class Bus {
 public:
  // A message's bytes, valid only during the call.
  using Handler = std::function<void(const void* data, int size)>;
  enum class Delivery { delivered, timed_out, ended };

  virtual ~Bus() = default;
  virtual void publishBytes(const std::string& channel, const void* data, int size) = 0;
  // Every message on `channel` (its exact name) goes to `handler`, in arrival order. Live, up to
  // `queue_capacity` messages wait between deliveries (0: the bus's default); the rest are lost.
  virtual void subscribe(const std::string& channel, Handler handler, int queue_capacity = 0) = 0;
  // Hands what has arrived to the subscribers, waiting at most `timeout_ms` for it. Live: the next
  // message (LcmBus says which), and the watched descriptors that are ready; ended never (a failed
  // receive throws std::runtime_error). A log: the next event at once; ended after its last.
  virtual Delivery deliver(int timeout_ms) = 0;
  // A device of the node's own (a serial port, a socket): deliver() also wakes when `fd` is readable
  // or closed, and calls `on_ready`. Only a live bus has devices: a log bus throws std::logic_error.
  virtual void watch(int fd, std::function<void()> on_ready) = 0;
  virtual void unwatch(int fd) = 0;
  // The bus's clock in microseconds: the wall clock live; on a log, the delivered event's time.
  virtual std::int64_t now() const = 0;

  template <class Message>
  void publish(const std::string& channel, const Message& msg) {
    const std::vector<std::uint8_t> bytes = encodeMessage(msg);
    publishBytes(channel, bytes.data(), static_cast<int>(bytes.size()));
  }
};

}  // namespace poleguard
