#pragma once
// A cell's flags in the obstacle grid, OBSTACLE_GRID's CELL_* (detector_messages.cpp and
// controller_messages.cpp check that they agree): the detector sets them, the controller reads them.
#include <cstdint>

namespace poleguard {

enum CellFlag : std::uint8_t {
  kCellObstacle = 1,
  kCellPole = 2,
  kCellFloor = 4,
  kCellDrop = 8,
  kCellSuspect = 16,  // floor that should be seen but gives no reading: said, not avoided
  kCellBelowFloor = 32,  // a little below the floor, no drop: not taken as free unseen (local map)
};
// What the robot must not drive into: an obstacle, an infinite pole, a drop.
inline constexpr std::uint8_t kCellOccupied = kCellObstacle | kCellPole | kCellDrop;

}  // namespace poleguard
