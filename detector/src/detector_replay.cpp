#include "poleguard/detector/detector_replay.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cstring>
#include <stdexcept>

#include "poleguard/common/channels.hpp"

namespace poleguard {

ReplayResult replayDetectorLog(const std::string& log_path, DetectorNode& node) {
  lcm::LogFile log(log_path, "r");
  if (!log.good()) throw std::runtime_error(log_path + ": cannot open the LCM log");
  ReplayResult result;
  while (const lcm::LogEvent* event = log.readNextEvent()) {
    std::string problem;
    if (event->channel == channels::kDepth) {
      if (auto out = node.onDepth(event->data, event->datalen, event->timestamp, &problem)) result.outputs.push_back(std::move(*out));
      else result.problems.push_back(problem);
    } else if (event->channel == channels::kGroundPlane) {
      if (!node.onGroundPlane(event->data, event->datalen, &problem)) result.problems.push_back(problem);
    }
  }
  return result;
}

std::vector<DetectorOutputs> readDetectorOutputs(const std::string& log_path) {
  lcm::LogFile log(log_path, "r");
  if (!log.good()) throw std::runtime_error(log_path + ": cannot open the LCM log");
  std::vector<obstacle_grid_t> grids;
  std::vector<depth_validity_t> validities;
  while (const lcm::LogEvent* event = log.readNextEvent()) {
    if (event->channel == channels::kObstacleGrid) {
      obstacle_grid_t msg;
      if (msg.decode(event->data, 0, event->datalen) < 0) throw std::runtime_error(log_path + ": undecodable grid");
      grids.push_back(std::move(msg));
    } else if (event->channel == channels::kDepthValidity) {
      depth_validity_t msg;
      if (msg.decode(event->data, 0, event->datalen) < 0) throw std::runtime_error(log_path + ": undecodable validity");
      validities.push_back(msg);
    }
  }
  if (grids.size() != validities.size())
    throw std::runtime_error(log_path + ": " + std::to_string(grids.size()) + " grids but " +
                             std::to_string(validities.size()) + " validity messages");
  std::vector<DetectorOutputs> out;
  for (std::size_t i = 0; i < grids.size(); ++i) out.push_back({std::move(grids[i]), validities[i]});
  return out;
}

}  // namespace poleguard
