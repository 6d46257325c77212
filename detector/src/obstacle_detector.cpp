#include "poleguard/detector/obstacle_detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

namespace poleguard {

int GridGeometry::numX() const { return static_cast<int>(std::lround((x_max_m - x_min_m) / cell_size_m)); }
int GridGeometry::numY() const { return static_cast<int>(std::lround((y_max_m - y_min_m) / cell_size_m)); }

std::optional<int> GridGeometry::cellIndex(double x, double y) const {
  const double fx = std::floor((x - x_min_m) / cell_size_m);
  const double fy = std::floor((y - y_min_m) / cell_size_m);
  if (!(fx >= 0.0 && fx < numX() && fy >= 0.0 && fy < numY())) return std::nullopt;
  return static_cast<int>(fx) * numY() + static_cast<int>(fy);
}

Eigen::Vector2d GridGeometry::cellCentre(int index) const {
  const int ix = index / numY();
  const int iy = index % numY();
  return {x_min_m + (ix + 0.5) * cell_size_m, y_min_m + (iy + 0.5) * cell_size_m};
}

CalibrationMask CalibrationMask::none(int width, int height) {
  return {width, height, std::vector<std::uint8_t>(static_cast<std::size_t>(width) * height, 0)};
}

CalibrationMask CalibrationMask::fromFrames(const std::vector<DepthImage>& frames, int dilation_px,
                                            double min_depth_m, double max_depth_m) {
  if (frames.empty()) throw std::invalid_argument("a calibration mask needs at least one frame");
  const int w = frames.front().width, h = frames.front().height;
  std::vector<std::uint8_t> invalid(static_cast<std::size_t>(w) * h, 0);
  for (const auto& frame : frames) {
    if (frame.width != w || frame.height != h)
      throw std::invalid_argument("calibration frames differ in size");
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u) {
        const double z = frame.metresAt(u, v);
        if (!(z >= min_depth_m && z <= max_depth_m)) invalid[static_cast<std::size_t>(v) * w + u] = 1;
      }
  }
  CalibrationMask mask = none(w, h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      if (!invalid[static_cast<std::size_t>(v) * w + u]) continue;
      for (int dv = -dilation_px; dv <= dilation_px; ++dv)
        for (int du = -dilation_px; du <= dilation_px; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu >= 0 && uu < w && vv >= 0 && vv < h) mask.masked[static_cast<std::size_t>(vv) * w + uu] = 1;
        }
    }
  return mask;
}

int CalibrationMask::maskedCount() const {
  return static_cast<int>(std::count(masked.begin(), masked.end(), std::uint8_t{1}));
}

std::vector<std::uint8_t> cellFlags(const FrameDetection& d, int min_obstacle_points) {
  std::vector<std::uint8_t> flags(static_cast<std::size_t>(d.num_cells), 0);
  const auto threshold = static_cast<std::uint32_t>(std::max(1, min_obstacle_points));
  for (int cell = 0; cell < d.num_cells; ++cell) {
    std::uint8_t f = 0;
    if (d.count(cell, PixelClass::kObstacle) >= threshold) f |= kCellObstacle;
    if (d.count(cell, PixelClass::kPoleFloor) > 0) f |= kCellPole;
    if (d.count(cell, PixelClass::kFloor) + d.count(cell, PixelClass::kPoleFloor) > 0) f |= kCellFloor;
    if (d.count(cell, PixelClass::kPassUnder) > 0) f |= kCellPassUnder;
    if (d.count(cell, PixelClass::kBelowFloor) > 0) f |= kCellBelowFloor;
    flags[cell] = f;
  }
  return flags;
}

ObstacleDetector::ObstacleDetector(DetectorParams params, GroundPlane plane, CalibrationMask mask)
    : params_(params), plane_(plane.normalised()), mask_(std::move(mask)) {
  if (params_.grid.numCells() <= 0) throw std::invalid_argument("the grid has no cells");
}

void ObstacleDetector::setPlane(const GroundPlane& plane) {
  plane_ = plane.normalised();
  prepared_intrinsics_.reset();
}

void ObstacleDetector::prepare(const DepthImage& frame) {
  const auto& k = frame.intrinsics;
  if (prepared_intrinsics_ && prepared_width_ == frame.width && int(rows_.size()) == frame.height &&
      prepared_intrinsics_->fx == k.fx && prepared_intrinsics_->fy == k.fy && prepared_intrinsics_->cx == k.cx &&
      prepared_intrinsics_->cy == k.cy)
    return;
  const GroundFrame ground(plane_);
  // The ray of pixel (u, v) is ((u - cx)/fx, (v - cy)/fy, 1); its dot product with any fixed vector a
  // is linear in u along a row: a . ray = (a_y (v - cy)/fy + a_z - a_x cx/fx) + (a_x/fx) u.
  auto linear = [&](const Eigen::Vector3d& a, int v, float* at0, float* per_u) {
    *at0 = static_cast<float>(a.y() * (v - k.cy) / k.fy + a.z() - a.x() * k.cx / k.fx);
    *per_u = static_cast<float>(a.x() / k.fx);
  };
  rows_.resize(frame.height);
  for (int v = 0; v < frame.height; ++v) {
    auto& r = rows_[v];
    linear(plane_.normal, v, &r.height0, &r.height_du);
    // Ground coordinates of a point p are forward . (p - origin) = forward . p since origin lies along
    // the normal, which is perpendicular to forward and left.
    linear(ground.forward, v, &r.forward0, &r.forward_du);
    linear(ground.left, v, &r.left0, &r.left_du);
  }
  column_index_.resize(frame.width);
  for (int u = 0; u < frame.width; ++u) column_index_[u] = static_cast<float>(u);
  near_invalid_.assign(frame.width + 2, 0);
  class_ring_.assign(3 * static_cast<std::size_t>(frame.width), 0);
  key_ring_.assign(3 * static_cast<std::size_t>(frame.width), 0);
  prepared_intrinsics_ = k;
  prepared_width_ = frame.width;
}

template <DepthFormat kFormat>
void ObstacleDetector::classifyRow(const DepthImage& frame, int v, std::uint8_t* classes,
                                   std::uint32_t* keys) const {
  const int width = frame.width;
  const std::uint16_t* samples = frame.pixels.data() + static_cast<std::size_t>(v) * width;
  const std::uint8_t* masked = mask_.masked.data() + static_cast<std::size_t>(v) * width;
  const RowCoefficients r = rows_[v];
  const float* column = column_index_.data();

  const float offset = static_cast<float>(plane_.offset);
  const float tau = static_cast<float>(params_.floor_tolerance_m);
  const float tau_h = static_cast<float>(params_.max_obstacle_height_m);
  const float min_depth = static_cast<float>(params_.min_depth_m);
  const float max_depth = static_cast<float>(params_.max_depth_m);
  const float slope = frame.encoding.raw_inverse_depth_slope;
  const float inverse_offset = frame.encoding.raw_inverse_depth_offset;
  const auto& g = params_.grid;
  const float inverse_cell = static_cast<float>(1.0 / g.cell_size_m);
  const float x_min = static_cast<float>(g.x_min_m), y_min = static_cast<float>(g.y_min_m);
  const int num_y = g.numY();
  const float num_x_f = static_cast<float>(g.numX()), num_y_f = static_cast<float>(num_y);
  const std::uint32_t outside_key = static_cast<std::uint32_t>(g.numCells()) * kNumPixelClassSlots;

  for (int u = 0; u < width; ++u) {
    const float sample = static_cast<float>(samples[u]);
    float z;
    bool valid;
    if constexpr (kFormat == DepthFormat::kRaw11Bit) {
      const float inverse_depth = sample * slope + inverse_offset;
      z = 1.0f / inverse_depth;
      valid = (sample < float(DepthEncoding::kRawNoReading)) & (inverse_depth > 0.0f);
    } else {
      z = sample * 0.001f;
      valid = true;
    }
    valid = valid & (z >= min_depth) & (z <= max_depth);
    const float u_f = column[u];
    const float h = z * (r.height0 + r.height_du * u_f) + offset;
    const float x_cells = (z * (r.forward0 + r.forward_du * u_f) - x_min) * inverse_cell;
    const float y_cells = (z * (r.left0 + r.left_du * u_f) - y_min) * inverse_cell;
    const bool in_grid = valid & (x_cells >= 0.0f) & (x_cells < num_x_f) & (y_cells >= 0.0f) & (y_cells < num_y_f);
    // Clamp before converting so that out-of-grid and NaN values convert safely (max(0, NaN) is 0).
    const int ix = static_cast<int>(std::min(std::max(0.0f, x_cells), num_x_f - 1.0f));
    const int iy = static_cast<int>(std::min(std::max(0.0f, y_cells), num_y_f - 1.0f));

    const std::uint8_t valid_class = std::abs(h) <= tau ? std::uint8_t(PixelClass::kFloor)
                                     : h > tau_h        ? std::uint8_t(PixelClass::kPassUnder)
                                     : h > tau          ? std::uint8_t(PixelClass::kObstacle)
                                                        : std::uint8_t(PixelClass::kBelowFloor);
    const std::uint8_t invalid_class = masked[u] ? std::uint8_t(PixelClass::kNoReadingMasked)
                                                 : std::uint8_t(PixelClass::kNoReading);
    const std::uint8_t c = valid ? valid_class : invalid_class;
    const std::uint32_t cell_key = static_cast<std::uint32_t>(ix * num_y + iy) * kNumPixelClassSlots;
    classes[u] = c;
    keys[u] = (in_grid ? cell_key : outside_key) + c;
  }
}

void ObstacleDetector::markPolesAndCount(const std::uint8_t* above, std::uint8_t* row, const std::uint8_t* below,
                                         std::uint32_t* keys, std::uint32_t* counts) {
  const int width = prepared_width_;
  constexpr auto kNoReading = std::uint8_t(PixelClass::kNoReading);
  // near_invalid_[u + 1]: column u of the three rows holds an unmasked invalid pixel.
  std::uint8_t* column_invalid = near_invalid_.data() + 1;
  for (int u = 0; u < width; ++u)
    column_invalid[u] = (row[u] == kNoReading) | (above && above[u] == kNoReading) | (below && below[u] == kNoReading);
  constexpr auto kFloor = std::uint8_t(PixelClass::kFloor);
  constexpr std::uint8_t kToPole = std::uint8_t(PixelClass::kPoleFloor) - kFloor;
  for (int u = 0; u < width; ++u) {
    const bool pole = (row[u] == kFloor) & (column_invalid[u - 1] | column_invalid[u] | column_invalid[u + 1]);
    row[u] = static_cast<std::uint8_t>(row[u] + (pole ? kToPole : 0));
    keys[u] += pole ? kToPole : 0;
  }
  // Neighbouring pixels mostly share a cell and a class: count runs of equal keys.
  std::uint32_t run_key = keys[0];
  int run_start = 0;
  for (int u = 1; u < width; ++u) {
    if (keys[u] != run_key) {
      counts[run_key] += static_cast<std::uint32_t>(u - run_start);
      run_key = keys[u];
      run_start = u;
    }
  }
  counts[run_key] += static_cast<std::uint32_t>(width - run_start);
}

void ObstacleDetector::detect(const DepthImage& frame, FrameDetection& out, std::vector<PixelClass>* classes) {
  if (!mask_.matches(frame.width, frame.height))
    throw std::invalid_argument("frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                " but the calibration mask is " + std::to_string(mask_.width) + "x" +
                                std::to_string(mask_.height));
  if (frame.pixels.size() != frame.pixelCount()) throw std::invalid_argument("frame pixel buffer has the wrong size");
  prepare(frame);
  const int width = frame.width, height = frame.height;
  const auto& g = params_.grid;
  out.grid = g;
  out.num_cells = g.numCells();
  out.counts.assign(static_cast<std::size_t>(out.num_cells + 1) * kNumPixelClassSlots, 0);
  out.num_pixels = width * height;
  if (classes) classes->resize(frame.pixelCount());

  auto class_row = [&](int v) { return class_ring_.data() + static_cast<std::size_t>(v % 3) * width; };
  auto key_row = [&](int v) { return key_ring_.data() + static_cast<std::size_t>(v % 3) * width; };
  auto classify = [&](int v) {
    if (frame.encoding.format == DepthFormat::kRaw11Bit)
      classifyRow<DepthFormat::kRaw11Bit>(frame, v, class_row(v), key_row(v));
    else
      classifyRow<DepthFormat::kMillimetres>(frame, v, class_row(v), key_row(v));
  };
  auto finish = [&](int v) {
    markPolesAndCount(v > 0 ? class_row(v - 1) : nullptr, class_row(v), v + 1 < height ? class_row(v + 1) : nullptr,
                      key_row(v), out.counts.data());
    if (classes)
      std::memcpy(classes->data() + static_cast<std::size_t>(v) * width, class_row(v), static_cast<std::size_t>(width));
  };
  // Row v is final once row v + 1 is classified (poles look one row up and down).
  for (int v = 0; v < height; ++v) {
    classify(v);
    if (v > 0) finish(v - 1);
  }
  finish(height - 1);

  out.num_invalid_unmasked = static_cast<int>(out.countOutsideGrid(PixelClass::kNoReading));
  out.num_invalid = out.num_invalid_unmasked + static_cast<int>(out.countOutsideGrid(PixelClass::kNoReadingMasked));
  out.num_masked = mask_.maskedCount();
}

FrameDetection detectObstaclesLiteral(const DepthImage& frame, const DetectorParams& params,
                                      const GroundPlane& plane, const CalibrationMask& mask) {
  const int w = frame.width, h = frame.height;
  const auto& g = params.grid;
  FrameDetection out;
  out.grid = g;
  out.num_cells = g.numCells();
  out.counts.assign(static_cast<std::size_t>(out.num_cells + 1) * kNumPixelClassSlots, 0);
  out.num_pixels = w * h;
  out.num_masked = mask.maskedCount();

  // Plane as n . p + d = 0 with n not necessarily unit: eq. 4 divides by |n|.
  const Eigen::Vector3d n = plane.normal;
  const double d = plane.offset;
  const GroundFrame ground(plane.normalised());
  std::vector<PixelClass> classes(static_cast<std::size_t>(w) * h);
  std::vector<Eigen::Vector3d> projected(static_cast<std::size_t>(w) * h, Eigen::Vector3d::Zero());

  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      const double z = frame.metresAt(u, v);
      if (!(z >= params.min_depth_m && z <= params.max_depth_m)) {
        classes[i] = mask.masked[i] ? PixelClass::kNoReadingMasked : PixelClass::kNoReading;
        continue;
      }
      const Eigen::Vector3d p = deproject(u, v, z, frame.intrinsics);
      const double height = (n.dot(p) + d) / n.norm();                   // eq. 4, corrected
      const Eigen::Vector3d on_floor = p - height * n / n.norm();        // eq. 5-7
      projected[i] = on_floor;
      if (std::abs(height) <= params.floor_tolerance_m) classes[i] = PixelClass::kFloor;
      else if (height > params.max_obstacle_height_m) classes[i] = PixelClass::kPassUnder;
      else if (height > params.floor_tolerance_m) classes[i] = PixelClass::kObstacle;
      else classes[i] = PixelClass::kBelowFloor;
    }

  // Infinite poles: every invalid (unmasked) pixel turns its floor neighbours into pole pixels.
  std::vector<PixelClass> final_classes = classes;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      if (classes[static_cast<std::size_t>(v) * w + u] != PixelClass::kNoReading) continue;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) {
          const int uu = u + du, vv = v + dv;
          if (uu < 0 || uu >= w || vv < 0 || vv >= h) continue;
          const std::size_t j = static_cast<std::size_t>(vv) * w + uu;
          if (classes[j] == PixelClass::kFloor) final_classes[j] = PixelClass::kPoleFloor;
        }
    }

  for (std::size_t i = 0; i < final_classes.size(); ++i) {
    const PixelClass c = final_classes[i];
    int cell = out.num_cells;
    if (c != PixelClass::kNoReading && c != PixelClass::kNoReadingMasked) {
      const Eigen::Vector3d q = ground.fromCamera(projected[i]);
      cell = g.cellIndex(q.x(), q.y()).value_or(out.num_cells);
    }
    ++out.counts[static_cast<std::size_t>(cell) * kNumPixelClassSlots + static_cast<int>(c)];
  }
  out.num_invalid_unmasked = static_cast<int>(out.countOutsideGrid(PixelClass::kNoReading));
  out.num_invalid = out.num_invalid_unmasked + static_cast<int>(out.countOutsideGrid(PixelClass::kNoReadingMasked));
  return out;
}

}  // namespace poleguard
