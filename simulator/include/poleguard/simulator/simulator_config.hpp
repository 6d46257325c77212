#pragma once
// poleguard_simulator's YAML config: the robot, the sensor model and the process's rates.
#include <string>

#include "poleguard/common/config_reader.hpp"
#include "poleguard/common/message_auth.hpp"
#include "poleguard/simulator/simulation.hpp"

namespace poleguard {

struct SimulatorConfig {
  RobotParams robot;
  SensorModel sensor;
  double frame_rate_hz = 30.0;
  bool compress_depth = false;           // zstd on DEPTH (for links slower than loopback)
  double lockstep_republish_s = 1.0;     // lockstep: send the frame again when no command came this long
  double lockstep_give_up_s = 60.0;      // lockstep: stop with an error after this long without one
  double command_timeout_s = 0.2;        // no command this long and the robot stops, as base_driver's
  std::string lcm_url;
  std::string depth_lcm_url;  // DEPTH on a bus of its own (another port), for the detector alone; empty: lcm_url
  double status_period_s = 1.0;
  auth::Settings auth;  // commands taken from the bus (no base_driver in the loop) must be signed with its key
};

// Throws ConfigError naming the key.
SimulatorConfig loadSimulatorConfig(ConfigReader reader);

}  // namespace poleguard
