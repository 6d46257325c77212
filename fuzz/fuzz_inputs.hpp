#pragma once
// What the fuzz harnesses and their seed generator (tools/make_fuzz_seeds.cpp) agree on: the key the
// seeds are signed with, the clock they are checked at, the size of the calibrated test frame, and
// the first byte that says what an input of messages_fuzz is.
#include <cstdint>

#include "poleguard/common/message_auth.hpp"

namespace poleguard::fuzz {

inline constexpr std::int64_t kNowUs = 1'800'000'000'000'000;
inline constexpr int kFrameWidth = 16, kFrameHeight = 12;

enum class MessageKind : std::uint8_t {
  kDepth = 0,
  kGrid = 1,
  kValidity = 2,
  kCommand = 3,
  kPlane = 4,
  kBaseState = 5,
  kSimTruth = 6,
  kProcessStatus = 7,
  kSmallFrame = 8,
  kControllerSequence = 9,
  kCommandSequence = 10,
};

inline auth::Key fuzzKey() {
  auth::Key key;
  for (std::size_t i = 0; i < key.bytes.size(); ++i) key.bytes[i] = static_cast<std::uint8_t>(i * 7 + 3);
  return key;
}

}  // namespace poleguard::fuzz
