// poleguard_viewer: watches the bus and shows depth (classified with the plane), the grid with the
// control box, the local map (LOCAL_MAP, when the controller keeps one), the command and the
// validity ratio, in a window; without a display (or --headless) it
// writes PNG snapshots instead.
#include <CLI/CLI.hpp>
#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/depth_validity_t.hpp"
#include "poleguard/detector/detector_messages.hpp"
#include "poleguard/detector/plane_file.hpp"
#include "poleguard/ground_plane_t.hpp"
#include "poleguard/local_map_t.hpp"
#include "poleguard/obstacle_grid_t.hpp"
#include "poleguard/velocity_command_t.hpp"
#include "poleguard/viewer/viewer_picture.hpp"

namespace {
using namespace poleguard;

class Viewer {
 public:
  explicit Viewer(std::optional<Calibration> calibration) {
    if (calibration) {
      plane_ = calibration->plane;
      mask_ = calibration->mask;
    }
  }
  void onDepth(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    ++received_;
    depth_image_t msg{};
    DepthImage frame;
    if (!decodeMessage(msg, rbuf->data, static_cast<int>(rbuf->data_size)) || !depthFromMessage(msg, frame).empty())
      return reject("DEPTH");
    inputs_.classes.clear();
    if (plane_) {
      if (!detector_ || !detector_->mask().matches(frame.width, frame.height))
        detector_.emplace(DetectorParams{}, *plane_,
                          mask_ && mask_->matches(frame.width, frame.height) ? *mask_
                                                                             : CalibrationMask::none(frame.width, frame.height));
      FrameDetection detection;
      detector_->detect(frame, detection, &inputs_.classes);
    }
    inputs_.depth = std::move(frame);
    changed_ = true;
  }
  void onPlane(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    ++received_;
    ground_plane_t msg{};
    GroundPlane plane;
    if (!decodeMessage(msg, rbuf->data, static_cast<int>(rbuf->data_size)) || !planeFromMessage(msg, plane).empty())
      return reject("GROUND_PLANE");
    if (!plane_ || plane.normal != plane_->normal || plane.offset != plane_->offset) detector_.reset();
    plane_ = plane;
  }
  void onGrid(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    ++received_;
    obstacle_grid_t msg{};
    if (!decodeMessage(msg, rbuf->data, static_cast<int>(rbuf->data_size)) || msg.num_x <= 0 || msg.num_y <= 0 ||
        msg.num_cells != int(msg.num_x) * msg.num_y || !(msg.cell_size_m > 0))
      return reject("OBSTACLE_GRID");
    GridGeometry g;
    g.cell_size_m = msg.cell_size_m;
    g.x_min_m = msg.x_min_m;
    g.y_min_m = msg.y_min_m;
    g.x_max_m = msg.x_min_m + msg.num_x * msg.cell_size_m;
    g.y_max_m = msg.y_min_m + msg.num_y * msg.cell_size_m;
    inputs_.grid = g;
    inputs_.cell_flags.assign(msg.cells.begin(), msg.cells.end());
    changed_ = true;
  }
  void onValidity(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    depth_validity_t msg{};
    ++received_;
    if (!decodeMessage(msg, rbuf->data, static_cast<int>(rbuf->data_size)) || !(msg.invalid_ratio >= 0.0f) ||
        msg.invalid_ratio > 1.0f)
      return reject("DEPTH_VALIDITY");
    inputs_.invalid_ratio = msg.invalid_ratio;
    changed_ = true;
  }
  void onCommand(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    velocity_command_t msg{};
    ++received_;
    if (!decodeMessage(msg, rbuf->data, static_cast<int>(rbuf->data_size)) || !std::isfinite(msg.linear_mps) ||
        !std::isfinite(msg.angular_radps))
      return reject("VELOCITY_COMMAND");
    inputs_.linear_mps = msg.linear_mps;
    inputs_.angular_radps = msg.angular_radps;
    inputs_.command_reason = msg.reason_text;
    changed_ = true;
  }
  void onLocalMap(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    static_assert(int(ViewerMapCell::kUnknown) == local_map_t::CELL_UNKNOWN &&
                  int(ViewerMapCell::kFree) == local_map_t::CELL_FREE &&
                  int(ViewerMapCell::kDriven) == local_map_t::CELL_DRIVEN &&
                  int(ViewerMapCell::kObstacle) == local_map_t::CELL_OBSTACLE &&
                  int(ViewerMapCell::kPole) == local_map_t::CELL_POLE);
    local_map_t msg{};
    ++received_;
    if (!decodeMessage(msg, rbuf->data, static_cast<int>(rbuf->data_size)) || msg.num_x <= 0 || msg.num_y <= 0 ||
        msg.num_cells != int(msg.num_x) * msg.num_y || !(msg.resolution_m > 0) || !std::isfinite(msg.origin_x_m) ||
        !std::isfinite(msg.origin_y_m) || !std::isfinite(msg.robot_x_m) || !std::isfinite(msg.robot_y_m) ||
        !std::isfinite(msg.robot_theta_rad))
      return reject("LOCAL_MAP");
    ViewerLocalMap map;
    map.resolution_m = msg.resolution_m;
    map.origin_x_m = msg.origin_x_m;
    map.origin_y_m = msg.origin_y_m;
    map.num_x = msg.num_x;
    map.num_y = msg.num_y;
    map.robot_x_m = msg.robot_x_m;
    map.robot_y_m = msg.robot_y_m;
    map.robot_theta_rad = msg.robot_theta_rad;
    map.cells.assign(msg.cells.begin(), msg.cells.end());
    inputs_.local_map = std::move(map);
    changed_ = true;
  }
  ViewerInputs& inputs() { return inputs_; }
  bool takeChanged() { return std::exchange(changed_, false); }
  std::int64_t rejected() const { return rejected_; }
  std::int64_t received() const { return received_; }

 private:
  void reject(const char* channel) {
    ++rejected_;
    warnLimited(log_limit_, std::string(channel) + " message rejected");
  }
  ViewerInputs inputs_;
  std::optional<GroundPlane> plane_;
  std::optional<CalibrationMask> mask_;
  std::optional<ObstacleDetector> detector_;
  bool changed_ = false;
  std::int64_t rejected_ = 0, received_ = 0;
  WarningLimiter log_limit_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poleguard viewer: depth, grid, control box, command and validity, live"};
  std::string plane_path, snapshot_dir, lcm_url;
  double every_s = 1.0, duration_s = 0.0;
  bool headless = false;
  std::vector<double> box{0.0, 1.0, -0.35, 0.35};
  app.add_option("-p,--plane", plane_path, "plane file, to colour floor and poles (else GROUND_PLANE from the bus)")
      ->check(CLI::ExistingFile);
  app.add_option("--box", box, "the controller's box: x_min x_max y_min y_max (metres)")->expected(4);
  app.add_flag("--headless", headless, "no window even if there is a display");
  app.add_option("--snapshot-dir", snapshot_dir, "write PNG snapshots here (always when headless)");
  app.add_option("--every-s", every_s, "seconds between snapshots")->check(CLI::PositiveNumber);
  app.add_option("--duration-s", duration_s, "stop after this long (0: until stopped)")->check(CLI::NonNegativeNumber);
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  CLI11_PARSE(app, argc, argv);
  try {
    const bool window = !headless && std::getenv("DISPLAY") != nullptr && *std::getenv("DISPLAY") != '\0';
    if (!window && snapshot_dir.empty()) snapshot_dir = "out/viewer";
    if (!snapshot_dir.empty()) std::filesystem::create_directories(snapshot_dir);
    std::optional<Calibration> calibration;
    if (!plane_path.empty()) calibration = readPlaneFile(plane_path);
    Viewer viewer(calibration);
    viewer.inputs().box_x_min_m = box[0];
    viewer.inputs().box_x_max_m = box[1];
    viewer.inputs().box_y_min_m = box[2];
    viewer.inputs().box_y_max_m = box[3];
    keepFreedMemoryForFrames();
    LcmBus bus(lcm_url);
    lcm::LCM* lcm = &bus.lcm();
    lcm->subscribe(channels::kDepth, &Viewer::onDepth, &viewer);
    lcm->subscribe(channels::kGroundPlane, &Viewer::onPlane, &viewer);
    lcm->subscribe(channels::kObstacleGrid, &Viewer::onGrid, &viewer);
    lcm->subscribe(channels::kDepthValidity, &Viewer::onValidity, &viewer);
    lcm->subscribe(channels::kVelocityCommand, &Viewer::onCommand, &viewer);
    lcm->subscribe(channels::kLocalMap, &Viewer::onLocalMap, &viewer);
    installStopSignalHandlers();
    StatusReporter status(bus, "viewer");
    ProcessCounters counters;
    spdlog::info("viewer: {}{}", window ? "a window" : "no window", snapshot_dir.empty() ? "" : ", snapshots in " + snapshot_dir);
    const std::int64_t start = steadyClockMicros();
    std::int64_t next_snapshot = start;
    int snapshots = 0;
    while (!stopRequested() && (duration_s == 0.0 || steadyClockMicros() - start < duration_s * 1e6)) {
      lcm->handleTimeout(30);
      counters.received = viewer.received();
      counters.rejected = viewer.rejected();
      status.update(wallClockMicros(), "running", counters);
      const bool changed = viewer.takeChanged();
      const std::int64_t now = steadyClockMicros();
      const bool snapshot_due = !snapshot_dir.empty() && now >= next_snapshot && viewer.inputs().depth;
      if (!(changed && window) && !snapshot_due) continue;
      const cv::Mat picture = viewerPicture(viewer.inputs());
      if (window && changed) {
        cv::imshow("poleguard", picture);
        if ((cv::waitKey(1) & 0xFF) == 'q') break;
      }
      if (snapshot_due) {
        char name[64];
        std::snprintf(name, sizeof name, "viewer_%05d.png", snapshots++);
        cv::imwrite((std::filesystem::path(snapshot_dir) / name).string(), picture);
        next_snapshot = now + static_cast<std::int64_t>(every_s * 1e6);
      }
    }
    counters.published = snapshots;
    status.update(wallClockMicros(), "stopped", counters, true);
    spdlog::info("viewer: {} snapshots, {} messages rejected", snapshots, viewer.rejected());
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
