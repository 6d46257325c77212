#pragma once
#include <cstdint>
#include <string>

#include "poleguard/common/depth_image.hpp"

namespace poleguard {

// The on-disk depth encodings of shared/data/real (see its README).
enum class DepthFileFormat {
  kMillimetres,            // 16-bit PGM (big-endian, as the format says) or PNG, millimetres, 0 = none
  kUnitsPerMetre,          // 16-bit PNG with units_per_metre units per metre (TUM: 5000), 0 = none
  kSunRotatedMillimetres,  // SUN RGB-D: mm = ((v >> 3) | (v << 13)) & 0xFFFF
  kFakenectRaw11Bit,       // fakenect/NYU raw dump: "P5 640 480 65535" header, LITTLE-endian samples
};

struct DepthFileSpec {
  DepthFileFormat format = DepthFileFormat::kMillimetres;
  double units_per_metre = 1000.0;      // kUnitsPerMetre only
  std::uint16_t extra_no_reading = 0;   // a second "no reading" value besides 0 (ESANet: 65535); 0 = none
  DepthEncoding raw_encoding = DepthEncoding::kinectRaw();  // kFakenectRaw11Bit only
};

// Reads a depth file into millimetres (or raw 11-bit for kFakenectRaw11Bit). Throws std::runtime_error
// naming the file and what is wrong with it.
DepthImage readDepthFile(const std::string& path, const DepthFileSpec& spec, const CameraIntrinsics& intrinsics);

// Writes a frame of raw 11-bit samples in fakenect's d-*.pgm layout (little-endian samples).
void writeFakenectDepth(const std::string& path, const DepthImage& raw_frame);

}  // namespace poleguard
