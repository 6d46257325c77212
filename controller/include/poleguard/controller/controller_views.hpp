#pragma once
// What the controller's units read and give: the inputs as the controller needs them (the fields of
// OBSTACLE_GRID, DEPTH_VALIDITY and BASE_STATE, no LCM) and the velocity command with its reason.
#include <cstdint>
#include <string>
#include <vector>

#include "poleguard/common/grid_cell_flags.hpp"
#include "poleguard/common/grid_layout.hpp"
#include "poleguard/common/sonar_ring.hpp"
#include "poleguard/controller/near_memory.hpp"

namespace poleguard {

// The grid as the controller needs it (OBSTACLE_GRID's fields; cells hold CellFlag bits).
struct GridView : GridLayout {
  std::vector<std::uint8_t> cells;  // flags (grid_cell_flags.hpp), at index(ix, iy)
  std::int64_t utime = 0;           // source frame
  std::int64_t seq = 0;
};

struct ValidityView {
  double invalid_ratio = 0.0;
  std::int64_t utime = 0;  // source frame
  std::int64_t seq = 0;
};

// BASE_STATE as the controller needs it: the wheels' odometry (odometry frame) and whether they stall.
struct OdometryView {
  double x_m = 0.0, y_m = 0.0, theta_rad = 0.0;
  double linear_mps = 0.0, angular_radps = 0.0;  // measured
  bool stalled = false;
  std::int64_t utime = 0;  // when the base's status was read
};

// The sonar readings of one BASE_STATE, with the odometry they came with.
struct SonarView {
  OdometryView at;
  SonarBeam beam;
  std::vector<SonarReading> readings;
};

// How the robot moved from odometry reading a to b, in a's frame (forward, left, turned the short way).
Motion motionBetween(const OdometryView& a, const OdometryView& b);

enum class CommandReason : std::int8_t {
  kCruise = 0,     // box clear
  kAvoid = 1,      // obstacle in the box: slow down and turn away
  kBlindStop = 2,  // too much invalid depth: stopping
  kBlindTurn = 3,  // too much invalid depth: turning in place
  kStale = 4,      // inputs missing, old or from different frames
  kStop = 5,       // stopped on request or at shutdown
  kRecover = 6,    // stuck (commanded motion, none measured): backing off, then turning away
  kRequested = 7,  // guard mode: the request in force, as asked
  kGuardSlow = 8,  // guard mode: the request slowed (slowdown zone, or approach by time to collision)
  kGuardAround = 9,  // guard mode: a nearby arc instead of the request's, which would touch something
  kGuardStop = 10,   // guard mode: forward motion stopped (stop zone, blind, nothing near the request clear)
};
const char* toString(CommandReason reason);

struct VelocityCommand {
  double linear_mps = 0.0;
  double angular_radps = 0.0;  // positive turns left
  CommandReason reason = CommandReason::kStop;
  std::int64_t utime = 0;  // source frame (0 when there is none)
  std::int64_t seq = 0;
  std::string detail;
  bool still() const { return linear_mps == 0.0 && angular_radps == 0.0; }
};

// A clause added to a command's reason text: "avoid: ...; turning in place until the way is open".
void addDetail(VelocityCommand& command, const std::string& clause);

}  // namespace poleguard
