#pragma once
// Reading lcm-logger files in the tools and the tests' checks: one loop, one error for a file that
// cannot be read, and messages decoded the one way (decodeMessage). Shell side: it includes LCM.
#include <lcm/lcm-cpp.hpp>

#include <cstdint>
#include <functional>
#include <string>

#include "poleguard/common/message_checks.hpp"

namespace poleguard {

// Calls each(event) for every event of the log at `path`, in file order. Throws std::runtime_error
// naming the file when it cannot be opened.
void forEachLogEvent(const std::string& path, const std::function<void(const lcm::LogEvent&)>& each);

// Calls each(message, event timestamp) for every message on `channel` that decodes; returns how many
// on it did not.
template <class Message, class Each>
std::int64_t forEachLogMessage(const std::string& path, const std::string& channel, Each&& each) {
  std::int64_t undecodable = 0;
  forEachLogEvent(path, [&](const lcm::LogEvent& e) {
    if (e.channel != channel) return;
    Message msg{};
    if (decodeMessage(msg, e.data, e.datalen)) each(msg, e.timestamp);
    else ++undecodable;
  });
  return undecodable;
}

}  // namespace poleguard
