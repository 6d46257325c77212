#include "poleguard/viewer/viewer_process.hpp"

#include <opencv2/highgui.hpp>
#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include <cmath>
#include <cstring>
#include <ctime>
#include <filesystem>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/depth_validity_t.hpp"
#include "poleguard/detector/detector_messages.hpp"
#include "poleguard/ground_plane_t.hpp"
#include "poleguard/local_map_t.hpp"
#include "poleguard/obstacle_grid_t.hpp"
#include "poleguard/velocity_command_t.hpp"
#include "poleguard/velocity_request_t.hpp"

namespace poleguard {

ViewerProcess::ViewerProcess(const ViewerOptions& options, std::optional<Calibration> calibration)
    : options_(options), log_limit_(std::make_unique<WarningLimiter>()) {
  if (calibration) {
    plane_ = calibration->plane;
    mask_ = calibration->mask;
    plane_from_file_ = true;
  }
  inputs_.box_x_min_m = options.box[0];
  inputs_.box_x_max_m = options.box[1];
  inputs_.box_y_min_m = options.box[2];
  inputs_.box_y_max_m = options.box[3];
  if (!options_.snapshot_dir.empty()) std::filesystem::create_directories(options_.snapshot_dir);
  spdlog::info("viewer: {}{}", options_.window ? "a window" : "no window",
               options_.snapshot_dir.empty() ? "" : ", snapshots in " + options_.snapshot_dir);
}

ViewerProcess::~ViewerProcess() = default;

void ViewerProcess::attach(Bus& bus) {
  bus_ = &bus;
  auto on = [this](void (ViewerProcess::*handler)(const void*, int)) {
    return [this, handler](const void* data, int size) {
      ++counters_.received;
      (this->*handler)(data, size);
    };
  };
  bus.subscribe(channels::kDepth, on(&ViewerProcess::onDepth));
  bus.subscribe(channels::kGroundPlane, on(&ViewerProcess::onPlane));
  bus.subscribe(channels::kObstacleGrid, on(&ViewerProcess::onGrid));
  bus.subscribe(channels::kDepthValidity, on(&ViewerProcess::onValidity));
  bus.subscribe(channels::kVelocityCommand, on(&ViewerProcess::onCommand));
  bus.subscribe(channels::kLocalMap, on(&ViewerProcess::onLocalMap));
  bus.subscribe(channels::kVelocityRequest, on(&ViewerProcess::onRequest));
}

void ViewerProcess::onRequest(const void* data, int size) {
  velocity_request_t msg{};
  if (!decodeMessage(msg, data, size) || !std::isfinite(msg.linear_mps) || !std::isfinite(msg.angular_radps) ||
      !std::isfinite(msg.hold_s) || !(msg.hold_s > 0.0f) || msg.hold_s > 2.0f)
    return reject("VELOCITY_REQUEST");
  // Shown as the newest heard; which one the controller follows its command's reason says.
  inputs_.request = ViewerRequest{msg.source, msg.linear_mps, msg.angular_radps};
  request_until_us_ = bus_->now() + static_cast<std::int64_t>(msg.hold_s * 1e6);
  changed_ = true;
}

namespace {
// A frame's utime as the wall-clock time of day in UTC, to the millisecond (a simulated lockstep
// frame's small utime as seconds).
std::string frameTimeText(std::int64_t utime) {
  char text[48];
  if (utime < 1'000'000'000'000'000LL) {
    std::snprintf(text, sizeof text, "t %.3f s", utime * 1e-6);
    return text;
  }
  const std::time_t seconds = static_cast<std::time_t>(utime / 1'000'000);
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  std::strftime(text, sizeof text, "%H:%M:%S", &utc);
  std::snprintf(text + std::strlen(text), sizeof text - std::strlen(text), ".%03lld UTC",
                static_cast<long long>(utime / 1000 % 1000));
  return text;
}
}  // namespace

void ViewerProcess::reject(const char* channel) {
  ++counters_.rejected;
  warnLimited(*log_limit_, std::string(channel) + " message rejected");
}

void ViewerProcess::onDepth(const void* data, int size) {
  depth_image_t msg{};
  DepthImage frame;
  if (!decodeMessage(msg, data, size) || !depthFromMessage(msg, frame).empty()) return reject("DEPTH");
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
  inputs_.frame_time = frameTimeText(msg.utime);
  changed_ = true;
}

void ViewerProcess::onPlane(const void* data, int size) {
  ground_plane_t msg{};
  GroundPlane plane;
  if (!decodeMessage(msg, data, size) || !planeFromMessage(msg, plane).empty()) return reject("GROUND_PLANE");
  if (plane_from_file_) return;  // the plane file given stays: the bus's plane may be another robot's, or stale
  if (!plane_ || plane.normal != plane_->normal || plane.offset != plane_->offset) detector_.reset();
  plane_ = plane;
}

void ViewerProcess::onGrid(const void* data, int size) {
  obstacle_grid_t msg{};
  if (!decodeMessage(msg, data, size) || msg.num_x <= 0 || msg.num_y <= 0 || msg.num_cells != int(msg.num_x) * msg.num_y ||
      !(msg.cell_size_m > 0))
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

void ViewerProcess::onValidity(const void* data, int size) {
  depth_validity_t msg{};
  if (!decodeMessage(msg, data, size) || !(msg.invalid_ratio >= 0.0f) || msg.invalid_ratio > 1.0f)
    return reject("DEPTH_VALIDITY");
  inputs_.invalid_ratio = msg.invalid_ratio;
  changed_ = true;
}

void ViewerProcess::onCommand(const void* data, int size) {
  velocity_command_t msg{};
  if (!decodeMessage(msg, data, size) || !std::isfinite(msg.linear_mps) || !std::isfinite(msg.angular_radps))
    return reject("VELOCITY_COMMAND");
  inputs_.linear_mps = msg.linear_mps;
  inputs_.angular_radps = msg.angular_radps;
  inputs_.command_reason = msg.reason_text;
  changed_ = true;
}

void ViewerProcess::onLocalMap(const void* data, int size) {
  static_assert(int(ViewerMapCell::kUnknown) == local_map_t::CELL_UNKNOWN &&
                int(ViewerMapCell::kFree) == local_map_t::CELL_FREE &&
                int(ViewerMapCell::kDriven) == local_map_t::CELL_DRIVEN &&
                int(ViewerMapCell::kObstacle) == local_map_t::CELL_OBSTACLE &&
                int(ViewerMapCell::kPole) == local_map_t::CELL_POLE &&
                int(ViewerMapCell::kHeard) == local_map_t::CELL_HEARD &&
                int(ViewerMapCell::kDrop) == local_map_t::CELL_DROP);
  local_map_t msg{};
  if (!decodeMessage(msg, data, size) || msg.num_x <= 0 || msg.num_y <= 0 || msg.num_cells != int(msg.num_x) * msg.num_y ||
      !(msg.resolution_m > 0) || !std::isfinite(msg.origin_x_m) || !std::isfinite(msg.origin_y_m) ||
      !std::isfinite(msg.robot_x_m) || !std::isfinite(msg.robot_y_m) || !std::isfinite(msg.robot_theta_rad))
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

void ViewerProcess::tick(std::int64_t bus_now_us) {
  if (inputs_.request && bus_now_us > request_until_us_) {  // lapsed: nobody asks any more
    inputs_.request.reset();
    changed_ = true;
  }
  const std::int64_t now = steadyClockMicros();
  if (start_us_ < 0) start_us_ = next_snapshot_us_ = now;
  if (options_.duration_s != 0.0 && now - start_us_ >= options_.duration_s * 1e6) {
    done_ = true;
    return;
  }
  const bool changed = std::exchange(changed_, false);
  const bool snapshot_due = !options_.snapshot_dir.empty() && now >= next_snapshot_us_ && inputs_.depth;
  if (!(changed && options_.window) && !snapshot_due) return;
  const cv::Mat picture = viewerPicture(inputs_);
  if (options_.window && changed) {
    cv::imshow("poleguard", picture);
    if ((cv::waitKey(1) & 0xFF) == 'q') done_ = true;
  }
  if (snapshot_due) {
    char name[64];
    std::snprintf(name, sizeof name, "viewer_%05lld.png", static_cast<long long>(counters_.published++));
    cv::imwrite((std::filesystem::path(options_.snapshot_dir) / name).string(), picture);
    next_snapshot_us_ = now + static_cast<std::int64_t>(options_.every_s * 1e6);
  }
}

void ViewerProcess::finish(std::int64_t) {
  spdlog::info("viewer: {} snapshots, {} messages rejected", counters_.published, counters_.rejected);
}

}  // namespace poleguard
