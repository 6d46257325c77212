#pragma once
// Worlds from YAML files (worlds/*.yaml; the format is in worlds/README.md), and generated rooms.
#include <cstdint>
#include <string>

#include "poleguard/simulator/simulation.hpp"

namespace poleguard {

// Throws ConfigError naming the file and key of anything wrong or unknown.
World loadWorldFile(const std::string& path);
World worldFromYaml(const std::string& yaml_text, const std::string& source = "<string>");

// A room of random clutter (boxes of many heights, specular posts, a bridge) with the robot's start
// area kept clear; the same seed gives the same room.
World randomClutteredRoom(std::uint64_t seed);

// "FAMILY:SEED" for a generated world (world_families.hpp: random, corridor, ...), else a file path.
World loadWorld(const std::string& spec);

}  // namespace poleguard
