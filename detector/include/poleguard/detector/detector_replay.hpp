#pragma once
// Feeds an lcm-logger file through a DetectorNode exactly as the live process would.
#include <string>
#include <vector>

#include "poleguard/detector/detector_node.hpp"

namespace poleguard {

struct ReplayResult {
  std::vector<DetectorOutputs> outputs;
  std::vector<std::string> problems;  // what the node reported for the events it did not use
};

// Throws std::runtime_error if the log cannot be opened.
ReplayResult replayDetectorLog(const std::string& log_path, DetectorNode& node);

// The OBSTACLE_GRID and DEPTH_VALIDITY messages recorded in a log, paired in order.
std::vector<DetectorOutputs> readDetectorOutputs(const std::string& log_path);

}  // namespace poleguard
