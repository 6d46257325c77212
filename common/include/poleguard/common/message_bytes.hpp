#pragma once
// LCM-generated types encode into caller-sized buffers; this gives the bytes of one message. And
// their decode() can throw (lcm-gen 1.3.1's C++ assigns strings and resizes arrays with lengths
// read from the bytes, so a malformed length throws std::length_error or std::bad_alloc):
// decodeMessage() is the one way to decode in a handler.
#include <cstdint>
#include <exception>
#include <vector>

namespace poleguard {

template <typename Message>
std::vector<std::uint8_t> encodeMessage(const Message& msg) {
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(msg.getEncodedSize()));
  msg.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
  return bytes;
}

// lcm-gen's decode also sizes an array by the length it reads before it reads the elements, so a
// few malformed bytes can make it allocate gigabytes; and it takes a string's length of 0 or less
// as a huge one, reading past the buffer. For the types with arrays or strings, the length fields
// are checked against the bytes at hand first (message_checks.hpp). Offsets are found from the
// encoded size of an empty message, so they follow the .lcm files.
inline std::int64_t readInt32BigEndian(const void* data, int offset) {
  const auto* b = static_cast<const std::uint8_t*>(data) + offset;
  return static_cast<std::int32_t>((std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) |
                                   (std::uint32_t(b[2]) << 8) | std::uint32_t(b[3]));
}

// An int32 array length at `length_offset`, with `after_array` bytes of fields after the array.
inline bool arrayLengthFits(const void* data, int size, int length_offset, int after_array) {
  if (size < length_offset + 4) return false;
  const std::int64_t length = readInt32BigEndian(data, length_offset);
  return length >= 0 && length <= static_cast<std::int64_t>(size) - length_offset - 4 - after_array;
}

// A string at `offset` (int32 length counting the NUL, then the bytes); *next is where it ends.
inline bool stringLengthFits(const void* data, int size, int offset, int* next) {
  if (size < offset + 4) return false;
  const std::int64_t length = readInt32BigEndian(data, offset);
  if (length < 1 || length > static_cast<std::int64_t>(size) - offset - 4) return false;
  *next = offset + 4 + static_cast<int>(length);
  return true;
}

template <typename>
inline constexpr bool kNoLengthCheck = false;

// Every message type has its own check in message_checks.hpp; a type without one does not compile
// (a check that said yes to anything would let a new type's strings and arrays through unchecked).
template <typename Message>
bool plausibleLengths(const void*, int) {
  static_assert(kNoLengthCheck<Message>, "no plausibleLengths for this message type: add one to message_checks.hpp");
  return false;
}

// False, never an exception, when `size` bytes at `data` are not a valid Message.
template <typename Message>
bool decodeMessage(Message& msg, const void* data, int size) noexcept {
  if (data == nullptr || size < 0) return false;
  try {
    if (!plausibleLengths<Message>(data, size)) return false;
    return msg.decode(data, 0, size) >= 0;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace poleguard
