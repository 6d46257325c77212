// The calibration mask: pixels that give no reading on the clear floor, from calibration frames.
#include "poleguard/detector/obstacle_detector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace poleguard {

CalibrationMask CalibrationMask::none(int width, int height) {
  return {width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height, 0)};
}

CalibrationMask CalibrationMask::fromFrames(const std::vector<DepthImage>& frames, int dilation_px,
                                            double min_depth_m, double max_depth_m, double min_invalid_share) {
  if (frames.empty()) throw std::invalid_argument("a calibration mask needs at least one frame");
  if (!(min_invalid_share >= 0.0 && min_invalid_share <= 1.0))
    throw std::invalid_argument("the mask's share of frames with no reading must be in [0, 1]");
  const int w = frames.front().width, h = frames.front().height;
  std::vector<int> invalid_frames(static_cast<std::size_t>(w) * h, 0);
  for (const auto& frame : frames) {
    if (frame.width != w || frame.height != h)
      throw std::invalid_argument("calibration frames differ in size");
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const double z = frame.metresAt(u, v);
        if (!(z >= min_depth_m && z <= max_depth_m)) ++invalid_frames[static_cast<std::size_t>(v) * w + u];
      }
  }
  const int needed = std::max(1, static_cast<int>(std::ceil(min_invalid_share * static_cast<double>(frames.size()))));
  CalibrationMask persistent = none(w, h);
  for (std::size_t i = 0; i < invalid_frames.size(); ++i) persistent.masked[i] = invalid_frames[i] >= needed;
  return persistent.dilated(dilation_px);
}

CalibrationMask CalibrationMask::dilated(int px) const {
  CalibrationMask grown = *this;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      if (!masked[static_cast<std::size_t>(v) * width + u]) continue;
      for (int dv = -px; dv <= px; ++dv)
        for (int du = -px; du <= px; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu >= 0 && uu < width && vv >= 0 && vv < height) grown.masked[static_cast<std::size_t>(vv) * width + uu] = 1;
        }
    }
  return grown;
}

CalibrationMask CalibrationMask::borderFromFrames(const std::vector<DepthImage>& frames, double invalid_share,
                                                  double min_depth_m, double max_depth_m) {
  if (frames.empty()) throw std::invalid_argument("a calibration mask needs at least one frame");
  const int w = frames.front().width, h = frames.front().height;
  CalibrationMask mask = none(w, h);
  auto invalid = [&](const DepthImage& f, int u, int v) {
    const double z = f.metresAt(u, v);
    return !(z >= min_depth_m && z <= max_depth_m);
  };
  auto mostly_invalid = [&](int count, int total) { return count >= invalid_share * total; };
  // Walk in from each edge while the row or column is mostly invalid in every frame.
  auto row_invalid = [&](int v) {
    for (const auto& f : frames) {
      int n = 0;
      for (int u = 0; u < w; ++u) n += invalid(f, u, v);
      if (!mostly_invalid(n, w)) return false;
    }
    return true;
  };
  auto column_invalid = [&](int u) {
    for (const auto& f : frames) {
      int n = 0;
      for (int v = 0; v < h; ++v) n += invalid(f, u, v);
      if (!mostly_invalid(n, h)) return false;
    }
    return true;
  };
  auto mark_row = [&](int v) { std::fill_n(mask.masked.begin() + static_cast<std::ptrdiff_t>(v) * w, w, 1); };
  auto mark_column = [&](int u) {
    for (int v = 0; v < h; ++v) mask.masked[static_cast<std::size_t>(v) * w + u] = 1;
  };
  for (int v = 0; v < h && row_invalid(v); ++v) mark_row(v);
  for (int v = h - 1; v >= 0 && row_invalid(v); --v) mark_row(v);
  for (int u = 0; u < w && column_invalid(u); ++u) mark_column(u);
  for (int u = w - 1; u >= 0 && column_invalid(u); --u) mark_column(u);
  // One more pixel inwards: the border's edge flickers.
  return mask.dilated(1);
}

int CalibrationMask::maskedCount() const {
  return static_cast<int>(std::count(masked.begin(), masked.end(), std::uint8_t{1}));
}

}  // namespace poleguard
