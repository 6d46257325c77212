#include "poleguard/common/depth_file.hpp"

#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace poleguard {

namespace {

cv::Mat readSixteenBit(const std::string& path) {
  cv::Mat image = cv::imread(path, cv::IMREAD_UNCHANGED);
  if (image.empty()) throw std::runtime_error(path + ": cannot be read as an image (missing or not PNG/PGM)");
  if (image.type() != CV_16UC1) {
    const int bits = image.depth() == CV_8U || image.depth() == CV_8S ? 8 : image.depth() == CV_32F || image.depth() == CV_32S ? 32 : 16;
    const std::string what = image.channels() >= 3 ? "a colour image (" + std::to_string(image.channels()) + " channels)"
                                                   : image.channels() == 2 ? "a grey image with alpha" : "a grey image";
    throw std::runtime_error(path + ": " + what + " of " + std::to_string(bits) +
                             "-bit samples, not a depth image (one channel of 16-bit samples, PNG or PGM)" +
                             (image.channels() >= 3 ? ": the colour frame beside the depth one?" : ""));
  }
  return image;
}

std::uint16_t byteSwapped(std::uint16_t v) { return static_cast<std::uint16_t>((v >> 8) | (v << 8)); }

}  // namespace

DepthImage readDepthFile(const std::string& path, const DepthFileSpec& spec, const CameraIntrinsics& intrinsics) {
  const cv::Mat image = readSixteenBit(path);
  DepthImage frame;
  frame.width = image.cols;
  frame.height = image.rows;
  frame.intrinsics = intrinsics;
  frame.encoding = spec.format == DepthFileFormat::kFakenectRaw11Bit ? spec.raw_encoding : DepthEncoding::millimetres();
  frame.pixels.resize(frame.pixelCount());
  std::size_t i = 0;
  for (int v = 0; v < image.rows; ++v) {
    const auto* row = image.ptr<std::uint16_t>(v);
    for (int u = 0; u < image.cols; ++u, ++i) {
      std::uint16_t sample = row[u];
      if (spec.extra_no_reading != 0 && sample == spec.extra_no_reading) {
        frame.pixels[i] = spec.format == DepthFileFormat::kFakenectRaw11Bit ? DepthEncoding::kRawNoReading : 0;
        continue;
      }
      switch (spec.format) {
        case DepthFileFormat::kMillimetres: break;
        case DepthFileFormat::kUnitsPerMetre: {
          const double mm = std::round(sample * 1000.0 / spec.units_per_metre);
          sample = static_cast<std::uint16_t>(std::min(mm, 65535.0));
          break;
        }
        case DepthFileFormat::kSunRotatedMillimetres:
          sample = static_cast<std::uint16_t>(((sample >> 3) | (sample << 13)) & 0xFFFF);
          break;
        case DepthFileFormat::kFakenectRaw11Bit:
          // OpenCV decodes PGM as big-endian; fakenect wrote host (little-endian) order.
          sample = byteSwapped(sample);
          if (sample > DepthEncoding::kRawNoReading)
            throw std::runtime_error(path + ": sample " + std::to_string(sample) + " at pixel (" + std::to_string(u) +
                                     ", " + std::to_string(v) + ") exceeds 11 bits; not a fakenect raw dump");
          break;
      }
      frame.pixels[i] = sample;
    }
  }
  return frame;
}

void writeFakenectDepth(const std::string& path, const DepthImage& raw_frame) {
  if (raw_frame.encoding.format != DepthFormat::kRaw11Bit)
    throw std::runtime_error(path + ": fakenect dumps hold raw 11-bit frames, this frame is " +
                             toString(raw_frame.encoding.format));
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot be opened for writing");
  out << "P5 " << raw_frame.width << " " << raw_frame.height << " 65535\n";
  out.write(reinterpret_cast<const char*>(raw_frame.pixels.data()),
            static_cast<std::streamsize>(raw_frame.pixels.size() * sizeof(std::uint16_t)));
  if (!out) throw std::runtime_error(path + ": write failed");
}

}  // namespace poleguard
