#pragma once
// Translation between the detector's core types and its LCM messages.
#include <string>

#include "poleguard/depth_validity_t.hpp"
#include "poleguard/detector/calibration.hpp"
#include "poleguard/detector/obstacle_detector.hpp"
#include "poleguard/ground_plane_t.hpp"
#include "poleguard/obstacle_grid_t.hpp"

namespace poleguard {

// Cells flagged by params' min_*_points.
obstacle_grid_t gridToMessage(const FrameDetection& detection, std::int64_t utime, std::int64_t seq,
                              const DetectorParams& params);
depth_validity_t validityToMessage(const FrameDetection& detection, std::int64_t utime, std::int64_t seq);

ground_plane_t planeToMessage(const Calibration& calibration);
// Returns an empty string on success, otherwise what is wrong with the message.
std::string planeFromMessage(const ground_plane_t& msg, GroundPlane& plane);

}  // namespace poleguard
