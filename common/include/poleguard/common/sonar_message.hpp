#pragma once
// Sonar readings to and from BASE_STATE's sonar fields: base_driver and the simulator fill them, the
// controller reads them, checked.
#include <cmath>
#include <string>
#include <vector>

#include "poleguard/base_state_t.hpp"
#include "poleguard/common/sonar_ring.hpp"

namespace poleguard {

inline std::vector<sonar_reading_t> sonarMessages(const std::vector<SonarReading>& readings) {
  std::vector<sonar_reading_t> out;
  for (const SonarReading& r : readings) {
    sonar_reading_t m{};
    m.index = static_cast<std::int8_t>(r.index);
    m.x_m = static_cast<float>(r.at.x_m);
    m.y_m = static_cast<float>(r.at.y_m);
    m.bearing_rad = static_cast<float>(r.at.bearing_rad);
    m.range_m = static_cast<float>(r.range_m);
    out.push_back(m);
  }
  return out;
}

// Sets BASE_STATE's sonar fields: the readings and what any reading of `beam` means.
inline void setSonar(base_state_t& msg, const std::vector<SonarReading>& readings, const SonarBeam& beam) {
  msg.sonar = sonarMessages(readings);
  msg.sonar_count = static_cast<std::int32_t>(msg.sonar.size());
  msg.sonar_half_angle_rad = static_cast<float>(beam.half_angle_rad);
  msg.sonar_min_range_m = static_cast<float>(beam.min_range_m);
  msg.sonar_max_range_m = static_cast<float>(beam.max_range_m);
}

// The message's beam and readings, or what is wrong with them (empty when nothing is).
inline std::string sonarFromMessage(const base_state_t& msg, SonarBeam& beam, std::vector<SonarReading>& readings) {
  readings.clear();
  if (msg.sonar_count == 0) return "";
  if (static_cast<std::size_t>(msg.sonar_count) != msg.sonar.size()) return "sonar_count does not match its readings";
  if (!(msg.sonar_half_angle_rad > 0.0f && msg.sonar_half_angle_rad <= 1.6f))
    return "sonar_half_angle_rad " + std::to_string(msg.sonar_half_angle_rad) + " is not in (0, pi/2]";
  if (!(msg.sonar_min_range_m >= 0.0f && msg.sonar_max_range_m > msg.sonar_min_range_m && msg.sonar_max_range_m <= 100.0f))
    return "sonar ranges " + std::to_string(msg.sonar_min_range_m) + "-" + std::to_string(msg.sonar_max_range_m) +
           " m are not 0 <= min < max <= 100";
  beam = {msg.sonar_half_angle_rad, msg.sonar_min_range_m, msg.sonar_max_range_m};
  for (const sonar_reading_t& m : msg.sonar) {
    const bool placed = std::isfinite(m.x_m) && std::isfinite(m.y_m) && std::isfinite(m.bearing_rad) &&
                        std::abs(m.x_m) <= 2.0f && std::abs(m.y_m) <= 2.0f && std::abs(m.bearing_rad) <= 7.0f;
    std::string error;
    if (!placed) error = "sonar " + std::to_string(m.index) + " sits or points nowhere a robot has a transducer";
    else if (!(m.range_m >= 0.0f) || !std::isfinite(m.range_m))
      error = "sonar " + std::to_string(m.index) + " range " + std::to_string(m.range_m) + " is not a distance";
    if (!error.empty()) {
      readings.clear();  // all or nothing
      return error;
    }
    readings.push_back({m.index, {m.x_m, m.y_m, m.bearing_rad}, m.range_m});
  }
  return "";
}

}  // namespace poleguard
