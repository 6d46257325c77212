#pragma once
// One rule for how a speed (linear or angular) follows a target under acceleration limits: the
// simulated robot, the emulated Pioneer, the controller's rate limiter and the motion check's
// prediction all step with it, each with its own rates.
#include <algorithm>
#include <cmath>

namespace poleguard {

// Rates in units per second; infinity: at once.
struct SpeedChangeRates {
  double speeding_up;  // moving away from zero on the same side (or from rest)
  double slowing;      // moving toward zero on the same side (or to rest)
  double reversing;    // the target on the other side of zero
};

// `from` moved toward `to` by at most the rate that applies times dt.
inline double speedToward(double from, double to, const SpeedChangeRates& rates, double dt) {
  const double rate = to * from < 0.0                  ? rates.reversing
                      : std::abs(to) < std::abs(from) ? rates.slowing
                                                      : rates.speeding_up;
  if (std::isinf(rate)) return to;
  const double step = rate * dt;
  return from + std::clamp(to - from, -step, step);
}

// A body that brakes and reverses at its deceleration (a robot's wheels).
inline SpeedChangeRates bodyRates(double accel, double decel) { return {accel, decel, decel}; }

}  // namespace poleguard
