#pragma once
// Generated worlds, FAMILY:SEED: each seed a different world of the family, navigable by
// construction (the start pose clear, every gap meant to be driven wider than the robot with room
// to turn). worlds/README.md describes each family.
#include <cstdint>
#include <string>
#include <vector>

#include "poleguard/simulator/simulation.hpp"

namespace poleguard {

// random, corridor, office, clutter, alcoves, glossy, crowd, mixed, drops.
const std::vector<std::string>& worldFamilies();
// Throws std::invalid_argument naming the family if it is unknown.
World generatedWorld(const std::string& family, std::uint64_t seed);

// The generators' common promise, in numbers: the robot's footprint (0.5 m square) must fit
// through every gap meant to be driven; these are the narrowest they make.
inline constexpr double kNarrowestCorridorM = 0.9;
inline constexpr double kNarrowestDoorwayM = 0.8;
inline constexpr double kNarrowestGapM = 0.75;  // between furniture, clutter, posts
inline constexpr double kClearStartRadiusM = 1.2;  // nothing within this of the start pose's centre

}  // namespace poleguard
