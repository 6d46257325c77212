#include "poleguard/detector/detection_pictures.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace poleguard {

cv::Mat classifiedDepthPicture(const DepthImage& frame, const std::vector<PixelClass>& classes) {
  namespace c = picture_colours;
  cv::Mat out(frame.height, frame.width, CV_8UC3);
  for (int v = 0; v < frame.height; ++v)
    for (int u = 0; u < frame.width; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * frame.width + u;
      const double z = frame.metresAt(u, v);
      const auto grey = static_cast<std::uint8_t>(std::clamp(255.0 - z * 35.0, 40.0, 255.0));
      cv::Vec3b colour;
      switch (classes[i]) {
        case PixelClass::kNoReading: colour = c::kNoReading; break;
        case PixelClass::kNoReadingMasked: colour = c::kNoReadingMasked; break;
        case PixelClass::kFloor: colour = cv::Vec3b(grey / 2, grey, grey / 2); break;
        case PixelClass::kObstacle: colour = c::kObstacle; break;
        case PixelClass::kPassUnder: colour = cv::Vec3b(grey, grey, grey); break;
        case PixelClass::kBelowFloor: colour = c::kBelowFloor; break;
        case PixelClass::kDrop: colour = c::kDropCell; break;
        case PixelClass::kPoleFloor: colour = c::kPole; break;
      }
      out.at<cv::Vec3b>(v, u) = colour;
    }
  return out;
}

int gridPixelsPerCell(const GridGeometry& grid) {
  return std::max(2, static_cast<int>(std::lround(grid.cell_size_m * kGridPicturePixelsPerMetre)));
}

cv::Mat gridPicture(const GridGeometry& grid, const std::vector<std::uint8_t>& flags, int pixels_per_cell) {
  namespace c = picture_colours;
  const int nx = grid.numX(), ny = grid.numY();
  cv::Mat out(nx * pixels_per_cell, ny * pixels_per_cell, CV_8UC3, cv::Scalar(c::kUnknownCell));
  for (int ix = 0; ix < nx; ++ix)
    for (int iy = 0; iy < ny; ++iy) {
      const std::uint8_t f = flags[static_cast<std::size_t>(ix) * ny + iy];
      cv::Vec3b colour = c::kUnknownCell;
      if (f & kCellDrop) colour = c::kDropCell;
      else if (f & kCellPole) colour = c::kPole;
      else if (f & kCellObstacle) colour = c::kObstacle;
      else if (f & kCellFloor) colour = c::kFloorCell;
      else if (f & kCellSuspect) colour = c::kSuspectCell;
      else if (f & kCellBelowFloor) colour = c::kBelowFloor;
      // Row 0 of the picture is the far edge; column 0 is the left (largest y) edge.
      const int row = (nx - 1 - ix) * pixels_per_cell;
      const int col = (ny - 1 - iy) * pixels_per_cell;
      cv::rectangle(out, cv::Rect(col, row, pixels_per_cell, pixels_per_cell), cv::Scalar(colour), cv::FILLED);
    }
  // Cell borders and the camera's position at x = 0, y = 0.
  for (int ix = 0; ix <= nx; ++ix) cv::line(out, {0, ix * pixels_per_cell}, {out.cols, ix * pixels_per_cell}, {20, 20, 20});
  for (int iy = 0; iy <= ny; ++iy) cv::line(out, {iy * pixels_per_cell, 0}, {iy * pixels_per_cell, out.rows}, {20, 20, 20});
  const int camera_row = static_cast<int>((grid.x_max_m - 0.0) / grid.cell_size_m * pixels_per_cell);
  const int camera_col = static_cast<int>((grid.y_max_m - 0.0) / grid.cell_size_m * pixels_per_cell);
  cv::circle(out, {camera_col, std::min(camera_row, out.rows - 4)}, std::max(3, pixels_per_cell / 2), {255, 255, 255}, cv::FILLED);
  return out;
}

}  // namespace poleguard
