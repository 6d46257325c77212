#pragma once
// plausibleLengths() for the message types with large arrays (see message_bytes.hpp). Include
// this, not message_bytes.hpp alone, where those types are decoded.
#include "poleguard/common/message_bytes.hpp"
#include "poleguard/depth_image_t.hpp"
#include "poleguard/obstacle_grid_t.hpp"
#include "poleguard/process_status_t.hpp"
#include "poleguard/velocity_command_t.hpp"

namespace poleguard {

// depth_image_t ends with data_size then data[data_size].
template <>
inline bool plausibleLengths<depth_image_t>(const void* data, int size) {
  static const int empty_size = [] {
    depth_image_t empty{};
    empty.data_size = 0;
    return empty.getEncodedSize();
  }();
  return arrayLengthFits(data, size, empty_size - 4, 0);
}

// obstacle_grid_t has num_cells, cells[num_cells], then four int32 counts.
template <>
inline bool plausibleLengths<obstacle_grid_t>(const void* data, int size) {
  static const int empty_size = [] {
    obstacle_grid_t empty{};
    empty.num_cells = 0;
    return empty.getEncodedSize();
  }();
  constexpr int kAfterCells = 4 * 4;
  return arrayLengthFits(data, size, empty_size - kAfterCells - 4, kAfterCells);
}

// velocity_command_t ends with the string reason_text.
template <>
inline bool plausibleLengths<velocity_command_t>(const void* data, int size) {
  static const int empty_size = [] {
    velocity_command_t empty{};
    empty.reason_text.clear();
    return empty.getEncodedSize();
  }();
  int end = 0;
  return stringLengthFits(data, size, empty_size - 5, &end);  // "" encodes as length 1 and a NUL
}

// process_status_t: fingerprint, utime, then the strings name and state.
template <>
inline bool plausibleLengths<process_status_t>(const void* data, int size) {
  int after_name = 0, after_state = 0;
  return stringLengthFits(data, size, 16, &after_name) && stringLengthFits(data, size, after_name, &after_state);
}

}  // namespace poleguard
