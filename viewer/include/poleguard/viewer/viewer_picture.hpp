#pragma once
// What the viewer shows, as one picture: the depth image (invalid black, floor tinted, poles
// marked), the bird's-eye grid (obstacle and pole cells in their colours) with the control box, and
// a line with the commanded velocities, the command's reason and the validity ratio.
#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

#include "poleguard/common/depth_image.hpp"
#include "poleguard/detector/obstacle_detector.hpp"

namespace poleguard {

namespace viewer_colours {
inline const cv::Vec3b kControlBox{0, 220, 255};  // BGR yellow
inline const cv::Vec3b kText{255, 255, 255};
}  // namespace viewer_colours

struct ViewerInputs {
  std::optional<DepthImage> depth;
  std::vector<PixelClass> classes;  // per depth pixel; empty: grey depth, invalid black
  std::optional<GridGeometry> grid;
  std::vector<std::uint8_t> cell_flags;  // CellFlag bits, as OBSTACLE_GRID carries them
  double box_x_min_m = 0.0, box_x_max_m = 1.0, box_y_min_m = -0.35, box_y_max_m = 0.35;
  std::optional<double> linear_mps, angular_radps;
  std::string command_reason;
  std::optional<double> invalid_ratio;
};

inline constexpr int kViewerPixelsPerCell = 12;
inline constexpr int kViewerTextHeight = 28;

cv::Mat viewerPicture(const ViewerInputs& inputs);

// Where the centre of grid cell (ix, iy) lands in the picture (for tests and overlays).
cv::Point viewerCellCentre(const ViewerInputs& inputs, int ix, int iy);

}  // namespace poleguard
