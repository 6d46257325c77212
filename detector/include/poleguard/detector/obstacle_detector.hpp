#pragma once
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "poleguard/common/depth_image.hpp"
#include "poleguard/common/grid_cell_flags.hpp"
#include "poleguard/common/grid_layout.hpp"
#include "poleguard/common/vector_path.hpp"
#include "poleguard/common/ground_plane.hpp"

namespace poleguard {

// The bird's-eye grid in the ground frame; cell (ix, iy) has index ix * numY() + iy.
// The cell is half the paper's rho (0.125 m): the local map (5 cm) takes an obstacle's cell from the
// grid, and a 12.5 cm cell of a wall 0.2 m beside the robot landed inside its turning circle, so that
// it could not turn out of a corner (README, "The local map").
struct GridGeometry {
  double cell_size_m = 0.0625;
  double x_min_m = 0.0;
  double x_max_m = 5.0;
  double y_min_m = -2.5;
  double y_max_m = 2.5;

  // The paper's grid: 40 x 40 cells of rho = 0.125 m over the same area.
  static GridGeometry paper() {
    GridGeometry g;
    g.cell_size_m = 0.125;
    return g;
  }

  int numX() const;
  int numY() const;
  int numCells() const { return numX() * numY(); }
  GridLayout layout() const;  // the cells as OBSTACLE_GRID carries them
  std::optional<int> cellIndex(double x, double y) const;
  // Centre of a cell, ground frame.
  Eigen::Vector2d cellCentre(int index) const;
};

// What one pixel is. Values are stable: they index FrameDetection::counts.
enum class PixelClass : std::uint8_t {
  kNoReading = 0,        // invalid depth (a grid cell's count: those outside the calibration mask whose rays cross the floor in it)
  kNoReadingMasked = 1,  // invalid depth where calibration saw none either: raises no pole
  kFloor = 2,            // |h| <= tau
  kObstacle = 3,         // tau < h <= tau_h
  kPassUnder = 4,        // h > tau_h: the robot passes under it
  kBelowFloor = 5,       // -drop < h < -tau (drop: drop_depth_m + drop_depth_per_m * depth); a grid cell's count: where their rays cross the floor
  kPoleFloor = 6,        // floor pixel with a pole source among its 8 neighbours: an infinite pole
  kDrop = 7,             // h < -drop: seen through an opening in the floor, gridded where its ray crosses the floor
};
inline constexpr int kNumPixelClassSlots = 8;

struct DetectorParams {
  double floor_tolerance_m = 0.05;      // tau
  double max_obstacle_height_m = 0.5;   // tau_h
  double min_depth_m = 0.3;             // readings nearer than this are treated as no reading
  double max_depth_m = 10.0;            // readings farther than this are treated as no reading
  int min_obstacle_points = 1;          // points a cell needs to count as an obstacle (paper: 1)
  // A drop point lies deeper below the floor than drop_depth_m plus drop_depth_per_m times its depth:
  // beyond what a calibration's tilt and the sensor's noise put there at that range.
  double drop_depth_m = 0.10;
  double drop_depth_per_m = 0.03;
  int min_drop_points = 2;              // drop points a cell needs to count as a drop
  // Missing floor: a cell where at least this many pixels outside the calibration mask (pixels that
  // saw floor in the clear scene) have no reading and cross the floor, and no floor is seen, is
  // suspect (CELL_SUSPECT): a hole too deep or too dark to return, or the sensor failing there.
  int min_suspect_points = 8;
  bool infinite_poles = true;           // false: invalid depth raises no pole (for ablation tests)
  // Which unmasked invalid pixels are pole sources. 1: every one (the paper). 3: only the bottom row
  // of a 3 x 3 block of them, so that a specular object (a region of no reading) raises poles where
  // it meets the floor while the scattered single-pixel drop-out of a glossy floor raises none.
  int pole_min_block_px = 3;
  GridGeometry grid;
};

// Pixels that had no reading in the clear scene at calibration (floor beyond range or inside the
// blind spot, the image border), dilated so that their flickering edge is covered too. Invalid
// depth there raises no pole; it still counts in the validity ratio.
struct CalibrationMask {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> masked;  // 1 = masked, row-major

  static CalibrationMask none(int width, int height);
  // The pixels with no reading in at least `min_invalid_share` of `frames` (what persists, not the
  // scattered drop-out of a glossy floor; 0 or one frame: the union), dilated by `dilation_px`
  // (square neighbourhood).
  static CalibrationMask fromFrames(const std::vector<DepthImage>& frames, int dilation_px,
                                    double min_depth_m, double max_depth_m, double min_invalid_share = 0.0);
  // Only the image border that never sees anything (the registration border of depth mapped to a
  // colour camera): whole rows and columns in which at least `invalid_share` of the pixels have no
  // reading in every frame.
  static CalibrationMask borderFromFrames(const std::vector<DepthImage>& frames, double invalid_share,
                                          double min_depth_m, double max_depth_m);
  // This mask grown by `px` pixels (square neighbourhood).
  CalibrationMask dilated(int px) const;
  int maskedCount() const;
  bool matches(int w, int h) const { return width == w && height == h; }
};

// The result of one frame: pixel counts per cell and class, and the validity figures.
struct FrameDetection {
  GridGeometry grid;
  int num_cells = 0;
  // (num_cells + 1) * kNumPixelClassSlots; the extra cell collects pixels outside the grid.
  std::vector<std::uint32_t> counts;
  int num_pixels = 0;
  int num_invalid = 0;           // masked or not
  int num_invalid_unmasked = 0;
  int num_masked = 0;            // pixels in the calibration mask

  std::uint32_t count(int cell, PixelClass c) const {
    return counts[static_cast<std::size_t>(cell) * kNumPixelClassSlots + static_cast<int>(c)];
  }
  std::uint32_t countOutsideGrid(PixelClass c) const { return count(num_cells, c); }
  double invalidRatio() const { return num_pixels ? double(num_invalid) / num_pixels : 1.0; }
  double invalidRatioUnmasked() const {
    const int considered = num_pixels - num_masked;
    return considered > 0 ? double(num_invalid_unmasked) / considered : 1.0;
  }
};

// One byte of CellFlag bits per cell (common/grid_cell_flags.hpp).
// A drop: at least min_drop_points drop points whose rays cross the floor in the cell. Below the
// floor: no drop, no floor seen, and at least min_drop_points points below the floor (not as deep)
// crossing it: a lower floor, or a drop seen from too far to tell. Suspect: at least
// min_suspect_points unmasked pixels of no reading cross the floor in it, and no floor is seen.
std::vector<std::uint8_t> cellFlags(const FrameDetection& detection, int min_obstacle_points, int min_drop_points,
                                    int min_suspect_points);
std::vector<std::uint8_t> cellFlags(const FrameDetection& detection, const DetectorParams& params);

namespace detector_kernels {
struct FramePass;  // obstacle_detector.cpp: what the per-pixel passes read of the tables below
}

// The per-frame detector (paper section IV). Per-row constants are precomputed so that each pixel
// costs a handful of multiply-adds; pixels are accumulated per (cell, class) in runs, since
// neighbouring pixels mostly fall into the same cell.
class ObstacleDetector {
 public:
  ObstacleDetector(DetectorParams params, GroundPlane plane, CalibrationMask mask);

  // Fills `out` (reusing its storage). `classes`, if given, receives each pixel's PixelClass.
  // Throws std::invalid_argument if the frame's size differs from the mask's.
  void detect(const DepthImage& frame, FrameDetection& out, std::vector<PixelClass>* classes = nullptr);

  const DetectorParams& params() const { return params_; }
  const GroundPlane& plane() const { return plane_; }
  const CalibrationMask& mask() const { return mask_; }
  void setPlane(const GroundPlane& plane);
  // Which instruction set the per-pixel loop uses; every path gives bit-identical results.
  using VectorPath = poleguard::VectorPath;
  static VectorPath bestVectorPath();  // the widest this CPU runs
  static std::vector<VectorPath> availableVectorPaths();
  VectorPath vectorPath() const { return vector_path_; }
  // For tests and benchmarks. Throws std::invalid_argument for a path this CPU cannot run.
  void setVectorPath(VectorPath path);

  static constexpr int kMaxLanes = 16;
  static constexpr int kThresholds = 4;  // heights a pixel is compared with: -tau, tau, tau_h, -drop

 private:
  friend struct detector_kernels::FramePass;
  // Along a row, a . ray is linear in u: a row's value at u = 0 plus a column's term, the same in
  // every row (see prepare).
  struct RowCoefficients {
    float height0;   // n . ray = height0 + height_du * u
    float forward0;  // forward . ray / cell size = forward0 + forward_du * u
    float left0;     // left . ray / cell size = left0 + left_du * u
  };
  // Per column u, each coefficient times u as the hot loop would compute it (float(coefficient * u)),
  // padded with zeros to whole 64-pixel words and kMaxLanes beyond.
  enum ColumnTerm { kHeightDu, kForwardDu, kLeftDu, kRawB0, kRawB1, kRawB2, kRawB3, kNumColumnTerms };
  // Raw samples: per row and height threshold i (-tau, tau, tau_h, and -drop, which grows with depth),
  // a pixel is above it when sign * sample > a[i] + b_i * u (see prepareEncoding; b_i * u is the
  // column term kRawB0 + i).
  struct RawRowThresholds {
    float a[kThresholds];
  };

  void prepare(const DepthImage& frame);
  void prepareEncoding(const DepthEncoding& encoding);
  void fillColumnTerm(ColumnTerm term, float coefficient);

  DetectorParams params_;
  GroundPlane plane_;
  CalibrationMask mask_;
  int masked_count_ = 0;
  VectorPath vector_path_ = VectorPath::kBaseline;
  // Tables valid for prepared_intrinsics_ and the frame size.
  std::optional<CameraIntrinsics> prepared_intrinsics_;
  int prepared_width_ = 0;
  int words_ = 0;  // 64-bit words of one bit a pixel in a row
  std::vector<RowCoefficients> rows_;
  float height_du_ = 0.0f;  // n . ray's coefficient of u
  // Tables valid for prepared_encoding_ (and the above).
  std::optional<DepthEncoding> prepared_encoding_;
  std::pair<int, int> valid_samples_{1, 0};
  float raw_sign_[kThresholds] = {};
  float millimetre_limit_[kThresholds] = {};
  std::vector<RawRowThresholds> raw_rows_;
  std::vector<float> column_terms_;  // kNumColumnTerms tables of column_stride_ floats
  std::size_t column_stride_ = 0;
  float* columnTerm(ColumnTerm term) { return column_terms_.data() + term * column_stride_; }
  // Floor runs: the pixels of a row whose rays meet the floor in one cell; a row's runs tile it.
  std::vector<std::int32_t> floor_run_keys_;    // per run, in order: cell * kNumPixelClassSlots
  std::vector<std::uint64_t> floor_run_starts_;  // words a row: bit u of word k set where a run starts at 64 k + u
  std::vector<std::int32_t> floor_run_of_word_;  // words a row: the run holding pixel 64 k
  std::vector<std::uint64_t> mask_bits_;
  std::vector<std::uint64_t> live_bits_;
  // Work space: bit planes of three rows and an edge row (each with a zero word before and after),
  // one row's floor and pole bits, a row's obstacle keys.
  std::vector<std::uint64_t> planes_;
  std::vector<std::uint64_t> row_bits_;
  std::vector<std::int32_t> obstacle_keys_;
};

// Where a floor (or pole) pixel goes in the grid.
enum class FloorCellRule {
  kProjectMeasuredPoint,  // the paper: the measured point, projected along the normal (eq. 5-7)
  kRayFloorIntersection,  // the fast detector: where the pixel's ray meets the floor plane
};

// A literal, per-pixel implementation of the paper's eq. 4-7 (with the corrected normalisation), in
// double precision and without any precomputation: the reference the fast detector is checked and
// benchmarked against. Pass-under and below-floor pixels are, as in the fast detector, not gridded.
FrameDetection detectObstaclesLiteral(const DepthImage& frame, const DetectorParams& params,
                                      const GroundPlane& plane, const CalibrationMask& mask,
                                      FloorCellRule floor_rule = FloorCellRule::kProjectMeasuredPoint);

}  // namespace poleguard
