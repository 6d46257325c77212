#pragma once
// The one place where LCM channel names are spelled.
namespace poleguard::channels {
inline constexpr const char* kDepth = "DEPTH";
inline constexpr const char* kGroundPlane = "GROUND_PLANE";
inline constexpr const char* kObstacleGrid = "OBSTACLE_GRID";
inline constexpr const char* kDepthValidity = "DEPTH_VALIDITY";
inline constexpr const char* kVelocityCommand = "VELOCITY_COMMAND";
inline constexpr const char* kVelocityRequest = "VELOCITY_REQUEST";
inline constexpr const char* kGoal = "GOAL";
inline constexpr const char* kGoalStatus = "GOAL_STATUS";
inline constexpr const char* kBaseState = "BASE_STATE";
inline constexpr const char* kLocalMap = "LOCAL_MAP";
inline constexpr const char* kSimTruth = "SIM_TRUTH";
inline constexpr const char* kProcessStatus = "PROCESS_STATUS";
}  // namespace poleguard::channels
