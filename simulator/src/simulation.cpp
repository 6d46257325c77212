#include "poleguard/simulator/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "poleguard/common/ground_plane.hpp"
#include "poleguard/common/speed_change.hpp"

namespace poleguard {

namespace {

constexpr double kMaxSubstepS = 1.0 / 240.0;
constexpr double kPersonMarginM = 0.05;
// Someone walking a path, or pushing a cart, gives way to the robot well before touching it, as
// people do: they wait this far from its body (coming from beside or behind, out of its view, they
// would otherwise stop 5 cm from a robot that has no way of knowing, and any move of its would touch).
constexpr double kWalkerMarginM = 0.3;
constexpr double kContactClearM = 0.01;  // a contact ends when the robot is this far off again  // people keep this far from the robot's body
constexpr double kRearmExtraM = 0.8;     // someone who stepped in waits for the robot to leave first
constexpr double kReactionS = 1.0 / 30.0;  // a frame: what a robot needs to notice someone stepping in

double pointToBox(const Eigen::Vector2d& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const double dx = std::max({lo.x() - p.x(), 0.0, p.x() - hi.x()});
  const double dy = std::max({lo.y() - p.y(), 0.0, p.y() - hi.y()});
  return std::hypot(dx, dy);
}

struct Footprint {
  Eigen::Vector2d centre, forward, left;
  double half_length, half_width;
  Eigen::Vector2d toLocal(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - centre;
    return {d.dot(forward), d.dot(left)};
  }
  Eigen::Vector2d corner(int i) const {
    const double sx = (i & 1) ? 1.0 : -1.0, sy = (i & 2) ? 1.0 : -1.0;
    return centre + forward * (sx * half_length) + left * (sy * half_width);
  }
};

Footprint footprintOf(const RobotParams& robot, const RobotState& s) {
  const Eigen::Vector2d forward(std::cos(s.theta), std::sin(s.theta));
  return {{s.x, s.y}, forward, {-forward.y(), forward.x()}, robot.length_m / 2, robot.width_m / 2};
}

bool overlapsHeight(double z_min, double z_max, double robot_height) { return z_min < robot_height && z_max > 0.0; }

// A uniform draw in (0, 1) from a splitmix64 stream.
double uniformDraw(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return (static_cast<double>((z ^ (z >> 31)) >> 11) + 0.5) * 0x1.0p-53;
}

// Two standard normal draws (Box-Muller).
std::pair<double, double> normalDraws(std::uint64_t& state) {
  const double radius = std::sqrt(-2.0 * std::log(uniformDraw(state))), angle = 2.0 * M_PI * uniformDraw(state);
  return {radius * std::cos(angle), radius * std::sin(angle)};
}


}  // namespace

double footprintDistanceToRectangle(const RobotParams& robot, const RobotState& state, const Eigen::Vector2d& lo,
                                    const Eigen::Vector2d& hi) {
  const Footprint f = footprintOf(robot, state);
  // Separating axes: the world's x and y, the robot's forward and left.
  auto separated = [&](const Eigen::Vector2d& axis) {
    double a_min = 1e18, a_max = -1e18, b_min = 1e18, b_max = -1e18;
    for (int i = 0; i < 4; ++i) {
      const double a = f.corner(i).dot(axis);
      const Eigen::Vector2d c((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y());
      const double b = c.dot(axis);
      a_min = std::min(a_min, a);
      a_max = std::max(a_max, a);
      b_min = std::min(b_min, b);
      b_max = std::max(b_max, b);
    }
    return a_max < b_min || b_max < a_min;
  };
  if (!separated({1, 0}) && !separated({0, 1}) && !separated(f.forward) && !separated(f.left)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 4; ++i) {
    best = std::min(best, pointToBox(f.corner(i), lo, hi));
    const Eigen::Vector2d c((i & 1) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y());
    best = std::min(best, pointToBox(f.toLocal(c), {-f.half_length, -f.half_width}, {f.half_length, f.half_width}));
  }
  return best;
}

double footprintDistanceToCircle(const RobotParams& robot, const RobotState& state, const Eigen::Vector2d& centre,
                                 double radius) {
  const Footprint f = footprintOf(robot, state);
  const double d = pointToBox(f.toLocal(centre), {-f.half_length, -f.half_width}, {f.half_length, f.half_width});
  return std::max(0.0, d - radius);
}

Simulation::Simulation(World world, RobotParams robot, SensorModel sensor, std::uint64_t seed)
    : world_(std::move(world)), robot_(robot), renderer_(sensor), seed_(seed),
      odometry_random_(seed * 0x9E3779B97F4A7C15ull + 0x0D0E7E5ull),
      sonar_random_(seed * 0xD1B54A32D192ED03ull + 0x50AA2ull) {
  truth_.robot.x = world_.robot_start.x();
  truth_.robot.y = world_.robot_start.y();
  truth_.robot.theta = world_.robot_start.z();
  for (const Person& p : world_.people) {
    PersonState s;
    s.position = p.start;
    s.phase = p.step_in ? PersonState::Phase::kWaiting : PersonState::Phase::kWalking;
    people_.push_back(s);
  }
  truth_.clearance_m = bodyClearance(truth_.robot);
}

Scene Simulation::scene() const {
  Scene s{world_.boxes, world_.cylinders, world_.floor_dropout, world_.openings};
  for (std::size_t i = 0; i < people_.size(); ++i) {
    const Person& p = world_.people[i];
    if (p.box_size_m) {
      const Eigen::Vector2d lo = people_[i].position - *p.box_size_m / 2, hi = people_[i].position + *p.box_size_m / 2;
      s.boxes.push_back({{lo.x(), lo.y(), 0.0}, {hi.x(), hi.y(), p.height_m}, false});
    } else {
      s.cylinders.push_back({people_[i].position, p.radius_m, 0.0, p.height_m, false});
    }
  }
  return s;
}

std::vector<Eigen::Vector2d> Simulation::peoplePositions() const {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : people_) out.push_back(p.position);
  return out;
}

CameraPose Simulation::cameraPose() const {
  const auto& r = truth_.robot;
  CameraPose pose;
  pose.position = {r.x + std::cos(r.theta) * robot_.sensor_forward_m, r.y + std::sin(r.theta) * robot_.sensor_forward_m,
                   robot_.sensor_height_m};
  pose.yaw = r.theta;
  pose.pitch = robot_.sensor_pitch_rad;
  if (!world_.openings.empty()) {
    // On a ramp the body sits on the floor under it and tilts with the slope along its heading (its
    // roll across a slope is left out).
    const Eigen::Vector2d centre(r.x, r.y), half_forward = Eigen::Vector2d(std::cos(r.theta), std::sin(r.theta)) * (robot_.length_m / 2);
    const double behind = floorHeightAt(world_.openings, centre - half_forward);
    const double ahead = floorHeightAt(world_.openings, centre + half_forward);
    const double tilt = std::atan2(behind - ahead, robot_.length_m);  // positive nose down
    pose.pitch += tilt;
    pose.position.z() += groundHeight(r) - std::sin(tilt) * robot_.sensor_forward_m;
  }
  return pose;
}

double Simulation::groundHeight(const RobotState& state) const {
  return world_.openings.empty() ? 0.0 : floorHeightAt(world_.openings, {state.x, state.y});
}

int Simulation::fallInto(const RobotState& state, double margin_m) const {
  if (world_.openings.empty()) return -1;
  Footprint f = footprintOf(robot_, state);
  f.half_length += margin_m;
  f.half_width += margin_m;
  const double ground = groundHeight(state);
  constexpr int kSamples = 5;  // a side: 12.5 cm apart on the P3-AT, narrower than any opening
  for (int i = 0; i < kSamples; ++i)
    for (int j = 0; j < kSamples; ++j) {
      const double a = -1.0 + 2.0 * i / (kSamples - 1), b = -1.0 + 2.0 * j / (kSamples - 1);
      const Eigen::Vector2d p = f.centre + f.forward * (a * f.half_length) + f.left * (b * f.half_width);
      if (floorHeightAt(world_.openings, p) >= ground - robot_.climbable_step_m) continue;
      // The opening with the highest rim under that point: the edge it went over.
      int highest = -1;
      for (std::size_t k = 0; k < world_.openings.size(); ++k)
        if (world_.openings[k].contains(p) && (highest < 0 || world_.openings[k].top_m > world_.openings[highest].top_m))
          highest = static_cast<int>(k);
      return highest;
    }
  return -1;
}

void Simulation::renderFrame(std::int64_t utime, std::int64_t seq, DepthImage& frame) const {
  renderer_.renderInto(scene(), cameraPose(), seed_, utime, seq, frame);
}

GroundPlane Simulation::floorPlane() const { return floorInCameraFrame(cameraPose()); }

bool Simulation::bodyCollides(const RobotState& state) const { return bodyClearance(state) <= 0.0; }

std::string Simulation::describePlace(const ObstacleRef& contact, const RobotState& r) const {
  const auto index = static_cast<std::size_t>(contact.index);
  Eigen::Vector2d place(r.x, r.y);
  std::string doing;
  const char* which = "centre";
  switch (contact.kind) {
    case ObstacleKind::kBox: {
      const Box& b = world_.boxes[index];
      place = Eigen::Vector2d(r.x, r.y).cwiseMax(b.min_corner.head<2>()).cwiseMin(b.max_corner.head<2>());
      which = "nearest point";
      break;
    }
    case ObstacleKind::kCylinder: place = world_.cylinders[index].centre; break;
    case ObstacleKind::kDrop: {
      const FloorOpening& h = world_.openings[index];
      place = Eigen::Vector2d(r.x, r.y).cwiseMax(h.min_corner).cwiseMin(h.max_corner);
      which = "nearest point";
      break;
    }
    case ObstacleKind::kPerson:
    case ObstacleKind::kMover: {
      place = people_[index].position;
      using Phase = PersonState::Phase;
      switch (people_[index].phase) {
        case Phase::kWalking: doing = ", walking"; break;
        case Phase::kWaiting: doing = ", waiting"; break;
        case Phase::kStepping: doing = ", stepping in"; break;
        case Phase::kDwelling: doing = ", standing where they stepped"; break;
        case Phase::kReturning: doing = ", stepping back"; break;
      }
      break;
    }
    case ObstacleKind::kNone: break;
  }
  const Eigen::Vector2d local = footprintOf(robot_, r).toLocal(place);  // ahead, left
  char text[160];
  std::snprintf(text, sizeof text, "%s%s, %s %.2f m ahead, %.2f m left; the robot at %.2f m/s, %.2f rad/s",
                contact.describe().c_str(), doing.c_str(), which, local.x(), local.y(), r.linear_mps, r.angular_radps);
  return text;
}

const char* toString(ObstacleKind kind) {
  switch (kind) {
    case ObstacleKind::kNone: return "nothing";
    case ObstacleKind::kBox: return "box";
    case ObstacleKind::kCylinder: return "cylinder";
    case ObstacleKind::kPerson: return "person";
    case ObstacleKind::kMover: return "mover";
    case ObstacleKind::kDrop: return "drop";
  }
  return "unknown";
}

std::string ObstacleRef::describe() const {
  if (kind == ObstacleKind::kNone) return toString(kind);
  return std::string(toString(kind)) + " " + std::to_string(index) + (specular ? " (specular)" : "");
}

double Simulation::nearestObstacle(const RobotState& state, ObstacleRef* nearest) const {
  double best = std::numeric_limits<double>::infinity();
  const double h = robot_.height_m;
  auto consider = [&](double distance, ObstacleKind kind, std::size_t index, bool specular) {
    if (distance >= best) return;
    best = distance;
    if (nearest) *nearest = {kind, static_cast<int>(index), specular};
  };
  for (std::size_t i = 0; i < world_.boxes.size(); ++i) {
    const Box& b = world_.boxes[i];
    if (drivenOver(b, robot_)) continue;
    if (overlapsHeight(b.min_corner.z(), b.max_corner.z(), h))
      consider(footprintDistanceToRectangle(robot_, state, b.min_corner.head<2>(), b.max_corner.head<2>()),
               ObstacleKind::kBox, i, b.specular);
  }
  for (std::size_t i = 0; i < world_.cylinders.size(); ++i) {
    const Cylinder& c = world_.cylinders[i];
    if (overlapsHeight(c.z_min, c.z_max, h))
      consider(footprintDistanceToCircle(robot_, state, c.centre, c.radius), ObstacleKind::kCylinder, i, c.specular);
  }
  for (std::size_t i = 0; i < people_.size(); ++i)
    consider(distanceToMover(i, state, people_[i].position),
             world_.people[i].box_size_m ? ObstacleKind::kMover : ObstacleKind::kPerson, i, false);
  if (!world_.openings.empty()) {
    // The edge of a drop at the robot's level (a ramp's edges are where it gets too deep: only the
    // fall test sees those).
    const double ground = groundHeight(state);
    for (std::size_t i = 0; i < world_.openings.size(); ++i) {
      const FloorOpening& o = world_.openings[i];
      if (o.ramp_slope > 0.0 || std::abs(o.top_m - ground) > robot_.climbable_step_m ||
          o.top_m - o.bottom_m <= robot_.climbable_step_m)
        continue;
      consider(footprintDistanceToRectangle(robot_, state, o.min_corner, o.max_corner), ObstacleKind::kDrop, i, false);
    }
    if (best > 0.0)
      if (const int k = fallInto(state); k >= 0) consider(0.0, ObstacleKind::kDrop, static_cast<std::size_t>(k), false);
  }
  return best;
}

double Simulation::distanceToMover(std::size_t index, const RobotState& state, const Eigen::Vector2d& position) const {
  const Person& p = world_.people[index];
  if (p.box_size_m) return footprintDistanceToRectangle(robot_, state, position - *p.box_size_m / 2, position + *p.box_size_m / 2);
  return footprintDistanceToCircle(robot_, state, position, p.radius_m);
}

bool Simulation::personFits(std::size_t index, const Eigen::Vector2d& position) const {
  const double margin = world_.people[index].step_in ? kPersonMarginM : kWalkerMarginM;
  return distanceToMover(index, truth_.robot, position) >= margin;
}

void Simulation::movePeople(double dt) {
  const auto& r = truth_.robot;
  const Eigen::Vector2d heading(std::cos(r.theta), std::sin(r.theta));
  const Eigen::Vector2d front = Eigen::Vector2d(r.x, r.y) + heading * (robot_.length_m / 2);
  for (std::size_t i = 0; i < people_.size(); ++i) {
    const Person& p = world_.people[i];
    PersonState& s = people_[i];
    s.phase_time_s += dt;
    auto walkToward = [&](const Eigen::Vector2d& target, double speed) {
      const Eigen::Vector2d d = target - s.position;
      const double n = d.norm();
      const double step = speed * dt;
      const Eigen::Vector2d next = n <= step ? target : Eigen::Vector2d(s.position + d * (step / n));
      if (personFits(i, next)) s.position = next;  // people do not walk into the robot
      return (s.position - target).norm() < 1e-6;
    };
    // Someone stepping in front of a moving robot aims where the spot will be, not where it is: they
    // walk toward it as the robot sees it (at their speed over the floor), so that they come into its
    // path ahead of its front. Chasing the spot instead, they would meet its front corner from beside,
    // out of the camera's view. Someone too slow to gain on the spot stays where they are.
    auto leadToward = [&](const Eigen::Vector2d& target, const Eigen::Vector2d& target_velocity, double speed) {
      const Eigen::Vector2d d = target - s.position;
      const double n = d.norm();
      if (n < 1e-6) return true;
      const Eigen::Vector2d u = d / n;
      const double along = target_velocity.dot(u);
      const double discriminant = along * along - target_velocity.squaredNorm() + speed * speed;
      const double gain = discriminant < 0.0 ? 0.0 : std::sqrt(discriminant) - along;  // toward it, relative to it
      if (gain <= 0.0) return false;
      const bool arrives = n <= gain * dt;
      const Eigen::Vector2d next = arrives ? Eigen::Vector2d(target + target_velocity * dt)
                                           : Eigen::Vector2d(s.position + (target_velocity + u * gain) * dt);
      if (personFits(i, next)) s.position = next;
      return arrives;
    };
    using Phase = PersonState::Phase;
    switch (s.phase) {
      case Phase::kWalking:
        if (p.path.empty()) break;
        if (walkToward(p.path[s.next_waypoint], p.speed_mps))
          s.next_waypoint = (s.next_waypoint + 1) % static_cast<int>(p.path.size());
        break;
      case Phase::kWaiting:
        // Someone ahead of the robot (not beside it), close enough.
        if ((s.position - front).norm() < p.step_in->trigger_m && (s.position - front).dot(heading) > p.radius_m) {
          s.phase = Phase::kStepping;
          s.phase_time_s = 0.0;
          s.path_origin = front;
          s.path_heading = heading;
          s.path_progress_m = 0.0;
        }
        break;
      case Phase::kStepping:
        // Into the robot's path as it was when they set off, at gap_m beyond where it would come to
        // rest if it braked now (a frame late), so that a robot that stops at once does not hit them
        // and one that does not stop does. A robot that turns away leaves them standing in the path
        // it left: they step into its way, they do not chase it (nor come back toward it as its front
        // swings round in a turn in place).
        {
          s.path_progress_m = std::max(s.path_progress_m, (front - s.path_origin).dot(s.path_heading));
          const double v = std::max(0.0, r.linear_mps * heading.dot(s.path_heading));
          const double stopping = v * kReactionS + v * v / (2.0 * robot_.linear_decel_mps2);
          s.target = s.path_origin + s.path_heading * (s.path_progress_m + p.step_in->gap_m + stopping + p.radius_m);
          if (leadToward(s.target, s.path_heading * v, p.step_in->speed_mps) || s.phase_time_s > 5.0) {
            s.phase = Phase::kDwelling;
            s.phase_time_s = 0.0;
          }
        }
        break;
      case Phase::kDwelling:
        if (s.phase_time_s >= p.step_in->dwell_s) {
          s.phase = Phase::kReturning;
          s.phase_time_s = 0.0;
        }
        break;
      case Phase::kReturning:
        if (walkToward(p.start, p.step_in->speed_mps * 0.5) &&
            (s.position - front).norm() > p.step_in->trigger_m + kRearmExtraM) {
          s.phase = Phase::kWaiting;
          s.phase_time_s = 0.0;
        }
        break;
    }
  }
}

void Simulation::advance(double commanded_linear, double commanded_angular, double dt_s) {
  if (!std::isfinite(commanded_linear) || !std::isfinite(commanded_angular)) commanded_linear = commanded_angular = 0.0;
  const double want_v = std::clamp(commanded_linear, -robot_.max_linear_mps, robot_.max_linear_mps);
  const double want_w = std::clamp(commanded_angular, -robot_.max_angular_radps, robot_.max_angular_radps);
  const int steps = std::max(1, static_cast<int>(std::ceil(dt_s / kMaxSubstepS - 1e-9)));
  const double dt = dt_s / steps;
  bool blocked_any = false;
  for (int i = 0; i < steps; ++i) {
    RobotState next = truth_.robot;
    next.linear_mps =
        speedToward(next.linear_mps, want_v, bodyRates(robot_.linear_accel_mps2, robot_.linear_decel_mps2), dt);
    next.angular_radps =
        speedToward(next.angular_radps, want_w, bodyRates(robot_.angular_accel_radps2, robot_.angular_accel_radps2), dt);
    const double mid = next.theta + next.angular_radps * dt / 2;
    next.x += next.linear_mps * std::cos(mid) * dt;
    next.y += next.linear_mps * std::sin(mid) * dt;
    next.theta = std::remainder(next.theta + next.angular_radps * dt, 2 * M_PI);
    const bool moved = next.linear_mps != 0.0 || next.angular_radps != 0.0;
    ObstacleRef touched;
    const bool blocked = moved && nearestObstacle(next, &touched) <= 0.0;
    if (blocked) {
      // It pushes against the obstacle and stops there; pushing on is the same contact.
      if (!contact_) {
        ++truth_.collisions_total;
        if (touched.kind == ObstacleKind::kDrop) ++truth_.falls_total;
        truth_.contact = touched;
        truth_.contact_place = describePlace(touched, next);
      }
      blocked_any = true;
      truth_.robot.linear_mps = truth_.robot.angular_radps = 0.0;
    } else {
      truth_.distance_travelled_m += std::hypot(next.x - truth_.robot.x, next.y - truth_.robot.y);
      truth_.robot = next;
    }
    // A contact lasts until the robot has got clear (pushing on, it creeps against the obstacle).
    contact_ = blocked || (contact_ && (bodyClearance(truth_.robot) < kContactClearM ||
                                        fallInto(truth_.robot, kContactClearM) >= 0));
    movePeople(dt);
  }
  time_s_ += dt_s;
  // The wheels: the step's true motion, with noise drawn per step.
  {
    const auto [n1, n2] = normalDraws(odometry_random_);
    Odometry& o = truth_.odometry;
    o.linear_mps = truth_.robot.linear_mps * (1.0 + robot_.odometry_linear_noise * n1);
    o.angular_radps = truth_.robot.angular_radps * (1.0 + robot_.odometry_angular_noise * n2) +
                      (truth_.robot.angular_radps != 0.0 || truth_.robot.linear_mps != 0.0 ? robot_.odometry_angular_drift_radps : 0.0);
    const double mid = o.theta + o.angular_radps * dt_s / 2;
    o.x += o.linear_mps * std::cos(mid) * dt_s;
    o.y += o.linear_mps * std::sin(mid) * dt_s;
    o.theta = std::remainder(o.theta + o.angular_radps * dt_s, 2 * M_PI);
    o.stalled = blocked_any;
  }
  truth_.in_collision = blocked_any;
  truth_.clearance_m = bodyClearance(truth_.robot);
  // Under something the robot could not pass if it were taller.
  truth_.under_passable = false;
  for (const Box& b : world_.boxes)
    if (b.min_corner.z() >= robot_.height_m &&
        footprintDistanceToRectangle(robot_, truth_.robot, b.min_corner.head<2>(), b.max_corner.head<2>()) <= 0.0)
      truth_.under_passable = true;
  fireSonar();
}

void Simulation::fireSonar() {
  if (!robot_.sonar.enabled || !(robot_.sonar.firing_period_s > 0.0)) return;
  const auto& ring = p3atSonarRing();
  constexpr int kPerRing = kP3atSonarCount / 2;
  const Scene now = scene();
  const RobotState& r = truth_.robot;
  const double c = std::cos(r.theta), s = std::sin(r.theta);
  while (next_firing_s_ <= time_s_ + 1e-9) {
    const int turn = firings_++ % kPerRing;
    next_firing_s_ += robot_.sonar.firing_period_s;
    for (const int index : {turn, kPerRing + turn}) {
      const SonarTransducer& t = ring[static_cast<std::size_t>(index)];
      const Eigen::Vector2d origin(r.x + c * t.x_m - s * t.y_m, r.y + s * t.x_m + c * t.y_m);
      const double range = sonarRange(now, origin, r.theta + t.bearing_rad, robot_.sonar, normalDraws(sonar_random_).first);
      sonar_readings_.push_back({index, t, range});
    }
  }
}

std::vector<SonarReading> Simulation::takeSonarReadings() {
  std::vector<SonarReading> out;
  out.swap(sonar_readings_);
  return out;
}

}  // namespace poleguard
