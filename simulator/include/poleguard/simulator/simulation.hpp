#pragma once
// The simulated world, robot and people, advanced by the caller's time steps (no clock here).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "poleguard/common/sonar_ring.hpp"
#include "poleguard/simulator/depth_renderer.hpp"
#include "poleguard/simulator/sonar_model.hpp"

namespace poleguard {

// Someone who waits at `start` until the robot comes within trigger_m (with them ahead of it), then
// steps in front of it: gap_m beyond where it would stop if it braked at once, at speed_mps; stays
// dwell_s, then walks back. People never walk into the robot.
struct StepIn {
  double trigger_m = 1.2;
  double gap_m = 0.3;
  double speed_mps = 1.5;
  double dwell_s = 3.0;
};

struct Person {
  Eigen::Vector2d start{0.0, 0.0};
  std::vector<Eigen::Vector2d> path;  // walked in a loop from start, when not stepping in
  double speed_mps = 1.0;
  double radius_m = 0.25;
  double height_m = 1.7;
  std::optional<StepIn> step_in;
  // A moving object other than a person (a cart, a box on wheels): this footprint (x, y extent, axis
  // aligned) instead of a radius.
  std::optional<Eigen::Vector2d> box_size_m;
};

struct World {
  std::string name;
  std::string description;
  std::vector<Box> boxes;
  std::vector<Cylinder> cylinders;
  std::vector<Person> people;
  std::vector<FloorOpening> openings;  // drops, stairs, sunken floors and their ramps
  double floor_dropout = 0.0;
  Eigen::Vector3d robot_start{0.0, 0.0, 0.0};  // x, y, heading (rad)
  // For the top-down picture: the extent drawn.
  Eigen::Vector2d view_min{-1.0, -3.0}, view_max{9.0, 3.0};
};

// A P3-AT-sized robot: footprint about its centre, the body from the floor to height_m, the sensor at
// its front.
struct RobotParams {
  double length_m = 0.5;
  double width_m = 0.5;
  double height_m = 0.48;           // with the sensor: passes under anything higher
  double sensor_forward_m = 0.22;   // from the centre
  double sensor_height_m = 0.45;
  double sensor_pitch_rad = 15.0 * 3.14159265358979323846 / 180.0;  // looking down
  // It drives over anything no higher than this (door thresholds, cable covers) and down a step no
  // deeper; a wheel over a deeper drop is a fall. The P3-AT climbs more; this is what the worlds need.
  double climbable_step_m = 0.04;
  double max_linear_mps = 1.2;
  double max_angular_radps = 5.24;  // the P3-AT's 300 deg/s
  double linear_accel_mps2 = 1.0;
  double linear_decel_mps2 = 1.5;
  double angular_accel_radps2 = 6.0;
  // Its wheel odometry (BASE_STATE when no base_driver is in the loop): the true motion of each step
  // scaled by 1 + a normal draw of these shares (wheel slip, tyre wear), and a slow turn drift.
  double odometry_linear_noise = 0.02;
  double odometry_angular_noise = 0.05;
  double odometry_angular_drift_radps = 0.005;
  // Its sonar rings (the P3-AT's sixteen transducers), fired in turn as time goes on.
  SonarModelParams sonar;
};

// A box on the floor no higher than the robot climbs (a door threshold): driven over, not hit.
inline bool drivenOver(const Box& b, const RobotParams& robot) {
  return b.min_corner.z() <= 0.0 && b.max_corner.z() <= robot.climbable_step_m;
}

// What the wheels say: the pose integrated from the measured speeds, in the odometry frame (the
// start pose, x forward), and whether they are stalled (pushing against something).
struct Odometry {
  double x = 0.0, y = 0.0, theta = 0.0;
  double linear_mps = 0.0, angular_radps = 0.0;
  bool stalled = false;
};

struct RobotState {
  double x = 0.0, y = 0.0, theta = 0.0;
  double linear_mps = 0.0, angular_radps = 0.0;
};

// What the robot's body is nearest to, or touched: the kind of object and its index in the world's
// list of that kind (boxes, cylinders; people and movers share World::people).
// A drop (a floor opening) is met when a wheel would go over its edge.
enum class ObstacleKind : std::int8_t { kNone = 0, kBox = 1, kCylinder = 2, kPerson = 3, kMover = 4, kDrop = 5 };
const char* toString(ObstacleKind kind);
struct ObstacleRef {
  ObstacleKind kind = ObstacleKind::kNone;
  int index = -1;
  bool specular = false;
  std::string describe() const;  // "cylinder 3 (specular)", "person 0", "nothing"
};

struct SimulationTruth {
  RobotState robot;
  double clearance_m = 0.0;      // body to the nearest obstacle it could hit
  bool in_collision = false;     // the robot pushed into an obstacle during the last step
  int collisions_total = 0;      // entries into contact, falls included
  int falls_total = 0;           // contacts with a drop: a wheel over its edge
  ObstacleRef contact;           // what the latest contact was with (kNone before the first)
  // Where it was from the robot as they met, what a person was doing, and the robot's motion into it:
  // "person 3, walking, centre 0.41 m ahead, -0.30 m left; the robot at 0.00 m/s, 1.50 rad/s" (a
  // box's place is its point nearest the robot's centre); empty before the first.
  std::string contact_place;
  Odometry odometry;
  double distance_travelled_m = 0.0;
  bool under_passable = false;   // the body is under something higher than it
};

class Simulation {
 public:
  Simulation(World world, RobotParams robot, SensorModel sensor, std::uint64_t seed);

  // Moves everything on by dt_s with the robot commanded (linear, angular), within its limits.
  void advance(double commanded_linear_mps, double commanded_angular_radps, double dt_s);
  // The current view: the static world with the people where they are now.
  Scene scene() const;
  CameraPose cameraPose() const;
  // The depth frame at the current time (sequence number seq; the noise depends on seed and seq).
  void renderFrame(std::int64_t utime, std::int64_t seq, DepthImage& frame) const;
  // The floor in the camera frame, as a perfect calibration would find it.
  GroundPlane floorPlane() const;
  // The sonar readings fired since the last call (each ring fires one transducer every
  // firing_period_s, heard at the robot's pose at the end of the step it fell in); none when off.
  std::vector<SonarReading> takeSonarReadings();

  const SimulationTruth& truth() const { return truth_; }
  double timeS() const { return time_s_; }
  const World& world() const { return world_; }
  const RobotParams& robotParams() const { return robot_; }
  std::vector<Eigen::Vector2d> peoplePositions() const;

  // Geometry, for tests: the robot's body at `state` against the world's obstacles (people included).
  bool bodyCollides(const RobotState& state) const;
  double bodyClearance(const RobotState& state) const { return nearestObstacle(state, nullptr); }
  // The clearance, and in *nearest the object it is to (when not null).
  double nearestObstacle(const RobotState& state, ObstacleRef* nearest) const;
  // The floor's height under the robot's centre, and the opening one of its wheels would fall into
  // at `state` (-1: none): a point of its footprint (grown by margin_m) over floor more than
  // climbable_step_m lower.
  double groundHeight(const RobotState& state) const;
  int fallInto(const RobotState& state, double margin_m = 0.0) const;

 private:
  struct PersonState {
    Eigen::Vector2d position;
    int next_waypoint = 0;
    enum class Phase { kWalking, kWaiting, kStepping, kDwelling, kReturning } phase = Phase::kWalking;
    Eigen::Vector2d target{0.0, 0.0};
    // Stepping in: the robot's path as it was when they set off (its front then, and its heading), and
    // the farthest its front has come along it since.
    Eigen::Vector2d path_origin{0.0, 0.0}, path_heading{1.0, 0.0};
    double path_progress_m = 0.0;
    double phase_time_s = 0.0;
  };
  void movePeople(double dt_s);
  bool personFits(std::size_t index, const Eigen::Vector2d& position) const;
  double distanceToMover(std::size_t index, const RobotState& state, const Eigen::Vector2d& position) const;
  std::string describePlace(const ObstacleRef& contact, const RobotState& robot) const;

  World world_;
  RobotParams robot_;
  DepthRenderer renderer_;
  std::uint64_t seed_;
  double time_s_ = 0.0;
  SimulationTruth truth_;
  bool contact_ = false;  // the last substep pushed against an obstacle
  std::uint64_t odometry_random_;
  std::uint64_t sonar_random_;
  double next_firing_s_ = 0.0;
  int firings_ = 0;  // so far, per ring: which transducer is next
  std::vector<SonarReading> sonar_readings_;
  void fireSonar();
  std::vector<PersonState> people_;
};

// Distance in the plane between the robot's footprint at `state` and an axis-aligned rectangle or a
// circle; 0 when they overlap.
double footprintDistanceToRectangle(const RobotParams& robot, const RobotState& state, const Eigen::Vector2d& lo,
                                    const Eigen::Vector2d& hi);
double footprintDistanceToCircle(const RobotParams& robot, const RobotState& state, const Eigen::Vector2d& centre,
                                 double radius);

}  // namespace poleguard
