#pragma once
// What a sonar transducer hears in the simulated world: the nearest surface in its cone, at its
// height, that sends the sound back (a wall met at a glancing angle reflects it away, as real sonar
// does), or no echo. Glass and polished metal echo like anything else: sonar hears what the depth
// camera cannot see. Pure: the scene and the noise draw come in.
#include <Eigen/Core>

#include "poleguard/common/sonar_ring.hpp"
#include "poleguard/simulator/depth_renderer.hpp"

namespace poleguard {

struct SonarModelParams {
  bool enabled = true;
  SonarBeam beam;
  double height_m = 0.22;                               // the rings' height above the floor
  double max_incidence_rad = 60.0 * M_PI / 180.0;       // from the surface's normal; beyond it, no echo
  int rays = 5;                                         // across the cone
  double noise_m = 0.01;                                // standard deviation of a range
  double firing_period_s = 0.04;                        // each ring fires one transducer this often
};

// The range heard by a transducer at `origin` (world frame) pointing along `bearing_rad`; the beam's
// max_range_m for no echo. `noise` (a standard normal draw) times noise_m is added to an echo.
double sonarRange(const Scene& scene, const Eigen::Vector2d& origin, double bearing_rad, const SonarModelParams& p,
                  double noise);

}  // namespace poleguard
