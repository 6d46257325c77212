#pragma once
// Translation between DEPTH messages and DepthImage.
#include <string>

#include "poleguard/common/depth_image.hpp"
#include "poleguard/depth_image_t.hpp"

namespace poleguard {

inline constexpr int kMaxDepthImageSide = 4096;

// Fills `frame` from `msg`, reusing its storage. Returns an empty string on success, otherwise what
// is wrong with the message (the frame is then unspecified).
std::string depthFromMessage(const depth_image_t& msg, DepthImage& frame);

// Builds a DEPTH message; `compression` is one of depth_image_t::COMPRESSION_*.
depth_image_t depthToMessage(const DepthImage& frame, std::int8_t compression = depth_image_t::COMPRESSION_NONE);
// The same into `msg`, reusing its data's storage (a frame a publish: no 614 KB allocation each).
void depthToMessage(const DepthImage& frame, std::int8_t compression, depth_image_t& msg);

}  // namespace poleguard
