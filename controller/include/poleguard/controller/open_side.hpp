#pragma once
// Which way is open, by the local map: rays from the robot's centre, fanned out on each side of its
// heading, each as long as the free (seen or driven) floor it crosses before an occupied or unknown
// cell. The side whose rays reach farther in all is the way a turn should go: in a corridor's bend
// the next leg, not the corner the walls' centroid points away from. Pure.
#include "poleguard/controller/local_map.hpp"

namespace poleguard {

struct OpenSideParams {
  double max_ray_m = 3.0;          // a ray counts no farther than this
  double first_ray_rad = 0.26;     // the fan on each side: from this angle off the heading...
  double last_ray_rad = 1.57;      // ...to this one...
  int rays = 6;                    // ...in this many rays
  double prefer_share = 0.25;      // one side is open only if its rays reach this share farther in all
};

// How far, in metres, the ray from `from` along `heading` crosses free floor (at most max_m).
double freeRunM(const LocalMap& map, const Pose2& from, double heading, double max_m);

// +1 (left) or -1 (right) when that side's rays reach farther by prefer_share, else 0 (no way is
// clearly more open: the caller decides as before).
int openSide(const LocalMap& map, const Pose2& robot, const OpenSideParams& params = {});

}  // namespace poleguard
