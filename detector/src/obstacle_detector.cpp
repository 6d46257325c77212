// The detector's fast path: per-row tables from the plane and the encoding, the per-pixel passes
// (detector_kernels.inl, compiled for each instruction set), and detect(). The grid's cells are in
// grid_cells.cpp, the calibration mask in calibration_mask.cpp, the literal reference in
// detect_literal.cpp.
#include "poleguard/detector/obstacle_detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace poleguard {

namespace {
constexpr int kBitPlanesPerRow = 8;  // the pointers of detector_kernels::RowPlanes
constexpr int kPlaneRows = 4;        // three rows v % 3 and the edge row

// The work space planes_: kPlaneRows x kBitPlanesPerRow planes, each a row's words with a zero word
// before and after; then each row's any_pole_source word; then start_bits, with its zero words.
struct PlaneLayout {
  std::size_t plane_words;  // words + 2
  std::size_t planes() const { return kPlaneRows * kBitPlanesPerRow * plane_words; }
  std::size_t plane(int row, int i) const { return (static_cast<std::size_t>(row) * kBitPlanesPerRow + i) * plane_words + 1; }
  std::size_t anyPoleSource(int row) const { return planes() + row; }
  std::size_t startBits() const { return planes() + kPlaneRows + 1; }
  std::size_t size() const { return planes() + kPlaneRows + plane_words; }
};
PlaneLayout planeLayout(int words) { return {static_cast<std::size_t>(words) + 2}; }
}  // namespace

ObstacleDetector::ObstacleDetector(DetectorParams params, GroundPlane plane, CalibrationMask mask)
    : params_(params), plane_(plane.normalised()), mask_(std::move(mask)), masked_count_(mask_.maskedCount()),
      vector_path_(bestVectorPath()) {
  if (params_.grid.numCells() <= 0) throw std::invalid_argument("the grid has no cells");
  // Keys (cell * 8 + class) are 32-bit.
  if (params_.grid.numCells() >= (1 << 27)) throw std::invalid_argument("the grid has 2^27 cells or more");
  if (params_.pole_min_block_px != 1 && params_.pole_min_block_px != 3)
    throw std::invalid_argument("pole_min_block_px is " + std::to_string(params_.pole_min_block_px) +
                                "; it must be 1 (every invalid pixel) or 3 (a 3 x 3 block)");
}

void ObstacleDetector::setPlane(const GroundPlane& plane) {
  plane_ = plane.normalised();
  prepared_intrinsics_.reset();
  prepared_encoding_.reset();
}

void ObstacleDetector::prepareEncoding(const DepthEncoding& encoding) {
  if (prepared_encoding_ && prepared_encoding_->format == encoding.format &&
      prepared_encoding_->raw_inverse_depth_slope == encoding.raw_inverse_depth_slope &&
      prepared_encoding_->raw_inverse_depth_offset == encoding.raw_inverse_depth_offset && raw_rows_.size() == rows_.size())
    return;
  // Valid samples: depth within [min_depth, max_depth]. Depth is monotonic in the sample, so they
  // are one range (empty when first > second).
  const bool raw = encoding.format == DepthFormat::kRaw11Bit;
  const int last_sample = raw ? DepthEncoding::kRawNoReading - 1 : 65535;
  valid_samples_ = {1, 0};
  int num_valid = 0;
  for (int sample = 0; sample <= last_sample; ++sample) {
    const double z = encoding.toMetres(static_cast<std::uint16_t>(sample));
    if (!(z >= params_.min_depth_m && z <= params_.max_depth_m)) continue;
    if (num_valid++ == 0) valid_samples_.first = sample;
    valid_samples_.second = sample;
  }
  if (num_valid > 0 && num_valid != valid_samples_.second - valid_samples_.first + 1)
    throw std::invalid_argument("the depth encoding's valid samples are not one range");

  // Thresholds on height: -tau (at or above), tau and tau_h (above), and -drop (at or above), which
  // is -drop_depth - drop_depth_per_m z: z (n . ray) + d >= theta - k z <=> z (n . ray + k) + d >= theta,
  // the same test with k added to n . ray.
  const double theta[kThresholds] = {-params_.floor_tolerance_m, params_.floor_tolerance_m,
                                     params_.max_obstacle_height_m, -params_.drop_depth_m};
  const double ray_add[kThresholds] = {0.0, 0.0, 0.0, params_.drop_depth_per_m};
  const double d = plane_.offset;
  for (int i = 0; i < kThresholds; ++i) millimetre_limit_[i] = static_cast<float>(1000.0 * (theta[i] - d));
  // Raw: above theta <=> n . ray + (d - theta) (slope s + offset) > 0 <=> K s + C > 0 with
  // K = (d - theta) slope and C = n . ray + (d - theta) offset, linear in u along a row. Divided by
  // |K| (when not 0): sign(K) s > -C / |K| = a + b u.
  // b does not depend on the row: it is a column term.
  raw_rows_.resize(rows_.size());
  for (int i = 0; i < kThresholds; ++i) {
    const double k = (d - theta[i]) * encoding.raw_inverse_depth_slope;
    raw_sign_[i] = k > 0 ? 1.0f : k < 0 ? -1.0f : 0.0f;
    const double scale = k != 0 ? std::abs(k) : 1.0;
    for (std::size_t v = 0; v < rows_.size(); ++v) {
      const double c0 = rows_[v].height0 + ray_add[i] + (d - theta[i]) * encoding.raw_inverse_depth_offset;
      raw_rows_[v].a[i] = static_cast<float>(-c0 / scale);
    }
    fillColumnTerm(static_cast<ColumnTerm>(kRawB0 + i), static_cast<float>(-height_du_ / scale));
  }
  prepared_encoding_ = encoding;
}

void ObstacleDetector::fillColumnTerm(ColumnTerm term, float coefficient) {
  float* column = columnTerm(term);
  for (int u = 0; u < prepared_width_; ++u) column[u] = coefficient * static_cast<float>(u);  // in float, as the kernels did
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
  // The coefficient of u is the same in every row: a column term.
  auto at_u0 = [&](const Eigen::Vector3d& a, int v) {
    return static_cast<float>(a.y() * (v - k.cy) / k.fy + a.z() - a.x() * k.cx / k.fx);
  };
  auto per_u = [&](const Eigen::Vector3d& a) { return static_cast<float>(a.x() / k.fx); };
  // Ground coordinates of a point p are forward . (p - origin) = forward . p since origin lies along
  // the normal, which is perpendicular to forward and left.
  // In cells rather than metres, which saves the hot loop a multiplication.
  const double inverse_cell = 1.0 / params_.grid.cell_size_m;
  const Eigen::Vector3d forward_cells = ground.forward * inverse_cell, left_cells = ground.left * inverse_cell;
  rows_.resize(frame.height);
  for (int v = 0; v < frame.height; ++v)
    rows_[v] = {at_u0(plane_.normal, v), at_u0(forward_cells, v), at_u0(left_cells, v)};
  // Columns are read a whole 64-pixel word at a time.
  column_stride_ = static_cast<std::size_t>(frame.width + 63) / 64 * 64 + kMaxLanes;
  column_terms_.assign(kNumColumnTerms * column_stride_, 0.0f);
  prepared_width_ = frame.width;
  height_du_ = per_u(plane_.normal);
  fillColumnTerm(kHeightDu, height_du_);
  fillColumnTerm(kForwardDu, per_u(forward_cells));
  fillColumnTerm(kLeftDu, per_u(left_cells));

  // Floor and pole pixels go to the cell where their ray meets the floor plane: such a pixel lies on
  // the floor within tau, and the ray's intersection is its position without the depth noise, which
  // along a grazing ray moves the measured point by noise * distance / height. Each row is cut into
  // runs of one such cell.
  const auto& g = params_.grid;
  const int outside = g.numCells();
  words_ = (frame.width + 63) / 64;
  floor_run_keys_.clear();
  floor_run_starts_.assign(static_cast<std::size_t>(words_) * frame.height, 0);
  floor_run_of_word_.assign(static_cast<std::size_t>(words_) * frame.height, 0);
  for (int v = 0; v < frame.height; ++v) {
    int run_cell = -1;
    for (int u = 0; u < frame.width; ++u) {
      const Eigen::Vector3d ray((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
      const double toward_floor = plane_.normal.dot(ray);
      int cell = outside;
      if (toward_floor < 0.0) {  // else the ray never reaches the floor
        const Eigen::Vector3d q = ground.fromCamera(ray * (-plane_.offset / toward_floor));
        cell = g.cellIndex(q.x(), q.y()).value_or(outside);
      }
      const std::size_t word = static_cast<std::size_t>(v) * words_ + u / 64;
      if (cell != run_cell) {
        floor_run_keys_.push_back(cell * kNumPixelClassSlots);
        floor_run_starts_[word] |= std::uint64_t{1} << (u % 64);
        run_cell = cell;
      }
      if (u % 64 == 0) floor_run_of_word_[word] = static_cast<std::int32_t>(floor_run_keys_.size()) - 1;
    }
  }

  // The mask as bits, and which bits of a row are pixels.
  mask_bits_.assign(static_cast<std::size_t>(words_) * frame.height, 0);
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u)
      if (mask_.masked[static_cast<std::size_t>(v) * frame.width + u])
        mask_bits_[static_cast<std::size_t>(v) * words_ + u / 64] |= std::uint64_t{1} << (u % 64);
  live_bits_.assign(words_, ~std::uint64_t{0});
  if (frame.width % 64 != 0) live_bits_.back() = (std::uint64_t{1} << (frame.width % 64)) - 1;

  // Work space: the planes of each of 3 rows and the edge row (which stays 0: no invalid pixel).
  planes_.assign(planeLayout(words_).size(), 0);
  row_bits_.assign(3 * static_cast<std::size_t>(words_ + 1), 0);
  obstacle_keys_.assign(frame.width + kMaxLanes, 0);
  prepared_intrinsics_ = k;
  prepared_encoding_.reset();
}

// The per-pixel passes live in detector_kernels.inl, compiled twice: for baseline x86-64 (SSE2, 4
// lanes) and, under a target pragma, for AVX2 (8 lanes), chosen at run time. Other CPUs get the
// generic 4-lane copy. Neither copy enables FMA and the build does not contract a * b + c, so the
// copies give bit-identical results.
static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "depth samples are little-endian");

namespace detector_kernels {

// One row's bit planes (one bit a pixel, `words` 64-bit words each); the planes hold valid pixels only.
struct RowPlanes {
  std::uint64_t* valid;
  std::uint64_t* above_minus_tau;   // h >= -tau
  std::uint64_t* above_tau;         // h > tau
  std::uint64_t* above_tau_h;       // h > tau_h
  std::uint64_t* unmasked_invalid;  // no reading, outside the calibration mask
  std::uint64_t* invalid_two_rows;  // unmasked invalid here and in the row above
  std::uint64_t* pole_source;       // unmasked invalid pixels that raise poles (DetectorParams::pole_min_block_px)
  std::uint64_t* drop;              // valid, h < -(drop_depth + drop_depth_per_m z): drop points
  std::uint64_t* any_pole_source;   // one word: not 0 when pole_source has a bit set
};
static_assert(sizeof(RowPlanes) == (kBitPlanesPerRow + 1) * sizeof(std::uint64_t*));

// Pixels counted in the cell outside the grid, summed over a frame.
struct RowTotals {
  std::int64_t no_reading, no_reading_masked, pass_under, below_floor;
};


// What the passes over a frame need, in plain pointers and floats.
struct FramePass {
  using ColumnTerm = ObstacleDetector::ColumnTerm;
  static constexpr int kNumColumnTerms = ObstacleDetector::kNumColumnTerms;
  int width, height, words;  // words: 64-bit words a row of bits
  const std::uint16_t* samples;
  bool raw;
  float slope, inverse_offset;  // raw 11-bit: 1/z = slope * raw + inverse_offset
  float valid_min_sample, valid_max_sample;  // samples with depth in [min_depth, max_depth]
  float raw_sign[ObstacleDetector::kThresholds];       // raw: per threshold, -1, 0 or 1
  const ObstacleDetector::RawRowThresholds* raw_rows;  // raw: per row
  float millimetre_limit[ObstacleDetector::kThresholds];  // millimetres: 1000 (theta - d) per threshold
  float drop_ray_add;                                 // millimetres: k of the drop threshold (n . ray + k)
  const ObstacleDetector::RowCoefficients* rows;
  const float* column_terms[kNumColumnTerms];  // see ObstacleDetector::ColumnTerm
  const std::uint64_t* mask_bits;     // calibration mask, 1 = masked, `words` a row
  const std::uint64_t* live_bits;     // `words`: 1 for u < width
  // Floor runs (ObstacleDetector::prepare): per run its key; per word of a row, the bits where runs
  // start and the run holding the word's first pixel.
  const std::int32_t* floor_run_keys;
  const std::uint64_t* floor_run_starts;
  const std::int32_t* floor_run_of_word;
  float x_min, y_min, num_x, num_y, num_y_cells;  // grid in cells
  std::int32_t outside_cell;
  bool infinite_poles;  // false: no pole is raised
  bool pole_sources_in_blocks;  // pole_min_block_px 3: sources are bottom rows of 3 x 3 invalid blocks
  RowPlanes planes[3];  // rows v % 3
  RowPlanes edge;       // above the first and below the last row: all floor, no invalid pixel
  std::uint64_t* floor_bits;    // words + 1
  std::uint64_t* pole_bits;     // words + 1
  std::uint64_t* below_floor_bits;  // words + 1
  std::uint64_t* start_bits;    // words, with a zero word before and after (markPoleSources)
  std::int32_t* obstacle_keys;  // width + padding
  std::uint32_t* counts;
  std::uint8_t* classes_out;  // or nullptr
};

// Lanes of `values` whose bit is set in `lanes`, stored in lane order from `out`; returns how many.
// `out` must have room for N more.
template <int N, typename V>
inline int compressStoreScalar(const V& values, unsigned lanes, std::int32_t* out) {  // by reference: no vector ABI of its own
  int n = 0;
  while (lanes != 0) {
    out[n++] = values[__builtin_ctz(lanes)];
    lanes &= lanes - 1;
  }
  return n;
}

// For each 8-bit lane set, the indices of its lanes in order, one byte each (the rest 0): the
// permutation that packs those lanes to the bottom of an 8-lane vector.
struct CompressTable {
  std::uint64_t lane_indices[256];
  constexpr CompressTable() : lane_indices{} {
    for (unsigned lanes = 0; lanes < 256; ++lanes) {
      int n = 0;
      for (unsigned lane = 0; lane < 8; ++lane)
        if (lanes & (1u << lane)) lane_indices[lanes] |= std::uint64_t{lane} << (8 * n++);
    }
  }
};
constexpr CompressTable kCompress8;

namespace baseline {
constexpr int N = 4;
using f32 = float __attribute__((vector_size(16)));
using i32 = std::int32_t __attribute__((vector_size(16)));
#if defined(__x86_64__)
inline i32 widenU16(const std::uint16_t* p) {
  const __m128i words = _mm_loadl_epi64(reinterpret_cast<const __m128i*>(p));
  return (i32)_mm_unpacklo_epi16(words, _mm_setzero_si128());
}
inline unsigned signBits(i32 mask) { return static_cast<unsigned>(_mm_movemask_ps((__m128)mask)); }
#else
inline i32 widenU16(const std::uint16_t* p) {
  using u16x4 = std::uint16_t __attribute__((vector_size(8)));
  u16x4 v;
  std::memcpy(&v, p, sizeof v);
  return __builtin_convertvector(v, i32);
}
inline unsigned signBits(i32 mask) {
  unsigned bits = 0;
  for (int i = 0; i < N; ++i) bits |= (mask[i] < 0 ? 1u : 0u) << i;
  return bits;
}
#endif
inline int compressStore(i32 values, unsigned lanes, std::int32_t* out) {
  return compressStoreScalar<N>(values, lanes, out);
}
// Lane masks are vectors of all-ones or zero lanes; a pack of 4 groups is 16 bits.
using Mask = i32;
inline Mask gtMask(f32 a, f32 b) { return a > b; }
inline Mask geMask(f32 a, f32 b) { return a >= b; }
inline Mask leMask(f32 a, f32 b) { return a <= b; }
inline Mask maskAnd(Mask a, Mask b) { return a & b; }
constexpr int kGroupsPerPack = 4;
inline std::uint64_t packBits(const Mask (&m)[kGroupsPerPack]) {
#if defined(__x86_64__)
  const __m128i bytes = _mm_packs_epi16(_mm_packs_epi32((__m128i)m[0], (__m128i)m[1]), _mm_packs_epi32((__m128i)m[2], (__m128i)m[3]));
  return static_cast<std::uint64_t>(_mm_movemask_epi8(bytes));
#else
  std::uint64_t bits = 0;
  for (int g = 0; g < kGroupsPerPack; ++g) bits |= std::uint64_t{signBits(m[g])} << (g * N);
  return bits;
#endif
}
#include "detector_kernels.inl"
}  // namespace baseline

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define POLEGUARD_HAVE_AVX2_PATH 1
POLEGUARD_TARGET_BEGIN("avx2,popcnt")
namespace avx2 {
constexpr int N = 8;
using f32 = float __attribute__((vector_size(32)));
using i32 = std::int32_t __attribute__((vector_size(32)));
inline i32 widenU16(const std::uint16_t* p) {
  return (i32)_mm256_cvtepu16_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}
inline unsigned signBits(i32 mask) { return static_cast<unsigned>(_mm256_movemask_ps((__m256)mask)); }
inline int compressStore(i32 values, unsigned lanes, std::int32_t* out) {
  // A table permutation, stored whole: a lane-by-lane loop mispredicts its exit in every group.
  const __m256i indices = _mm256_cvtepu8_epi32(_mm_cvtsi64_si128(static_cast<long long>(kCompress8.lane_indices[lanes])));
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(out), _mm256_permutevar8x32_epi32((__m256i)values, indices));
  return __builtin_popcount(lanes);
}
using Mask = i32;
inline Mask gtMask(f32 a, f32 b) { return (Mask)_mm256_cmp_ps(a, b, _CMP_GT_OQ); }
inline Mask geMask(f32 a, f32 b) { return (Mask)_mm256_cmp_ps(a, b, _CMP_GE_OQ); }
inline Mask leMask(f32 a, f32 b) { return (Mask)_mm256_cmp_ps(a, b, _CMP_LE_OQ); }
inline Mask maskAnd(Mask a, Mask b) { return a & b; }
constexpr int kGroupsPerPack = 4;
// Four groups' masks to 32 bits: packed to bytes (which interleaves the 128-bit halves: dword j of
// the result is group j % 4's lanes 0-3 or, from j = 4, its lanes 4-7), put back in order.
inline std::uint64_t packBits(const Mask (&m)[kGroupsPerPack]) {
  const __m256i bytes = _mm256_packs_epi16(_mm256_packs_epi32((__m256i)m[0], (__m256i)m[1]),
                                           _mm256_packs_epi32((__m256i)m[2], (__m256i)m[3]));
  const __m256i ordered = _mm256_permutevar8x32_epi32(bytes, _mm256_setr_epi32(0, 4, 1, 5, 2, 6, 3, 7));
  return static_cast<std::uint32_t>(_mm256_movemask_epi8(ordered));
}
#include "detector_kernels.inl"
}  // namespace avx2
POLEGUARD_TARGET_END

// AVX-512F only: with AVX-512BW, GCC keeps the 64-bit bit-plane arithmetic in mask registers and
// moves it back and forth.
POLEGUARD_TARGET_BEGIN("avx512f,popcnt")
// GCC 12's own AVX-512 headers trip this warning (PR 105593).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
namespace avx512 {
constexpr int N = 16;
using f32 = float __attribute__((vector_size(64)));
using i32 = std::int32_t __attribute__((vector_size(64)));
inline i32 widenU16(const std::uint16_t* p) {
  return (i32)_mm512_cvtepu16_epi32(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
}
inline unsigned signBits(i32 mask) { return _mm512_cmplt_epi32_mask((__m512i)mask, _mm512_setzero_si512()); }
inline int compressStore(i32 values, unsigned lanes, std::int32_t* out) {
  // Compressing into a register and storing it whole is much faster than a compressing store.
  const __m512i packed = _mm512_maskz_compress_epi32(static_cast<__mmask16>(lanes), (__m512i)values);
  _mm512_storeu_si512(out, packed);
  return __builtin_popcount(lanes);
}
using Mask = unsigned;  // the compare's 16 lane bits
inline Mask gtMask(f32 a, f32 b) { return _mm512_cmp_ps_mask(a, b, _CMP_GT_OQ); }
inline Mask geMask(f32 a, f32 b) { return _mm512_cmp_ps_mask(a, b, _CMP_GE_OQ); }
inline Mask leMask(f32 a, f32 b) { return _mm512_cmp_ps_mask(a, b, _CMP_LE_OQ); }
inline Mask maskAnd(Mask a, Mask b) { return a & b; }
constexpr int kGroupsPerPack = 4;
inline std::uint64_t packBits(const Mask (&m)[kGroupsPerPack]) {
  return std::uint64_t{m[0]} | std::uint64_t{m[1]} << 16 | std::uint64_t{m[2]} << 32 | std::uint64_t{m[3]} << 48;
}
#include "detector_kernels.inl"
}  // namespace avx512
#pragma GCC diagnostic pop
POLEGUARD_TARGET_END
#endif
}  // namespace detector_kernels

ObstacleDetector::VectorPath ObstacleDetector::bestVectorPath() {
#ifdef POLEGUARD_HAVE_AVX2_PATH
  if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("popcnt"))
    return VectorPath::kAvx512;
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("popcnt")) return VectorPath::kAvx2;
#endif
  return VectorPath::kBaseline;
}

std::vector<ObstacleDetector::VectorPath> ObstacleDetector::availableVectorPaths() {
  return pathsUpTo(bestVectorPath());
}

void ObstacleDetector::setVectorPath(VectorPath path) {
  requireRunnable(path, bestVectorPath());
  vector_path_ = path;
}

void ObstacleDetector::detect(const DepthImage& frame, FrameDetection& out, std::vector<PixelClass>* classes) {
  if (!mask_.matches(frame.width, frame.height))
    throw std::invalid_argument("frame is " + std::to_string(frame.width) + "x" + std::to_string(frame.height) +
                                " but the calibration mask is " + std::to_string(mask_.width) + "x" +
                                std::to_string(mask_.height));
  if (frame.pixels.size() != frame.pixelCount()) throw std::invalid_argument("frame pixel buffer has the wrong size");
  prepare(frame);
  prepareEncoding(frame.encoding);
  const auto& g = params_.grid;
  out.grid = g;
  out.num_cells = g.numCells();
  out.counts.assign(static_cast<std::size_t>(out.num_cells + 1) * kNumPixelClassSlots, 0);
  out.num_pixels = frame.width * frame.height;
  if (classes) classes->resize(frame.pixelCount());

  detector_kernels::FramePass pass{};
  pass.width = frame.width;
  pass.height = frame.height;
  pass.samples = frame.pixels.data();
  pass.raw = frame.encoding.format == DepthFormat::kRaw11Bit;
  pass.slope = frame.encoding.raw_inverse_depth_slope;
  pass.inverse_offset = frame.encoding.raw_inverse_depth_offset;
  pass.valid_min_sample = static_cast<float>(valid_samples_.first);
  pass.valid_max_sample = static_cast<float>(valid_samples_.second);
  for (int i = 0; i < kThresholds; ++i) {
    pass.raw_sign[i] = raw_sign_[i];
    pass.millimetre_limit[i] = millimetre_limit_[i];
  }
  pass.drop_ray_add = static_cast<float>(params_.drop_depth_per_m);
  pass.raw_rows = raw_rows_.data();
  pass.words = words_;
  pass.rows = rows_.data();
  for (int term = 0; term < kNumColumnTerms; ++term) pass.column_terms[term] = columnTerm(static_cast<ColumnTerm>(term));
  pass.mask_bits = mask_bits_.data();
  pass.live_bits = live_bits_.data();
  pass.floor_run_keys = floor_run_keys_.data();
  pass.floor_run_starts = floor_run_starts_.data();
  pass.floor_run_of_word = floor_run_of_word_.data();
  pass.x_min = static_cast<float>(g.x_min_m / g.cell_size_m);
  pass.y_min = static_cast<float>(g.y_min_m / g.cell_size_m);
  pass.num_x = static_cast<float>(g.numX());
  pass.num_y = static_cast<float>(g.numY());
  pass.num_y_cells = static_cast<float>(g.numY());
  pass.outside_cell = out.num_cells;
  pass.infinite_poles = params_.infinite_poles;
  pass.pole_sources_in_blocks = params_.pole_min_block_px == 3;
  const PlaneLayout layout = planeLayout(words_);
  auto planes_of = [&](int row) {
    auto plane = [&](int i) { return planes_.data() + layout.plane(row, i); };
    return detector_kernels::RowPlanes{plane(0), plane(1), plane(2), plane(3), plane(4), plane(5), plane(6), plane(7),
                                       planes_.data() + layout.anyPoleSource(row)};
  };
  for (int row = 0; row < 3; ++row) pass.planes[row] = planes_of(row);
  pass.edge = planes_of(3);
  pass.start_bits = planes_.data() + layout.startBits();
  pass.floor_bits = row_bits_.data();
  pass.pole_bits = row_bits_.data() + words_ + 1;
  pass.below_floor_bits = row_bits_.data() + 2 * (words_ + 1);
  pass.obstacle_keys = obstacle_keys_.data();
  pass.counts = out.counts.data();
  pass.classes_out = classes ? reinterpret_cast<std::uint8_t*>(classes->data()) : nullptr;
  static_assert(sizeof(PixelClass) == 1);
#ifdef POLEGUARD_HAVE_AVX2_PATH
  switch (vector_path_) {
    case VectorPath::kAvx512: detector_kernels::avx512::runFramePass(pass); break;
    case VectorPath::kAvx2: detector_kernels::avx2::runFramePass(pass); break;
    case VectorPath::kBaseline: detector_kernels::baseline::runFramePass(pass); break;
  }
#else
  detector_kernels::baseline::runFramePass(pass);
#endif

  out.num_invalid_unmasked = static_cast<int>(out.countOutsideGrid(PixelClass::kNoReading));
  out.num_invalid = out.num_invalid_unmasked + static_cast<int>(out.countOutsideGrid(PixelClass::kNoReadingMasked));
  out.num_masked = masked_count_;
}

}  // namespace poleguard
