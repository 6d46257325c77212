#pragma once
// What the camera has seen around the robot, kept in the odometry frame in a window that rolls with
// the robot, so that what has left the 57 degree view (beside a front corner, behind a blind turn) is
// still there when a command would sweep the robot into it. A cell changes only on evidence: an
// obstacle or pole seen in it, its floor seen again, the robot's own footprint over it. What was never
// seen is unknown, not free. Pure: no clock, no LCM; poses and grids come in as arguments.
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "poleguard/common/sonar_ring.hpp"
#include "poleguard/controller/controller_views.hpp"
#include "poleguard/controller/near_memory.hpp"

namespace poleguard {

// A pose in the odometry frame: the robot's centre (its turning point), heading counter-clockwise.
struct Pose2 {
  double x = 0.0, y = 0.0, theta = 0.0;
};
// `from` moved by `m` (given in from's own frame).
Pose2 compose(const Pose2& from, const Motion& m);

// The robot's outline about its centre, and where the sensor's floor origin (the grid's origin) sits.
struct Footprint {
  double centre_behind_origin_m = 0.22;
  double half_length_m = 0.25;
  double half_width_m = 0.25;
  // How far its corners are from the centre: the circle a turn in place sweeps.
  double cornerRadiusM() const { return std::hypot(half_length_m, half_width_m); }
};
// The footprint the near memory's parameters give (controller.yaml's near_memory section).
inline Footprint footprintOf(const NearMemoryParams& p) { return {p.centre_behind_origin_m, p.half_length_m, p.half_width_m}; }

enum class MapCell : std::uint8_t {
  kUnknown = 0,   // never seen
  kFree = 1,      // its floor seen (or in view just ahead of the robot in a frame that was not blind)
  kDriven = 2,    // the robot's own footprint has been over it
  kObstacle = 3,  // obstacle points seen in it
  kPole = 4,      // an infinite pole: floor next to invalid depth
  kDrop = 6,      // a drop: points below the floor seen through it (5 is LOCAL_MAP's heard)
};
inline bool occupied(MapCell c) { return c == MapCell::kObstacle || c == MapCell::kPole || c == MapCell::kDrop; }

struct LocalMapParams {
  double resolution_m = 0.05;
  int size_cells = 160;            // the window's side: 8 m at 5 cm
  double recentre_after_m = 1.0;   // the window is moved when the robot is this far from its centre
  // An obstacle or pole cell needs its floor seen, with nothing on it, in this many frames to clear:
  // a thin leg that one frame loses to drop-out is not forgotten.
  int clear_after_frames = 4;
  // In a frame that is not blind, unknown floor ahead of the robot, in view (or in front of its
  // footprint) and nearer than this to the sensor, is taken as free: something standing there fills
  // the image with invalid depth (the 40 % rule) or shows as obstacle points. The camera sees no
  // floor nearer than about 0.6 m.
  double near_clear_range_m = 0.8;
  double view_half_angle_rad = 0.497;  // half of 57 degrees
  // Also the strip in front of the footprint outside the view (what stands there is not in the image).
  bool near_clear_in_front = false;
  // In a frame that is not blind, unknown cells of the robot's turning circle are taken as free
  // (driving forward, what is beside it was ahead in view or driven through). In a blind frame
  // nothing is assumed, and a blind turn needs known free space.
  bool turning_disc_free = true;
  // And the crescent of that circle ahead of the front edge, outside the view (true), where a table
  // leg or a box's corner at a front corner is in no image: three contacts on seeds 2000-2099 were
  // such cells taken as free. false (the default) frees only beside and behind the front edge.
  bool turning_disc_ahead_free = false;
  // At the first frame the robot's turning circle is taken as free, and (if that frame is not blind)
  // the strip in front of its footprint up to near_clear_range_m: it was put down there, facing the
  // way it is to go, and that strip outside the 57 degree view is seen only by driving into it.
  bool start_disc_free = true;
  // Someone who walks out of the view. Obstacle points seen on a cell whose floor was seen are
  // something that came there (a person stepping in, not a wall: the wall was there when its floor
  // was not seen; not a pole, which drop-out raises on floor seen before). Such arrivals, cells
  // wholly on grid cells with points, at least mover_min_cells of them in one frame within a mover_bin_m square,
  // are a sighting. Floor out of view within reach of a sighting (mover_reach_m plus mover_speed_mps
  // times its age, at most mover_reach_max_m) and not seen since may hold the one who came; the
  // sweep check keeps out of it for mover_memory_s. mover_speed_mps 0 turns this off.
  double mover_speed_mps = 1.0;
  double mover_reach_m = 0.15;
  double mover_reach_max_m = 0.8;
  double mover_memory_s = 3.0;
  int mover_min_cells = 3;
  double mover_bin_m = 0.25;
  // Floor seen after a sighting is evidence only as of then: the one who came may walk onto it
  // later, out of the view (crowd_2628: floor beside the robot's front seen free 0.3 s after the
  // sighting, the person stepped onto it 0.5 s later and the robot drove into them). So within
  // reach of a sighting, floor not seen in the last mover_fresh_s may hold them. At least
  // mover_memory_s (60, the most, is longer than any sighting is kept) gives the older rule: floor
  // seen once since the sighting holds nobody.
  double mover_fresh_s = 0.3;
  // Sightings' reach is marked only this far from the robot's centre along each axis, so that the
  // cost stays bounded however many sightings there are: at least as far as a command's sweep
  // reaches (the controller's config checks that; at 0.8 m/s it is 1.1 m).
  double mover_window_m = 1.25;
  // Sonar (BASE_STATE's readings): an echo nearer than sonar_use_within_m marks the arc of its cone
  // at its range as heard; a reading clears what was heard in its cone nearer than its range (and
  // beyond the transducer's blanking distance). The camera seeing a heard cell's floor, or the robot
  // standing on it, clears it too. A heard cell is kept out of like an occupied one, beside and behind
  // the robot where the camera never looks. Transducers pointing less than sonar_min_bearing_rad off
  // ahead are not used (ahead is the camera's). sonar_use_within_m 0 turns sonar off.
  double sonar_use_within_m = 1.2;
  double sonar_min_bearing_rad = 0.0;
  // Poles of a blind frame (over blind_invalid_ratio invalid) are mapped (true), or not (false, the
  // default): then its invalid pixels are taken for what fills the view just ahead, which the 40 %
  // rule answers for, not a specular object where they meet the floor. Mapped, they stayed where
  // someone who stepped in front of the robot stood, nearer than the camera's floor, after they had
  // gone, and guard mode stood before them for good. Wander mode on seeds 2000-2009 of the nine
  // families, both profiles: 2 of 180 runs differ, no contact either way, the same mean speed.
  bool poles_when_blind = false;
  // Floor the grid reports just behind an obstacle, along the line of sight from the sensor, is no
  // evidence. The detector takes a pixel within tau of the floor for floor and puts it where its ray
  // meets the floor: the bottom tau of an obstacle's face lands up to tau / sensor height of its range
  // behind the face, inside the obstacle (random_2904: a 0.21 m box seen from 4.5 m was mapped as its
  // face alone, its inside free, and the robot later turned its corner into it). Floor within this
  // share of its range (plus a grid cell) behind an obstacle cell is taken as not seen; 0 turns it off.
  double floor_behind_obstacle_share = 0.12;
};

// `grid` without the floor flag of cells that lie within params.floor_behind_obstacle_share of their
// range (plus a cell) behind a cell with obstacle points, a drop or points a little below the floor,
// along the ray from the grid's origin (the sensor's floor point): what LocalMap takes as floor seen.
// An opening's far wall is an obstacle's face upside down: its top tau is floor to the detector and
// lands inside the opening, just behind the cells its lower parts put there (drops:3069 fell so).
GridView withoutFloorBehindObstacles(GridView grid, double share);

// Where something that moved was last seen coming, odometry frame.
struct MoverSighting {
  double x = 0.0, y = 0.0;
  std::int64_t utime = 0;
};

class LocalMap {
 public:
  LocalMap(LocalMapParams params, Footprint footprint);

  // One frame's grid, seen with the robot's centre at `centre` (odometry frame); `blind` when its
  // validity ratio was over the limit. Then the footprint at `centre` is marked driven.
  void update(const GridView& grid, const Pose2& centre, bool blind);
  // `grid` (a frame seen with the robot's centre at `centre`) with what the map holds under the
  // cells the frame did not see (no point of any kind): such a cell over an occupied map cell is
  // marked occupied (obstacle or pole, as the map has it). So the paper's law also avoids what the
  // camera no longer sees: what is nearer than its floor, or beside its view.
  GridView withRemembered(GridView grid, const Pose2& centre) const;
  // Sonar readings heard with the robot's centre at `centre` (see the sonar_* parameters).
  void hear(const std::vector<SonarReading>& readings, const SonarBeam& beam, const Pose2& centre);
  // The cell holding an odometry-frame point; unknown outside the window.
  MapCell at(double x, double y) const;
  // Whether a sonar echo was heard in the cell holding a point and not cleared since.
  bool heard(double x, double y) const;
  bool heardAt(std::size_t index) const { return heard_[index] != 0; }
  // Whether the cell holding a point (free or driven) may hold someone who walked out of the view
  // since (the mover_* parameters): as of the last update, within mover_window_m of the robot's
  // centre along each axis; false farther off.
  bool mayHoldMover(double x, double y) const;
  const std::vector<MoverSighting>& moverSightings() const { return sightings_; }
  // The window: size_cells x size_cells, cell (i, j) covers x in [origin_x + i*res, +res), likewise y;
  // index i * size + j.
  double originX() const { return origin_i_ * params_.resolution_m; }
  double originY() const { return origin_j_ * params_.resolution_m; }
  int size() const { return params_.size_cells; }
  const std::vector<MapCell>& cells() const { return cells_; }
  const LocalMapParams& params() const { return params_; }
  const Footprint& footprint() const { return footprint_; }
  bool empty() const { return !started_; }
  std::size_t count(MapCell kind) const;

 private:
  // Cell index of a point, or -1 outside the window.
  long indexOf(double x, double y) const;
  // The window's row (x) and column (y) holding a coordinate, unchecked, and a row's or column's centre.
  long rowOf(double x) const { return static_cast<long>(std::floor(x / params_.resolution_m)) - origin_i_; }
  long columnOf(double y) const { return static_cast<long>(std::floor(y / params_.resolution_m)) - origin_j_; }
  double centreX(long i) const { return (origin_i_ + i + 0.5) * params_.resolution_m; }
  double centreY(long j) const { return (origin_j_ + j + 0.5) * params_.resolution_m; }
  void recentre(const Pose2& centre);
  // The disc's cells, or (max_ahead_m) only those no farther ahead of centre, along its heading.
  void markDisc(const Pose2& centre, double radius, MapCell kind, bool only_unknown,
                double max_ahead_m = std::numeric_limits<double>::infinity());
  void markFootprint(const Pose2& centre, std::int64_t now_us);

  LocalMapParams params_;
  Footprint footprint_;
  std::vector<MapCell> cells_;
  std::vector<std::uint8_t> confidence_;  // of an occupied cell: frames of floor still needed to clear it
  std::vector<std::uint32_t> touched_;    // the frame that last changed a cell's confidence
  // When each cell's floor was last seen (or the robot stood on it); kNever if it was not.
  static constexpr std::int64_t kNever = std::numeric_limits<std::int64_t>::min();
  std::vector<std::int64_t> floor_seen_us_;
  std::vector<std::uint8_t> may_hold_mover_;
  std::vector<std::uint8_t> heard_;  // a sonar echo in the cell, not cleared since
  // Unknown, with points a little below the floor seen in it (CELL_BELOW_FLOOR): a lower floor, or
  // a drop seen from too far to tell. Not taken as free unseen (the blind spot's rules), until its
  // floor or a drop is seen there.
  std::vector<std::uint8_t> below_floor_;
  std::vector<MoverSighting> sightings_;
  void noteSightings(const std::vector<std::size_t>& arrivals, std::int64_t now_us);
  void markMoverReach(const Pose2& centre, std::int64_t now_us);
  // The last update's grid as floor evidence (withoutFloorBehindObstacles), and the cells it came
  // from: withRemembered, given the same grid just after, takes it instead of working it out again.
  GridView evidence_;
  std::vector<std::uint8_t> evidence_from_;
  const GridView& evidenceOf(const GridView& grid, GridView& scratch) const;
  std::uint32_t frame_ = 0;
  long origin_i_ = 0, origin_j_ = 0;  // the window's lower corner, in cells from the odometry origin
  bool started_ = false;
};

}  // namespace poleguard
