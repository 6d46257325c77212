#include "poleguard/common/depth_message.hpp"

#include <cmath>
#include <cstring>

#include "poleguard/common/depth_compression.hpp"

namespace poleguard {

std::string depthFromMessage(const depth_image_t& msg, DepthImage& frame) {
  if (msg.width <= 0 || msg.height <= 0 || msg.width > kMaxDepthImageSide || msg.height > kMaxDepthImageSide)
    return "image size " + std::to_string(msg.width) + "x" + std::to_string(msg.height) + " is out of range";
  if (msg.format != depth_image_t::FORMAT_RAW_11BIT && msg.format != depth_image_t::FORMAT_MILLIMETRES)
    return "unknown depth format " + std::to_string(msg.format);
  if (!(std::isfinite(msg.fx) && std::isfinite(msg.fy) && std::isfinite(msg.cx) && std::isfinite(msg.cy)) ||
      msg.fx <= 0.0f || msg.fy <= 0.0f)
    return "intrinsics are not finite and positive";
  if (msg.format == depth_image_t::FORMAT_RAW_11BIT &&
      !(std::isfinite(msg.raw_inverse_depth_slope) && std::isfinite(msg.raw_inverse_depth_offset) &&
        msg.raw_inverse_depth_slope != 0.0f))
    return "raw 11-bit frame without a usable raw-to-depth conversion";
  if (msg.data_size < 0 || static_cast<std::size_t>(msg.data_size) != msg.data.size())
    return "data_size " + std::to_string(msg.data_size) + " disagrees with the data";

  const std::size_t count = static_cast<std::size_t>(msg.width) * static_cast<std::size_t>(msg.height);
  frame.pixels.resize(count);
  if (msg.compression == depth_image_t::COMPRESSION_NONE) {
    if (msg.data.size() != count * sizeof(std::uint16_t))
      return "holds " + std::to_string(msg.data.size()) + " bytes, a " + std::to_string(msg.width) + "x" +
             std::to_string(msg.height) + " frame needs " + std::to_string(count * 2);
    std::memcpy(frame.pixels.data(), msg.data.data(), msg.data.size());
  } else if (msg.compression == depth_image_t::COMPRESSION_ZSTD) {
    if (std::string error = decompressDepthSamples(msg.data.data(), msg.data.size(), frame.pixels.data(), count);
        !error.empty())
      return error;
  } else {
    return "unknown compression " + std::to_string(msg.compression);
  }
  frame.utime = msg.utime;
  frame.seq = msg.seq;
  frame.width = msg.width;
  frame.height = msg.height;
  frame.intrinsics = {msg.fx, msg.fy, msg.cx, msg.cy};
  frame.encoding.format = msg.format == depth_image_t::FORMAT_RAW_11BIT ? DepthFormat::kRaw11Bit : DepthFormat::kMillimetres;
  frame.encoding.raw_inverse_depth_slope = msg.raw_inverse_depth_slope;
  frame.encoding.raw_inverse_depth_offset = msg.raw_inverse_depth_offset;
  return {};
}

depth_image_t depthToMessage(const DepthImage& frame, std::int8_t compression) {
  depth_image_t msg{};
  depthToMessage(frame, compression, msg);
  return msg;
}

void depthToMessage(const DepthImage& frame, std::int8_t compression, depth_image_t& msg) {
  msg.utime = frame.utime;
  msg.seq = frame.seq;
  msg.width = static_cast<std::int16_t>(frame.width);
  msg.height = static_cast<std::int16_t>(frame.height);
  msg.fx = static_cast<float>(frame.intrinsics.fx);
  msg.fy = static_cast<float>(frame.intrinsics.fy);
  msg.cx = static_cast<float>(frame.intrinsics.cx);
  msg.cy = static_cast<float>(frame.intrinsics.cy);
  msg.format = frame.encoding.format == DepthFormat::kRaw11Bit ? depth_image_t::FORMAT_RAW_11BIT
                                                               : depth_image_t::FORMAT_MILLIMETRES;
  msg.raw_inverse_depth_slope = frame.encoding.raw_inverse_depth_slope;
  msg.raw_inverse_depth_offset = frame.encoding.raw_inverse_depth_offset;
  msg.compression = compression;
  for (float& a : msg.accel_mps2) a = 0.0f;
  msg.tilt_deg = 0.0f;
  if (compression == depth_image_t::COMPRESSION_ZSTD) {
    msg.data = compressDepthSamples(frame.pixels.data(), frame.pixels.size());
  } else {
    msg.data.resize(frame.pixels.size() * sizeof(std::uint16_t));
    std::memcpy(msg.data.data(), frame.pixels.data(), msg.data.size());
  }
  msg.data_size = static_cast<std::int32_t>(msg.data.size());
}

}  // namespace poleguard
