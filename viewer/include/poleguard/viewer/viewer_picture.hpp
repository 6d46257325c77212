#pragma once
// What the viewer shows, as one picture: the depth image (invalid black, floor tinted, poles
// marked), the bird's-eye grid (obstacle and pole cells in their colours) with the control box,
// once the controller publishes one the local map around the robot (heading up, as the grid), and
// a line with the commanded velocities, the command's reason and the validity ratio; with a request
// in force (guard mode), the request on that line and guard mode's zones on the map panel. Beneath
// the panels a legend of the colours and a 1 m scale for the grid and the map; the depth frame's
// time on the line; without a plane the depth panel says why it is grey.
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
inline const cv::Vec3b kDriven{200, 150, 60};  // BGR: the map's cells the footprint has been over
inline const cv::Vec3b kRobot{255, 255, 255};
inline const cv::Vec3b kHeard{200, 60, 200};  // BGR purple: a sonar echo the camera does not hold
inline const cv::Vec3b kStopZone{40, 40, 230};      // BGR red: guard mode's stop zone
inline const cv::Vec3b kSlowdownZone{0, 150, 255};  // BGR orange: its slowdown zone
}  // namespace viewer_colours

// A LOCAL_MAP cell, by local_map_t's CELL_* values (viewer_main checks that they agree).
enum class ViewerMapCell : std::uint8_t { kUnknown = 0, kFree = 1, kDriven = 2, kObstacle = 3, kPole = 4, kHeard = 5, kDrop = 6 };

// LOCAL_MAP's fields (local_map_t): a window in the odometry frame, the robot's pose in it.
struct ViewerLocalMap {
  double resolution_m = 0.05, origin_x_m = 0.0, origin_y_m = 0.0;
  int num_x = 0, num_y = 0;
  double robot_x_m = 0.0, robot_y_m = 0.0, robot_theta_rad = 0.0;
  std::vector<std::uint8_t> cells;  // ViewerMapCell values, index i * num_y + j
};

// The request in force (VELOCITY_REQUEST) and guard mode's zones ahead of the footprint (the shipped
// controller's: its footprint 0.5 x 0.5 m with the turning centre 0.22 m behind the sensor, grown by
// the 0.05 m margin; stop zone 0.10 m and slowdown zone 0.40 m beyond it), drawn straight ahead.
struct ViewerRequest {
  std::string source;
  double linear_mps = 0.0, angular_radps = 0.0;
};
struct ViewerZones {
  double half_length_m = 0.30, half_width_m = 0.30;  // the grown footprint about the centre
  double stop_m = 0.10, slowdown_m = 0.40;
};

struct ViewerInputs {
  std::optional<DepthImage> depth;
  std::vector<PixelClass> classes;  // per depth pixel; empty: grey depth, invalid black
  std::optional<GridGeometry> grid;
  std::vector<std::uint8_t> cell_flags;  // CellFlag bits, as OBSTACLE_GRID carries them
  double box_x_min_m = 0.0, box_x_max_m = 1.0, box_y_min_m = -0.35, box_y_max_m = 0.35;
  std::optional<double> linear_mps, angular_radps;
  std::string command_reason;
  std::optional<double> invalid_ratio;
  std::optional<ViewerLocalMap> local_map;
  std::optional<ViewerRequest> request;  // while one holds
  ViewerZones zones;
  std::string frame_time;  // when the depth frame was taken, as the line shows it ("" if none)
};

// The grid's panel is drawn at gridPixelsPerCell (detection_pictures.hpp): 96 pixels to the metre.
inline constexpr int kViewerTextHeight = 28;
// The legend's band, between the panels and the text line.
inline constexpr int kViewerLegendHeight = 26;
// The map's panel: 480 pixels square, 60 to the metre (8 m across), the robot at its centre facing up.
inline constexpr int kViewerMapPanel = 480;
inline constexpr double kViewerMapPixelsPerMetre = 60.0;

cv::Mat viewerPicture(const ViewerInputs& inputs);

// Where the centre of grid cell (ix, iy) lands in the picture (for tests and overlays).
cv::Point viewerCellCentre(const ViewerInputs& inputs, int ix, int iy);
// Where a point `ahead_m` in front of the robot's centre and `left_m` to its left lands in the
// picture's map panel (only drawn with a local map).
cv::Point viewerMapPoint(const ViewerInputs& inputs, double ahead_m, double left_m);

}  // namespace poleguard
