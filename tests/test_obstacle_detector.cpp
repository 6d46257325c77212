#include <gtest/gtest.h>

#include <cstdio>

#include <random>

#include "poleguard/common/real_frames.hpp"
#include "poleguard/detector/calibration.hpp"
#include "poleguard/detector/obstacle_detector.hpp"
#include "poleguard/simulator/fixture_scene.hpp"

namespace poleguard {
namespace {

// A 4 x 3 image from a level camera 1 m above the floor, fx = fy = 2, cx = 1.5, cy = 0, millimetres.
// Camera frame y points down, so height h = 1 - p_y = 1 - v z / 2, and the ground frame has
// x = z, y = -p_x = -(u - 1.5) z / 2. A pixel's ray meets the floor at z = 2 / v (row 1: 2 m, row 2:
// 1 m), which is where floor and pole pixels go. Every class, cell and pole below is worked out by hand.
DepthImage handMadeFrame() {
  DepthImage f;
  f.width = 4;
  f.height = 3;
  f.intrinsics = {2.0, 2.0, 1.5, 0.0};
  f.encoding = DepthEncoding::millimetres();
  f.pixels = {
      0,    0,    3000, 2800,  // row 0: h = 1 for any depth: pass-under (> 0.5); two without reading
      2000, 1600, 2500, 1950,  // row 1: h = 1 - z/2 = 0, 0.2, -0.25, 0.025
      1000, 0,    1040, 900,   // row 2: h = 1 - z = 0, -, -0.04, 0.1
  };
  return f;
}

GroundPlane levelCameraOneMetreUp() { return GroundPlane{{0.0, -1.0, 0.0}, 1.0}; }

// The paper's pole rule: every unmasked invalid pixel is a pole source. On the paper's grid, where
// the cells below are hand-worked.
DetectorParams everyInvalidPixelRaisesPoles() {
  DetectorParams p;
  p.pole_min_block_px = 1;
  p.grid = GridGeometry::paper();
  return p;
}

// Only the bottom rows of 3 x 3 blocks of unmasked invalid pixels are pole sources (the default).
DetectorParams regionsOfNoReadingRaisePoles() {
  DetectorParams p;
  p.pole_min_block_px = 3;
  p.grid = GridGeometry::paper();
  return p;
}

// Cell of ground point (x, y) in the paper's 40 x 40 grid: ix = floor(x / 0.125), iy = floor((y + 2.5) / 0.125).
int cell(int ix, int iy) { return ix * 40 + iy; }

TEST(GridGeometry, DefaultIsFiveMetresAheadAndTwoAndAHalfEachSideInCellsOfHalfThePapers) {
  const GridGeometry fine;
  EXPECT_EQ(fine.cell_size_m, 0.0625);
  EXPECT_EQ(fine.numX(), 80);
  EXPECT_EQ(fine.numY(), 80);
  EXPECT_EQ(fine.cellIndex(0.0625, -2.5), 80);
  EXPECT_EQ(fine.cellIndex(4.99, 2.49), 80 * 80 - 1);
  const GridGeometry g = GridGeometry::paper();
  EXPECT_EQ(g.numX(), 40);
  EXPECT_EQ(g.numY(), 40);
  EXPECT_EQ(g.cellIndex(0.0, -2.5), 0);
  EXPECT_EQ(g.cellIndex(0.124, -2.376), 0);
  EXPECT_EQ(g.cellIndex(0.125, -2.5), 40);
  EXPECT_EQ(g.cellIndex(4.99, 2.49), 40 * 40 - 1);
  EXPECT_FALSE(g.cellIndex(5.0, 0.0));
  EXPECT_FALSE(g.cellIndex(-0.01, 0.0));
  EXPECT_FALSE(g.cellIndex(1.0, 2.5));
  EXPECT_NEAR(g.cellCentre(cell(8, 20)).x(), 1.0625, 1e-12);
  EXPECT_NEAR(g.cellCentre(cell(8, 20)).y(), 0.0625, 1e-12);
}

class HandMadeImage : public ::testing::TestWithParam<ObstacleDetector::VectorPath> {};

TEST_P(HandMadeImage, ClassesCellsPolesAndValidityAreTheHandWorkedOnes) {
  const DepthImage frame = handMadeFrame();
  ObstacleDetector detector(everyInvalidPixelRaisesPoles(), levelCameraOneMetreUp(), CalibrationMask::none(4, 3));
  detector.setVectorPath(GetParam());
  FrameDetection d;
  std::vector<PixelClass> classes;
  detector.detect(frame, d, &classes);

  using C = PixelClass;
  // Poles: floor pixels with an invalid neighbour. (0,1) touches (0,0); (0,2) and (2,2) touch (1,2).
  // (3,1) has no invalid neighbour and stays floor.
  const std::vector<C> expected = {
      C::kNoReading, C::kNoReading,  C::kPassUnder,  C::kPassUnder,
      C::kPoleFloor, C::kObstacle,   C::kDrop,       C::kFloor,
      C::kPoleFloor, C::kNoReading,  C::kPoleFloor,  C::kObstacle,
  };
  EXPECT_EQ(classes, expected);

  EXPECT_EQ(d.num_pixels, 12);
  EXPECT_EQ(d.num_invalid, 3);
  EXPECT_DOUBLE_EQ(d.invalidRatio(), 0.25);

  // Obstacles are projected along the normal: (1,1): z 1.6, y = 0.5 * 1.6 / 2 = 0.4 -> cell (12, 23);
  // (3,2): z 0.9, y = -0.675 -> (7, 14).
  EXPECT_EQ(d.count(cell(12, 23), C::kObstacle), 1u);
  EXPECT_EQ(d.count(cell(7, 14), C::kObstacle), 1u);
  // Poles where their rays meet the floor: (0,1) z 2, y 1.5 -> (16, 32); (0,2) z 1, y 0.75 -> (8, 26);
  // (2,2) z 1 (measured 1.04), y -0.25 -> (8, 18).
  EXPECT_EQ(d.count(cell(16, 32), C::kPoleFloor), 1u);
  EXPECT_EQ(d.count(cell(8, 26), C::kPoleFloor), 1u);
  EXPECT_EQ(d.count(cell(8, 18), C::kPoleFloor), 1u);
  // Floor (3,1): z 2 (measured 1.95), y -1.5 -> (16, 8).
  EXPECT_EQ(d.count(cell(16, 8), C::kFloor), 1u);
  // (2,1), h -0.25 at depth 2.5, is deeper than the drop threshold (0.10 + 0.03 x 2.5 = 0.175): a drop
  // point, gridded where its ray meets the floor like floor ones (into the opening it looks through):
  // z 2, y -0.5 -> (16, 16). Pass-under pixels are counted, not gridded.
  EXPECT_EQ(d.count(cell(16, 16), C::kDrop), 1u);
  EXPECT_EQ(d.countOutsideGrid(C::kDrop), 0u);
  EXPECT_EQ(d.countOutsideGrid(C::kPassUnder), 2u);

  const auto flags = cellFlags(d, 1, 1, 1000000);
  EXPECT_EQ(flags[cell(12, 23)], kCellObstacle);
  EXPECT_EQ(flags[cell(8, 18)], kCellPole | kCellFloor);
  EXPECT_EQ(flags[cell(16, 8)], kCellFloor);
  int occupied = 0, floor = 0;
  for (auto f : flags) {
    occupied += (f & (kCellObstacle | kCellPole)) != 0;
    floor += (f & kCellFloor) != 0;
  }
  EXPECT_EQ(occupied, 5);
  EXPECT_EQ(floor, 4);
}

INSTANTIATE_TEST_SUITE_P(VectorPaths, HandMadeImage, ::testing::ValuesIn(ObstacleDetector::availableVectorPaths()));

// Level floor 1 m below a camera with focal length f (pixels) and the principal point at row 0: row
// v's floor is at z = f / v; rows whose floor lies beyond 10 m read 3 m instead (h = 1 - 3 v / f:
// pass-under for v < f / 6). `invalid` lists the pixels without a reading.
DepthImage floorFrame(int width, int height, double f, const std::vector<std::pair<int, int>>& invalid) {
  DepthImage frame;
  frame.width = width;
  frame.height = height;
  frame.intrinsics = {f, f, (width - 1) / 2.0, 0.0};
  frame.encoding = DepthEncoding::millimetres();
  frame.pixels.assign(static_cast<std::size_t>(width) * height, 3000);
  for (int v = 1; v < height; ++v)
    if (f / v <= 10.0)
      std::fill_n(frame.pixels.begin() + static_cast<std::ptrdiff_t>(v) * width, width,
                  static_cast<std::uint16_t>(std::lround(1000.0 * f / v)));
  for (auto [u, v] : invalid) frame.pixels[static_cast<std::size_t>(v) * width + u] = 0;
  return frame;
}

// A stairwell: the floor 1 m below a level camera (f = 20, principal point at row 0: row v's ray
// meets the floor at z_f = 20 / v) has an opening from 1.5 to 2.5 m ahead, its bottom 0.5 m lower.
// Rows 9-13 (z_f 2.22, 2.0, 1.82, 1.67, 1.54) look through it: at the far wall (z = 2.5, while the
// lower floor's z = 1.5 z_f is beyond it: rows 9-12) or at the lower floor (row 13, z 2.31). Their
// heights, 1 - z v / 20: -0.125, -0.25, -0.375, -0.5, -0.5, all below -tau; against the drop
// threshold, 0.10 + 0.03 z (0.175 at 2.5 m, 0.169 at 2.31 m), row 9 is below the floor but no drop,
// rows 10-13 are drop points. Each goes where its ray meets the floor, inside the opening: row 11
// (z_f 1.818, x row 14 of the paper's grid) at y = -(u - 2) 0.0909: columns 1 and 2 in cell
// (14, 20), column 3 in (14, 19). Row 9 is counted outside the grid, and in its cells as below the floor.
TEST_P(HandMadeImage, PointsSeenThroughAnOpeningAreADropWhereTheirRaysCrossTheFloor) {
  DepthImage frame = floorFrame(5, 30, 20.0, {});
  for (int v = 9; v <= 13; ++v) {
    const double z_floor = 20.0 / v, z = std::min(1.5 * z_floor, 2.5);
    std::fill_n(frame.pixels.begin() + v * 5, 5, static_cast<std::uint16_t>(std::lround(1000.0 * z)));
  }
  ObstacleDetector detector(regionsOfNoReadingRaisePoles(), levelCameraOneMetreUp(), CalibrationMask::none(5, 30));
  detector.setVectorPath(GetParam());
  FrameDetection d;
  std::vector<PixelClass> classes;
  detector.detect(frame, d, &classes);
  for (int v = 8; v <= 14; ++v)
    for (int u = 0; u < 5; ++u)
      EXPECT_EQ(classes[static_cast<std::size_t>(v) * 5 + u], v == 8 || v == 14 ? PixelClass::kFloor
                                                             : v == 9            ? PixelClass::kBelowFloor
                                                                                 : PixelClass::kDrop)
          << u << ", " << v;
  EXPECT_EQ(d.count(cell(14, 20), PixelClass::kDrop), 2u);
  EXPECT_EQ(d.count(cell(14, 19), PixelClass::kDrop), 1u);
  EXPECT_EQ(d.countOutsideGrid(PixelClass::kDrop), 0u);
  EXPECT_EQ(d.countOutsideGrid(PixelClass::kBelowFloor), 5u);
  std::uint32_t drops = 0;
  for (int c = 0; c < d.num_cells; ++c) drops += d.count(c, PixelClass::kDrop);
  EXPECT_EQ(drops, 20u);
  // Two drop points make a drop (the default); the opening's floor was not seen.
  const auto flags = cellFlags(d, 1, 2, 1000000);
  EXPECT_EQ(flags[cell(14, 20)], kCellDrop);
  EXPECT_EQ(flags[cell(14, 19)], 0);
  EXPECT_EQ(cellFlags(d, 1, 1, 1000000)[cell(14, 19)], kCellDrop);
  for (int ix = 12; ix <= 17; ++ix)
    for (int iy = 0; iy < 40; ++iy) EXPECT_FALSE(flags[cell(ix, iy)] & kCellFloor) << ix << ", " << iy;
  EXPECT_TRUE(flags[cell(10, 20)] & kCellFloor);  // row 14, z_f 1.43: the near floor
  // Row 9, below the floor but no drop, goes where its ray crosses it too (z_f 2.22, x row 17; y =
  // -(u - 2) 0.111: columns 1 and 2 in (17, 20)): a cell a little below the floor, not yet a drop.
  EXPECT_EQ(d.count(cell(17, 20), PixelClass::kBelowFloor), 2u);
  EXPECT_EQ(flags[cell(17, 20)], kCellBelowFloor);
  EXPECT_EQ(flags[cell(17, 19)], 0);  // one point is not two
  // The reference detector places them alike.
  const FrameDetection literal = detectObstaclesLiteral(frame, regionsOfNoReadingRaisePoles(), levelCameraOneMetreUp(),
                                                        CalibrationMask::none(5, 30), FloorCellRule::kRayFloorIntersection);
  EXPECT_EQ(cellFlags(literal, 1, 1, 1), cellFlags(d, 1, 1, 1));
}

// Missing floor: in the stairwell's frame above, rows 11 and 12 give no reading instead (a hole too
// deep or too dark to return). Their rays cross the floor at z_f = 20 / v: row 11 at 1.818 (x row 14),
// y = -(u - 2) 0.0909, so columns 1 and 2 in (14, 20), 0, 3 and 4 in (14, 21), (14, 19), (14, 18); row
// 12 at 1.667 (x row 13), y = -(u - 2) 0.0833: columns 1 and 2 in (13, 20), the others one each in
// (13, 21), (13, 19), (13, 18). No floor is seen in those rows of cells (rows 10 and 13 of the image
// cross at x rows 16 and 12), and a region two pixels high raises no pole. All ten still count
// toward the invalid ratio, outside the grid; inside the calibration mask none is missing floor.
TEST_P(HandMadeImage, FloorThatShouldBeSeenButGivesNoReadingIsSuspect) {
  DepthImage frame = floorFrame(5, 30, 20.0, {});
  for (int v = 11; v <= 12; ++v) std::fill_n(frame.pixels.begin() + v * 5, 5, std::uint16_t{0});
  ObstacleDetector detector(regionsOfNoReadingRaisePoles(), levelCameraOneMetreUp(), CalibrationMask::none(5, 30));
  detector.setVectorPath(GetParam());
  FrameDetection d;
  detector.detect(frame, d);
  EXPECT_EQ(d.count(cell(14, 20), PixelClass::kNoReading), 2u);
  EXPECT_EQ(d.count(cell(13, 20), PixelClass::kNoReading), 2u);
  for (const int iy : {18, 19, 21}) {
    EXPECT_EQ(d.count(cell(14, iy), PixelClass::kNoReading), 1u) << iy;
    EXPECT_EQ(d.count(cell(13, iy), PixelClass::kNoReading), 1u) << iy;
  }
  EXPECT_EQ(d.countOutsideGrid(PixelClass::kNoReading), 10u);
  EXPECT_EQ(d.num_invalid_unmasked, 10);
  const auto flags = cellFlags(d, 1, 2, 2);
  for (int ix = 12; ix <= 16; ++ix)
    for (int iy = 0; iy < 40; ++iy)
      EXPECT_EQ(flags[cell(ix, iy)], (ix == 13 || ix == 14) && iy == 20 ? kCellSuspect : ix == 12 || ix == 16 ? flags[cell(ix, iy)] : 0)
          << ix << ", " << iy;
  EXPECT_EQ(cellFlags(d, 1, 2, 3)[cell(14, 20)], 0);  // two are not three
  // Where the floor is seen, its missing pixels make no suspect: (12, 20) holds row 13's floor.
  EXPECT_TRUE(flags[cell(12, 20)] & kCellFloor);
  // The reference detector counts them alike.
  const FrameDetection literal = detectObstaclesLiteral(frame, regionsOfNoReadingRaisePoles(), levelCameraOneMetreUp(),
                                                        CalibrationMask::none(5, 30), FloorCellRule::kRayFloorIntersection);
  EXPECT_EQ(literal.counts, d.counts);
  // In the calibration mask (pixels that saw nothing in the clear scene either) nothing is missing.
  CalibrationMask mask = CalibrationMask::none(5, 30);
  for (int i = 55; i < 65; ++i) mask.masked[static_cast<std::size_t>(i)] = 1;
  ObstacleDetector masked(regionsOfNoReadingRaisePoles(), levelCameraOneMetreUp(), mask);
  masked.setVectorPath(GetParam());
  masked.detect(frame, d);
  for (int c = 0; c < d.num_cells; ++c) EXPECT_EQ(d.count(c, PixelClass::kNoReading), 0u) << c;
  EXPECT_EQ(d.countOutsideGrid(PixelClass::kNoReadingMasked), 10u);
}

// Row 0 sees no floor (h = 1: pass-under). Rows 1-5 are floor but for: a 3 x 3 region of no reading
// at columns 1-3, rows 1-3 (a specular object); single drop-outs at (6,2) and (6,5); a 2-wide region
// at columns 8-9, rows 2-5. Only the 3 x 3 region's bottom row (3) is a source: the floor pixels
// around it in rows 2-4 become poles, (0,1) and (4,1) beside its upper rows do not, and nothing
// around the drop-outs or the 2-wide region does.
TEST_P(HandMadeImage, PolesOnlyWhereAThreeByThreeRegionOfNoReadingMeetsTheFloor) {
  std::vector<std::pair<int, int>> invalid = {{6, 2}, {6, 5}};
  for (int v = 1; v <= 3; ++v)
    for (int u = 1; u <= 3; ++u) invalid.push_back({u, v});
  for (int v = 2; v <= 5; ++v)
    for (int u = 8; u <= 9; ++u) invalid.push_back({u, v});
  const DepthImage frame = floorFrame(10, 6, 2.0, invalid);
  ObstacleDetector detector(regionsOfNoReadingRaisePoles(), levelCameraOneMetreUp(), CalibrationMask::none(10, 6));
  detector.setVectorPath(GetParam());
  FrameDetection d;
  std::vector<PixelClass> classes;
  detector.detect(frame, d, &classes);
  std::vector<std::pair<int, int>> poles;
  for (int v = 0; v < 6; ++v)
    for (int u = 0; u < 10; ++u)
      if (classes[static_cast<std::size_t>(v) * 10 + u] == PixelClass::kPoleFloor) poles.push_back({u, v});
  const std::vector<std::pair<int, int>> expected = {{0, 2}, {4, 2}, {0, 3}, {4, 3}, {0, 4},
                                                     {1, 4}, {2, 4}, {3, 4}, {4, 4}};
  EXPECT_EQ(poles, expected);
  EXPECT_EQ(classes[1 * 10 + 0], PixelClass::kFloor);
  EXPECT_EQ(classes[3 * 10 + 7], PixelClass::kFloor);  // beside both the drop-out and the 2-wide region

  // The paper's rule raises poles around every one of them.
  ObstacleDetector paper(everyInvalidPixelRaisesPoles(), levelCameraOneMetreUp(), CalibrationMask::none(10, 6));
  paper.setVectorPath(GetParam());
  paper.detect(frame, d, &classes);
  EXPECT_EQ(classes[1 * 10 + 0], PixelClass::kPoleFloor);
  EXPECT_EQ(classes[3 * 10 + 7], PixelClass::kPoleFloor);
}

// Sources cross the 64-pixel words of the bit planes: regions of no reading of every width from 1 to
// 5 at every offset around the word edges of a 200-pixel row, some 2 rows tall and some 3, and the
// kernel's poles are exactly the floor pixels next to a bottom row of a 3 x 3 block, worked out here
// pixel by pixel from its own classes.
TEST_P(HandMadeImage, PoleSourcesAcrossWordEdgesAreTheBottomRowsOfThreeByThreeBlocks) {
  const int width = 200, height = 40;
  std::vector<std::pair<int, int>> invalid;
  int v0 = 2;
  for (int edge : {64, 128, 192})
    for (int region_width = 1; region_width <= 5; ++region_width)
      for (int offset = -region_width; offset <= 1; ++offset, v0 = v0 % 30 + 5) {
        const int rows = region_width % 2 ? 3 : 2;
        for (int v = v0; v < v0 + rows; ++v)
          for (int u = edge + offset; u < edge + offset + region_width; ++u)
            if (u < width) invalid.push_back({u, v});
      }
  const DepthImage frame = floorFrame(width, height, 20.0, invalid);
  ObstacleDetector detector(regionsOfNoReadingRaisePoles(), levelCameraOneMetreUp(), CalibrationMask::none(width, height));
  detector.setVectorPath(GetParam());
  FrameDetection d;
  std::vector<PixelClass> classes;
  detector.detect(frame, d, &classes);
  auto no_reading = [&](int u, int v) {
    return u >= 0 && u < width && v >= 0 && v < height && classes[static_cast<std::size_t>(v) * width + u] == PixelClass::kNoReading;
  };
  auto source = [&](int u, int v) {
    for (int right = u; right <= u + 2; ++right) {
      bool block = true;
      for (int vv = v - 2; vv <= v; ++vv)
        for (int uu = right - 2; uu <= right; ++uu) block = block && no_reading(uu, vv);
      if (block) return true;
    }
    return false;
  };
  int poles = 0;
  for (int v = 0; v < height; ++v)
    for (int u = 0; u < width; ++u) {
      const PixelClass c = classes[static_cast<std::size_t>(v) * width + u];
      if (c != PixelClass::kFloor && c != PixelClass::kPoleFloor) continue;
      bool near_source = false;
      for (int dv = -1; dv <= 1; ++dv)
        for (int du = -1; du <= 1; ++du) near_source = near_source || source(u + du, v + dv);
      EXPECT_EQ(c == PixelClass::kPoleFloor, near_source) << "pixel (" << u << ", " << v << ")";
      poles += c == PixelClass::kPoleFloor;
    }
  EXPECT_GT(poles, 40);  // the 3 x 3 and wider 3-row regions raise some
}

TEST(ObstacleDetector, MaskedInvalidPixelsRaiseNoPolesButStillCountAsInvalid) {
  const DepthImage frame = handMadeFrame();
  CalibrationMask mask = CalibrationMask::none(4, 3);
  mask.masked[2 * 4 + 1] = 1;  // pixel (1,2)
  ObstacleDetector detector(everyInvalidPixelRaisesPoles(), levelCameraOneMetreUp(), mask);
  FrameDetection d;
  std::vector<PixelClass> classes;
  detector.detect(frame, d, &classes);
  EXPECT_EQ(classes[2 * 4 + 1], PixelClass::kNoReadingMasked);
  EXPECT_EQ(classes[1 * 4 + 0], PixelClass::kPoleFloor);  // still touches (0,0)
  EXPECT_EQ(classes[2 * 4 + 0], PixelClass::kFloor);
  EXPECT_EQ(classes[2 * 4 + 2], PixelClass::kFloor);
  EXPECT_EQ(d.num_invalid, 3);
  EXPECT_EQ(d.num_invalid_unmasked, 2);
  EXPECT_DOUBLE_EQ(d.invalidRatio(), 0.25);
  EXPECT_DOUBLE_EQ(d.invalidRatioUnmasked(), 2.0 / 11.0);
}

TEST(ObstacleDetector, RawElevenBitFramesUseTheirConversion) {
  // Raw value r with 1/z = -0.0030711016 r + 3.3309495161: r = 759 gives z = 1.0000 m (row 2 floor).
  DepthImage frame = handMadeFrame();
  frame.encoding = DepthEncoding::kinectRaw();
  for (auto& s : frame.pixels) s = DepthEncoding::kRawNoReading;
  frame.pixels[2 * 4 + 0] = 759;
  ASSERT_NEAR(frame.metresAt(0, 2), 1.0, 0.003);
  ObstacleDetector detector(DetectorParams{}, levelCameraOneMetreUp(), CalibrationMask::none(4, 3));
  FrameDetection d;
  std::vector<PixelClass> classes;
  detector.detect(frame, d, &classes);
  EXPECT_EQ(classes[2 * 4 + 0], PixelClass::kPoleFloor);  // floor, next to no-reading pixels
  EXPECT_EQ(d.num_invalid, 11);
}

TEST(ObstacleDetector, ReadingsOutsideTheDepthRangeCountAsNoReading) {
  DepthImage frame = handMadeFrame();
  frame.pixels[1 * 4 + 3] = 200;  // 0.2 m: nearer than min_depth_m 0.3
  ObstacleDetector detector(DetectorParams{}, levelCameraOneMetreUp(), CalibrationMask::none(4, 3));
  FrameDetection d;
  std::vector<PixelClass> classes;
  detector.detect(frame, d, &classes);
  EXPECT_EQ(classes[1 * 4 + 3], PixelClass::kNoReading);
  EXPECT_EQ(d.num_invalid, 4);
}

TEST(ObstacleDetector, RejectsAFrameOfAnotherSize) {
  ObstacleDetector detector(DetectorParams{}, levelCameraOneMetreUp(), CalibrationMask::none(8, 3));
  FrameDetection d;
  EXPECT_THROW(detector.detect(handMadeFrame(), d), std::invalid_argument);
}

// Ten calibration frames of a floor with 8 % scattered drop-out and a region that never reads: the
// mask holds the region (grown by a pixel) and not the scattered drop-out, which would cover nearly
// everything as a union of ten frames; one frame alone gives the union.
TEST(CalibrationMask, MasksWhatPersistsNotTheScatteredDropOutOfAGlossyFloor) {
  std::mt19937 random(7);
  std::bernoulli_distribution drop(0.08);
  std::vector<DepthImage> frames;
  for (int i = 0; i < 10; ++i) {
    std::vector<std::pair<int, int>> invalid;
    for (int v = 0; v < 40; ++v)
      for (int u = 0; u < 60; ++u)
        if ((u >= 10 && u < 20 && v >= 10 && v < 20) || drop(random)) invalid.push_back({u, v});
    frames.push_back(floorFrame(60, 40, 40.0, invalid));
  }
  // Rows 0-3 read pass-under, the rest floor (within 10 m): valid but for the drop-out and the region.
  const CalibrationMask persistent = CalibrationMask::fromFrames(frames, 1, 0.3, 10.0, 0.5);
  EXPECT_EQ(persistent.masked[15 * 60 + 15], 1);
  EXPECT_EQ(persistent.masked[9 * 60 + 9], 1);  // the region's corner grown by one pixel
  EXPECT_GE(persistent.maskedCount(), 12 * 12);
  EXPECT_LT(persistent.maskedCount(), 12 * 12 + 150);  // a scattered pixel in 5 of 10 frames is rare
  const CalibrationMask union_of_all = CalibrationMask::fromFrames(frames, 1, 0.3, 10.0, 0.0);
  EXPECT_GT(union_of_all.maskedCount(), 60 * 40 * 9 / 10);
  EXPECT_EQ(CalibrationMask::fromFrames({frames[0]}, 0, 0.3, 10.0, 0.5).maskedCount(),
            CalibrationMask::fromFrames({frames[0]}, 0, 0.3, 10.0, 0.0).maskedCount());
  EXPECT_THROW(CalibrationMask::fromFrames(frames, 1, 0.3, 10.0, 1.5), std::invalid_argument);
}

// The fast detector against the literal eq. 4-7 on full frames, with floor pixels placed by the same
// rule. Float against double changes the cell of a pixel lying within about 1e-6 of a cell edge, so a
// handful of pixels may move; cell flags must agree almost everywhere, and the validity figures
// exactly.
void expectAgreesWithLiteral(const DepthImage& frame, const GroundPlane& plane, const CalibrationMask& mask) {
  for (auto [path, params] : {std::pair{ObstacleDetector::VectorPath::kBaseline, everyInvalidPixelRaisesPoles()},
                              std::pair{ObstacleDetector::bestVectorPath(), everyInvalidPixelRaisesPoles()},
                              std::pair{ObstacleDetector::VectorPath::kBaseline, regionsOfNoReadingRaisePoles()},
                              std::pair{ObstacleDetector::bestVectorPath(), regionsOfNoReadingRaisePoles()}}) {
    SCOPED_TRACE("pole_min_block_px " + std::to_string(params.pole_min_block_px));
    ObstacleDetector detector(params, plane, mask);
    detector.setVectorPath(path);
    FrameDetection fast;
    detector.detect(frame, fast);
    const FrameDetection literal =
        detectObstaclesLiteral(frame, params, plane, mask, FloorCellRule::kRayFloorIntersection);
    EXPECT_EQ(fast.num_invalid, literal.num_invalid);
    EXPECT_EQ(fast.num_invalid_unmasked, literal.num_invalid_unmasked);
    long differing_pixels = 0;
    for (std::size_t i = 0; i < fast.counts.size(); ++i)
      differing_pixels += std::abs(static_cast<long>(fast.counts[i]) - static_cast<long>(literal.counts[i]));
    EXPECT_LT(differing_pixels, 40) << "pixels counted in other (cell, class) slots";
    const auto a = cellFlags(fast, 1, 1, 1), b = cellFlags(literal, 1, 1, 1);
    int differing_cells = 0;
    for (std::size_t i = 0; i < a.size(); ++i) differing_cells += a[i] != b[i];
    EXPECT_LE(differing_cells, 4);
  }
}

TEST(ObstacleDetector, AgreesWithTheLiteralPaperEquationsOnASyntheticFrame) {
  const DepthImage frame = DepthRenderer{SensorModel{}}.render(fixtureScene(), fixturePose(0), 1000, 0, 0);
  expectAgreesWithLiteral(frame, floorInCameraFrame(fixturePose(0)), CalibrationMask::none(640, 480));
}

// A camera lower than tau_h: the raw thresholds of tau and tau_h then have opposite signs, which
// takes the detector's general raw path.
TEST(ObstacleDetector, AgreesWithTheLiteralPaperEquationsForACameraBelowTauH) {
  CameraPose pose = fixturePose(0);
  pose.position.z() = 0.35;
  const DepthImage frame = DepthRenderer{SensorModel{}}.render(fixtureScene(), pose, 1000, 0, 0);
  ASSERT_EQ(frame.encoding.format, DepthFormat::kRaw11Bit);
  expectAgreesWithLiteral(frame, floorInCameraFrame(pose), CalibrationMask::none(640, 480));
}

TEST(ObstacleDetector, AgreesWithTheLiteralPaperEquationsOnRealFrames) {
  for (const char* name : {"nyu_raw_basement", "cape_tunnel", "nyu_dining_1"}) {
    SCOPED_TRACE(name);
    const DepthImage frame = loadRealFrame(realFrame(name));
    const CalibrationResult c = calibrate({frame}, CalibrationParams{});
    ASSERT_TRUE(c.fit.acceptable());
    expectAgreesWithLiteral(frame, c.calibration.plane,
                            CalibrationMask::borderFromFrames({frame}, 0.95, 0.3, 10.0));
  }
}

// The two rules for where a pole goes differ by the floor pixel's height error times distance over
// camera height: on real frames nearly every pole cell of one rule has one of the other within a cell.
TEST(ObstacleDetector, PoleCellsOfBothFloorRulesAgreeWithinACell) {
  for (const char* name : {"nyu_raw_basement", "cape_tunnel", "nyu_dining_1"}) {
    SCOPED_TRACE(name);
    const DepthImage frame = loadRealFrame(realFrame(name));
    const CalibrationResult c = calibrate({frame}, CalibrationParams{});
    const CalibrationMask mask = CalibrationMask::borderFromFrames({frame}, 0.95, 0.3, 10.0);
    const auto paper = cellFlags(
        detectObstaclesLiteral(frame, DetectorParams{}, c.calibration.plane, mask, FloorCellRule::kProjectMeasuredPoint), 1, 1, 1000000);
    const auto ours = cellFlags(
        detectObstaclesLiteral(frame, DetectorParams{}, c.calibration.plane, mask, FloorCellRule::kRayFloorIntersection), 1, 1, 1000000);
    const GridGeometry g;
    auto matched_share = [&](const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
      int poles = 0, matched = 0;
      for (int ix = 0; ix < g.numX(); ++ix)
        for (int iy = 0; iy < g.numY(); ++iy) {
          if (!(a[ix * g.numY() + iy] & kCellPole)) continue;
          ++poles;
          bool near = false;
          for (int dx = -1; dx <= 1; ++dx)
            for (int dy = -1; dy <= 1; ++dy) {
              const int jx = ix + dx, jy = iy + dy;
              if (jx >= 0 && jx < g.numX() && jy >= 0 && jy < g.numY()) near |= (b[jx * g.numY() + jy] & kCellPole) != 0;
            }
          matched += near;
        }
      return poles ? double(matched) / poles : 1.0;
    };
    EXPECT_GT(matched_share(paper, ours), 0.85);
    EXPECT_GT(matched_share(ours, paper), 0.85);
  }
}

// Every vector path this CPU runs (baseline, AVX2, AVX-512) against the baseline, on every real
// frame of shared/data/real (raw 11-bit and millimetres, their own sizes), with the floor calibrated
// in it (or a level one where none is found) and two masks: its calibration mask (which masks every
// pixel with no reading in that frame, so no pole is raised) and its border only (poles raised):
// counts, validity and every pixel's class the same, bit for bit; with both pole rules (the
// paper's, and 3 x 3 blocks, the default).
TEST(ObstacleDetector, EveryVectorPathIsBitIdenticalToTheBaselineOnEveryRealFrame) {
  const auto paths = ObstacleDetector::availableVectorPaths();
  ASSERT_FALSE(paths.empty());
  int compared = 0;
  long poles_compared = 0;
  for (const RealFrame& real : realFrames()) {
    SCOPED_TRACE(real.name);
    const DepthImage frame = loadRealFrame(real);
    const CalibrationResult c = calibrate({frame}, CalibrationParams{});
    const GroundPlane plane = c.fit.acceptable() ? c.calibration.plane : GroundPlane{{0.0, -1.0, 0.0}, 1.0};
    const CalibrationMask calibration_mask =
        c.fit.acceptable() ? c.calibration.mask : CalibrationMask::none(frame.width, frame.height);
    const CalibrationMask border_mask = CalibrationMask::borderFromFrames({frame}, 0.95, 0.3, 10.0);
    for (const auto& [mask_name, mask] : {std::pair<const char*, const CalibrationMask&>{"calibration mask", calibration_mask},
                                           std::pair<const char*, const CalibrationMask&>{"border mask", border_mask}}) {
      for (const DetectorParams& params : {everyInvalidPixelRaisesPoles(), DetectorParams{}}) {
        SCOPED_TRACE(std::string(mask_name) + ", pole_min_block_px " + std::to_string(params.pole_min_block_px));
        ObstacleDetector baseline(params, plane, mask);
        baseline.setVectorPath(ObstacleDetector::VectorPath::kBaseline);
        FrameDetection expected;
        std::vector<PixelClass> expected_classes;
        baseline.detect(frame, expected, &expected_classes);
        for (const auto path : paths) {
          SCOPED_TRACE(toString(path));
          ObstacleDetector detector(params, plane, mask);
          detector.setVectorPath(path);
          FrameDetection got;
          std::vector<PixelClass> classes;
          detector.detect(frame, got, &classes);
          EXPECT_EQ(got.counts, expected.counts);
          EXPECT_EQ(got.num_invalid, expected.num_invalid);
          EXPECT_EQ(got.num_invalid_unmasked, expected.num_invalid_unmasked);
          EXPECT_TRUE(classes == expected_classes) << "a pixel's class differs";
          ++compared;
        }
        for (int cell = 0; cell <= expected.num_cells; ++cell) poles_compared += expected.count(cell, PixelClass::kPoleFloor);
      }
    }
  }
  EXPECT_GE(realFrames().size(), 10u);  // the shared data are there: the loop compared something
  EXPECT_GT(poles_compared, 1000) << "the comparisons raised (almost) no pole";
  std::printf("%d comparisons: %zu real frames x 2 masks x 2 pole rules x %zu vector paths; %ld pole pixels\n", compared,
              realFrames().size(), paths.size(), poles_compared);
}

TEST(CalibrationMask, UnionOfNoReadingPixelsDilatedByOne) {
  DepthImage f = handMadeFrame();
  const CalibrationMask mask = CalibrationMask::fromFrames({f}, 1, 0.3, 10.0);
  // (0,0), (1,0), (1,2) have no reading; dilation by one covers columns 0-2 of rows 0-2 except... all
  // of them: every pixel of columns 0..2 is within one of an invalid pixel; column 3 is not.
  for (int v = 0; v < 3; ++v) {
    for (int u = 0; u < 3; ++u) EXPECT_EQ(mask.masked[v * 4 + u], 1) << u << "," << v;
    EXPECT_EQ(mask.masked[v * 4 + 3], 0) << v;
  }
  EXPECT_EQ(mask.maskedCount(), 9);
}

}  // namespace
}  // namespace poleguard
