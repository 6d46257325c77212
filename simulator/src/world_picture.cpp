#include "poleguard/simulator/world_picture.hpp"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace poleguard {

cv::Mat topDownPicture(const World& world, const RobotParams& robot, const std::vector<Eigen::Vector2d>& trajectory,
                       const std::vector<Eigen::Vector2d>& collisions, const std::string& title) {
  constexpr double kPixelsPerMetre = 60.0;
  const Eigen::Vector2d lo = world.view_min, hi = world.view_max;
  const int w = static_cast<int>((hi.x() - lo.x()) * kPixelsPerMetre), h = static_cast<int>((hi.y() - lo.y()) * kPixelsPerMetre);
  constexpr int kHeader = 44;
  cv::Mat img(h + kHeader, w, CV_8UC3, cv::Scalar(255, 255, 255));
  // World x to the right, y up.
  auto px = [&](const Eigen::Vector2d& p) {
    return cv::Point(static_cast<int>((p.x() - lo.x()) * kPixelsPerMetre), kHeader + static_cast<int>((hi.y() - p.y()) * kPixelsPerMetre));
  };
  // Drops in shades of orange, deeper darker (a stair's steps one after the other); ramps hatched.
  for (int i : openingsFromTheTop(world.openings)) {
    const FloorOpening& o = world.openings[i];
    const double deepest = std::min(1.0, -o.bottom_m);
    const cv::Scalar colour(60 + 140 * (1.0 - deepest), 150 + 80 * (1.0 - deepest), 255);
    cv::rectangle(img, px(o.min_corner), px(o.max_corner), colour, cv::FILLED);
    if (o.ramp_slope > 0.0) {
      // Lines across the ramp every 10 cm, from its side to its foot.
      const double length = (o.top_m - o.bottom_m) / o.ramp_slope;
      for (double d = 0.0; d <= length; d += 0.1) {
        Eigen::Vector2d a = o.min_corner, b = o.max_corner;
        switch (o.ramp_side) {
          case FloorOpening::Side::kMinX: a.x() = b.x() = std::min(o.max_corner.x(), o.min_corner.x() + d); break;
          case FloorOpening::Side::kMaxX: a.x() = b.x() = std::max(o.min_corner.x(), o.max_corner.x() - d); break;
          case FloorOpening::Side::kMinY: a.y() = b.y() = std::min(o.max_corner.y(), o.min_corner.y() + d); break;
          case FloorOpening::Side::kMaxY: a.y() = b.y() = std::max(o.min_corner.y(), o.max_corner.y() - d); break;
        }
        cv::line(img, px(a), px(b), {40, 120, 200}, 1);
      }
    }
  }
  for (const Box& b : world.boxes) {
    const bool passable = b.min_corner.z() >= robot.height_m;
    const bool driven_over = drivenOver(b, robot);  // a threshold
    const cv::Scalar colour = b.specular      ? cv::Scalar(200, 120, 230)
                              : passable      ? cv::Scalar(235, 200, 150)
                              : driven_over ? cv::Scalar(150, 190, 215)
                                            : cv::Scalar(110, 110, 110);
    cv::rectangle(img, px(b.min_corner.head<2>()), px(b.max_corner.head<2>()), colour, passable ? 1 : cv::FILLED);
  }
  for (const Cylinder& c : world.cylinders) {
    const cv::Scalar colour = c.specular ? cv::Scalar(200, 60, 230) : cv::Scalar(60, 60, 60);
    cv::circle(img, px(c.centre), std::max(2, static_cast<int>(c.radius * kPixelsPerMetre)), colour, cv::FILLED);
  }
  for (const Person& p : world.people) {
    if (p.box_size_m)
      cv::rectangle(img, px(p.start - *p.box_size_m / 2), px(p.start + *p.box_size_m / 2), {0, 140, 255}, 2);
    else
      cv::circle(img, px(p.start), static_cast<int>(p.radius_m * kPixelsPerMetre), {0, 140, 255}, 2);
    Eigen::Vector2d from = p.start;
    for (const auto& to : p.path) {
      cv::line(img, px(from), px(to), {0, 180, 255}, 1);
      from = to;
    }
  }
  for (std::size_t i = 1; i < trajectory.size(); ++i) cv::line(img, px(trajectory[i - 1]), px(trajectory[i]), {200, 80, 0}, 2);
  // The start (green; the world's start pose when there is no trajectory, with its heading) and the end.
  const Eigen::Vector2d start = trajectory.empty() ? Eigen::Vector2d(world.robot_start.head<2>()) : trajectory.front();
  cv::circle(img, px(start), 6, {0, 170, 0}, cv::FILLED);
  if (trajectory.empty())
    cv::line(img, px(start), px(start + 0.5 * Eigen::Vector2d(std::cos(world.robot_start.z()), std::sin(world.robot_start.z()))),
             {0, 170, 0}, 2);
  else
    cv::circle(img, px(trajectory.back()), 6, {200, 80, 0}, cv::FILLED);
  for (const auto& c : collisions) {
    cv::drawMarker(img, px(c), {0, 0, 255}, cv::MARKER_TILTED_CROSS, 18, 3);
  }
  // The caption's two lines: the run, then its figures.
  const auto split = title.find(": ");
  cv::putText(img, title.substr(0, split), {5, 17}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  if (split != std::string::npos)
    cv::putText(img, title.substr(split + 2), {5, 37}, cv::FONT_HERSHEY_SIMPLEX, 0.45, {0, 0, 0}, 1, cv::LINE_AA);
  return img;
}

}  // namespace poleguard
