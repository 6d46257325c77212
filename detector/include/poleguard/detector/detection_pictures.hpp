#pragma once
// Pictures of what the detector found: the depth image with each pixel's class coloured, and the
// bird's-eye grid. Shared by the demo and the viewer.
#include <opencv2/core.hpp>

#include <vector>

#include "poleguard/detector/obstacle_detector.hpp"

namespace poleguard {

// BGR colours of the pictures, so that tests can look for them.
namespace picture_colours {
inline const cv::Vec3b kNoReading{0, 0, 0};
inline const cv::Vec3b kNoReadingMasked{60, 60, 60};
inline const cv::Vec3b kObstacle{40, 40, 230};
inline const cv::Vec3b kPole{230, 60, 200};
inline const cv::Vec3b kBelowFloor{160, 60, 120};
inline const cv::Vec3b kFloorCell{90, 170, 90};
inline const cv::Vec3b kDropCell{0, 140, 255};  // orange: a drop
inline const cv::Vec3b kSuspectCell{170, 160, 40};  // teal: floor that should be seen gives no reading
inline const cv::Vec3b kUnknownCell{35, 35, 35};
}  // namespace picture_colours

// Depth as grey (near bright; pass-under pixels stay grey), floor tinted green, obstacle, pole and
// below-floor pixels in their colours, invalid black.
cv::Mat classifiedDepthPicture(const DepthImage& frame, const std::vector<PixelClass>& classes);

// The grid's pictures are 96 pixels to the metre (a 5 m grid is 480 pixels, as high as the depth
// image), whatever the cell: 12 pixels a 12.5 cm cell, 6 a 6.25 cm one; at least 2.
inline constexpr double kGridPicturePixelsPerMetre = 96.0;
int gridPixelsPerCell(const GridGeometry& grid);

// The grid seen from above, x (forward) up, y (left) to the left, `pixels_per_cell` on a side.
// A pole cell shows as pole even if it also holds obstacle points.
cv::Mat gridPicture(const GridGeometry& grid, const std::vector<std::uint8_t>& cell_flags, int pixels_per_cell);

}  // namespace poleguard
