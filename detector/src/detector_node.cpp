#include "poleguard/detector/detector_node.hpp"

#include <algorithm>
#include <exception>

#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/depth_image_t.hpp"
#include "poleguard/detector/detector_messages.hpp"
#include "poleguard/ground_plane_t.hpp"

namespace poleguard {

namespace {
// A frame with no reading anywhere (something closer than the minimum range fills the view) is the
// same frame after frame on a working Kinect too: only a repeated frame with readings is stuck.
bool hasAnyReading(const DepthImage& frame) {
  return std::any_of(frame.pixels.begin(), frame.pixels.end(),
                     [&](std::uint16_t sample) { return frame.encoding.toMetres(sample) > 0.0; });
}
}  // namespace

DetectorNode::DetectorNode(DetectorConfig config, std::optional<Calibration> calibration)
    : config_(std::move(config)), calibration_(std::move(calibration)) {
  if (calibration_) detector_.emplace(config_.detection, calibration_->plane, calibration_->mask);
}

std::optional<DetectorOutputs> DetectorNode::onDepth(const void* data, int size, std::int64_t now_us, std::string* problem) {
  ++counters_.received;
  try {
    depth_image_t& msg = depth_msg_;  // its data's storage reused frame after frame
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
    // Frames that never arrived (the receive queue overflowed, the link lost them): gaps in seq. A
    // seq that goes back is a restarted sensor driver, counting afresh.
    if (last_depth_seq_ && frame_.seq > *last_depth_seq_ + 1) counters_.lost += frame_.seq - *last_depth_seq_ - 1;
    last_depth_seq_ = frame_.seq;
    const std::string frame_name = "DEPTH frame " + std::to_string(frame_.seq);
    if (newest_utime_ && frame_.utime <= *newest_utime_ && now_us - newest_at_us_ <= 1'000'000) {
      ++counters_.dropped;
      *problem = frame_name + " dropped: its utime " + std::to_string(frame_.utime) + " is not after the newest frame's (" +
                 std::to_string(*newest_utime_) + ")";
      return std::nullopt;
    }
    const bool repeats = have_previous_ && frame_.width == previous_frame_.width &&
                         frame_.height == previous_frame_.height && frame_.pixels == previous_frame_.pixels &&
                         hasAnyReading(frame_);
    newest_utime_ = frame_.utime;
    newest_at_us_ = now_us;
    have_previous_ = true;
    std::swap(frame_, previous_frame_);  // previous_frame_ is now this frame
    sensor_frozen_ = repeats;
    if (repeats) {
      ++counters_.dropped;
      ++counters_.frozen;
      *problem = frame_name + " dropped: its pixels repeat the previous frame's (the sensor is stuck)";
      return std::nullopt;
    }
    const DepthImage& frame = previous_frame_;
    if (!detector_ && pending_plane_)
      detector_.emplace(config_.detection, *pending_plane_, CalibrationMask::none(frame.width, frame.height));
    if (!detector_) {
      ++counters_.dropped;
      *problem = "DEPTH frame " + std::to_string(frame.seq) + " dropped: no ground plane yet";
      return std::nullopt;
    }
    if (!detector_->mask().matches(frame.width, frame.height)) {
      ++counters_.rejected;
      *problem = "DEPTH frame " + std::to_string(frame.seq) + " is " + std::to_string(frame.width) + "x" +
                 std::to_string(frame.height) + " but the calibration is for " +
                 std::to_string(detector_->mask().width) + "x" + std::to_string(detector_->mask().height);
      return std::nullopt;
    }
    detector_->detect(frame, detection_);
    DetectorOutputs out{gridToMessage(detection_, frame.utime, frame.seq, config_.detection),
                        validityToMessage(detection_, frame.utime, frame.seq)};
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
  if (const auto problems = planeProblems(plane, config_.plane_limits); !problems.empty()) {
    ++counters_.rejected;
    *problem = "GROUND_PLANE from '" + msg.auth.sender + "' rejected as implausible: " + problems.front();
    return false;
  }
  if (detector_) detector_->setPlane(plane);
  else pending_plane_ = plane;
  return true;
}

}  // namespace poleguard
