// The viewer's picture: the expected colours at known cells, the control box, the depth panel.
#include <gtest/gtest.h>

#include <cmath>

#include "poleguard/detector/detection_pictures.hpp"
#include "poleguard/viewer/viewer_picture.hpp"

namespace poleguard {
namespace {

cv::Vec3b pixel(const cv::Mat& m, cv::Point p) { return m.at<cv::Vec3b>(p); }

TEST(ViewerPicture, CellsBoxDepthAndTextAreWhereAndWhatTheyShouldBe) {
  ViewerInputs in;
  in.grid = GridGeometry::paper();  // 40 x 40 cells of 12.5 cm, x 0..5 m, y -2.5..2.5 m
  in.cell_flags.assign(1600, 0);
  in.cell_flags[4 * 40 + 20] = kCellObstacle | kCellFloor;
  in.cell_flags[6 * 40 + 10] = kCellPole | kCellFloor;
  in.cell_flags[2 * 40 + 20] = kCellFloor;
  in.cell_flags[8 * 40 + 30] = kCellPole | kCellObstacle;  // a pole shows as a pole
  DepthImage f;
  f.width = 640;
  f.height = 480;
  f.encoding = DepthEncoding::millimetres();
  f.pixels.assign(640 * 480, 2000);
  f.pixels[100 * 640 + 50] = 0;  // no reading
  in.depth = f;
  in.classes.assign(640 * 480, PixelClass::kFloor);
  in.classes[100 * 640 + 50] = PixelClass::kNoReading;
  in.classes[300 * 640 + 400] = PixelClass::kPoleFloor;
  in.linear_mps = 0.2;
  in.angular_radps = -0.5;
  in.command_reason = "avoid";
  in.invalid_ratio = 0.12;

  const cv::Mat m = viewerPicture(in);
  ASSERT_EQ(gridPixelsPerCell(*in.grid), 12);
  ASSERT_EQ(m.cols, 640 + 8 + 40 * 12);
  ASSERT_EQ(m.rows, 480 + kViewerLegendHeight + kViewerTextHeight);
  namespace c = picture_colours;
  EXPECT_EQ(pixel(m, viewerCellCentre(in, 4, 20)), c::kObstacle);
  EXPECT_EQ(pixel(m, viewerCellCentre(in, 6, 10)), c::kPole);
  EXPECT_EQ(pixel(m, viewerCellCentre(in, 2, 20)), c::kFloorCell);
  EXPECT_EQ(pixel(m, viewerCellCentre(in, 8, 30)), c::kPole);
  EXPECT_EQ(pixel(m, viewerCellCentre(in, 30, 5)), c::kUnknownCell);
  // Cell (4, 20) is x 0.5-0.625 m, y 0-0.125 m: 4 cells from the bottom, 19 from the right.
  EXPECT_EQ(viewerCellCentre(in, 4, 20), cv::Point(640 + 8 + 19 * 12 + 6, 35 * 12 + 6));
  // The control box's far edge (x = 1 m) crosses the grid 4 m below its top, from y 0.35 to -0.35.
  const int far_row = static_cast<int>((5.0 - 1.0) / 0.125 * 12);
  EXPECT_EQ(pixel(m, {640 + 8 + 20 * 12, far_row}), viewer_colours::kControlBox);
  EXPECT_NE(pixel(m, {640 + 8 + 5 * 12, far_row}), viewer_colours::kControlBox);  // y = 1.9 m: outside it
  // Depth: invalid black, floor tinted green, a pole pixel in the pole colour.
  EXPECT_EQ(pixel(m, {50, 100}), c::kNoReading);
  const cv::Vec3b floor = pixel(m, {10, 10});
  EXPECT_GT(floor[1], floor[2]);
  EXPECT_GT(floor[1], floor[0]);
  EXPECT_EQ(pixel(m, {400, 300}), c::kPole);
  // The text line: light (anti-aliased white) letters in the bottom strip.
  int light = 0;
  for (int x = 0; x < m.cols; ++x)
    for (int y = 480 + kViewerLegendHeight; y < m.rows; ++y) {
      const cv::Vec3b p = pixel(m, {x, y});
      light += p[0] > 150 && p[1] > 150 && p[2] > 150;
    }
  EXPECT_GT(light, 300);
  // The legend beneath the panels: its first swatch is the floor's colour; the grid's 1 m scale bar
  // (96 pixels) in its bottom-left corner, white.
  EXPECT_EQ(pixel(m, {13, 480 + 13}), c::kFloorCell);
  EXPECT_EQ(pixel(m, {640 + 8 + 10 + 48, 480 - 10}), viewer_colours::kText);
  EXPECT_NE(pixel(m, {640 + 8 + 10 + 48, 480 - 30}), viewer_colours::kText);
}

TEST(ViewerPicture, WithoutAPlaneTheDepthPanelSaysWhyItIsGrey) {
  ViewerInputs in;
  DepthImage f;
  f.width = 640;
  f.height = 480;
  f.encoding = DepthEncoding::millimetres();
  f.pixels.assign(640 * 480, 2000);
  in.depth = f;  // no classes: no plane to classify with
  const cv::Mat m = viewerPicture(in);
  int light = 0, dark = 0;
  for (int x = 0; x < 640; ++x)
    for (int y = 0; y < 30; ++y) {
      const cv::Vec3b p = pixel(m, {x, y});
      light += p[0] > 150 && p[1] > 150 && p[2] > 150;
      dark += p == cv::Vec3b(0, 0, 0);
    }
  EXPECT_GT(light, 300);        // the words
  EXPECT_GT(dark, 640 * 30 / 2);  // on a black band
  in.classes.assign(640 * 480, PixelClass::kFloor);
  EXPECT_EQ(pixel(viewerPicture(in), {5, 5}), pixel(viewerPicture(in), {5, 100}));  // classified: no band
}

// A 4 x 4 m window of 5 cm cells from (-2, -2), the robot at (0.5, 0) facing +y (90 degrees left):
// an obstacle 1 m to its left in the odometry frame (0.5, 1) is 1 m ahead of it, so straight up in
// the panel; a pole at (1.5, 0) is 1 m to its right; the cells it has driven over are under it.
TEST(ViewerPicture, TheLocalMapIsDrawnAroundTheRobotHeadingUp) {
  ViewerInputs in;
  ViewerLocalMap map;
  map.origin_x_m = map.origin_y_m = -2.0;
  map.num_x = map.num_y = 80;
  map.robot_x_m = 0.5;
  map.robot_y_m = 0.0;
  map.robot_theta_rad = M_PI / 2;
  map.cells.assign(80 * 80, std::uint8_t(ViewerMapCell::kFree));
  auto cell = [&](double x, double y) -> std::uint8_t& {
    return map.cells[static_cast<std::size_t>(std::floor((x + 2.0) / 0.05)) * 80 +
                     static_cast<std::size_t>(std::floor((y + 2.0) / 0.05))];
  };
  cell(0.52, 1.02) = std::uint8_t(ViewerMapCell::kObstacle);
  cell(1.52, 0.02) = std::uint8_t(ViewerMapCell::kPole);
  cell(0.42, -0.18) = std::uint8_t(ViewerMapCell::kDriven);  // driven: in the robot's frame 0.15-0.2 m behind its centre, 5-10 cm left
  in.local_map = map;
  const cv::Mat m = viewerPicture(in);
  // The default grid: 80 x 80 cells of 6.25 cm, 6 pixels each (480 pixels, as the depth image).
  ASSERT_EQ(gridPixelsPerCell(GridGeometry{}), 6);
  ASSERT_EQ(m.cols, 640 + 8 + 80 * 6 + 8 + kViewerMapPanel);
  namespace c = picture_colours;
  EXPECT_EQ(pixel(m, viewerMapPoint(in, 1.025, -0.025)), c::kObstacle);
  EXPECT_EQ(pixel(m, viewerMapPoint(in, 0.025, -1.025)), c::kPole);
  EXPECT_EQ(pixel(m, viewerMapPoint(in, -0.175, 0.075)), viewer_colours::kDriven);
  EXPECT_EQ(pixel(m, viewerMapPoint(in, 1.025, 1.025)), c::kFloorCell);
  // Beyond the window (3 m ahead is y = 3 m): unknown.
  EXPECT_EQ(pixel(m, viewerMapPoint(in, 3.0, 0.0)), c::kUnknownCell);
  // The robot's heading line, up from the centre.
  EXPECT_EQ(pixel(m, viewerMapPoint(in, 0.2, 0.0)), viewer_colours::kRobot);
}

// Guard mode: while a request holds, the zones ahead of the grown footprint (front 0.30 m ahead,
// sides 0.30 m out): the slowdown zone's band to 0.70 m ahead in orange, the stop zone's to 0.40 m
// in red, over it. Their left edges at 0.30 m left; nothing there without a request.
TEST(ViewerPicture, GuardModesZonesAreDrawnWhileARequestHolds) {
  ViewerInputs in;
  ViewerLocalMap map;
  map.origin_x_m = map.origin_y_m = -2.0;
  map.num_x = map.num_y = 80;
  map.cells.assign(80 * 80, std::uint8_t(ViewerMapCell::kFree));
  in.local_map = map;
  namespace c = picture_colours;
  EXPECT_EQ(pixel(viewerPicture(in), viewerMapPoint(in, 0.55, 0.30)), c::kFloorCell);
  in.request = ViewerRequest{"teleop", 0.2, 0.0};
  const cv::Mat m = viewerPicture(in);
  EXPECT_EQ(pixel(m, viewerMapPoint(in, 0.55, 0.30)), viewer_colours::kSlowdownZone);
  EXPECT_EQ(pixel(m, viewerMapPoint(in, 0.35, 0.30)), viewer_colours::kStopZone);
  EXPECT_EQ(pixel(m, viewerMapPoint(in, 0.85, 0.30)), c::kFloorCell);  // beyond the zones
}

TEST(ViewerPicture, WithoutInputsItStillDrawsAndSaysSo) {
  const cv::Mat m = viewerPicture(ViewerInputs{});
  EXPECT_EQ(m.rows, 480 + kViewerLegendHeight + kViewerTextHeight);
  EXPECT_EQ(pixel(m, viewerCellCentre(ViewerInputs{}, 10, 10)), picture_colours::kUnknownCell);
}

}  // namespace
}  // namespace poleguard
