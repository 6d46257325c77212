#pragma once
// plausibleLengths() for every message type (see message_bytes.hpp): the lengths of arrays and
// strings checked against the bytes at hand, and fixed-size types checked to be exactly their size.
// Include this, not message_bytes.hpp alone, where messages are decoded.
#include <cstdint>

#include "poleguard/auth_tag_t.hpp"
#include "poleguard/base_state_t.hpp"
#include "poleguard/depth_validity_t.hpp"
#include "poleguard/common/message_bytes.hpp"
#include "poleguard/depth_image_t.hpp"
#include "poleguard/goal_status_t.hpp"
#include "poleguard/goal_t.hpp"
#include "poleguard/ground_plane_t.hpp"
#include "poleguard/local_map_t.hpp"
#include "poleguard/obstacle_grid_t.hpp"
#include "poleguard/velocity_request_t.hpp"
#include "poleguard/process_status_t.hpp"
#include "poleguard/sim_truth_t.hpp"
#include "poleguard/sonar_reading_t.hpp"
#include "poleguard/velocity_command_t.hpp"

namespace poleguard {

// The encoded size of a T whose array (its length field `length`) is empty: its fixed part.
template <class T>
int encodedSizeWithEmptyArray(std::int32_t T::*length) {
  T empty{};
  empty.*length = 0;
  return empty.getEncodedSize();
}

// A type with no strings or arrays: exactly its encoded size.
template <class T>
bool hasFixedSize(int size) {
  static const int fixed = T{}.getEncodedSize();
  return size == fixed;
}
// base_state_t ends with sonar_count then sonar[sonar_count], each reading of a fixed size: exactly
// that many bytes.
template <>
inline bool plausibleLengths<base_state_t>(const void* data, int size) {
  static const int empty_size = encodedSizeWithEmptyArray(&base_state_t::sonar_count);
  static const int reading_size = sonar_reading_t{}._getEncodedSizeNoHash();
  if (size < empty_size) return false;
  const std::int64_t count = readInt32BigEndian(data, empty_size - 4);
  return count >= 0 && count <= 255 && size == empty_size + count * reading_size;
}
template <>
inline bool plausibleLengths<depth_validity_t>(const void*, int size) {
  return hasFixedSize<depth_validity_t>(size);
}
template <>
inline bool plausibleLengths<sim_truth_t>(const void*, int size) {
  return hasFixedSize<sim_truth_t>(size);
}

// depth_image_t ends with data_size then data[data_size].
template <>
inline bool plausibleLengths<depth_image_t>(const void* data, int size) {
  static const int empty_size = encodedSizeWithEmptyArray(&depth_image_t::data_size);
  return arrayLengthFits(data, size, empty_size - 4, 0);
}

// obstacle_grid_t has num_cells, cells[num_cells], then four int32 counts.
template <>
inline bool plausibleLengths<obstacle_grid_t>(const void* data, int size) {
  static const int empty_size = encodedSizeWithEmptyArray(&obstacle_grid_t::num_cells);
  constexpr int kAfterCells = 4 * 4;
  return arrayLengthFits(data, size, empty_size - kAfterCells - 4, kAfterCells);
}

// local_map_t ends with num_cells then cells[num_cells].
template <>
inline bool plausibleLengths<local_map_t>(const void* data, int size) {
  static const int empty_size = encodedSizeWithEmptyArray(&local_map_t::num_cells);
  return arrayLengthFits(data, size, empty_size - 4, 0);
}

// An auth_tag_t at `offset` fills the rest exactly: the string sender, three int64, the 32-byte MAC.
inline bool authTagFits(const void* data, int size, int offset) {
  static const int fixed_after_sender = [] {
    auth_tag_t empty{};
    return empty._getEncodedSizeNoHash() - 5;  // "" encodes as length 1 and a NUL
  }();
  int after_sender = 0;
  return stringLengthFits(data, size, offset, &after_sender) && after_sender + fixed_after_sender == size;
}

inline int emptyAuthTagBytes() {
  static const int bytes = [] {
    auth_tag_t empty{};
    return empty._getEncodedSizeNoHash();
  }();
  return bytes;
}

// velocity_command_t ends with the string reason_text, then its auth_tag_t.
template <>
inline bool plausibleLengths<velocity_command_t>(const void* data, int size) {
  static const int reason_text_at = [] {
    velocity_command_t empty{};
    return empty.getEncodedSize() - 5 - emptyAuthTagBytes();
  }();
  int end = 0;
  return stringLengthFits(data, size, reason_text_at, &end) && authTagFits(data, size, end);
}

// velocity_request_t: utime, seq, the string source, four fixed fields, then its auth_tag_t.
template <>
inline bool plausibleLengths<velocity_request_t>(const void* data, int size) {
  constexpr int kAfterSource = 4 * 4;  // priority, linear_mps, angular_radps, hold_s
  static const int source_at = [] {
    velocity_request_t empty{};
    return empty.getEncodedSize() - emptyAuthTagBytes() - kAfterSource - 5;
  }();
  int end = 0;
  return stringLengthFits(data, size, source_at, &end) && end + kAfterSource <= size &&
         authTagFits(data, size, end + kAfterSource);
}

// goal_t: utime, seq, the string source, five fixed fields, then its auth_tag_t.
template <>
inline bool plausibleLengths<goal_t>(const void* data, int size) {
  constexpr int kAfterSource = 8 + 8 + 1 + 4 + 4;  // x_m, y_m, has_heading, heading_rad, tolerance_m
  static const int source_at = [] {
    goal_t empty{};
    return empty.getEncodedSize() - emptyAuthTagBytes() - kAfterSource - 5;
  }();
  int end = 0;
  return stringLengthFits(data, size, source_at, &end) && end + kAfterSource <= size &&
         authTagFits(data, size, end + kAfterSource);
}

// goal_status_t: utime, goal_seq, the string source, seven fixed fields, the string reason last.
template <>
inline bool plausibleLengths<goal_status_t>(const void* data, int size) {
  constexpr int kAfterSource = 1 + 8 + 8 + 4 * 4;  // state, goal_x_m, goal_y_m, four floats
  static const int source_at = [] {
    goal_status_t empty{};
    return empty.getEncodedSize() - 5 - kAfterSource - 5;
  }();
  int end = 0, reason_end = 0;
  return stringLengthFits(data, size, source_at, &end) && stringLengthFits(data, size, end + kAfterSource, &reason_end) &&
         reason_end == size;
}

// ground_plane_t: fixed fields, then its auth_tag_t.
template <>
inline bool plausibleLengths<ground_plane_t>(const void* data, int size) {
  static const int auth_at = [] {
    ground_plane_t empty{};
    return empty.getEncodedSize() - emptyAuthTagBytes();
  }();
  return authTagFits(data, size, auth_at);
}

// process_status_t: fingerprint, utime, then the strings name and state.
template <>
inline bool plausibleLengths<process_status_t>(const void* data, int size) {
  int after_name = 0, after_state = 0;
  return stringLengthFits(data, size, 16, &after_name) && stringLengthFits(data, size, after_name, &after_state);
}

}  // namespace poleguard
