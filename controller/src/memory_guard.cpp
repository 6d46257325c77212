#include "poleguard/controller/memory_guard.hpp"

#include <string>

namespace poleguard {

VelocityCommand guardByMemory(const NearMemory& memory, VelocityCommand wanted) {
  if (!memory.sweepHits(wanted.linear_mps, wanted.angular_radps)) return wanted;
  auto say = [&](const char* what) {
    addDetail(wanted, std::string(what) + " one of " + std::to_string(memory.size()) + " cells near");
  };
  if (wanted.linear_mps != 0.0 && wanted.angular_radps != 0.0 && !memory.sweepHits(0.0, wanted.angular_radps)) {
    wanted.linear_mps = 0.0;
    say("turning in place: ahead would touch");
  } else if (wanted.angular_radps != 0.0 && !memory.sweepHits(wanted.linear_mps, 0.0)) {
    wanted.angular_radps = 0.0;
    say("straight on: turning would touch");
  } else {
    wanted.linear_mps = wanted.angular_radps = 0.0;
    say("holding still: moving would touch");
  }
  return wanted;
}

}  // namespace poleguard
