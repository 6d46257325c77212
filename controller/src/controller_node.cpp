#include "poleguard/controller/controller_node.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/sonar_message.hpp"
#include "poleguard/base_state_t.hpp"
#include "poleguard/controller/controller_messages.hpp"

namespace poleguard {

void ControllerNode::onGrid(const void* data, int size, std::int64_t now_us, std::string* problem) {
  ++counters_.received;
  obstacle_grid_t msg;
  GridView grid;
  if (!decodeMessage(msg, data, size)) {
    ++counters_.rejected;
    *problem = "OBSTACLE_GRID message of " + std::to_string(size) + " bytes does not decode";
    return;
  }
  if (std::string error = gridFromMessage(msg, grid); !error.empty()) {
    ++counters_.rejected;
    *problem = "OBSTACLE_GRID of frame " + std::to_string(msg.seq) + " rejected: " + error;
    return;
  }
  if (!grid_order_.accept(msg.utime, now(now_us))) {
    ++counters_.dropped;
    *problem = "OBSTACLE_GRID of frame " + std::to_string(msg.seq) + " dropped: its utime " + std::to_string(msg.utime) +
               " is older than the newest grid's (" + std::to_string(grid_order_.newest()) + ")";
    return;
  }
  latest_input_utime_ = std::max(latest_input_utime_, msg.utime);
  controller_.onGrid(std::move(grid), now(now_us));
}

void ControllerNode::onValidity(const void* data, int size, std::int64_t now_us, std::string* problem) {
  ++counters_.received;
  depth_validity_t msg;
  ValidityView validity;
  if (!decodeMessage(msg, data, size)) {
    ++counters_.rejected;
    *problem = "DEPTH_VALIDITY message of " + std::to_string(size) + " bytes does not decode";
    return;
  }
  if (std::string error = validityFromMessage(msg, validity); !error.empty()) {
    ++counters_.rejected;
    *problem = "DEPTH_VALIDITY of frame " + std::to_string(msg.seq) + " rejected: " + error;
    return;
  }
  if (!validity_order_.accept(msg.utime, now(now_us))) {
    ++counters_.dropped;
    *problem = "DEPTH_VALIDITY of frame " + std::to_string(msg.seq) + " dropped: its utime " + std::to_string(msg.utime) +
               " is older than the newest validity's (" + std::to_string(validity_order_.newest()) + ")";
    return;
  }
  latest_input_utime_ = std::max(latest_input_utime_, msg.utime);
  controller_.onValidity(validity, now(now_us));
}

void ControllerNode::onBaseState(const void* data, int size, std::int64_t now_us, std::string* problem) {
  ++counters_.received;
  base_state_t msg;
  if (!decodeMessage(msg, data, size)) {
    ++counters_.rejected;
    *problem = "BASE_STATE message of " + std::to_string(size) + " bytes does not decode";
    return;
  }
  if (!std::isfinite(msg.x_m) || !std::isfinite(msg.y_m) || !std::isfinite(msg.theta_rad) ||
      !std::isfinite(msg.linear_mps) || !std::isfinite(msg.angular_radps) || std::abs(msg.linear_mps) > 10.0f ||
      std::abs(msg.angular_radps) > 50.0f) {
    ++counters_.rejected;
    *problem = "BASE_STATE rejected: its odometry holds NaN, Inf or speeds no base has";
    return;
  }
  SonarView sonar;
  if (std::string error = sonarFromMessage(msg, sonar.beam, sonar.readings); !error.empty()) {
    ++counters_.rejected;
    *problem = "BASE_STATE rejected: " + error;
    return;
  }
  if (msg.link_state != base_state_t::LINK_CONNECTED || !base_order_.accept(msg.utime, now(now_us))) {
    ++counters_.dropped;  // the base is not talking (its last odometry is old), or the message is
    return;
  }
  const OdometryView odometry{msg.x_m,          msg.y_m, msg.theta_rad, msg.linear_mps, msg.angular_radps,
                              msg.stall_left || msg.stall_right, msg.utime};
  controller_.onOdometry(odometry);
  sonar.at = odometry;
  controller_.onSonar(std::move(sonar));
}

void ControllerNode::onRequest(const void* data, int size, std::int64_t now_us, std::string* problem) {
  ++counters_.received;
  velocity_request_t msg;
  if (!decodeMessage(msg, data, size)) {
    ++counters_.rejected;
    *problem = "VELOCITY_REQUEST message of " + std::to_string(size) + " bytes does not decode";
    return;
  }
  const MotionRequest request{msg.source, msg.priority, msg.utime, msg.linear_mps, msg.angular_radps, msg.hold_s};
  if (std::string why = controller_.onRequest(request, now(now_us)); !why.empty()) {
    ++counters_.rejected;
    *problem = "VELOCITY_REQUEST " + std::to_string(msg.seq) + " of '" + msg.source + "' refused: " + why;
  }
}

void ControllerNode::onGoal(const void* data, int size, std::int64_t now_us, std::string* problem) {
  ++counters_.received;
  goal_t msg;
  if (!decodeMessage(msg, data, size)) {
    ++counters_.rejected;
    *problem = "GOAL message of " + std::to_string(size) + " bytes does not decode";
    return;
  }
  GoalSpec goal{msg.source, msg.seq, msg.x_m, msg.y_m, std::nullopt, msg.tolerance_m};
  if (msg.has_heading) goal.heading_rad = msg.heading_rad;
  if (std::string why = controller_.onGoal(goal, now(now_us)); !why.empty()) {
    ++counters_.rejected;
    *problem = "GOAL " + std::to_string(msg.seq) + " of '" + msg.source + "' refused: " + why;
  }
}

std::optional<goal_status_t> ControllerNode::goalStatusDue() {
  if (config_.law.mode != ControlMode::kGoal || !std::exchange(status_due_, false)) return std::nullopt;
  const GoalStatus& s = controller_.goalStatus();
  goal_status_t msg{};
  msg.utime = controller_.mappedFrame().first;
  msg.goal_seq = s.goal.seq;
  msg.source = s.goal.source;
  msg.state = static_cast<std::int8_t>(s.state);
  msg.goal_x_m = s.goal.x_m;
  msg.goal_y_m = s.goal.y_m;
  msg.distance_m = static_cast<float>(s.distance_m);
  msg.path_m = static_cast<float>(s.path_m);
  msg.progress = static_cast<float>(s.progress);
  msg.elapsed_s = static_cast<float>(s.elapsed_s);
  msg.reason = s.reason;
  static_assert(int(GoalStatus::State::kNone) == goal_status_t::STATE_NONE &&
                int(GoalStatus::State::kActive) == goal_status_t::STATE_ACTIVE &&
                int(GoalStatus::State::kReached) == goal_status_t::STATE_REACHED &&
                int(GoalStatus::State::kBlocked) == goal_status_t::STATE_BLOCKED);
  return msg;
}

std::optional<velocity_command_t> ControllerNode::poll(std::int64_t wall_us) {
  const std::int64_t now_us = now(wall_us);
  if (auto stop = controller_.stopIfRequestLapsed(now_us)) {
    ++counters_.published;
    return commandToMessage(*stop);
  }
  if (controller_.newFrameReady() && !controller_.staleness(now_us)) {
    last_stale_publish_us_.reset();
    ++counters_.published;
    status_due_ = true;
    return commandToMessage(controller_.update(now_us));
  }
  if (!controller_.staleness(now_us)) return std::nullopt;
  const auto period = static_cast<std::int64_t>(config_.stale_check_period_s * 1e6);
  if (last_stale_publish_us_ && now_us - *last_stale_publish_us_ < period) return std::nullopt;
  last_stale_publish_us_ = now_us;
  ++counters_.published;
  return commandToMessage(controller_.update(now_us));
}

std::optional<local_map_t> ControllerNode::localMapDue(std::int64_t wall_us) {
  const std::int64_t now_us = now(wall_us);
  const LocalMap& map = controller_.localMap();
  if (config_.map_period_s <= 0.0 || !config_.law.use_local_map || map.empty()) return std::nullopt;
  if (last_map_publish_us_ && now_us - *last_map_publish_us_ < static_cast<std::int64_t>(config_.map_period_s * 1e6))
    return std::nullopt;
  last_map_publish_us_ = now_us;
  return localMapToMessage(map, controller_.pose(), controller_.mappedFrame().first, controller_.mappedFrame().second);
}

std::string ControllerNode::state(std::int64_t now_us) const {
  return controller_.staleness(now_us) ? "stale_input" : "running";
}

}  // namespace poleguard
