#pragma once
// LCM-generated types encode into caller-sized buffers; this gives the bytes of one message.
#include <cstdint>
#include <vector>

namespace poleguard {

template <typename Message>
std::vector<std::uint8_t> encodeMessage(const Message& msg) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

}  // namespace poleguard
