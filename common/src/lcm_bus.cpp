#include "poleguard/common/lcm_bus.hpp"

#include <poll.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <utility>

namespace poleguard {

std::unique_ptr<lcm::LCM> openLcm(const std::string& url) {
  auto lcm = std::make_unique<lcm::LCM>(url);
  if (!lcm->good()) {
    const char* env = std::getenv("LCM_DEFAULT_URL");
    const std::string shown = !url.empty() ? url : (env ? std::string(env) + " (LCM_DEFAULT_URL)" : "LCM's default URL");
    throw std::runtime_error("cannot start LCM on " + shown +
                             "; is there a network interface with multicast (see README, 'private bus')?");
  }
  return lcm;
}

struct LcmBus::Subscription {
  Handler handler;
  void onMessage(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    handler(rbuf->data, static_cast<int>(rbuf->data_size));
  }
};

LcmBus::LcmBus(const std::string& url, const std::map<std::string, std::string>& routes, bool drain_queues)
    : drain_queues_(drain_queues), main_(openLcm(url)) {
  for (const auto& [channel, route_url] : routes)
    if (!route_url.empty()) routed_[channel] = openLcm(route_url);
  lcms_.push_back(main_.get());
  for (auto& [channel, lcm] : routed_) lcms_.push_back(lcm.get());
}

LcmBus::~LcmBus() = default;

lcm::LCM& LcmBus::lcmFor(const std::string& channel) {
  const auto it = routed_.find(channel);
  return it != routed_.end() ? *it->second : *main_;
}

void LcmBus::publishBytes(const std::string& channel, const void* data, int size) {
  if (lcmFor(channel).publish(channel, data, static_cast<unsigned int>(size)) != 0)
    throw std::runtime_error("LCM could not publish on " + channel);
}

void LcmBus::subscribe(const std::string& channel, Handler handler, int queue_capacity) {
  subscriptions_.push_back(std::make_unique<Subscription>(Subscription{std::move(handler)}));
  lcm::Subscription* subscription =
      lcmFor(channel).subscribe(channel, &Subscription::onMessage, subscriptions_.back().get());
  if (queue_capacity > 0) subscription->setQueueCapacity(queue_capacity);
}

void LcmBus::watch(int fd, std::function<void()> on_ready) { watched_[fd] = std::move(on_ready); }

void LcmBus::unwatch(int fd) { watched_.erase(fd); }

Bus::Delivery LcmBus::deliver(int timeout_ms) {
  // Reused from delivery to delivery: no allocation once it has held them all.
  std::vector<pollfd>& fds = poll_fds_;
  fds.clear();
  for (lcm::LCM* lcm : lcms_) fds.push_back({lcm->getFileno(), POLLIN, 0});
  for (const auto& [fd, on_ready] : watched_) fds.push_back({fd, POLLIN, 0});
  const int ready = ::poll(fds.data(), fds.size(), timeout_ms);
  if (ready < 0 && errno != EINTR) throw std::runtime_error(std::string("LCM receive failed: ") + std::strerror(errno));
  if (ready <= 0) return Delivery::timed_out;
  for (std::size_t i = 0; i < lcms_.size(); ++i) {
    if (!(fds[i].revents & POLLIN)) continue;
    for (int handled = 0; handled < (drain_queues_ ? 10'000 : 1); ++handled) {
      const int status = lcms_[i]->handleTimeout(0);
      if (status < 0) throw std::runtime_error("LCM receive failed");
      if (status == 0) break;
    }
  }
  for (std::size_t i = lcms_.size(); i < fds.size(); ++i) {
    if (!(fds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
    // A callback may unwatch (a link dropped): only what is still watched is called.
    const auto it = watched_.find(fds[i].fd);
    if (it == watched_.end()) continue;
    const std::function<void()> on_ready = it->second;
    on_ready();
  }
  return Delivery::delivered;
}

std::int64_t LcmBus::now() const {
  using namespace std::chrono;
  return duration_cast<microseconds>(system_clock::now().time_since_epoch()).count();
}

LogBus::LogBus(const std::string& input_path, const Options& options)
    : input_(input_path, "r"),
      output_path_(options.output_path),
      output_channels_(options.output_channels),
      delay_us_(options.delay_us) {
  if (!input_.good()) throw std::runtime_error(input_path + ": cannot open the LCM log");
  if (!options.output_path.empty()) {
    output_ = std::make_unique<lcm::LogFile>(options.output_path, "w");
    if (!output_->good()) throw std::runtime_error(options.output_path + ": cannot write an LCM log there");
  }
}

LogBus::~LogBus() = default;

void LogBus::publishBytes(const std::string& channel, const void* data, int size) {
  if (!output_) return;
  if (!output_channels_.empty() &&
      std::find(output_channels_.begin(), output_channels_.end(), channel) == output_channels_.end())
    return;
  lcm::LogEvent event{};
  event.timestamp = now_us_;
  event.channel = channel;
  event.datalen = size;
  event.data = const_cast<void*>(data);
  if (output_->writeEvent(&event) != 0) throw std::runtime_error(output_path_ + ": could not write an event to the log");
  ++recorded_;
}

void LogBus::subscribe(const std::string& channel, Handler handler, int) { handlers_.emplace(channel, std::move(handler)); }

void LogBus::watch(int, std::function<void()>) {
  throw std::logic_error("a log bus has no devices to wait on: this node runs live only");
}

Bus::Delivery LogBus::deliver(int timeout_ms) {
  const std::int64_t timeout_us = std::int64_t{timeout_ms} * 1000;
  for (;;) {
    if (!pending_) {
      pending_ = input_.readNextEvent();
      if (!pending_) return Delivery::ended;
      if (!started_) now_us_ = pending_->timestamp + delay_us_;
      started_ = true;
    }
    const std::int64_t due_us = pending_->timestamp + delay_us_;
    if (due_us > now_us_ + timeout_us) {
      now_us_ += timeout_us;
      return Delivery::timed_out;
    }
    now_us_ = std::max(now_us_, due_us);
    const lcm::LogEvent* event = std::exchange(pending_, nullptr);
    const auto [first, last] = handlers_.equal_range(event->channel);
    if (first == last) continue;
    for (auto it = first; it != last; ++it) it->second(event->data, event->datalen);
    return Delivery::delivered;
  }
}

}  // namespace poleguard
