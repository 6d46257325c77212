#pragma once
// The two buses (bus.hpp): LCM live, an lcm-logger file in replay. Shell side: includes LCM.
#include <lcm/lcm-cpp.hpp>
#include <poll.h>

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "poleguard/common/bus.hpp"

namespace poleguard {

// Opens LCM at `url` (empty: LCM_DEFAULT_URL, else LCM's default). Throws std::runtime_error if LCM
// cannot start, naming the URL.
std::unique_ptr<lcm::LCM> openLcm(const std::string& url);

// LCM at `url` (empty: LCM_DEFAULT_URL, else LCM's default). A channel in `routes` goes over an LCM
// of its own at the URL given there (the detector's DEPTH on depth_lcm_url: its 614 KB frames reach
// only the processes that want them). Throws std::runtime_error naming a URL where LCM cannot start.
// A delivery hands over one message of each LCM that has one, so that a node ticks after every
// message, whatever arrived together: runs in lockstep come out the same every time. With
// `drain_queues`, it hands over every message queued (at most 10000 of each LCM), for a node that
// wants only the newest of what arrived together (the base driver's commands).
class LcmBus : public Bus {
 public:
  explicit LcmBus(const std::string& url, const std::map<std::string, std::string>& routes = {},
                  bool drain_queues = false);
  ~LcmBus() override;
  void publishBytes(const std::string& channel, const void* data, int size) override;
  void subscribe(const std::string& channel, Handler handler, int queue_capacity = 0) override;
  // A signal that interrupts the wait is a timeout, not a failure.
  Delivery deliver(int timeout_ms) override;
  void watch(int fd, std::function<void()> on_ready) override;
  void unwatch(int fd) override;
  std::int64_t now() const override;
  // The main LCM, for shells that still talk to it directly.
  lcm::LCM& lcm() { return *main_; }

 private:
  struct Subscription;
  lcm::LCM& lcmFor(const std::string& channel);
  bool drain_queues_;
  std::unique_ptr<lcm::LCM> main_;
  std::map<std::string, std::unique_ptr<lcm::LCM>> routed_;  // by channel
  std::vector<lcm::LCM*> lcms_;  // the main one, then the routed ones: the first poll descriptors
  std::vector<pollfd> poll_fds_;
  std::vector<std::unique_ptr<Subscription>> subscriptions_;
  std::map<int, std::function<void()>> watched_;
};

// An lcm-logger file as the bus, on a clock of its own that starts at the first event's time: an
// event is due `delay_us` after its timestamp (what a message takes to arrive). deliver(timeout) hands
// the subscribers the next event if it is due within the timeout, setting the clock to when it is
// due; else the clock moves on by the timeout and it says timed_out, as a live wait would. Events
// nobody subscribed to are passed over, as LCM never wakes a process for them. What is published goes,
// stamped with the clock, to the log at `output_path` (none: dropped), if its channel is one of
// `output_channels` (none: every channel). Throws std::runtime_error naming a file that cannot be
// opened or written.
class LogBus : public Bus {
 public:
  struct Options {
    std::string output_path;
    std::vector<std::string> output_channels;
    std::int64_t delay_us = 0;
  };
  LogBus(const std::string& input_path, const Options& options);
  ~LogBus() override;
  void publishBytes(const std::string& channel, const void* data, int size) override;
  // A log has no queue: `queue_capacity` is not used.
  void subscribe(const std::string& channel, Handler handler, int queue_capacity = 0) override;
  Delivery deliver(int timeout_ms) override;
  void watch(int fd, std::function<void()> on_ready) override;
  void unwatch(int) override {}
  std::int64_t now() const override { return now_us_; }
  std::int64_t recorded() const { return recorded_; }

 private:
  lcm::LogFile input_;
  std::string output_path_;
  std::unique_ptr<lcm::LogFile> output_;
  std::vector<std::string> output_channels_;
  std::int64_t delay_us_;
  const lcm::LogEvent* pending_ = nullptr;  // read, not yet due; valid until the next read
  bool started_ = false;
  std::int64_t now_us_ = 0;
  std::int64_t recorded_ = 0;  // events written to the output log
  std::multimap<std::string, Handler> handlers_;
};

}  // namespace poleguard
