#pragma once
// Whether a command is safe on the local map: the robot's outline, grown by a margin, swept along what
// the robot would do: go on as it moves now for the latency, follow the command for commit_s, then
// brake to rest at the base's limits. Admissible when that sweep enters no occupied cell, no unknown
// cell, and, backing up, only space the robot has driven through. Pure: no clock.
#include <string>
#include <vector>

#include "poleguard/controller/local_map.hpp"

namespace poleguard {

struct MotionCheckParams {
  double margin_m = 0.05;
  double latency_s = 0.15;           // from the frame's capture to the wheels answering a command
  double commit_s = 0.3;             // a command is checked as if held this long before braking
  double linear_decel_mps2 = 1.0;    // the base brakes at least this hard (the P3-AT: 1.5)
  double linear_accel_mps2 = 0.6;    // and speeds up at most this (the controller's own limit)
  double angular_accel_radps2 = 6.0;
  double step_s = 0.02;
};

// kHeard: a sonar echo (LocalMap::heard), beside or behind the robot where the camera does not look.
enum class Blocker : std::int8_t { kNone, kOccupied, kUnknown, kNotDriven, kMover, kHeard };
const char* toString(Blocker b);

struct SweepVerdict {
  Blocker blocker = Blocker::kNone;
  double x = 0.0, y = 0.0;  // where, odometry frame
  bool ok() const { return blocker == Blocker::kNone; }
};

// The sweep of command (v, w) from `centre`, moving now at (v_now, w_now). Floor that may hold
// someone who walked out of the view (LocalMap::mayHoldMover) blocks as unknown floor does. With
// `unknown_ok` neither blocks (a trapped robot's last resort); occupied and heard ones always do. A cell already inside
// the grown outline at the start does not block as long as the motion goes no deeper into it.
SweepVerdict checkSweep(const LocalMap& map, const Pose2& centre, double v_now, double w_now, double v, double w,
                        const MotionCheckParams& params, bool unknown_ok = false);

// The farthest from its centre a command's sweep can take the grown outline, from max_linear_mps:
// on at that speed for the latency and commit_s, then braking, plus the grown outline's corner.
double sweepReachM(const MotionCheckParams& params, double max_linear_mps, const Footprint& footprint);

struct Candidate {
  double linear_mps = 0.0, angular_radps = 0.0;
};
// How the commands tried instead of a wish are ordered and which are left out.
struct CandidateChoice {
  double creep_v = 0.0;                 // a wish to turn in place may be had creeping forward at this (0: not)
  double in_place_turn_discount = 0.0;  // turning in place a turning wish's way counts this much nearer
  double straight_creep_min_mps = 0.05;  // driving straight on slower than this is left out
  double other_way_cost = 0.5;          // turning against a turning wish counts this much farther
};
// The commands tried instead of a wish, nearest first: slower, turning more or less or the other way,
// turning in place either way, backing straight; for a wish to turn in place, with creep_v > 0, also
// creeping forward at creep_v (not while blind: what filled the image is just ahead).
std::vector<Candidate> candidatesNear(double wish_v, double wish_w, double max_v, double max_w, double backoff_v,
                                      const CandidateChoice& choice = {});

}  // namespace poleguard
