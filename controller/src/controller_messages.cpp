#include "poleguard/controller/controller_messages.hpp"

#include <cmath>

namespace poleguard {

static_assert(kCellObstacle == obstacle_grid_t::CELL_OBSTACLE && kCellPole == obstacle_grid_t::CELL_POLE &&
              kCellFloor == obstacle_grid_t::CELL_FLOOR && kCellDrop == obstacle_grid_t::CELL_DROP);

std::string gridFromMessage(const obstacle_grid_t& msg, GridView& grid) {
  if (!(std::isfinite(msg.cell_size_m) && std::isfinite(msg.x_min_m) && std::isfinite(msg.y_min_m)))
    return "grid geometry is not finite";
  // What a detector could mean (its config allows 1 cm to 2 m cells within 20 m): anything else is
  // corrupt or forged, and would overflow the cell arithmetic (found by fuzzing).
  if (!(msg.cell_size_m >= 0.005f && msg.cell_size_m <= 5.0f))
    return "grid cell size " + std::to_string(msg.cell_size_m) + " m is outside [0.005, 5] m";
  if (std::abs(msg.x_min_m) > 100.0f || std::abs(msg.y_min_m) > 100.0f)
    return "grid origin (" + std::to_string(msg.x_min_m) + ", " + std::to_string(msg.y_min_m) + ") m lies over 100 m away";
  if (msg.num_x <= 0 || msg.num_y <= 0) return "grid has no cells";
  if (msg.num_cells != static_cast<std::int32_t>(msg.num_x) * msg.num_y ||
      msg.cells.size() != static_cast<std::size_t>(msg.num_cells))
    return "grid says " + std::to_string(msg.num_x) + " x " + std::to_string(msg.num_y) + " but holds " +
           std::to_string(msg.cells.size()) + " cells";
  grid.cell_size_m = msg.cell_size_m;
  grid.x_min_m = msg.x_min_m;
  grid.y_min_m = msg.y_min_m;
  grid.num_x = msg.num_x;
  grid.num_y = msg.num_y;
  grid.cells.assign(msg.cells.begin(), msg.cells.end());
  grid.utime = msg.utime;
  grid.seq = msg.seq;
  return {};
}

std::string validityFromMessage(const depth_validity_t& msg, ValidityView& validity) {
  if (!std::isfinite(msg.invalid_ratio) || msg.invalid_ratio < 0.0f || msg.invalid_ratio > 1.0f)
    return "invalid_ratio " + std::to_string(msg.invalid_ratio) + " is not in [0, 1]";
  validity = {msg.invalid_ratio, msg.utime, msg.seq};
  return {};
}

velocity_command_t commandToMessage(const VelocityCommand& c) {
  velocity_command_t msg{};
  msg.utime = c.utime;
  msg.seq = c.seq;
  msg.linear_mps = static_cast<float>(c.linear_mps);
  msg.angular_radps = static_cast<float>(c.angular_radps);
  msg.reason = static_cast<std::int8_t>(c.reason);
  msg.reason_text = c.detail.empty() ? toString(c.reason) : std::string(toString(c.reason)) + ": " + c.detail;
  static_assert(int(CommandReason::kCruise) == velocity_command_t::REASON_CRUISE &&
                int(CommandReason::kAvoid) == velocity_command_t::REASON_AVOID &&
                int(CommandReason::kBlindStop) == velocity_command_t::REASON_BLIND_STOP &&
                int(CommandReason::kBlindTurn) == velocity_command_t::REASON_BLIND_TURN &&
                int(CommandReason::kStale) == velocity_command_t::REASON_STALE &&
                int(CommandReason::kStop) == velocity_command_t::REASON_STOP &&
                int(CommandReason::kRecover) == velocity_command_t::REASON_RECOVER &&
                int(CommandReason::kRequested) == velocity_command_t::REASON_REQUESTED &&
                int(CommandReason::kGuardSlow) == velocity_command_t::REASON_GUARD_SLOW &&
                int(CommandReason::kGuardAround) == velocity_command_t::REASON_GUARD_AROUND &&
                int(CommandReason::kGuardStop) == velocity_command_t::REASON_GUARD_STOP);
  return msg;
}

VelocityCommand commandFromMessage(const velocity_command_t& msg) {
  VelocityCommand c;
  c.utime = msg.utime;
  c.seq = msg.seq;
  c.linear_mps = msg.linear_mps;
  c.angular_radps = msg.angular_radps;
  c.reason = static_cast<CommandReason>(msg.reason);
  c.detail = msg.reason_text;
  return c;
}

local_map_t localMapToMessage(const LocalMap& map, const Pose2& robot, std::int64_t utime, std::int64_t seq) {
  static_assert(int(MapCell::kUnknown) == local_map_t::CELL_UNKNOWN && int(MapCell::kFree) == local_map_t::CELL_FREE &&
                int(MapCell::kDriven) == local_map_t::CELL_DRIVEN && int(MapCell::kObstacle) == local_map_t::CELL_OBSTACLE &&
                int(MapCell::kPole) == local_map_t::CELL_POLE && int(MapCell::kDrop) == local_map_t::CELL_DROP);
  local_map_t msg{};
  msg.utime = utime;
  msg.seq = seq;
  msg.resolution_m = static_cast<float>(map.params().resolution_m);
  msg.origin_x_m = map.originX();
  msg.origin_y_m = map.originY();
  msg.num_x = msg.num_y = static_cast<std::int16_t>(map.size());
  msg.robot_x_m = robot.x;
  msg.robot_y_m = robot.y;
  msg.robot_theta_rad = robot.theta;
  msg.num_cells = static_cast<std::int32_t>(map.cells().size());
  msg.cells.resize(map.cells().size());
  for (std::size_t k = 0; k < map.cells().size(); ++k) {
    const MapCell cell = map.cells()[k];
    msg.cells[k] = !occupied(cell) && map.heardAt(k) ? local_map_t::CELL_HEARD : static_cast<std::uint8_t>(cell);
  }
  return msg;
}

}  // namespace poleguard
