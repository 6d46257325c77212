#pragma once
// What happened in a simulated run, from its lcm-logger file (SIM_TRUTH, VELOCITY_COMMAND) and the
// world: the figures poleguard_scenario_report prints, checks and draws, and the files it writes.
#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "poleguard/sim_truth_t.hpp"
#include "poleguard/simulator/simulation.hpp"
#include "poleguard/simulator/world_file.hpp"
#include "poleguard/velocity_command_t.hpp"

namespace poleguard {

inline constexpr double kMovingMps = 0.02;

struct RunSummary {
  int frames = 0;
  double duration_s = 0.0;
  int collisions = 0;
  double distance_m = 0.0;
  double made_good_m = 0.0;  // the centre's way from start to end along the start heading (a straight request's)
  double moving_share = 0.0;
  int stops = 0;
  double min_clearance_m = 1e9;
  int passes_under = 0;      // entries under something higher than the robot
  int falls = 0;             // of the collisions, falls (a wheel over a drop's edge)
  int ramps_descended = 0;   // ramps whose foot the robot's centre reached
  int thresholds_crossed = 0;  // thresholds (boxes no higher than it climbs) it drove over and off again
  double blind_share = 0.0;  // of commands, blind stop or blind turn
  std::vector<sim_truth_t> truth;
  std::map<std::int64_t, velocity_command_t> commands;  // by the frame's seq
  std::vector<Eigen::Vector2d> collision_points;
  std::vector<std::string> hits;  // per collision: when, and what (SIM_TRUTH's contact)
  double first_collision_s = -1.0;
  double stuck_s = 0.0;  // time spent pushing against something (in contact, blocked)
  int rejected_truth = 0, rejected_commands = 0;  // bad input on the bus, recorded with the run
  // Goal mode (GOAL_STATUS): its first end, reached or blocked, or the last status (-1: none).
  int goal_state = -1;
  double goal_elapsed_s = 0.0, goal_distance_m = 0.0;
  std::string goal_reason;
};

// Reads the log (std::runtime_error if it cannot, or it holds no SIM_TRUTH). Truth that is not the
// simulator's, and commands not of its frames (bad input recorded with the run), are counted and left out.
RunSummary summarise(const std::string& log_path, const World& world, const RobotParams& robot);

// The summary as text (summary.txt and stdout), the hits included.
std::string summaryText(const RunSummary& s, const std::string& world_name);
// Frame by frame: the truth, and the command that frame led to (timeline.csv).
void writeTimeline(const RunSummary& s, const std::string& path);
// The run's figures as one CSV row after `prefix` (already comma-separated), appended to `path`.
void appendRow(const RunSummary& s, const std::string& prefix, const std::string& path);
// What the first collision was with ("" without one).
std::string firstHit(const RunSummary& s);

// What a scenario requires of its run (--require-*): the checks that fail, each said.
struct RunRequirements {
  bool no_collisions = false, collisions = false, pass_under = false;
  std::string first_hit;  // box, cylinder, person, mover, drop; "specular cylinder" for a specular one
  double min_distance_m = -1, min_moving_share = -1;
  double min_made_good_m = -1e9, max_made_good_m = 1e9;
  std::string goal;  // "reached", or "reached_or_blocked" (blocked with a reason); empty: not checked
  double goal_within_s = 1e9;  // reached no later than this
};
std::vector<std::string> failedRequirements(const RunSummary& s, const RunRequirements& required);

}  // namespace poleguard
