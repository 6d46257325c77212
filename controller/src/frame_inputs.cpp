#include "poleguard/controller/frame_inputs.hpp"

namespace poleguard {

std::string describe(const Staleness& s) {
  const std::string limit = std::to_string(s.limit_us / 1000) + " ms";
  switch (s.cause) {
    case Staleness::Cause::kNoFrameYet: return "no grid and validity of one frame yet";
    case Staleness::Cause::kNoGrid: return "no grid for over " + limit;
    case Staleness::Cause::kNoValidity: return "no validity for over " + limit;
    case Staleness::Cause::kFramesDisagree: return "grid and validity come from different frames for over " + limit;
    case Staleness::Cause::kCapturedLongAgo:
      return "the newest frame was captured " + std::to_string(s.frame_age_us / 1000) + " ms ago (over " + limit + ")";
  }
  return "stale";
}

void FrameInputs::onGrid(GridView grid, std::int64_t now_us) {
  grid_ = std::move(grid);
  grid_received_us_ = now_us;
  match(now_us);
}

void FrameInputs::onValidity(ValidityView validity, std::int64_t now_us) {
  validity_ = validity;
  validity_received_us_ = now_us;
  match(now_us);
}

void FrameInputs::match(std::int64_t now_us) {
  if (!grid_ || !validity_ || grid_->seq != validity_->seq || grid_->utime != validity_->utime) return;
  if (matched_ && matched_->first.seq == grid_->seq) return;
  matched_.emplace(*grid_, *validity_);
  matched_us_ = now_us;
}

std::optional<Staleness> FrameInputs::staleness(std::int64_t now_us) const {
  Staleness s;
  s.limit_us = stale_us_;
  if (!matched_) return s;
  if (now_us - matched_us_ > stale_us_) {
    // Which input is missing.
    s.cause = now_us - grid_received_us_ > stale_us_       ? Staleness::Cause::kNoGrid
              : now_us - validity_received_us_ > stale_us_ ? Staleness::Cause::kNoValidity
                                                           : Staleness::Cause::kFramesDisagree;
    return s;
  }
  // Fresh by the frame's own capture time too, not only by when its messages arrived: a path that
  // stalled and then delivered a backlog must not steer the robot.
  if (now_us - matched_->first.utime > stale_us_) {
    s.cause = Staleness::Cause::kCapturedLongAgo;
    s.frame_age_us = now_us - matched_->first.utime;
    return s;
  }
  return std::nullopt;
}

const std::pair<GridView, ValidityView>& FrameInputs::take() {
  taken_seq_ = matched_->first.seq;
  return *matched_;
}

}  // namespace poleguard
