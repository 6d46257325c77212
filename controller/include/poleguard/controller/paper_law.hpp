#pragma once
// The controller's wish (paper section IV-D), the first step of its chain: from one frame's grid and
// validity ratio, what the robot wants to do, as one of five explicit modes. Cruise with the box
// ahead clear; avoid (slow down with the distance, turn away from the occupied cells) with something
// in it; with over tau_v of the image invalid, stop, then (with the guard on the map) back off until
// the turning circle clears the front, then turn in place until the ratio has fallen back and the
// turn is long enough. Pure: time and the motion made come in as arguments.
#include <cstdint>
#include <optional>
#include <utility>

#include "poleguard/controller/controller_params.hpp"
#include "poleguard/controller/controller_views.hpp"

namespace poleguard {

// Occupied cells (obstacle or pole) whose centre lies in the box.
struct BoxOccupancy {
  int occupied_cells = 0;
  double nearest_m = 0.0;           // from the origin to the nearest point of the nearest occupied cell
  double centroid_angle_rad = 0.0;  // of the occupied cells' centres, positive to the left
};
BoxOccupancy occupancyInBox(const GridView& grid, const ControllerParams& params);

// +1 (left) or -1: the way a turn starting now goes, away from the occupied cells ahead and to each
// side up to turn_side_look_m (else away from the box's, else left).
int turnSideAway(const GridView& grid, const ControllerParams& params, const std::optional<BoxOccupancy>& box);

enum class LawMode : std::int8_t { kCruise, kAvoid, kBlindStop, kBlindBackOff, kBlindTurn };

class PaperLaw {
 public:
  explicit PaperLaw(ControllerParams params) : params_(std::move(params)) {}
  // The wish for this frame. turned_rad and travelled_m: how far the robot has turned and driven
  // since the last frame (by the commands given), which a blind turn counts toward blind_turn_min_rad
  // and a blind back-off toward blindBackOffM. The reason says the mode (a back-off is part of the
  // blind turn: kBlindTurn, backing); kBlindStop means zero at once, past the guard and the rate limits.
  VelocityCommand wish(const GridView& grid, const ValidityView& validity, std::int64_t now_us, double turned_rad,
                       double travelled_m = 0.0);
  // Inputs went stale: a blind stop or turn under way starts over.
  void forgetBlindness();
  LawMode mode() const { return mode_; }
  // 0 none, +1 left, -1 right: kept until the box is clear; the guard may turn it the other way.
  int turnDirection() const { return turn_direction_; }
  void setTurnDirection(int direction) { turn_direction_ = direction; }
  // For the next wish: the side a turn that starts then goes (+1 left, -1 right; 0: away from the
  // occupied cells, turnSideAway). The controller gives the map's open side here.
  void preferTurnSide(int side) { preferred_side_ = side; }

 private:
  ControllerParams params_;
  LawMode mode_ = LawMode::kCruise;
  int turn_direction_ = 0;
  int preferred_side_ = 0;
  int startingTurnSide(const GridView& grid, const std::optional<BoxOccupancy>& box) const {
    return preferred_side_ != 0 ? preferred_side_ : turnSideAway(grid, params_, box);
  }
  std::optional<std::int64_t> blind_since_us_;  // when the ratio first went above tau_v
  bool blind_turn_begun_ = false;
  double blind_turned_rad_ = 0.0;  // since the blind turn began
  std::optional<std::int64_t> backing_since_us_;  // when the blind back-off began
  double blind_backed_m_ = 0.0;                   // since then
};

}  // namespace poleguard
