#include "poleguard/simulator/world_file.hpp"

#include <cmath>
#include <random>

#include "poleguard/common/config_reader.hpp"
#include "poleguard/simulator/world_builder.hpp"
#include "poleguard/simulator/world_families.hpp"

namespace poleguard {

namespace {

constexpr double kDegree = M_PI / 180.0;

Eigen::Vector2d vector2(ConfigReader& r, const std::string& key, Eigen::Vector2d fallback) {
  const auto v = r.get<std::vector<double>>(key, {fallback.x(), fallback.y()});
  if (v.size() != 2) r.fail(key, "needs two numbers [x, y]");
  return {v[0], v[1]};
}

Eigen::Vector3d vector3(ConfigReader& r, const std::string& key) {
  if (!r.has(key)) r.fail(key, "is required");
  const auto v = r.get<std::vector<double>>(key, {});
  if (v.size() != 3) r.fail(key, "needs three numbers [x, y, z]");
  return {v[0], v[1], v[2]};
}

// Each element of the sequence at `key` as a mapping of its own.
template <typename Each>
void forEach(ConfigReader& r, const std::string& key, Each&& each) {
  const YAML::Node list = r.get<YAML::Node>(key, YAML::Node());
  if (!list || list.IsNull()) return;
  if (!list.IsSequence()) r.fail(key, "must be a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    ConfigReader item(list[i], r.source(), r.qualified(key) + "[" + std::to_string(i) + "]");
    each(item);
    item.finish();
  }
}

void addBox(World& w, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, bool specular) {
  WorldBuilder(w).box(lo, hi, specular);
}

World readWorld(ConfigReader& r) {
  World w;
  w.name = r.get<std::string>("name", "");
  if (w.name.empty()) r.fail("name", "is required");
  w.description = r.get<std::string>("description", "");
  {
    const auto start = r.get<std::vector<double>>("robot_start", {0.0, 0.0, 0.0});
    if (start.size() != 3) r.fail("robot_start", "needs [x, y, heading_deg]");
    w.robot_start = {start[0], start[1], start[2] * kDegree};
  }
  w.floor_dropout = r.getInRange("floor_dropout", 0.0, 0.0, 0.5);
  if (r.has("room")) {
    ConfigReader room = r.child("room");
    const Eigen::Vector2d lo = vector2(room, "min", {0, 0}), hi = vector2(room, "max", {0, 0});
    if (!(hi.x() > lo.x() && hi.y() > lo.y())) room.fail("max", "must exceed min in x and y");
    WorldBuilder(w).room(lo, hi, room.getInRange("wall_height_m", 2.5, 0.1, 20), room.getInRange("wall_thickness_m", 0.1, 0.01, 2));
    room.finish();
  }
  if (r.has("view")) {
    ConfigReader view = r.child("view");
    w.view_min = vector2(view, "min", w.view_min);
    w.view_max = vector2(view, "max", w.view_max);
    view.finish();
  }
  forEach(r, "boxes", [&](ConfigReader& b) { addBox(w, vector3(b, "min"), vector3(b, "max"), b.get<bool>("specular", false)); });
  forEach(r, "cylinders", [&](ConfigReader& c) {
    const auto z = c.get<std::vector<double>>("z_m", {0.0, 1.0});
    if (z.size() != 2 || !(z[1] > z[0])) c.fail("z_m", "needs [bottom, top] with top above bottom");
    w.cylinders.push_back({vector2(c, "centre", {0, 0}), c.getInRange("radius_m", 0.1, 0.001, 10), z[0], z[1],
                           c.get<bool>("specular", false)});
  });
  forEach(r, "cables", [&](ConfigReader& c) {
    const double thickness = c.getInRange("thickness_m", 0.005, 0.001, 0.05);
    const double bottom = c.getInRange("bottom_m", 0.05, 0.0, 5.0), top = c.getInRange("top_m", 2.5, 0.1, 20.0);
    if (!(top > bottom)) c.fail("top_m", "must be above bottom_m");
    w.cylinders.push_back({vector2(c, "at", {0, 0}), thickness / 2, bottom, top, false});
  });
  forEach(r, "tables", [&](ConfigReader& t) {
    WorldBuilder(w).table(vector2(t, "centre", {0, 0}), vector2(t, "size", {1.2, 0.8}), t.getInRange("height_m", 0.75, 0.1, 3),
             t.getInRange("top_thickness_m", 0.04, 0.005, 0.5), t.getInRange("leg_m", 0.04, 0.005, 0.5),
             t.get<bool>("specular_legs", true));
  });
  // Drops: openings in the floor (bottom_m below the rim at top_m), optionally with a ramp up to one
  // side; stairs down a well.
  auto side = [](ConfigReader& c, const std::string& key) {
    const auto name = c.get<std::string>(key, "min_x");
    if (name == "min_x") return FloorOpening::Side::kMinX;
    if (name == "max_x") return FloorOpening::Side::kMaxX;
    if (name == "min_y") return FloorOpening::Side::kMinY;
    if (name == "max_y") return FloorOpening::Side::kMaxY;
    c.fail(key, "is min_x, max_x, min_y or max_y, not '" + name + "'");
  };
  auto floorRect = [](ConfigReader& c) {
    const FloorRect where{vector2(c, "min", {0, 0}), vector2(c, "max", {0, 0})};
    if (!(where.hi.x() > where.lo.x() && where.hi.y() > where.lo.y())) c.fail("max", "must exceed min in x and y");
    return where;
  };
  forEach(r, "openings", [&](ConfigReader& o) {
    const FloorRect where = floorRect(o);
    const double top = o.getInRange("top_m", 0.0, -20.0, 0.0);
    const double depth = o.getInRange("depth_m", 0.5, 0.005, 20.0);
    if (o.has("ramp")) {
      ConfigReader ramp = o.child("ramp");
      WorldBuilder(w).rampDown(where, side(ramp, "from"), depth, ramp.getInRange("slope", 1.0 / 12.0, 0.005, 1.0), top);
      ramp.finish();
    } else {
      WorldBuilder(w).opening(where, depth, top);
    }
  });
  forEach(r, "stairs_down", [&](ConfigReader& st) {
    const FloorRect well = floorRect(st);
    WorldBuilder(w).stairsDown(well, side(st, "from"), st.getIntInRange("steps", 6, 1, 100), st.getInRange("rise_m", 0.17, 0.01, 1.0),
                               st.getInRange("going_m", 0.28, 0.05, 2.0));
  });
  forEach(r, "thresholds", [&](ConfigReader& t) { WorldBuilder(w).threshold(floorRect(t), t.getInRange("height_m", 0.02, 0.001, 0.2)); });
  auto readMover = [&](ConfigReader& p, bool is_box) {
    Person person;
    if (is_box) {
      const auto size = p.get<std::vector<double>>("size_m", {0.6, 0.4, 0.9});
      if (size.size() != 3 || !(size[0] > 0 && size[1] > 0 && size[2] > 0))
        p.fail("size_m", "needs [x, y, height], all above 0");
      person.box_size_m = Eigen::Vector2d(size[0], size[1]);
      person.height_m = size[2];
    }
    person.start = vector2(p, "start", {0, 0});
    const YAML::Node path = p.get<YAML::Node>("path", YAML::Node());
    if (path && !path.IsNull()) {
      if (!path.IsSequence()) p.fail("path", "must be a list of [x, y] points");
      for (std::size_t i = 0; i < path.size(); ++i) {
        std::vector<double> xy;
        try {
          xy = path[i].as<std::vector<double>>();
        } catch (const YAML::Exception&) {
        }
        if (xy.size() != 2) p.fail("path", "point " + std::to_string(i) + " needs two numbers [x, y]");
        if (!std::isfinite(xy[0]) || !std::isfinite(xy[1])) p.fail("path", "point " + std::to_string(i) + " must be finite");
        person.path.push_back({xy[0], xy[1]});
      }
    }
    person.speed_mps = p.getInRange("speed_mps", 1.0, 0.0, 3.0);
    if (!is_box) {
      person.radius_m = p.getInRange("radius_m", 0.25, 0.05, 1.0);
      person.height_m = p.getInRange("height_m", 1.7, 0.2, 2.5);
    }
    if (p.has("step_in")) {
      ConfigReader s = p.child("step_in");
      StepIn step;
      step.trigger_m = s.getInRange("trigger_m", step.trigger_m, 0.1, 10);
      step.gap_m = s.getInRange("gap_m", step.gap_m, 0.0, 2);
      step.speed_mps = s.getInRange("speed_mps", step.speed_mps, 0.1, 3);
      step.dwell_s = s.getInRange("dwell_s", step.dwell_s, 0.0, 60);
      s.finish();
      person.step_in = step;
      if (!person.path.empty()) p.fail("step_in", "a person either walks a path or steps in, not both");
    }
    w.people.push_back(person);
  };
  forEach(r, "people", [&](ConfigReader& p) { readMover(p, false); });
  forEach(r, "movers", [&](ConfigReader& p) { readMover(p, true); });
  r.finish();
  return w;
}

}  // namespace

World worldFromYaml(const std::string& yaml_text, const std::string& source) {
  ConfigReader r = ConfigReader::fromString(yaml_text, source);
  return readWorld(r);
}

World loadWorldFile(const std::string& path) {
  ConfigReader r = ConfigReader::fromFile(path);
  return readWorld(r);
}

World randomClutteredRoom(std::uint64_t seed) {
  WorldRandom random(seed);
  auto uniform = [&](double lo, double hi) { return random.uniform(lo, hi); };
  World w;
  w.name = "random_" + std::to_string(seed);
  w.description = "a generated room of random clutter";
  WorldBuilder(w).room({0.0, -3.0}, {8.0, 3.0}, 2.5, 0.1);
  w.robot_start = {1.0, 0.0, 0.0};
  const Eigen::Vector2d start(1.0, 0.0);
  int placed = 0;
  for (int attempt = 0; attempt < 200 && placed < 14; ++attempt) {
    const Eigen::Vector2d at(uniform(0.5, 7.5), uniform(-2.5, 2.5));
    if ((at - start).norm() < 1.5) continue;
    const double kind = uniform(0, 1);
    if (kind < 0.55) {
      const Eigen::Vector2d half(uniform(0.1, 0.4), uniform(0.1, 0.4));
      const double height = uniform(0.1, 1.2);
      addBox(w, {at.x() - half.x(), at.y() - half.y(), 0.0}, {at.x() + half.x(), at.y() + half.y(), height}, false);
    } else if (kind < 0.8) {
      w.cylinders.push_back({at, uniform(0.02, 0.06), 0.0, uniform(0.4, 1.0), true});
    } else if (kind < 0.9) {
      WorldBuilder(w).table(at, {uniform(0.8, 1.4), uniform(0.6, 0.9)}, 0.75, 0.04, 0.04, uniform(0, 1) < 0.5);
    } else {
      // A shelf the robot passes under.
      addBox(w, {at.x() - 0.3, at.y() - 0.6, 0.65}, {at.x() + 0.3, at.y() + 0.6, 0.75}, false);
    }
    ++placed;
  }
  return w;
}

World loadWorld(const std::string& spec) {
  // FAMILY:SEED for a generated world (random:7, corridor:1000), else a file path.
  const auto colon = spec.find(':');
  if (colon != std::string::npos && spec.find('/') == std::string::npos) {
    const std::string family = spec.substr(0, colon), seed = spec.substr(colon + 1);
    if (seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos)
      throw ConfigError("world '" + spec + "': the seed after " + family + ": must be a number");
    try {
      return generatedWorld(family, std::stoull(seed));
    } catch (const std::invalid_argument& e) {
      throw ConfigError("world '" + spec + "': " + e.what());
    } catch (const std::out_of_range&) {
      throw ConfigError("world '" + spec + "': the seed is too large");
    }
  }
  return loadWorldFile(spec);
}

}  // namespace poleguard
