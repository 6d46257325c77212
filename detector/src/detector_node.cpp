#include "poleguard/detector/detector_node.hpp"

#include <exception>

#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/depth_image_t.hpp"
#include "poleguard/detector/detector_messages.hpp"
#include "poleguard/ground_plane_t.hpp"

namespace poleguard {

DetectorNode::DetectorNode(DetectorConfig config, std::optional<Calibration> calibration)
    : config_(std::move(config)), calibration_(std::move(calibration)) {
  if (calibration_) detector_.emplace(config_.detection, calibration_->plane, calibration_->mask);
}

std::optional<DetectorOutputs> DetectorNode::onDepth(const void* data, int size, std::string* problem) {
  ++counters_.received;
  try {
    depth_image_t msg;
    if (!decodeMessage(msg, data, size)) {
      ++counters_.rejected;
      *problem = "DEPTH message of " + std::to_string(size) + " bytes does not decode as depth_image_t";
      return std::nullopt;
    }
    if (std::string error = depthFromMessage(msg, frame_); !error.empty()) {
      ++counters_.rejected;
      *problem = "DEPTH frame " + std::to_string(msg.seq) + " rejected: " + error;
      return std::nullopt;
    }
    if (!detector_ && pending_plane_)
      detector_.emplace(config_.detection, *pending_plane_, CalibrationMask::none(frame_.width, frame_.height));
    if (!detector_) {
      ++counters_.dropped;
      *problem = "DEPTH frame " + std::to_string(frame_.seq) + " dropped: no ground plane yet";
      return std::nullopt;
    }
    if (!detector_->mask().matches(frame_.width, frame_.height)) {
      ++counters_.rejected;
      *problem = "DEPTH frame " + std::to_string(frame_.seq) + " is " + std::to_string(frame_.width) + "x" +
                 std::to_string(frame_.height) + " but the calibration is for " +
                 std::to_string(detector_->mask().width) + "x" + std::to_string(detector_->mask().height);
      return std::nullopt;
    }
    detector_->detect(frame_, detection_);
    DetectorOutputs out{gridToMessage(detection_, frame_.utime, frame_.seq, config_.detection.min_obstacle_points),
                        validityToMessage(detection_, frame_.utime, frame_.seq)};
    counters_.published += 2;
    return out;
  } catch (const std::exception& e) {
    ++counters_.rejected;
    *problem = std::string("DEPTH message rejected: ") + e.what();
    return std::nullopt;
  }
}

bool DetectorNode::onGroundPlane(const void* data, int size, std::string* problem) {
  ++counters_.received;
  ground_plane_t msg;
  if (!decodeMessage(msg, data, size)) {
    ++counters_.rejected;
    *problem = "GROUND_PLANE message of " + std::to_string(size) + " bytes does not decode as ground_plane_t";
    return false;
  }
  GroundPlane plane;
  if (std::string error = planeFromMessage(msg, plane); !error.empty()) {
    ++counters_.rejected;
    *problem = "GROUND_PLANE rejected: " + error;
    return false;
  }
  if (detector_) detector_->setPlane(plane);
  else pending_plane_ = plane;
  return true;
}

}  // namespace poleguard
