#pragma once
// Pictures of a simulated run for poleguard_scenario_report: the top-down view and the depth strip.
#include <opencv2/core.hpp>

#include <string>

#include "poleguard/simulator/simulator_config.hpp"
#include "run_summary.hpp"

namespace poleguard {

// The world from above with the run's path, its collisions and `caption`.
cv::Mat runPicture(const RunSummary& s, const World& world, const RobotParams& robot, const std::string& caption);

// Up to `max_frames` of the simulator's depth snapshots in `dir`, each with the detector's classes
// beside its grid (the plane from `plane_path`); empty if there are none. Throws
// std::runtime_error naming a snapshot that cannot be read.
cv::Mat snapshotStrip(const std::string& dir, const std::string& plane_path, const SimulatorConfig& config, int max_frames);

}  // namespace poleguard
