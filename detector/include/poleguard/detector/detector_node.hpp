#pragma once
// The detector between its messages: decodes DEPTH and GROUND_PLANE, runs the core, builds
// OBSTACLE_GRID and DEPTH_VALIDITY. The live process and the replay tests both go through it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "poleguard/depth_validity_t.hpp"
#include "poleguard/detector/detector_config.hpp"
#include "poleguard/obstacle_grid_t.hpp"

namespace poleguard {

struct DetectorOutputs {
  obstacle_grid_t grid;
  depth_validity_t validity;
};

struct DetectorCounters {
  std::int64_t received = 0;   // DEPTH and GROUND_PLANE messages
  std::int64_t published = 0;  // output messages (two per processed frame)
  std::int64_t dropped = 0;    // well-formed but unusable now (no plane yet)
  std::int64_t rejected = 0;   // malformed: undecodable, wrong size, unknown format, bad plane
};

class DetectorNode {
 public:
  // `calibration` from the plane file; without one the node waits for GROUND_PLANE.
  DetectorNode(DetectorConfig config, std::optional<Calibration> calibration);

  // Raw LCM payloads. Never throw; on a problem they count it and put the reason in *problem.
  std::optional<DetectorOutputs> onDepth(const void* data, int size, std::string* problem);
  bool onGroundPlane(const void* data, int size, std::string* problem);

  const DetectorCounters& counters() const { return counters_; }
  std::string state() const { return detector_ ? "running" : "waiting_for_plane"; }

 private:
  DetectorConfig config_;
  std::optional<Calibration> calibration_;
  std::optional<ObstacleDetector> detector_;
  std::optional<GroundPlane> pending_plane_;  // from GROUND_PLANE before the first frame sized the mask
  DepthImage frame_;
  FrameDetection detection_;
  DetectorCounters counters_;
};

}  // namespace poleguard
