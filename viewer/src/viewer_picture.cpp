#include "poleguard/viewer/viewer_picture.hpp"

#include <opencv2/imgproc.hpp>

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
  return picture;
}

GridGeometry gridOf(const ViewerInputs& in) { return in.grid ? *in.grid : GridGeometry{}; }

}  // namespace

cv::Point viewerCellCentre(const ViewerInputs& in, int ix, int iy) {
  const GridGeometry g = gridOf(in);
  const int p = kViewerPixelsPerCell;
  return {kDepthWidth + kGap + (g.numY() - 1 - iy) * p + p / 2, (g.numX() - 1 - ix) * p + p / 2};
}

cv::Mat viewerPicture(const ViewerInputs& in) {
  const GridGeometry g = gridOf(in);
  const int p = kViewerPixelsPerCell;
  std::vector<std::uint8_t> flags = in.cell_flags;
  if (flags.size() != static_cast<std::size_t>(g.numCells())) flags.assign(g.numCells(), 0);
  cv::Mat grid = gridPicture(g, flags, p);
  // The control box, in the grid's picture coordinates (x forward is up, y left is left).
  auto at = [&](double x, double y) {
    return cv::Point(static_cast<int>((g.y_max_m - y) / g.cell_size_m * p), static_cast<int>((g.x_max_m - x) / g.cell_size_m * p));
  };
  cv::rectangle(grid, at(in.box_x_max_m, in.box_y_max_m), at(in.box_x_min_m, in.box_y_min_m),
                cv::Scalar(viewer_colours::kControlBox), 2);

  const cv::Mat depth = depthPanel(in);
  const int height = std::max(depth.rows, grid.rows) + kViewerTextHeight;
  cv::Mat out(height, depth.cols + kGap + grid.cols, CV_8UC3, cv::Scalar(0, 0, 0));
  depth.copyTo(out(cv::Rect(0, 0, depth.cols, depth.rows)));
  grid.copyTo(out(cv::Rect(depth.cols + kGap, 0, grid.cols, grid.rows)));

  char line[256];
  char velocity[64] = "no command yet", ratio[48] = "no validity yet";
  if (in.linear_mps && in.angular_radps)
    std::snprintf(velocity, sizeof velocity, "v %+.2f m/s  w %+.2f rad/s", *in.linear_mps, *in.angular_radps);
  if (in.invalid_ratio) std::snprintf(ratio, sizeof ratio, "invalid %.0f %%", *in.invalid_ratio * 100);
  std::snprintf(line, sizeof line, "%s  %s  |  %s", velocity, in.command_reason.c_str(), ratio);
  cv::putText(out, line, {6, height - 9}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(viewer_colours::kText), 1,
              cv::LINE_AA);
  return out;
}

}  // namespace poleguard
