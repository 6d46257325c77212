#pragma once
// The P3-AT's sonar: two rings of eight transducers, the front one from side to side across the nose,
// the rear one likewise across the tail, so that beside and behind the robot (where the camera's
// 57 degree view never looks) something is heard. Each transducer fires in turn, one a ring at a time,
// so a transducer's reading is renewed only every eight firings. One reading says: nothing nearer than
// its range within its cone, beyond the transducer's blanking distance (an echo sooner than that is
// lost in the ring-down), and (below the most it can hear) something at that range in the cone.
#include <array>
#include <cmath>
#include <cstdint>

namespace poleguard {

// Where one transducer sits, from the robot's centre (x forward, y left, metres), and where it points
// (radians counter-clockwise from ahead).
struct SonarTransducer {
  double x_m = 0.0, y_m = 0.0, bearing_rad = 0.0;
};

// What any one reading of a transducer means.
struct SonarBeam {
  double half_angle_rad = 12.5 * M_PI / 180.0;  // the cone's half width
  double min_range_m = 0.15;                     // blanking: nothing nearer is heard
  double max_range_m = 5.0;                      // a reading this far or farther: no echo
};

// The transducers' places as the Pioneer's own parameter files (p3at) list them, in that order: the
// front ring 0-7 from the left side (90 deg) to the right side (-90 deg), the rear ring 8-15 from the
// right side round the back to the left side.
inline constexpr int kP3atSonarCount = 16;
inline const std::array<SonarTransducer, kP3atSonarCount>& p3atSonarRing() {
  constexpr double d = M_PI / 180.0;
  static const std::array<SonarTransducer, kP3atSonarCount> ring{{
      {0.147, 0.136, 90 * d},    {0.193, 0.119, 50 * d},    {0.227, 0.079, 30 * d},    {0.245, 0.027, 10 * d},
      {0.245, -0.027, -10 * d},  {0.227, -0.079, -30 * d},  {0.193, -0.119, -50 * d},  {0.147, -0.136, -90 * d},
      {-0.144, -0.136, -90 * d}, {-0.189, -0.119, -130 * d}, {-0.223, -0.079, -150 * d}, {-0.241, -0.027, -170 * d},
      {-0.241, 0.027, 170 * d},  {-0.223, 0.079, 150 * d},  {-0.189, 0.119, 130 * d},  {-0.144, 0.136, 90 * d},
  }};
  return ring;
}

// One reading: which transducer, where it sat and pointed, the range heard (metres; at or beyond the
// beam's max_range_m: no echo).
struct SonarReading {
  int index = 0;
  SonarTransducer at;
  double range_m = 0.0;
};

}  // namespace poleguard
