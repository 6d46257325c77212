#pragma once
#include <string>

#include "poleguard/common/config_reader.hpp"
#include "poleguard/common/message_auth.hpp"
#include "poleguard/detector/calibration.hpp"
#include "poleguard/detector/obstacle_detector.hpp"

namespace poleguard {

// detector.yaml
struct DetectorConfig {
  DetectorParams detection;
  std::string plane_file;  // relative paths are taken from the config's folder
  // Take GROUND_PLANE from the bus (authenticated, and only when asked: a plane on the bus otherwise
  // moves nobody's floor). Without a plane file the detector then waits for one.
  bool plane_from_bus = false;
  PlaneLimits plane_limits;  // every plane, from the file or the bus, must lie within these
  auth::Settings auth;       // for GROUND_PLANE from the bus
  std::string lcm_url;       // empty: LCM_DEFAULT_URL
  std::string depth_lcm_url;  // DEPTH on a bus of its own (another port), e.g. in lockstep sweeps; empty: lcm_url
  double status_period_s = 1.0;
};

// calibrate.yaml
struct CalibrateConfig {
  CalibrationParams calibration;
  int frames = 30;
  double timeout_s = 10.0;
  std::string lcm_url;
  auth::Settings auth;  // for --publish
};

// Both throw ConfigError naming the file and the key. Missing keys take the defaults above.
DetectorConfig loadDetectorConfig(ConfigReader reader);
CalibrateConfig loadCalibrateConfig(ConfigReader reader);
DetectorConfig loadDetectorConfigFile(const std::string& path);
CalibrateConfig loadCalibrateConfigFile(const std::string& path);

}  // namespace poleguard
