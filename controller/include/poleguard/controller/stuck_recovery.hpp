#pragma once
// Stuck and what to do about it, ahead of the law in the controller's chain (recover_when_stuck):
// motion commanded for stuck_after_s while the wheels measure none (or stall) → back off the way it
// came for backoff_s, unless something is behind, then turn in place recover_turn_rad away from what
// is near. Pure: time, the commands given and the odometry come in as arguments.
#include <cstdint>
#include <functional>
#include <optional>
#include <utility>

#include "poleguard/controller/controller_params.hpp"
#include "poleguard/controller/controller_views.hpp"

namespace poleguard {

struct RecoveryInputs {
  std::int64_t now_us = 0;
  double since_s = 0.0;                  // since the last command
  double commanded_linear_mps = 0.0;     // the last command given
  double commanded_angular_radps = 0.0;
  std::optional<OdometryView> odometry;  // fresh odometry, none when it is old or missing
  std::function<bool()> backing_blocked;  // whether backing straight would touch something
  std::function<int()> turn_side;         // +1 left, -1 right: away from what is near
};

class StuckRecovery {
 public:
  explicit StuckRecovery(ControllerParams params) : params_(std::move(params)) {}
  // The recovery's command while one is under way (reason kRecover), nothing otherwise.
  std::optional<VelocityCommand> step(const RecoveryInputs& in);
  // The guard allowed no motion at all: the law decides again.
  void abandon() { phase_ = Phase::kNone; }
  bool recovering() const { return phase_ != Phase::kNone; }

 private:
  ControllerParams params_;
  std::optional<std::int64_t> stuck_since_us_;
  enum class Phase { kNone, kBackingOff, kTurning } phase_ = Phase::kNone;
  std::int64_t phase_since_us_ = 0;
  double turned_rad_ = 0.0;
  int direction_ = 1;
};

}  // namespace poleguard
