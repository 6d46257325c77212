#include "poleguard/viewer/viewer_picture.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "poleguard/detector/detection_pictures.hpp"

namespace poleguard {

namespace {

constexpr int kGap = 8;
constexpr int kDepthWidth = 640, kDepthHeight = 480;

cv::Mat depthPanel(const ViewerInputs& in) {
  if (!in.depth) {
    cv::Mat blank(kDepthHeight, kDepthWidth, CV_8UC3, cv::Scalar(40, 40, 40));
    cv::putText(blank, "no DEPTH yet", {20, 40}, cv::FONT_HERSHEY_SIMPLEX, 0.8, cv::Scalar(viewer_colours::kText), 1,
                cv::LINE_AA);
    return blank;
  }
  const DepthImage& f = *in.depth;
  std::vector<PixelClass> classes = in.classes;
  if (classes.size() != f.pixelCount()) {
    // No plane to classify with: grey depth (drawn like pass-under pixels), invalid black.
    classes.assign(f.pixelCount(), PixelClass::kPassUnder);
    for (int v = 0; v < f.height; ++v)
      for (int u = 0; u < f.width; ++u)
        if (!(f.metresAt(u, v) > 0.0)) classes[static_cast<std::size_t>(v) * f.width + u] = PixelClass::kNoReading;
  }
  cv::Mat picture = classifiedDepthPicture(f, classes);
  if (picture.cols != kDepthWidth || picture.rows != kDepthHeight)
    cv::resize(picture, picture, {kDepthWidth, kDepthHeight}, 0, 0, cv::INTER_NEAREST);
  if (in.classes.size() != f.pixelCount()) {
    cv::rectangle(picture, {0, 0}, {kDepthWidth - 1, 30}, cv::Scalar(0, 0, 0), cv::FILLED);
    cv::putText(picture, "no plane: depth in grey, unclassified (--plane FILE, or wait for GROUND_PLANE)", {8, 21},
                cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(viewer_colours::kText), 1, cv::LINE_AA);
  }
  return picture;
}

GridGeometry gridOf(const ViewerInputs& in) { return in.grid ? *in.grid : GridGeometry{}; }

cv::Vec3b mapCellColour(std::uint8_t cell) {
  switch (static_cast<ViewerMapCell>(cell)) {
    case ViewerMapCell::kFree: return picture_colours::kFloorCell;
    case ViewerMapCell::kDriven: return viewer_colours::kDriven;
    case ViewerMapCell::kObstacle: return picture_colours::kObstacle;
    case ViewerMapCell::kPole: return picture_colours::kPole;
    case ViewerMapCell::kHeard: return viewer_colours::kHeard;
    case ViewerMapCell::kDrop: return picture_colours::kDropCell;
    case ViewerMapCell::kUnknown: break;
  }
  return picture_colours::kUnknownCell;  // and any value no CELL_* has
}

// Every pixel of the panel, taken back to the robot's frame (ahead up, left to the left), then to
// the odometry frame, looks up its map cell; outside the window is unknown.
cv::Mat mapPanel(const ViewerLocalMap& map) {
  cv::Mat panel(kViewerMapPanel, kViewerMapPanel, CV_8UC3);
  const double c = std::cos(map.robot_theta_rad), s = std::sin(map.robot_theta_rad);
  const double centre = kViewerMapPanel / 2.0;
  const bool sized = map.num_x > 0 && map.num_y > 0 && map.resolution_m > 0.0 &&
                     map.cells.size() == static_cast<std::size_t>(map.num_x) * map.num_y;
  for (int row = 0; row < kViewerMapPanel; ++row)
    for (int col = 0; col < kViewerMapPanel; ++col) {
      const double ahead = (centre - (row + 0.5)) / kViewerMapPixelsPerMetre;
      const double left = (centre - (col + 0.5)) / kViewerMapPixelsPerMetre;
      const double x = map.robot_x_m + c * ahead - s * left, y = map.robot_y_m + s * ahead + c * left;
      const double i = std::floor((x - map.origin_x_m) / map.resolution_m);
      const double j = std::floor((y - map.origin_y_m) / map.resolution_m);
      std::uint8_t cell = 0;
      if (sized && i >= 0 && j >= 0 && i < map.num_x && j < map.num_y)
        cell = map.cells[static_cast<std::size_t>(i) * map.num_y + static_cast<std::size_t>(j)];
      panel.at<cv::Vec3b>(row, col) = mapCellColour(cell);
    }
  // The robot: its centre and a line to 0.3 m ahead.
  const cv::Point at(kViewerMapPanel / 2, kViewerMapPanel / 2);
  cv::circle(panel, at, 4, cv::Scalar(viewer_colours::kRobot), cv::FILLED);
  cv::line(panel, at, {at.x, at.y - static_cast<int>(0.3 * kViewerMapPixelsPerMetre)}, cv::Scalar(viewer_colours::kRobot), 2);
  return panel;
}

}  // namespace

cv::Point viewerMapPoint(const ViewerInputs& in, double ahead_m, double left_m) {
  const int left_of_map = kDepthWidth + kGap + gridOf(in).numY() * gridPixelsPerCell(gridOf(in)) + kGap;
  return {left_of_map + static_cast<int>(std::floor(kViewerMapPanel / 2.0 - left_m * kViewerMapPixelsPerMetre)),
          static_cast<int>(std::floor(kViewerMapPanel / 2.0 - ahead_m * kViewerMapPixelsPerMetre))};
}

cv::Point viewerCellCentre(const ViewerInputs& in, int ix, int iy) {
  const GridGeometry g = gridOf(in);
  const int p = gridPixelsPerCell(g);
  return {kDepthWidth + kGap + (g.numY() - 1 - iy) * p + p / 2, (g.numX() - 1 - ix) * p + p / 2};
}

namespace {
// Guard mode's zones on the map panel (robot at its centre, facing up): the band of each zone ahead
// of the grown footprint's front, as wide as it.
void drawZones(cv::Mat& panel, const ViewerZones& z) {
  const double c = kViewerMapPanel / 2.0, k = kViewerMapPixelsPerMetre;
  auto row = [&](double ahead) { return static_cast<int>(std::lround(c - ahead * k)); };
  const int left = static_cast<int>(std::lround(c - z.half_width_m * k)), right = static_cast<int>(std::lround(c + z.half_width_m * k));
  cv::rectangle(panel, {left, row(z.half_length_m + z.slowdown_m)}, {right, row(z.half_length_m)},
                cv::Scalar(viewer_colours::kSlowdownZone), 1);
  cv::rectangle(panel, {left, row(z.half_length_m + z.stop_m)}, {right, row(z.half_length_m)},
                cv::Scalar(viewer_colours::kStopZone), 2);
}
}  // namespace

namespace {
// A bar `metres` long at `pixels_per_metre` in the panel's bottom-left corner, labelled.
void drawScale(cv::Mat& panel, double pixels_per_metre) {
  const int length = static_cast<int>(std::lround(pixels_per_metre)), y = panel.rows - 10;
  cv::line(panel, {10, y}, {10 + length, y}, cv::Scalar(viewer_colours::kText), 2);
  for (const int x : {10, 10 + length}) cv::line(panel, {x, y - 4}, {x, y + 4}, cv::Scalar(viewer_colours::kText), 1);
  cv::putText(panel, "1 m", {14 + length, y + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(viewer_colours::kText), 1,
              cv::LINE_AA);
}

// The colours, a swatch and a word each, from the left of the band at `top`.
void drawLegend(cv::Mat& out, int top, bool with_map) {
  namespace c = picture_colours;
  std::vector<std::pair<cv::Vec3b, const char*>> keys{
      {c::kFloorCell, "floor"},          {c::kObstacle, "obstacle"},  {c::kPole, "pole"},
      {c::kBelowFloor, "below floor"},   {c::kNoReading, "no reading"}, {c::kUnknownCell, "unseen"},
      {viewer_colours::kControlBox, "control box"}};
  if (with_map) {
    keys.push_back({viewer_colours::kDriven, "driven"});
    keys.push_back({viewer_colours::kHeard, "sonar only"});
    keys.push_back({c::kDropCell, "drop"});
  }
  int x = 6;
  for (const auto& [colour, word] : keys) {
    cv::rectangle(out, {x, top + 6}, {x + 14, top + 20}, cv::Scalar(colour), cv::FILLED);
    cv::rectangle(out, {x, top + 6}, {x + 14, top + 20}, cv::Scalar(120, 120, 120), 1);
    cv::putText(out, word, {x + 19, top + 18}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(viewer_colours::kText), 1,
                cv::LINE_AA);
    int baseline = 0;
    x += 19 + cv::getTextSize(word, cv::FONT_HERSHEY_SIMPLEX, 0.45, 1, &baseline).width + 14;
  }
}
}  // namespace

cv::Mat viewerPicture(const ViewerInputs& in) {
  const GridGeometry g = gridOf(in);
  const int p = gridPixelsPerCell(g);
  std::vector<std::uint8_t> flags = in.cell_flags;
  if (flags.size() != static_cast<std::size_t>(g.numCells())) flags.assign(g.numCells(), 0);
  cv::Mat grid = gridPicture(g, flags, p);
  // The control box, in the grid's picture coordinates (x forward is up, y left is left).
  auto at = [&](double x, double y) {
    return cv::Point(static_cast<int>((g.y_max_m - y) / g.cell_size_m * p), static_cast<int>((g.x_max_m - x) / g.cell_size_m * p));
  };
  cv::rectangle(grid, at(in.box_x_max_m, in.box_y_max_m), at(in.box_x_min_m, in.box_y_min_m),
                cv::Scalar(viewer_colours::kControlBox), 2);
  drawScale(grid, p / g.cell_size_m);

  const cv::Mat depth = depthPanel(in);
  cv::Mat map = in.local_map ? mapPanel(*in.local_map) : cv::Mat();
  if (!map.empty() && in.request) drawZones(map, in.zones);
  if (!map.empty()) drawScale(map, kViewerMapPixelsPerMetre);
  const int panels = std::max({depth.rows, grid.rows, map.rows});
  const int height = panels + kViewerLegendHeight + kViewerTextHeight;
  const int width = depth.cols + kGap + grid.cols + (map.empty() ? 0 : kGap + map.cols);
  cv::Mat out(height, width, CV_8UC3, cv::Scalar(0, 0, 0));
  depth.copyTo(out(cv::Rect(0, 0, depth.cols, depth.rows)));
  grid.copyTo(out(cv::Rect(depth.cols + kGap, 0, grid.cols, grid.rows)));
  if (!map.empty()) map.copyTo(out(cv::Rect(depth.cols + kGap + grid.cols + kGap, 0, map.cols, map.rows)));
  drawLegend(out, panels, !map.empty());

  char line[384];
  char velocity[64] = "no command yet", ratio[48] = "no validity yet", request[96] = "";
  if (in.linear_mps && in.angular_radps)
    std::snprintf(velocity, sizeof velocity, "v %+.2f m/s  w %+.2f rad/s", *in.linear_mps, *in.angular_radps);
  if (in.invalid_ratio) std::snprintf(ratio, sizeof ratio, "invalid %.0f %%", *in.invalid_ratio * 100);
  if (in.request)
    std::snprintf(request, sizeof request, "asked by %.24s %+.2f m/s %+.2f rad/s  |  ", in.request->source.c_str(),
                  in.request->linear_mps, in.request->angular_radps);
  std::snprintf(line, sizeof line, "%s%s%s%s  %s  |  %s", in.frame_time.c_str(), in.frame_time.empty() ? "" : "  |  ",
                request, velocity, in.command_reason.c_str(), ratio);
  cv::putText(out, line, {6, height - 9}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(viewer_colours::kText), 1,
              cv::LINE_AA);
  return out;
}

}  // namespace poleguard
