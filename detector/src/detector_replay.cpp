#include "poleguard/detector/detector_replay.hpp"

#include <cstring>
#include <stdexcept>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/lcm_log.hpp"

namespace poleguard {

ReplayResult replayDetectorLog(const std::string& log_path, DetectorNode& node) {
  ReplayResult result;
  forEachLogEvent(log_path, [&](const lcm::LogEvent& event) {
    std::string problem;
    if (event.channel == channels::kDepth) {
      if (auto out = node.onDepth(event.data, event.datalen, event.timestamp, &problem)) result.outputs.push_back(std::move(*out));
      else result.problems.push_back(problem);
    } else if (event.channel == channels::kGroundPlane) {
      if (!node.onGroundPlane(event.data, event.datalen, &problem)) result.problems.push_back(problem);
    }
  });
  return result;
}

std::vector<DetectorOutputs> readDetectorOutputs(const std::string& log_path) {
  std::vector<obstacle_grid_t> grids;
  std::vector<depth_validity_t> validities;
  forEachLogEvent(log_path, [&](const lcm::LogEvent& event) {
    if (event.channel == channels::kObstacleGrid) {
      obstacle_grid_t msg;
      if (!decodeMessage(msg, event.data, event.datalen)) throw std::runtime_error(log_path + ": undecodable grid");
      grids.push_back(std::move(msg));
    } else if (event.channel == channels::kDepthValidity) {
      depth_validity_t msg;
      if (!decodeMessage(msg, event.data, event.datalen)) throw std::runtime_error(log_path + ": undecodable validity");
      validities.push_back(msg);
    }
  });
  if (grids.size() != validities.size())
    throw std::runtime_error(log_path + ": " + std::to_string(grids.size()) + " grids but " +
                             std::to_string(validities.size()) + " validity messages");
  std::vector<DetectorOutputs> out;
  for (std::size_t i = 0; i < grids.size(); ++i) out.push_back({std::move(grids[i]), validities[i]});
  return out;
}

}  // namespace poleguard
