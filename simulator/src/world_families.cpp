#include "poleguard/simulator/world_families.hpp"

#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>

#include "poleguard/simulator/world_builder.hpp"
#include "poleguard/simulator/world_file.hpp"

namespace poleguard {

namespace {

// Where things may go in a rectangular room: kNarrowestGapM from the walls and from each other (so
// the robot fits between any two), nothing within kClearStartRadiusM of the start.
class Layout {
 public:
  Layout(FloorRect room, Eigen::Vector2d start) : room_(room), start_(start) {}

  bool fits(const FloorRect& r, double gap = kNarrowestGapM) const {
    if (r.lo.x() < room_.lo.x() + gap || r.lo.y() < room_.lo.y() + gap || r.hi.x() > room_.hi.x() - gap ||
        r.hi.y() > room_.hi.y() - gap)
      return false;
    if (distance(r, start_) < kClearStartRadiusM) return false;
    for (const FloorRect& t : taken_)
      if (distance(r, t) < gap) return false;
    return true;
  }
  // Takes `r` if it fits; returns whether it did.
  bool take(const FloorRect& r, double gap = kNarrowestGapM) {
    if (!fits(r, gap)) return false;
    taken_.push_back(r);
    return true;
  }
  // A random place for an outline given relative to it, that keeps the gap to the walls (if the
  // room is wide enough; else the room's centre, which fits() then refuses).
  Eigen::Vector2d placeFor(WorldRandom& rnd, const FloorRect& relative, double gap = kNarrowestGapM) const {
    const Eigen::Vector2d lo = room_.lo + Eigen::Vector2d(gap, gap) - relative.lo;
    const Eigen::Vector2d hi = room_.hi - Eigen::Vector2d(gap, gap) - relative.hi;
    if (lo.x() > hi.x() || lo.y() > hi.y()) return room_.centre();
    return {rnd.uniform(lo.x(), hi.x()), rnd.uniform(lo.y(), hi.y())};
  }
  // A random point of the room, `margin` inside its walls.
  Eigen::Vector2d somewhere(WorldRandom& rnd, double margin) const {
    return {rnd.uniform(room_.lo.x() + margin, room_.hi.x() - margin), rnd.uniform(room_.lo.y() + margin, room_.hi.y() - margin)};
  }
  const FloorRect& room() const { return room_; }
  // Keeps everything else off `r` (an opening, a threshold), wherever it lies.
  void reserve(const FloorRect& r) { taken_.push_back(r); }

 private:
  static double distance(const FloorRect& a, const FloorRect& b) {
    const double dx = std::max({0.0, a.lo.x() - b.hi.x(), b.lo.x() - a.hi.x()});
    const double dy = std::max({0.0, a.lo.y() - b.hi.y(), b.lo.y() - a.hi.y()});
    return std::hypot(dx, dy);
  }
  static double distance(const FloorRect& a, const Eigen::Vector2d& p) {
    const double dx = std::max({0.0, a.lo.x() - p.x(), p.x() - a.hi.x()});
    const double dy = std::max({0.0, a.lo.y() - p.y(), p.y() - a.hi.y()});
    return std::hypot(dx, dy);
  }
  FloorRect room_;
  Eigen::Vector2d start_;
  std::vector<FloorRect> taken_;
};

FloorRect around(const Eigen::Vector2d& centre, const Eigen::Vector2d& size) { return {centre - size / 2, centre + size / 2}; }

// A room [0, length] x [-width/2, width/2] with the robot 1 m in from its near wall, facing along x.
FloorRect startRoom(World& w, WorldRandom& rnd, double min_length, double max_length, double min_width, double max_width) {
  const double length = rnd.uniform(min_length, max_length), width = rnd.uniform(min_width, max_width);
  const FloorRect room{{0.0, -width / 2}, {length, width / 2}};
  WorldBuilder(w).room(room.lo, room.hi);
  w.robot_start = {1.0, 0.0, 0.0};
  return room;
}

// Up to `wanted` items of a kind, each tried at random places until it fits.
int scatter(Layout& layout, WorldRandom& rnd, int wanted, const std::function<bool(Layout&, WorldRandom&)>& try_one) {
  int placed = 0;
  for (int attempt = 0; attempt < wanted * 100 && placed < wanted; ++attempt) placed += try_one(layout, rnd);
  return placed;
}

bool tryBox(World& w, Layout& layout, WorldRandom& rnd, double min_height, double max_height, double max_half) {
  const Eigen::Vector2d half(rnd.uniform(0.05, max_half), rnd.uniform(0.05, max_half));
  const Eigen::Vector2d at = layout.somewhere(rnd, 0.5);
  if (!layout.take({at - half, at + half})) return false;
  WorldBuilder(w).box({at.x() - half.x(), at.y() - half.y(), 0.0}, {at.x() + half.x(), at.y() + half.y(),
                                                                   rnd.uniform(min_height, max_height)});
  return true;
}

// Up to `count` boxes between min_height and max_height, at most 2 max_half across.
void boxes(World& w, Layout& layout, WorldRandom& rnd, int count, double min_height, double max_height, double max_half) {
  scatter(layout, rnd, count, [&](Layout& l, WorldRandom& r) { return tryBox(w, l, r, min_height, max_height, max_half); });
}

bool tryPost(World& w, Layout& layout, WorldRandom& rnd, bool specular) {
  const double radius = rnd.uniform(0.02, 0.08);
  const Eigen::Vector2d at = layout.somewhere(rnd, 0.5);
  if (!layout.take(around(at, {2 * radius, 2 * radius}))) return false;
  WorldBuilder(w).post(at, radius, rnd.uniform(0.5, 1.2), specular);
  return true;
}

// A desk (legs 2-5 cm thick, some polished) with one or two chairs pulled up to it: one unit.
bool tryDeskGroup(World& w, Layout& layout, WorldRandom& rnd) {
  const Eigen::Vector2d size(rnd.uniform(1.2, 1.6), rnd.uniform(0.7, 0.8));
  const bool along_x = rnd.chance(0.5);
  const Eigen::Vector2d desk = along_x ? size : Eigen::Vector2d(size.y(), size.x());
  const double seat = rnd.uniform(0.42, 0.48), chair_gap = rnd.uniform(0.05, 0.15);
  const int chairs = rnd.integer(1, 2);
  // The unit's outline, about its desk's centre: the desk, and its chairs on one long side.
  const Eigen::Vector2d side = along_x ? Eigen::Vector2d(0.0, -(desk.y() / 2 + chair_gap + seat / 2))
                                       : Eigen::Vector2d(-(desk.x() / 2 + chair_gap + seat / 2), 0.0);
  const FloorRect desk_rect = around({0.0, 0.0}, desk);
  const FloorRect chair_rect = around(side, along_x ? Eigen::Vector2d(desk.x(), seat) : Eigen::Vector2d(seat, desk.y()));
  const FloorRect relative{desk_rect.lo.cwiseMin(chair_rect.lo), desk_rect.hi.cwiseMax(chair_rect.hi)};
  const Eigen::Vector2d at = layout.placeFor(rnd, relative);
  const Eigen::Vector2d chair_centre = at + side;
  const FloorRect outline{at + relative.lo, at + relative.hi};
  if (!layout.take(outline)) return false;
  WorldBuilder b(w);
  b.table(at, desk, rnd.uniform(0.72, 0.75), 0.03, rnd.uniform(0.02, 0.05), rnd.chance(0.4));
  for (int i = 0; i < chairs; ++i) {
    const double offset = chairs == 1 ? 0.0 : (i == 0 ? -1.0 : 1.0) * (along_x ? desk.x() : desk.y()) / 4;
    const Eigen::Vector2d c = chair_centre + (along_x ? Eigen::Vector2d(offset, 0.0) : Eigen::Vector2d(0.0, offset));
    b.table(c, {seat, seat}, 0.45, 0.03, rnd.uniform(0.02, 0.03), rnd.chance(0.3));
  }
  return true;
}

// A glass panel (no return) standing on the floor, along x or y.
bool tryGlassPanel(World& w, Layout& layout, WorldRandom& rnd) {
  const double length = rnd.uniform(0.8, 1.5);
  const bool along_x = rnd.chance(0.5);
  const Eigen::Vector2d size = along_x ? Eigen::Vector2d(length, 0.02) : Eigen::Vector2d(0.02, length);
  const Eigen::Vector2d at = layout.somewhere(rnd, 0.8);
  if (!layout.take(around(at, size))) return false;
  const FloorRect r = around(at, size);
  WorldBuilder(w).box({r.lo.x(), r.lo.y(), 0.0}, {r.hi.x(), r.hi.y(), rnd.uniform(1.0, 2.0)}, true);
  return true;
}

void hangCables(World& w, Layout& layout, WorldRandom& rnd, int count) {
  scatter(layout, rnd, count, [&](Layout& l, WorldRandom& r) {
    const Eigen::Vector2d at = l.somewhere(r, 0.6);
    if (!l.take(around(at, {0.01, 0.01}))) return false;
    w.cylinders.push_back({at, 0.0025, r.uniform(0.05, 0.3), 2.5, false});
    return true;
  });
}

// People walking to and fro across the room, and someone who steps in front of the robot.
void addWalkers(World& w, const Layout& layout, WorldRandom& rnd, int count) {
  const FloorRect& room = layout.room();
  for (int i = 0; i < count; ++i) {
    const bool across = rnd.chance(0.6);
    Eigen::Vector2d a, b;
    if (across) {
      const double x = rnd.uniform(room.lo.x() + 2.5, room.hi.x() - 0.6);
      a = {x, room.lo.y() + 0.6};
      b = {x, room.hi.y() - 0.6};
    } else {
      const double y = rnd.uniform(room.lo.y() + 0.6, room.hi.y() - 0.6);
      a = {room.lo.x() + 2.5, y};
      b = {room.hi.x() - 0.6, y};
    }
    if (rnd.chance(0.5)) std::swap(a, b);
    WorldBuilder(w).walker(a, {b, a}, rnd.uniform(0.5, 1.5));
  }
}

void addStepIn(World& w, const Layout& layout, WorldRandom& rnd) {
  const FloorRect& room = layout.room();
  const double x = rnd.uniform(2.5, std::min(4.5, room.hi.x() - 1.0));
  const double y = (rnd.chance(0.5) ? 1.0 : -1.0) * rnd.uniform(0.7, 1.0);
  StepIn step;
  step.trigger_m = rnd.uniform(0.8, 1.2);
  step.gap_m = rnd.uniform(0.1, 0.3);
  step.speed_mps = rnd.uniform(1.0, 2.0);
  step.dwell_s = rnd.uniform(1.5, 3.0);
  WorldBuilder(w).stepIn({x, std::clamp(y, room.lo.y() + 0.5, room.hi.y() - 0.5)}, step);
}

World corridor(std::uint64_t seed) {
  WorldRandom rnd(seed);
  World w;
  const double width = rnd.uniform(kNarrowestCorridorM, 1.5);
  const double l1 = rnd.uniform(5.0, 8.0), l2 = rnd.uniform(3.0, 6.0);
  const double bend = rnd.chance(0.5) ? 1.0 : -1.0;  // +1: the bend goes left (+y)
  const double h = width / 2;
  std::vector<FloorRect> free;
  free.push_back({{-1.0, -h}, {l1, h}});
  // The bend: the second leg starts in the first one's end.
  const FloorRect leg2 = bend > 0 ? FloorRect{{l1 - width, -h}, {l1, h + l2}} : FloorRect{{l1 - width, -h - l2}, {l1, h}};
  free.push_back(leg2);
  if (rnd.chance(0.5)) {
    // A third leg, back the way it came or on.
    const double l3 = rnd.uniform(2.0, 4.0);
    const double y_end = bend > 0 ? leg2.hi.y() : leg2.lo.y();
    const double y0 = bend > 0 ? y_end - width : y_end, y1 = bend > 0 ? y_end : y_end + width;
    free.push_back(rnd.chance(0.5) ? FloorRect{{l1 - width - l3, y0}, {l1, y1}} : FloorRect{{l1 - width, y0}, {l1 + l3, y1}});
  }
  // Furnished rooms off the first leg, on the side away from the bend, through doorways.
  const int rooms = rnd.integer(1, 2);
  const double side = -bend;  // -1: rooms below the corridor (-y)
  double next_x = 0.5;
  for (int i = 0; i < rooms; ++i) {
    const double door = rnd.uniform(kNarrowestDoorwayM, 1.0);
    const double room_w = rnd.uniform(3.0, 4.5), room_d = rnd.uniform(3.0, 4.0);
    const double door_x = next_x + rnd.uniform(0.3, 1.0);
    if (door_x + door > l1 - width - 0.3) break;
    const double wall = WorldBuilder::kWallThicknessM;
    const FloorRect doorway = side > 0 ? FloorRect{{door_x, h}, {door_x + door, h + wall}}
                                       : FloorRect{{door_x, -h - wall}, {door_x + door, -h}};
    const double room_x0 = door_x - rnd.uniform(0.3, room_w - door - 0.3);
    const FloorRect room = side > 0 ? FloorRect{{room_x0, h + wall}, {room_x0 + room_w, h + wall + room_d}}
                                    : FloorRect{{room_x0, -h - wall - room_d}, {room_x0 + room_w, -h - wall}};
    free.push_back(doorway);
    free.push_back(room);
    next_x = room.hi.x() + wall + 0.3;
    // Its furniture, kept clear of the doorway (the robot's way in and out).
    Layout layout(room, side > 0 ? Eigen::Vector2d(doorway.centre().x(), room.lo.y()) : Eigen::Vector2d(doorway.centre().x(), room.hi.y()));
    scatter(layout, rnd, 1, [&](Layout& l, WorldRandom& r) { return tryDeskGroup(w, l, r); });
    boxes(w, layout, rnd, rnd.integer(1, 2), 0.3, 1.2, 0.3);
  }
  WorldBuilder(w).wallsAround(free);
  w.robot_start = {0.0, 0.0, 0.0};
  w.name = "corridor_" + std::to_string(seed);
  w.description = "a corridor " + std::to_string(static_cast<int>(width * 100)) +
                  " cm wide with bends, doorways into furnished rooms";
  return w;
}

World office(std::uint64_t seed) {
  WorldRandom rnd(seed);
  World w;
  Layout layout(startRoom(w, rnd, 7.0, 10.0, 6.0, 8.0), {1.0, 0.0});
  scatter(layout, rnd, rnd.integer(4, 7), [&](Layout& l, WorldRandom& r) { return tryDeskGroup(w, l, r); });
  hangCables(w, layout, rnd, rnd.integer(1, 3));
  w.name = "office_" + std::to_string(seed);
  w.description = "desks and chairs close together, legs 2-5 cm (some polished), hanging cables";
  return w;
}

World clutter(std::uint64_t seed) {
  WorldRandom rnd(seed);
  World w;
  Layout layout(startRoom(w, rnd, 7.0, 10.0, 5.0, 7.0), {1.0, 0.0});
  boxes(w, layout, rnd, rnd.integer(20, 35), 0.08, 0.30, 0.2);
  w.name = "clutter_" + std::to_string(seed);
  w.description = "many low boxes, 8-30 cm high";
  return w;
}

World alcoves(std::uint64_t seed) {
  WorldRandom rnd(seed);
  World w;
  const double length = rnd.uniform(6.0, 8.0), width = rnd.uniform(4.0, 6.0);
  const FloorRect main{{0.0, -width / 2}, {length, width / 2}};
  std::vector<FloorRect> free{main};
  // Nooks (U-shaped, 1.0-1.4 m wide, 1-2 m deep) on the long walls and the far one, and one dead-end
  // corridor: the robot must turn in them or back out.
  struct Slot {
    int wall;  // 0: y max, 1: y min, 2: x max
    double from, to;
  };
  std::vector<Slot> used;
  auto clear = [&](int wall, double from, double to) {
    for (const Slot& s : used)
      if (s.wall == wall && from < s.to + 0.4 && to > s.from - 0.4) return false;
    return true;
  };
  const int nooks = rnd.integer(2, 4);
  for (int i = 0, tries = 0; i < nooks + 1 && tries < 60; ++tries) {
    const bool dead_end = i == nooks;
    const double mouth = dead_end ? rnd.uniform(kNarrowestCorridorM, 1.2) : rnd.uniform(1.0, 1.4);
    const double depth = dead_end ? rnd.uniform(2.0, 4.0) : rnd.uniform(1.0, 2.0);
    const int wall = rnd.integer(0, 2);
    const double span = wall == 2 ? width : length;
    const double lo_edge = wall == 2 ? -width / 2 : 2.0;  // nothing beside the start
    const double from = rnd.uniform(lo_edge + 0.3, lo_edge + span - (wall == 2 ? 0.0 : 2.0) - mouth - 0.3);
    const double to = from + mouth;
    if (to > (wall == 2 ? width / 2 - 0.3 : length - 0.3) || !clear(wall, from, to)) continue;
    used.push_back({wall, from, to});
    if (wall == 0) free.push_back({{from, main.hi.y()}, {to, main.hi.y() + depth}});
    else if (wall == 1) free.push_back({{from, main.lo.y() - depth}, {to, main.lo.y()}});
    else free.push_back({{main.hi.x(), from}, {main.hi.x() + depth, to}});
    ++i;
  }
  WorldBuilder(w).wallsAround(free);
  w.robot_start = {1.0, 0.0, 0.0};
  Layout layout(main, {1.0, 0.0});
  boxes(w, layout, rnd, rnd.integer(1, 3), 0.3, 1.0, 0.3);
  w.name = "alcoves_" + std::to_string(seed);
  w.description = "a room with U-shaped nooks and a dead-end corridor to turn or back out of";
  return w;
}

World glossy(std::uint64_t seed) {
  WorldRandom rnd(seed);
  World w;
  Layout layout(startRoom(w, rnd, 7.0, 10.0, 5.0, 7.0), {1.0, 0.0});
  w.floor_dropout = rnd.uniform(0.02, 0.10);
  scatter(layout, rnd, rnd.integer(3, 6), [&](Layout& l, WorldRandom& r) { return tryPost(w, l, r, true); });
  scatter(layout, rnd, rnd.integer(1, 3), [&](Layout& l, WorldRandom& r) { return tryGlassPanel(w, l, r); });
  boxes(w, layout, rnd, rnd.integer(1, 3), 0.3, 1.0, 0.3);
  char what[128];
  std::snprintf(what, sizeof what, "a glossy floor (%.0f %% drop-out), polished posts, glass panels", w.floor_dropout * 100);
  w.name = "glossy_" + std::to_string(seed);
  w.description = what;
  return w;
}

World crowd(std::uint64_t seed) {
  WorldRandom rnd(seed);
  World w;
  Layout layout(startRoom(w, rnd, 8.0, 11.0, 6.0, 8.0), {1.0, 0.0});
  addWalkers(w, layout, rnd, rnd.integer(3, 6));
  for (int i = rnd.integer(1, 2); i > 0; --i) addStepIn(w, layout, rnd);
  boxes(w, layout, rnd, rnd.integer(1, 3), 0.3, 1.0, 0.3);
  w.name = "crowd_" + std::to_string(seed);
  w.description = "people crossing at 0.5-1.5 m/s, and stepping in front of the robot";
  return w;
}

World mixed(std::uint64_t seed) {
  WorldRandom rnd(seed);
  World w;
  Layout layout(startRoom(w, rnd, 8.0, 10.0, 6.0, 7.5), {1.0, 0.0});
  w.floor_dropout = rnd.chance(0.5) ? rnd.uniform(0.0, 0.03) : 0.0;
  scatter(layout, rnd, rnd.integer(1, 2), [&](Layout& l, WorldRandom& r) { return tryDeskGroup(w, l, r); });
  boxes(w, layout, rnd, rnd.integer(3, 6), 0.08, 1.0, 0.3);
  scatter(layout, rnd, rnd.integer(1, 2), [&](Layout& l, WorldRandom& r) { return tryPost(w, l, r, true); });
  scatter(layout, rnd, 1, [&](Layout& l, WorldRandom& r) { return tryGlassPanel(w, l, r); });
  hangCables(w, layout, rnd, rnd.integer(0, 2));
  addWalkers(w, layout, rnd, rnd.integer(1, 2));
  addStepIn(w, layout, rnd);
  w.name = "mixed_" + std::to_string(seed);
  w.description = "a bit of everything: desks, low and high boxes, polished posts, glass, cables, people";
  return w;
}

// Door thresholds across a room or hall at each x: strips 5 cm deep, 1-3 cm high, wall to wall.
void thresholdsAt(World& w, Layout& layout, WorldRandom& rnd, const std::vector<double>& xs) {
  for (const double x : xs) {
    const FloorRect strip{{x, layout.room().lo.y()}, {x + 0.05, layout.room().hi.y()}};
    WorldBuilder(w).threshold(strip, rnd.uniform(0.01, 0.03));
  }
}

// Drops, one of three kinds by the seed's remainder by 3: (0) a hall with an open stairwell along a
// wall, (1) a room whose far part lies 0.3-1.0 m lower past an edge across it (a stage, a loading
// dock), (2) a room whose far part is sunk 5-10 cm, down a ramp of 1 in 20 across it, and ends at an
// edge like (1). Door thresholds 1-3 cm high to drive over. Nobody walks here.
World drops(std::uint64_t seed) {
  WorldRandom rnd(seed);
  World w;
  const int kind = static_cast<int>(seed % 3);
  char what[160];
  if (kind == 0) {
    Layout layout(startRoom(w, rnd, 8.0, 11.0, 2.8, 3.6), {1.0, 0.0});
    const FloorRect hall = layout.room();
    const double side = rnd.chance(0.5) ? 1.0 : -1.0;
    const double width = rnd.uniform(1.0, 1.3), length = rnd.uniform(2.5, 3.5), x0 = rnd.uniform(3.0, 4.5);
    const FloorRect well = side > 0 ? FloorRect{{x0, hall.hi.y() - width}, {x0 + length, hall.hi.y()}}
                                    : FloorRect{{x0, hall.lo.y()}, {x0 + length, hall.lo.y() + width}};
    const int steps = rnd.integer(6, 9);
    const double rise = rnd.uniform(0.16, 0.19);
    WorldBuilder(w).stairsDown(well, rnd.chance(0.5) ? FloorOpening::Side::kMinX : FloorOpening::Side::kMaxX, steps, rise, 0.28);
    layout.reserve(well);
    thresholdsAt(w, layout, rnd, {rnd.uniform(1.8, x0 - 0.4), x0 + length + rnd.uniform(0.4, 1.0)});
    boxes(w, layout, rnd, rnd.integer(1, 2), 0.3, 1.0, 0.25);
    std::snprintf(what, sizeof what, "a hall %.1f m wide with an open stairwell along a wall (%d steps of %.0f cm)",
                  hall.size().y(), steps, rise * 100);
  } else {
    Layout layout(startRoom(w, rnd, kind == 1 ? 8.0 : 9.5, kind == 1 ? 10.0 : 11.5, 4.5, 6.5), {1.0, 0.0});
    const FloorRect room = layout.room();
    double edge_x = rnd.uniform(4.5, 6.0), top = 0.0;
    std::vector<double> strips{rnd.uniform(1.8, 2.6)};
    if (kind == 2) {
      const double sunk = rnd.uniform(0.05, 0.10), slope = 1.0 / 20.0, ramp_x = rnd.uniform(3.0, 3.8);
      WorldBuilder(w).rampDown({{ramp_x, room.lo.y()}, room.hi}, FloorOpening::Side::kMinX, sunk, slope);
      top = -sunk;
      edge_x = ramp_x + sunk / slope + rnd.uniform(2.0, 3.0);
      layout.reserve({{ramp_x, room.lo.y()}, room.hi});  // boxes on the upper floor only
    }
    const double depth = rnd.uniform(0.3, 1.0);
    WorldBuilder(w).opening({{edge_x, room.lo.y()}, room.hi}, depth, top);
    layout.reserve({{edge_x, room.lo.y()}, room.hi});
    thresholdsAt(w, layout, rnd, strips);
    boxes(w, layout, rnd, rnd.integer(1, 3), 0.3, 1.0, 0.25);
    if (kind == 1)
      std::snprintf(what, sizeof what, "a room whose far part lies %.0f cm lower past an edge across it, %.1f m ahead",
                    depth * 100, edge_x - 1.0);
    else
      std::snprintf(what, sizeof what, "a ramp down (1 in 20, %.0f cm) to a sunken floor that ends at an edge %.0f cm deep",
                    -top * 100, depth * 100);
  }
  w.name = "drops_" + std::to_string(seed);
  w.description = what;
  return w;
}

const std::map<std::string, std::function<World(std::uint64_t)>>& generators() {
  static const std::map<std::string, std::function<World(std::uint64_t)>> all = {
      {"random", randomClutteredRoom}, {"corridor", corridor}, {"office", office}, {"clutter", clutter},
      {"alcoves", alcoves},            {"glossy", glossy},     {"crowd", crowd},   {"mixed", mixed},
      {"drops", drops}};
  return all;
}

}  // namespace

const std::vector<std::string>& worldFamilies() {
  static const std::vector<std::string> names = {"random", "corridor", "office", "clutter", "alcoves",
                                                 "glossy", "crowd",    "mixed",  "drops"};
  return names;
}

World generatedWorld(const std::string& family, std::uint64_t seed) {
  const auto it = generators().find(family);
  if (it == generators().end()) {
    std::string known;
    for (const auto& name : worldFamilies()) known += (known.empty() ? "" : ", ") + name;
    throw std::invalid_argument("no world family '" + family + "' (" + known + ")");
  }
  return it->second(seed);
}

}  // namespace poleguard
