#pragma once
// The detector between its messages: decodes DEPTH and GROUND_PLANE, runs the core, builds
// OBSTACLE_GRID and DEPTH_VALIDITY. The live process and the replay tests both go through it.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "poleguard/common/process_counters.hpp"
#include "poleguard/depth_image_t.hpp"
#include "poleguard/depth_validity_t.hpp"
#include "poleguard/detector/detector_config.hpp"
#include "poleguard/obstacle_grid_t.hpp"

namespace poleguard {

struct DetectorOutputs {
  obstacle_grid_t grid;
  depth_validity_t validity;
};

// received: DEPTH and GROUND_PLANE messages; published: output messages (two per processed frame);
// dropped: well-formed but unusable now (no plane yet, a frozen sensor, utime going back); rejected:
// malformed (undecodable, wrong size, unknown format, implausible plane).
struct DetectorCounters : ProcessCounters {
  std::int64_t frozen = 0;  // of the dropped: frames whose pixels repeat the previous frame's
};

class DetectorNode {
 public:
  // `calibration` from the plane file; without one the node waits for GROUND_PLANE.
  DetectorNode(DetectorConfig config, std::optional<Calibration> calibration);

  // Raw LCM payloads. Never throw; on a problem they count it and put the reason in *problem.
  // A frame is dropped, and nothing published for it, when its pixels are those of the frame before
  // and hold a reading (a real Kinect's noise never repeats such a frame: the camera is stuck; one
  // with no reading at all is the blind spot filled, and is detected) or its utime is not after the
  // newest frame's (unless that one came over a second ago by `now_us`, as after a sensor restart):
  // the controller then stops on stale input.
  std::optional<DetectorOutputs> onDepth(const void* data, int size, std::int64_t now_us, std::string* problem);
  // A GROUND_PLANE payload (its MAC checked by the caller): refused unless plausible.
  bool onGroundPlane(const void* data, int size, std::string* problem);

  const DetectorCounters& counters() const { return counters_; }
  std::string state() const { return !detector_ ? "waiting_for_plane" : sensor_frozen_ ? "sensor_frozen" : "running"; }

 private:
  DetectorConfig config_;
  std::optional<Calibration> calibration_;
  std::optional<ObstacleDetector> detector_;
  std::optional<GroundPlane> pending_plane_;  // from GROUND_PLANE before the first frame sized the mask
  depth_image_t depth_msg_;
  DepthImage frame_, previous_frame_;  // swapped after each frame: the comparison needs no copy
  bool have_previous_ = false, sensor_frozen_ = false;
  std::optional<std::int64_t> newest_utime_;
  std::optional<std::int64_t> last_depth_seq_;  // for DEPTH's lost frames (counters().lost)
  std::int64_t newest_at_us_ = 0;
  FrameDetection detection_;
  DetectorCounters counters_;
};

}  // namespace poleguard
