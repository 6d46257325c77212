#pragma once
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace poleguard {

// Pinhole intrinsics of the depth camera, in pixels. Camera frame: x right, y down, z forward.
struct CameraIntrinsics {
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;

  // Kinect v1 IR camera, a typical calibration (shared/KINECT.md).
  static CameraIntrinsics kinectV1() { return {594.2, 591.0, 339.3, 242.7}; }
};

enum class DepthFormat : std::int8_t { kRaw11Bit = 0, kMillimetres = 1 };

// How a stored 16-bit sample maps to metres along the optical axis.
struct DepthEncoding {
  DepthFormat format = DepthFormat::kMillimetres;
  // Raw 11-bit only: 1/z = slope * raw + offset.
  float raw_inverse_depth_slope = 0.0f;
  float raw_inverse_depth_offset = 0.0f;

  static constexpr std::uint16_t kRawNoReading = 2047;

  static DepthEncoding millimetres() { return {DepthFormat::kMillimetres, 0.0f, 0.0f}; }
  // The widely used Kinect v1 fit, z = 1 / (raw * -0.0030711016 + 3.3309495161).
  static DepthEncoding kinectRaw() { return {DepthFormat::kRaw11Bit, -0.0030711016f, 3.3309495161f}; }
  // NYU Depth V2 toolbox: z = 351.3 / (1092.5 - raw), i.e. 1/z = -raw/351.3 + 1092.5/351.3.
  static DepthEncoding nyuRaw() {
    return {DepthFormat::kRaw11Bit, static_cast<float>(-1.0 / 351.3), static_cast<float>(1092.5 / 351.3)};
  }

  // Depth in metres, or 0 when the sample holds no reading.
  double toMetres(std::uint16_t sample) const {
    if (format == DepthFormat::kMillimetres) return sample * 0.001;
    if (sample >= kRawNoReading) return 0.0;
    const double inverse_depth = double(raw_inverse_depth_slope) * sample + double(raw_inverse_depth_offset);
    return inverse_depth > 0.0 ? 1.0 / inverse_depth : 0.0;
  }
};

// The names of the formats in configuration files and logs.
inline const std::vector<std::pair<std::string, DepthFormat>>& depthFormatNames() {
  static const std::vector<std::pair<std::string, DepthFormat>> names = {{"raw_11bit", DepthFormat::kRaw11Bit},
                                                                          {"millimetres", DepthFormat::kMillimetres}};
  return names;
}

inline std::string toString(DepthFormat format) {
  switch (format) {
    case DepthFormat::kRaw11Bit: return "raw_11bit";
    case DepthFormat::kMillimetres: return "millimetres";
  }
  return "unknown(" + std::to_string(static_cast<int>(format)) + ")";
}

// One depth frame, row-major 16-bit samples.
struct DepthImage {
  std::int64_t utime = 0;
  std::int64_t seq = 0;
  int width = 0;
  int height = 0;
  CameraIntrinsics intrinsics;
  DepthEncoding encoding;
  std::vector<std::uint16_t> pixels;

  std::uint16_t at(int u, int v) const { return pixels[static_cast<std::size_t>(v) * width + u]; }
  double metresAt(int u, int v) const { return encoding.toMetres(at(u, v)); }
  bool validAt(int u, int v) const { return metresAt(u, v) > 0.0; }
  std::size_t pixelCount() const { return static_cast<std::size_t>(width) * height; }
};

}  // namespace poleguard
