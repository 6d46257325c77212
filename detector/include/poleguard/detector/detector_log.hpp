#pragma once
// The detector's outputs as a log recorded them (to check a replay or a live run against).
#include <string>
#include <vector>

#include "poleguard/detector/detector_node.hpp"

namespace poleguard {

// The OBSTACLE_GRID and DEPTH_VALIDITY messages recorded in a log, paired in order. Throws
// std::runtime_error if the log cannot be opened, holds an undecodable one or unpaired ones.
std::vector<DetectorOutputs> readDetectorOutputs(const std::string& log_path);

}  // namespace poleguard
