#pragma once
// The guard on the local map, the step of the controller's chain between the wish and the rate
// limits: gives the wish if its sweep (MotionCheck) touches nothing the map holds, else the nearest
// admissible candidate (slower, turning more or less or the other way, turning in place, backing
// into space driven through). Having had to back off or turn in place, it goes on doing so for a
// while (an escape) rather than take the wish again each frame; with nothing admissible for
// trapped_after_s it turns in place through unseen space, the last resort. Pure: time as an argument.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "poleguard/controller/controller_params.hpp"
#include "poleguard/controller/controller_views.hpp"
#include "poleguard/controller/local_map.hpp"
#include "poleguard/controller/motion_check.hpp"

namespace poleguard {

// The robot as the guard sees it for one frame.
struct GuardView {
  const LocalMap& map;
  Pose2 pose;                   // the robot's centre, odometry frame
  double v_now = 0.0, w_now = 0.0;  // how it moves now (measured, or the last command)
  bool blind = false;           // the frame's validity ratio is over the limit: no creeping forward
};

// What stopped a sweep and where, from the robot: "occupied space at 0.30 m ahead, -0.05 m left".
std::string describe(const SweepVerdict& verdict, const Pose2& robot);

// Whether (v, w) from the view's pose, moving as it moves now, sweeps nothing the map holds.
SweepVerdict sweepOf(const GuardView& view, const MotionCheckParams& check, double v, double w, bool unknown_ok = false);

struct Guarded {
  VelocityCommand command;
  int turn_direction = 0;  // the law's turn, turned the way the guard found open
};

class MapGuard {
 public:
  explicit MapGuard(ControllerParams params) : params_(std::move(params)) {}
  // The wish, or the nearest admissible command; turn_direction is the law's (0: not turning).
  Guarded check(VelocityCommand wanted, const GuardView& view, int turn_direction, std::int64_t now_us);
  bool escaping() const { return escape_ != Escape::kNone; }

 private:
  SweepVerdict sweep(const GuardView& view, double v, double w, bool unknown_ok = false) const {
    return sweepOf(view, params_.motion_check, v, w, unknown_ok);
  }
  // The check of (v, w) as if the robot were already moving so: what holds once a switch is made
  // (a turn that opens only while the robot still backs would close again as soon as it turns).
  SweepVerdict sweepOnceMovingSo(const GuardView& view, double v, double w) const;
  std::optional<VelocityCommand> continueEscape(VelocityCommand wanted, const GuardView& view, int& turn_direction,
                                                std::int64_t now_us);

  ControllerParams params_;
  std::optional<std::int64_t> trapped_since_us_;
  enum class Escape { kNone, kBacking, kTurning } escape_ = Escape::kNone;
  std::int64_t escape_since_us_ = 0;
  int escape_direction_ = 1;
  std::optional<std::int64_t> escape_ended_us_;
};

}  // namespace poleguard
