#include "poleguard/detector/detector_log.hpp"

#include <stdexcept>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/lcm_log.hpp"

namespace poleguard {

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
