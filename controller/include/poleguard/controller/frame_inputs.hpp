#pragma once
// The first unit of the controller's chain: pairs each frame's grid with its validity ratio and says,
// as a value, why the inputs are not usable now (missing, late, mismatched or captured too long ago).
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "poleguard/controller/controller_views.hpp"

namespace poleguard {

struct Staleness {
  enum class Cause : std::int8_t {
    kNoFrameYet,       // no grid and validity of one frame has arrived
    kNoGrid,           // the grid stopped coming
    kNoValidity,       // the validity ratios stopped coming
    kFramesDisagree,   // both come, but never of the same frame
    kCapturedLongAgo,  // the newest pair arrived in time but its frame was captured too long ago
  };
  Cause cause = Cause::kNoFrameYet;
  std::int64_t limit_us = 0;
  std::int64_t frame_age_us = 0;  // kCapturedLongAgo: now minus the frame's capture time
};
// "no grid for over 200 ms", as the stale command's detail says it.
std::string describe(const Staleness& staleness);

class FrameInputs {
 public:
  explicit FrameInputs(double stale_after_s) : stale_us_(static_cast<std::int64_t>(stale_after_s * 1e6)) {}
  void onGrid(GridView grid, std::int64_t now_us);
  void onValidity(ValidityView validity, std::int64_t now_us);
  // Why no command may be based on the inputs now; nothing when they are usable.
  std::optional<Staleness> staleness(std::int64_t now_us) const;
  // True when a frame's grid and validity have both arrived since the last take() (one command a frame).
  bool newFrameReady() const { return matched_ && matched_->first.seq != taken_seq_; }
  // The newest frame with both inputs, marked as commanded; only while staleness() is empty.
  const std::pair<GridView, ValidityView>& take();
  // The newest grid received, matched or not (a stale command names its frame).
  const std::optional<GridView>& latestGrid() const { return grid_; }

 private:
  void match(std::int64_t now_us);
  std::int64_t stale_us_;
  std::optional<GridView> grid_;
  std::optional<ValidityView> validity_;
  std::int64_t grid_received_us_ = 0, validity_received_us_ = 0;
  // The newest frame with both inputs, and when its second input arrived.
  std::optional<std::pair<GridView, ValidityView>> matched_;
  std::int64_t matched_us_ = 0;
  std::int64_t taken_seq_ = -1;
};

}  // namespace poleguard
