#pragma once
// The controller between its messages; the live process and the replay tests both go through it.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "poleguard/common/process_counters.hpp"
#include "poleguard/controller/controller.hpp"
#include "poleguard/controller/controller_config.hpp"
#include "poleguard/depth_validity_t.hpp"
#include "poleguard/local_map_t.hpp"
#include "poleguard/obstacle_grid_t.hpp"
#include "poleguard/velocity_command_t.hpp"
#include "poleguard/goal_status_t.hpp"
#include "poleguard/goal_t.hpp"
#include "poleguard/velocity_request_t.hpp"

namespace poleguard {

using ControllerCounters = ProcessCounters;

// Inputs of one kind arrive in the order of their frames: one older than the newest (utime going
// back) is dropped, unless the newest came over a second ago (a restarted sensor, a log replayed).
class InputOrder {
 public:
  bool accept(std::int64_t utime, std::int64_t now_us) {
    if (newest_ && utime < *newest_ && now_us - newest_at_us_ <= 1'000'000) return false;
    newest_ = utime;
    newest_at_us_ = now_us;
    return true;
  }
  std::int64_t newest() const { return newest_.value_or(0); }

 private:
  std::optional<std::int64_t> newest_;
  std::int64_t newest_at_us_ = 0;
};

class ControllerNode {
 public:
  explicit ControllerNode(ControllerConfig config) : config_(config), controller_(config.law) {}

  // Raw LCM payloads; never throw. A message that is malformed is counted and explained in *problem,
  // as is one whose utime goes back (dropped).
  void onGrid(const void* data, int size, std::int64_t now_us, std::string* problem);
  void onValidity(const void* data, int size, std::int64_t now_us, std::string* problem);
  // BASE_STATE: the odometry, while the base's link is up.
  void onBaseState(const void* data, int size, std::int64_t now_us, std::string* problem);
  // VELOCITY_REQUEST (its MAC already checked): offered to the arbiter; refused ones are counted
  // and explained.
  void onRequest(const void* data, int size, std::int64_t now_us, std::string* problem);
  // GOAL (its MAC already checked): goal mode drives to it.
  void onGoal(const void* data, int size, std::int64_t now_us, std::string* problem);
  // GOAL_STATUS in goal mode, with each command published.
  std::optional<goal_status_t> goalStatusDue();
  // The command to publish now, if any: one per frame whose grid and validity have both arrived,
  // and, while the inputs are stale, a zero command every stale_check_period_s.
  std::optional<velocity_command_t> poll(std::int64_t now_us);

  // LOCAL_MAP, every map_period_s of the node's clock while the map is in use and holds a frame.
  std::optional<local_map_t> localMapDue(std::int64_t wall_us);

  const ControllerCounters& counters() const { return counters_; }
  // The time the node goes by: `wall_us`, or with the message clock the latest input's utime.
  std::int64_t now(std::int64_t wall_us) const { return config_.message_clock ? latest_input_utime_ : wall_us; }
  std::string state(std::int64_t now_us) const;

 private:
  ControllerConfig config_;
  Controller controller_;
  ControllerCounters counters_;
  std::optional<std::int64_t> last_stale_publish_us_;
  bool status_due_ = false;
  std::optional<std::int64_t> last_map_publish_us_;
  std::int64_t latest_input_utime_ = 0;
  InputOrder grid_order_, validity_order_, base_order_;
};

}  // namespace poleguard
