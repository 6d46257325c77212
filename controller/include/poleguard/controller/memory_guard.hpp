#pragma once
// The guard on the near memory (use_local_map false; the map is the default): a wish whose sweep would touch a
// cell seen near the robot in the last seconds turns in place instead, or goes straight, or holds still.
#include "poleguard/controller/controller_views.hpp"
#include "poleguard/controller/near_memory.hpp"

namespace poleguard {

VelocityCommand guardByMemory(const NearMemory& memory, VelocityCommand wanted);

}  // namespace poleguard
