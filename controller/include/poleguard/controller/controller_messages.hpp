#pragma once
// Translation between the controller's core types and its LCM messages.
#include <string>

#include "poleguard/controller/controller_views.hpp"
#include "poleguard/controller/local_map.hpp"
#include "poleguard/depth_validity_t.hpp"
#include "poleguard/local_map_t.hpp"
#include "poleguard/obstacle_grid_t.hpp"
#include "poleguard/velocity_command_t.hpp"

namespace poleguard {

// Return an empty string on success, otherwise what is wrong with the message.
std::string gridFromMessage(const obstacle_grid_t& msg, GridView& grid);
std::string validityFromMessage(const depth_validity_t& msg, ValidityView& validity);

velocity_command_t commandToMessage(const VelocityCommand& command);
VelocityCommand commandFromMessage(const velocity_command_t& msg);
// The map's window and the robot's pose in it, as of frame (utime, seq).
local_map_t localMapToMessage(const LocalMap& map, const Pose2& robot, std::int64_t utime, std::int64_t seq);

}  // namespace poleguard
