#pragma once
// What the fuzz harnesses and their seed generator (tools/make_fuzz_seeds.cpp) agree on: the key the
// seeds are signed with, the clock they are checked at, the size of the calibrated test frame, and
// the first byte that says what an input of messages_fuzz is.
#include <cstdint>

#include "poleguard/common/message_auth.hpp"
#include "poleguard/depth_validity_t.hpp"
#include "poleguard/obstacle_grid_t.hpp"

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
  kRequest = 11,     // VELOCITY_REQUEST into a guard-mode controller, then a frame
  kGoal = 12,        // GOAL into a goal-mode controller, then a frame
  kGoalStatus = 13,  // GOAL_STATUS decoded
};
inline constexpr int kMessageKinds = 14;

// A frame's grid (floor, one obstacle and one pole cell near the robot) and its validity ratio.
inline obstacle_grid_t gridMessage(std::int64_t utime, std::int64_t seq) {
  obstacle_grid_t g{};
  g.utime = utime;
  g.seq = seq;
  g.cell_size_m = 0.125f;
  g.x_min_m = 0.0f;
  g.y_min_m = -2.5f;
  g.num_x = 40;
  g.num_y = 40;
  g.num_cells = 1600;
  g.cells.assign(1600, obstacle_grid_t::CELL_FLOOR);
  g.cells[5 * 40 + 20] = obstacle_grid_t::CELL_OBSTACLE;
  g.cells[6 * 40 + 18] = obstacle_grid_t::CELL_POLE;
  g.num_obstacle_cells = 1;
  g.num_pole_cells = 1;
  return g;
}

inline depth_validity_t validityMessage(std::int64_t utime, std::int64_t seq, float ratio) {
  depth_validity_t v{};
  v.utime = utime;
  v.seq = seq;
  v.invalid_ratio = v.invalid_ratio_unmasked = ratio;
  v.num_pixels = 307200;
  v.num_invalid = static_cast<std::int32_t>(ratio * 307200);
  return v;
}

inline auth::Key fuzzKey() {
  auth::Key key;
  for (std::size_t i = 0; i < key.bytes.size(); ++i) key.bytes[i] = static_cast<std::uint8_t>(i * 7 + 3);
  return key;
}

}  // namespace poleguard::fuzz
