// The main job until the simulator exists: runs the detector over every real frame in
// shared/data/real and over the synthetic fixture scene, and writes, for each, the depth image with
// floor, obstacle and pole pixels coloured beside the bird's-eye grid. Each real frame is calibrated
// on itself (the floor fit over its lower half), with only its never-valid border masked.
#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdio>
#include <filesystem>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/real_frames.hpp"
#include "poleguard/detector/calibration.hpp"
#include "poleguard/detector/detection_pictures.hpp"
#include "poleguard/simulator/fixture_scene.hpp"

namespace {
using namespace poleguard;

cv::Mat composite(const DepthImage& frame, const std::vector<PixelClass>& classes, const FrameDetection& detection,
                  const std::vector<std::uint8_t>& flags, const std::string& title) {
  cv::Mat depth = classifiedDepthPicture(frame, classes);
  cv::Mat grid = gridPicture(detection.grid, flags, gridPixelsPerCell(detection.grid));
  const int height = std::max(depth.rows, grid.rows) + 30;
  cv::Mat out(height, depth.cols + grid.cols + 10, CV_8UC3, cv::Scalar(255, 255, 255));
  depth.copyTo(out(cv::Rect(0, 30, depth.cols, depth.rows)));
  grid.copyTo(out(cv::Rect(depth.cols + 10, 30, grid.cols, grid.rows)));
  cv::putText(out, title, {5, 20}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
  return out;
}

int countFlag(const std::vector<std::uint8_t>& flags, std::uint8_t flag) {
  int n = 0;
  for (auto f : flags) n += (f & flag) != 0;
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Detector demo: pictures of what the detector finds in real and synthetic frames"};
  poleguard::standardFlags(app);
  std::string out_dir = "out/demo";
  app.add_option("-o,--output-dir", out_dir, "where to write the pictures");
  CLI11_PARSE(app, argc, argv);
  std::filesystem::create_directories(out_dir);

  std::printf("%-17s %9s %8s %8s %8s %8s %9s %9s %6s %6s  %s\n", "frame", "height_m", "pitch", "roll", "rms_mm",
              "inliers", "invalid", "obstacle", "poles", "drops", "picture");
  const CalibrationParams calibration_params;
  const DetectorParams detector_params;
  int refused = 0, misjudged = 0;  // misjudged: refused though the frame table says it shows a floor, or the other way
  for (const RealFrame& real : realFrames()) {
    DepthImage frame;
    try {
      frame = loadRealFrame(real);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", real.name.c_str(), e.what());
      return 1;
    }
    const CalibrationResult calibration = calibrate({frame}, calibration_params);
    const auto& q = calibration.fit.quality;
    if (calibration.fit.acceptable() != real.floor_visible_below) ++misjudged;
    if (!calibration.fit.acceptable()) {
      ++refused;
      std::printf("%-17s calibration refused: %s\n", real.name.c_str(),
                  calibration.fit.problems.empty() ? "?" : calibration.fit.problems.front().c_str());
      continue;
    }
    ObstacleDetector detector(detector_params, calibration.calibration.plane,
                              CalibrationMask::borderFromFrames({frame}, 0.95, calibration_params.min_depth_m,
                                                                calibration_params.max_depth_m));
    FrameDetection detection;
    std::vector<PixelClass> classes;
    detector.detect(frame, detection, &classes);
    const auto flags = cellFlags(detection, detector_params);
    const std::string picture = out_dir + "/" + real.name + ".png";
    char title[200];
    std::snprintf(title, sizeof title, "%s: camera %.2f m up, pitch %.1f deg; %d obstacle cells, %d pole cells, %d drop cells",
                  real.name.c_str(), q.camera_height_m, q.pitch_deg, countFlag(flags, kCellObstacle),
                  countFlag(flags, kCellPole), countFlag(flags, kCellDrop));
    cv::imwrite(picture, composite(frame, classes, detection, flags, title));
    std::printf("%-17s %9.3f %8.1f %8.1f %8.1f %7.0f%% %8.1f%% %9d %6d %6d  %s\n", real.name.c_str(), q.camera_height_m,
                q.pitch_deg, q.roll_deg, q.rms_residual_m * 1000, q.inlier_ratio * 100, detection.invalidRatio() * 100,
                countFlag(flags, kCellObstacle), countFlag(flags, kCellPole), countFlag(flags, kCellDrop), picture.c_str());
  }

  // The synthetic fixture scene with its true floor: a box, a specular leg, two bridges and a wall.
  const DepthRenderer renderer{SensorModel{}};
  const DepthImage frame = renderer.render(fixtureScene(), fixturePose(0), 1000, 0, 0);
  ObstacleDetector detector(detector_params, floorInCameraFrame(fixturePose(0)),
                            CalibrationMask::none(frame.width, frame.height));
  FrameDetection detection;
  std::vector<PixelClass> classes;
  detector.detect(frame, detection, &classes);
  const auto flags = cellFlags(detection, detector_params);
  const std::string picture = out_dir + "/synthetic_fixture.png";
  cv::imwrite(picture, composite(frame, classes, detection, flags,
                                 "synthetic: box (red), specular leg (poles, magenta), bridges, wall"));
  std::printf("%-17s %9.3f %8.1f %8s %8s %8s %8.1f%% %9d %6d %6d  %s\n", "synthetic", kFixtureCameraHeight,
              kFixturePitch * 180 / M_PI, "-", "-", "-", detection.invalidRatio() * 100, countFlag(flags, kCellObstacle),
              countFlag(flags, kCellPole), countFlag(flags, kCellDrop), picture.c_str());
  std::printf("%d real frames refused calibration; %d judged otherwise than the frame table (which frames show a floor)\n",
              refused, misjudged);
  return misjudged == 0 ? 0 : 1;
}
