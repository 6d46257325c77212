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
  const CalibrationMask border = mask;
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u)
      if (border.masked[static_cast<std::size_t>(v) * w + u])
        for (int dv = -1; dv <= 1; ++dv)
          for (int du = -1; du <= 1; ++du) {
            const int uu = u + du, vv = v + dv;
            if (uu >= 0 && uu < w && vv >= 0 && vv < h) mask.masked[static_cast<std::size_t>(vv) * w + uu] = 1;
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
    : params_(params), plane_(plane.normalised()), mask_(std::move(mask)), masked_count_(mask_.maskedCount()),
      vector_path_(bestVectorPath()) {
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
    // In cells rather than metres, which saves the hot loop a multiplication.
    const double inverse_cell = 1.0 / params_.grid.cell_size_m;
    linear(ground.forward * inverse_cell, v, &r.forward0, &r.forward_du);
    linear(ground.left * inverse_cell, v, &r.left0, &r.left_du);
  }
  column_index_.resize(frame.width);
  for (int u = 0; u < frame.width; ++u) column_index_[u] = static_cast<float>(u);
  invalid_.assign(frame.width + 2 * kMaxLanes, 0);
  changed_.assign(frame.width + 64, 0);
  // Three rows in use and a fourth of valid, outside-the-grid pixels for the image's edges.
  key_ring_.assign(4 * static_cast<std::size_t>(frame.width),
                   params_.grid.numCells() * kNumPixelClassSlots + static_cast<std::int32_t>(PixelClass::kFloor));
  prepared_intrinsics_ = k;
  prepared_width_ = frame.width;
}

namespace {

// The per-pixel work is written once with GCC/Clang vector extensions (the auto-vectoriser gives up
// on it easily) for a lane count N, and compiled twice: N = 4 for any x86-64 (SSE2) or ARM64 (NEON)
// CPU, and N = 8 for CPUs with AVX2, chosen at run time. No FMA is enabled in either and the build
// does not contract a * b + c, so both give bit-identical results.
template <int N>
struct VectorTypes;
// GCC ignores vector_size on a type that depends on a template parameter, so each width is spelt out.
template <>
struct VectorTypes<4> {
  using f32 = float __attribute__((vector_size(16)));
  using i32 = std::int32_t __attribute__((vector_size(16)));
  using u16 = std::uint16_t __attribute__((vector_size(8)));
  using u8 = std::uint8_t __attribute__((vector_size(4)));
  using i16 = std::int16_t __attribute__((vector_size(8)));
  using i8 = std::int8_t __attribute__((vector_size(4)));
};
template <>
struct VectorTypes<8> {
  using f32 = float __attribute__((vector_size(32)));
  using i32 = std::int32_t __attribute__((vector_size(32)));
  using u16 = std::uint16_t __attribute__((vector_size(16)));
  using u8 = std::uint8_t __attribute__((vector_size(8)));
  using i16 = std::int16_t __attribute__((vector_size(16)));
  using i8 = std::int8_t __attribute__((vector_size(8)));
};

template <int N>
struct Lanes : VectorTypes<N> {
  using f32 = typename VectorTypes<N>::f32;
  using i32 = typename VectorTypes<N>::i32;

  template <typename V, typename T>
  static inline __attribute__((always_inline)) V load(const T* p) {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  static inline __attribute__((always_inline)) i32 select(i32 mask, i32 a, i32 b) { return (mask & a) | (~mask & b); }
  static inline __attribute__((always_inline)) f32 select(i32 mask, f32 a, f32 b) { return (f32)select(mask, (i32)a, (i32)b); }
  static inline __attribute__((always_inline)) f32 splat(float x) { return f32{} + x; }
  static inline __attribute__((always_inline)) i32 splat(std::int32_t x) { return i32{} + x; }
};

struct RowInputs {
  const std::uint16_t* samples;
  const std::uint8_t* masked;
  const float* column;
  int width;
  // h = z * (height0 + height_du * u) + offset; likewise for the ground coordinates, in cells.
  float height0, height_du, forward0, forward_du, left0, left_du, offset;
  float tau, tau_h, min_depth, max_depth;
  float slope, inverse_offset;  // raw 11-bit only
  float x_min, y_min, num_x, num_y;  // grid edges and size in cells
  float row_key_stride;  // num_y * kNumPixelClassSlots: the key step from one grid row (ix) to the next
  std::int32_t outside_key;
};

constexpr auto kClassMask = std::int32_t{kNumPixelClassSlots - 1};

// Zero-extends N mask bytes to N 32-bit lanes. Going through 16 bits keeps GCC 12 from turning the
// conversion into one insert per lane.
template <int N>
inline __attribute__((always_inline)) typename Lanes<N>::i32 widenBytes(const std::uint8_t* p) {
  using L = Lanes<N>;
  return __builtin_convertvector(
      __builtin_convertvector(L::template load<typename L::u8>(p), typename L::u16), typename L::i32);
}

// Keys of N pixels starting at column u: cell * kNumPixelClassSlots + class, where the extra cell
// num_cells collects invalid pixels and pixels outside the grid.
template <int N, bool kRaw>
inline __attribute__((always_inline)) typename Lanes<N>::i32 classifyLanes(const RowInputs& in,
                                                                            const std::uint16_t* samples,
                                                                            const std::uint8_t* masked,
                                                                            const float* column) {
  using L = Lanes<N>;
  using f32 = typename L::f32;
  using i32 = typename L::i32;
  const f32 sample = __builtin_convertvector(L::template load<typename L::u16>(samples), f32);
  const f32 u_f = L::template load<f32>(column);

  f32 z;
  i32 valid;
  if constexpr (kRaw) {
    const f32 inverse_depth = sample * in.slope + in.inverse_offset;
    const i32 has_depth = (sample < float(DepthEncoding::kRawNoReading)) & (inverse_depth > 0.0f);
    // Pixels without depth divide by 1 instead: their lanes are discarded below.
    z = L::splat(1.0f) / L::select(has_depth, inverse_depth, L::splat(1.0f));
    valid = has_depth & (z >= in.min_depth) & (z <= in.max_depth);
  } else {
    z = sample * 0.001f;
    valid = (z >= in.min_depth) & (z <= in.max_depth);
  }
  const f32 h = z * (in.height0 + in.height_du * u_f) + in.offset;
  // Grid coordinates in cells: the row coefficients already include 1 / cell size.
  const f32 x_cells = z * (in.forward0 + in.forward_du * u_f) - in.x_min;
  const f32 y_cells = z * (in.left0 + in.left_du * u_f) - in.y_min;
  const i32 in_grid = valid & (x_cells >= 0.0f) & (x_cells < in.num_x) & (y_cells >= 0.0f) & (y_cells < in.num_y);
  // Lanes outside the grid are zeroed (all bits clear is 0.0f) so that every conversion is in range.
  const f32 ix = __builtin_convertvector(__builtin_convertvector((f32)((i32)x_cells & in_grid), i32), f32);
  const i32 iy = __builtin_convertvector((f32)((i32)y_cells & in_grid), i32);
  const i32 cell_key = __builtin_convertvector(ix * in.row_key_stride, i32) + iy * kNumPixelClassSlots;

  // With masks of -1: below floor 5, floor 5 - 3 = 2, obstacle 2 + 1 = 3, pass-under 3 + 1 = 4.
  static_assert(int(PixelClass::kBelowFloor) == 5 && int(PixelClass::kFloor) == 2 &&
                int(PixelClass::kObstacle) == 3 && int(PixelClass::kPassUnder) == 4);
  const i32 valid_class = 5 + ((h >= -in.tau) & -3) - (h > in.tau) - (h > in.tau_h);
  // The mask holds 0 or 1, which are kNoReading and kNoReadingMasked.
  static_assert(int(PixelClass::kNoReading) == 0 && int(PixelClass::kNoReadingMasked) == 1);
  const i32 invalid_class = widenBytes<N>(masked);
  return (((cell_key - in.outside_key) & in_grid) + in.outside_key) + L::select(valid, valid_class, invalid_class);
}

template <int N, bool kRaw>
inline __attribute__((always_inline)) void classifyRow(const RowInputs& in, std::int32_t* keys) {
  int u = 0;
  for (; u + N <= in.width; u += N) {
    const auto k = classifyLanes<N, kRaw>(in, in.samples + u, in.masked + u, in.column + u);
    std::memcpy(keys + u, &k, sizeof k);
  }
  if (u == in.width) return;
  // The last partial group goes through the same code on padded copies.
  const int rest = in.width - u;
  std::uint16_t samples[N] = {};
  std::uint8_t masked[N] = {};
  float column[N] = {};
  std::memcpy(samples, in.samples + u, rest * sizeof(std::uint16_t));
  std::memcpy(masked, in.masked + u, rest);
  std::memcpy(column, in.column + u, rest * sizeof(float));
  const auto k = classifyLanes<N, kRaw>(in, samples, masked, column);
  std::memcpy(keys + u, &k, rest * sizeof(std::int32_t));
}

// Turns floor pixels with an unmasked invalid pixel among their 8 neighbours into pole pixels.
// `invalid` has room for width + 2 * N entries; entries outside [N, N + width) stay 0.
template <int N>
inline __attribute__((always_inline)) void markPoles(const std::int32_t* above, std::int32_t* row,
                                                    const std::int32_t* below, int width, std::int32_t* invalid) {
  using L = Lanes<N>;
  using i32 = typename L::i32;
  constexpr auto kNoReading = std::int32_t(PixelClass::kNoReading);
  constexpr auto kToPole = std::int32_t(PixelClass::kPoleFloor) - std::int32_t(PixelClass::kFloor);
  std::int32_t* column_invalid = invalid + N;
  const int whole = width - width % N;
  for (int u = 0; u < whole; u += N) {
    const i32 a = L::template load<i32>(above + u), r = L::template load<i32>(row + u),
              b = L::template load<i32>(below + u);
    const i32 any = ((a & kClassMask) == kNoReading) | ((r & kClassMask) == kNoReading) |
                    ((b & kClassMask) == kNoReading);
    std::memcpy(column_invalid + u, &any, sizeof any);
  }
  for (int u = whole; u < width; ++u)
    column_invalid[u] = -static_cast<std::int32_t>(((above[u] & kClassMask) == kNoReading) |
                                                   ((row[u] & kClassMask) == kNoReading) |
                                                   ((below[u] & kClassMask) == kNoReading));
  for (int u = 0; u < whole; u += N) {
    const i32 near = L::template load<i32>(column_invalid + u - 1) | L::template load<i32>(column_invalid + u) |
                     L::template load<i32>(column_invalid + u + 1);
    i32 r = L::template load<i32>(row + u);
    r += near & ((r & kClassMask) == std::int32_t(PixelClass::kFloor)) & kToPole;
    std::memcpy(row + u, &r, sizeof r);
  }
  for (int u = whole; u < width; ++u) {
    const bool near = column_invalid[u - 1] | column_invalid[u] | column_invalid[u + 1];
    if (near && (row[u] & kClassMask) == std::int32_t(PixelClass::kFloor)) row[u] += kToPole;
  }
}

// Flags (nonzero byte) where a key differs from its left neighbour; changed[0] is set. The
// narrowing goes through 16 bits, which GCC 12 turns into packs instead of one extract per lane.
template <int N>
inline __attribute__((always_inline)) void flagChanges(const std::int32_t* keys, int width, std::uint8_t* changed) {
  using L = Lanes<N>;
  using i32 = typename L::i32;
  changed[0] = 1;
  int u = 1;
  for (; u + N <= width; u += N) {
    const i32 differs = L::template load<i32>(keys + u) != L::template load<i32>(keys + u - 1);
    const auto bytes = __builtin_convertvector(__builtin_convertvector(differs, typename L::i16), typename L::i8);
    std::memcpy(changed + u, &bytes, sizeof bytes);
  }
  for (; u < width; ++u) changed[u] = keys[u] != keys[u - 1];
}

// Adds each run of equal keys to its counter. Runs are long (neighbouring pixels mostly share a cell
// and a class): the change flags are packed into one bit a pixel, 64 pixels a word, so that the scan
// takes one branch per change and one per 64 pixels. `changed` must be readable in whole 8-byte
// words past the row.
inline __attribute__((always_inline)) void countRuns(const std::int32_t* keys, const std::uint8_t* changed, int width, std::uint32_t* counts) {
  std::int32_t run_key = keys[0];
  int run_start = 0;
  for (int block = 0; block < width; block += 64) {
    std::uint64_t bits = 0;
    for (int byte = 0; byte < 64 && block + byte < width; byte += 8) {
      std::uint64_t word;
      std::memcpy(&word, changed + block + byte, sizeof word);
      // One bit per byte: byte i's low bit lands in bit 56 + i, then shifts down to bit i.
      const std::uint64_t packed = ((word & 0x0101010101010101ULL) * 0x0102040810204080ULL) >> 56;
      bits |= packed << byte;
    }
    if (block + 64 > width) bits &= (std::uint64_t{1} << (width - block)) - 1;
    if (block == 0) bits &= ~std::uint64_t{1};
    while (bits != 0) {
      const int u = block + __builtin_ctzll(bits);
      bits &= bits - 1;
      counts[run_key] += static_cast<std::uint32_t>(u - run_start);
      run_key = keys[u];
      run_start = u;
    }
  }
  counts[run_key] += static_cast<std::uint32_t>(width - run_start);
}

}  // namespace

// All that the row loop needs, gathered so that one function per instruction set can run it.
struct ObstacleDetector::FramePass {
  RowInputs in;
  const DepthImage* frame;
  const std::vector<RowCoefficients>* rows;
  std::int32_t* key_ring;        // 3 rows in use + 1 row of valid outside-grid pixels
  std::int32_t* invalid;         // width + 2 * kMaxLanes
  std::uint8_t* changed;         // width + 64
  std::uint32_t* counts;
  PixelClass* classes;           // or nullptr
  bool raw;
};

namespace {

template <int N>
inline __attribute__((always_inline)) void runFramePass(const ObstacleDetector::FramePass& pass) {
  const int width = pass.in.width, height = pass.frame->height;
  RowInputs in = pass.in;
  auto key_row = [&](int v) __attribute__((always_inline)) { return pass.key_ring + static_cast<std::size_t>(v % 3) * width; };
  const std::int32_t* outside_row = pass.key_ring + 3 * static_cast<std::size_t>(width);
  auto classify = [&](int v) __attribute__((always_inline)) {
    const std::size_t offset = static_cast<std::size_t>(v) * width;
    in.samples = pass.frame->pixels.data() + offset;
    in.masked = pass.in.masked + offset;
    const auto& r = (*pass.rows)[v];
    in.height0 = r.height0;
    in.height_du = r.height_du;
    in.forward0 = r.forward0;
    in.forward_du = r.forward_du;
    in.left0 = r.left0;
    in.left_du = r.left_du;
    if (pass.raw) classifyRow<N, true>(in, key_row(v));
    else classifyRow<N, false>(in, key_row(v));
  };
  auto finish = [&](int v) __attribute__((always_inline)) {
    std::int32_t* keys = key_row(v);
    markPoles<N>(v > 0 ? key_row(v - 1) : outside_row, keys, v + 1 < height ? key_row(v + 1) : outside_row, width,
                 pass.invalid + (ObstacleDetector::kMaxLanes - N));
    flagChanges<N>(keys, width, pass.changed);
    countRuns(keys, pass.changed, width, pass.counts);
    if (pass.classes) {
      PixelClass* dst = pass.classes + static_cast<std::size_t>(v) * width;
      for (int u = 0; u < width; ++u) dst[u] = static_cast<PixelClass>(keys[u] & kClassMask);
    }
  };
  // Row v is final once row v + 1 is classified (poles look one row up and down).
  for (int v = 0; v < height; ++v) {
    classify(v);
    if (v > 0) finish(v - 1);
  }
  finish(height - 1);
}

void runFramePassBaseline(const ObstacleDetector::FramePass& pass) { runFramePass<4>(pass); }

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define POLEGUARD_HAVE_AVX2_PATH 1
__attribute__((target("avx2"))) void runFramePassAvx2(const ObstacleDetector::FramePass& pass) {
  runFramePass<8>(pass);
}
#endif

}  // namespace

ObstacleDetector::VectorPath ObstacleDetector::bestVectorPath() {
#ifdef POLEGUARD_HAVE_AVX2_PATH
  if (__builtin_cpu_supports("avx2")) return VectorPath::kAvx2;
#endif
  return VectorPath::kBaseline;
}

std::vector<ObstacleDetector::VectorPath> ObstacleDetector::availableVectorPaths() {
  std::vector<VectorPath> paths{VectorPath::kBaseline};
  if (bestVectorPath() == VectorPath::kAvx2) paths.push_back(VectorPath::kAvx2);
  return paths;
}

void ObstacleDetector::setVectorPath(VectorPath path) {
  const auto available = availableVectorPaths();
  if (std::find(available.begin(), available.end(), path) == available.end())
    throw std::invalid_argument(std::string("this CPU cannot run the ") + toString(path) + " path");
  vector_path_ = path;
}

const char* toString(ObstacleDetector::VectorPath path) {
  switch (path) {
    case ObstacleDetector::VectorPath::kBaseline: return "baseline (4 lanes)";
    case ObstacleDetector::VectorPath::kAvx2: return "avx2 (8 lanes)";
  }
  return "unknown";
}

void ObstacleDetector::detect(const DepthImage& frame, FrameDetection& out, std::vector<PixelClass>* classes) {
  if (!mask_.matches(frame.width, frame.height))
    throw std::invalid_argument("frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                " but the calibration mask is " + std::to_string(mask_.width) + "x" +
                                std::to_string(mask_.height));
  if (frame.pixels.size() != frame.pixelCount()) throw std::invalid_argument("frame pixel buffer has the wrong size");
  prepare(frame);
  const auto& g = params_.grid;
  out.grid = g;
  out.num_cells = g.numCells();
  out.counts.assign(static_cast<std::size_t>(out.num_cells + 1) * kNumPixelClassSlots, 0);
  out.num_pixels = frame.width * frame.height;
  if (classes) classes->resize(frame.pixelCount());

  FramePass pass{};
  RowInputs& in = pass.in;
  in.masked = mask_.masked.data();
  in.column = column_index_.data();
  in.width = frame.width;
  in.offset = static_cast<float>(plane_.offset);
  in.tau = static_cast<float>(params_.floor_tolerance_m);
  in.tau_h = static_cast<float>(params_.max_obstacle_height_m);
  in.min_depth = static_cast<float>(params_.min_depth_m);
  in.max_depth = static_cast<float>(params_.max_depth_m);
  in.slope = frame.encoding.raw_inverse_depth_slope;
  in.inverse_offset = frame.encoding.raw_inverse_depth_offset;
  in.x_min = static_cast<float>(g.x_min_m / g.cell_size_m);
  in.y_min = static_cast<float>(g.y_min_m / g.cell_size_m);
  in.num_x = static_cast<float>(g.numX());
  in.num_y = static_cast<float>(g.numY());
  in.row_key_stride = static_cast<float>(g.numY() * kNumPixelClassSlots);
  in.outside_key = out.num_cells * kNumPixelClassSlots;
  pass.frame = &frame;
  pass.rows = &rows_;
  pass.key_ring = key_ring_.data();
  pass.invalid = invalid_.data();
  pass.changed = changed_.data();
  pass.counts = out.counts.data();
  pass.classes = classes ? classes->data() : nullptr;
  pass.raw = frame.encoding.format == DepthFormat::kRaw11Bit;
#ifdef POLEGUARD_HAVE_AVX2_PATH
  switch (vector_path_) {
    case VectorPath::kAvx2: runFramePassAvx2(pass); break;
    case VectorPath::kBaseline: runFramePassBaseline(pass); break;
  }
#else
  runFramePassBaseline(pass);
#endif

  out.num_invalid_unmasked = static_cast<int>(out.countOutsideGrid(PixelClass::kNoReading));
  out.num_invalid = out.num_invalid_unmasked + static_cast<int>(out.countOutsideGrid(PixelClass::kNoReadingMasked));
  out.num_masked = masked_count_;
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
