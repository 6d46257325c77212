#pragma once
#include <string>

#include "poleguard/common/config_reader.hpp"
#include "poleguard/common/message_auth.hpp"
#include "poleguard/controller/controller_params.hpp"

namespace poleguard {

// controller.yaml. `profile` picks the paper's speeds ("normal": 0.2 m/s and 2.8 rad/s,
// "high_speed": 0.8 m/s and 5.6 rad/s, with the distance gain scaled alike); any other key overrides.
struct ControllerConfig {
  ControllerParams law;
  std::string profile = "normal";
  std::string lcm_url;
  double stale_check_period_s = 0.05;  // how often the process checks for stale input
  double status_period_s = 1.0;
  double map_period_s = 0.2;  // LOCAL_MAP this often (0: never)
  // "wall": time is the host's clock. "message": time is the utime of the latest input, so that a
  // lockstep simulation runs the same at any speed (stale input is then never noticed by waiting).
  bool message_clock = false;
  auth::Settings auth;  // the key VELOCITY_COMMAND is signed with
};

ControllerParams speedProfile(const std::string& name);  // throws std::invalid_argument for an unknown name
// Throws ConfigError naming the key. A non-empty `profile_override` (the command line's) replaces
// the file's profile; keys in the file still override the profile's values. A non-empty
// `mode_override` ("wander" or "guard") replaces the file's mode.
ControllerConfig loadControllerConfig(ConfigReader reader, const std::string& profile_override = "",
                                      const std::string& mode_override = "");
ControllerConfig loadControllerConfigFile(const std::string& path);

}  // namespace poleguard
