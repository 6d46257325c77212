#include "run_pictures.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "poleguard/detector/detection_pictures.hpp"
#include "poleguard/detector/plane_file.hpp"
#include "poleguard/simulator/world_picture.hpp"

namespace poleguard {

cv::Mat runPicture(const RunSummary& s, const World& world, const RobotParams& robot, const std::string& caption) {
  std::vector<Eigen::Vector2d> path;
  for (const auto& t : s.truth) path.push_back({t.x_m, t.y_m});
  return topDownPicture(world, robot, path, s.collision_points, caption);
}

cv::Mat snapshotStrip(const std::string& dir, const std::string& plane_path, const SimulatorConfig& config, int max_frames) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".png" && e.path().filename().string().rfind("depth_", 0) == 0) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) return {};
  if (static_cast<int>(files.size()) > max_frames) {
    std::vector<std::filesystem::path> picked;
    for (int i = 0; i < max_frames; ++i) picked.push_back(files[i * files.size() / max_frames]);
    files = picked;
  }
  const Calibration calibration = readPlaneFile(plane_path);
  const DetectorParams params;
  ObstacleDetector detector(params, calibration.plane, calibration.mask);
  std::vector<cv::Mat> tiles;
  for (const auto& f : files) {
    const cv::Mat samples = cv::imread(f.string(), cv::IMREAD_ANYDEPTH);
    if (samples.empty() || samples.type() != CV_16UC1) throw std::runtime_error("cannot read the snapshot " + f.string());
    DepthImage frame;
    frame.width = samples.cols;
    frame.height = samples.rows;
    frame.intrinsics = config.sensor.intrinsics;
    frame.encoding = config.sensor.encoding;
    frame.pixels.assign(samples.ptr<std::uint16_t>(), samples.ptr<std::uint16_t>() + samples.total());
    FrameDetection detection;
    std::vector<PixelClass> classes;
    detector.detect(frame, detection, &classes);
    cv::Mat depth = classifiedDepthPicture(frame, classes);
    cv::Mat grid = gridPicture(detection.grid, cellFlags(detection, params), gridPixelsPerCell(detection.grid));
    cv::Mat tile(std::max(depth.rows, grid.rows) + 24, depth.cols + grid.cols + 6, CV_8UC3, cv::Scalar(255, 255, 255));
    depth.copyTo(tile(cv::Rect(0, 24, depth.cols, depth.rows)));
    grid.copyTo(tile(cv::Rect(depth.cols + 6, 24, grid.cols, grid.rows)));
    cv::putText(tile, f.stem().string(), {4, 17}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
    cv::resize(tile, tile, {}, 0.5, 0.5, cv::INTER_AREA);
    tiles.push_back(tile);
  }
  cv::Mat strip;
  cv::vconcat(tiles, strip);
  return strip;
}

}  // namespace poleguard
