#include "poleguard/controller/controller_config.hpp"

#include <cmath>
#include <stdexcept>

namespace poleguard {

ControllerParams speedProfile(const std::string& name) {
  ControllerParams p;
  if (name == "normal") return p;
  if (name == "high_speed") {
    p.max_linear_mps = 0.8;
    p.max_angular_radps = 5.6;
    p.linear_gain_per_s = 0.8;  // full speed at the far edge of the 1 m box, as in the normal profile
    p.linear_accel_mps2 = 1.2;
    p.angular_accel_radps2 = 12.0;
    // At 0.8 m/s the box's far edge is 1.25 s away: turning at the normal profile's 0.5 rad/s from
    // something dead ahead, the robot came to rest at stop_distance_m and turned there. Tuning seeds
    // 1000-1019, all families, 30 s: 52.6 % of top speed at 0.5, 56.9 % at 1.5 (corridor, clutter
    // and crowd: 48.5 % at 1.5, 55.4 % at 2.5, but at 2.5 the suite's crowd_9 turned into a person).
    p.min_avoid_angular_radps = 1.5;
    return p;
  }
  throw std::invalid_argument("unknown speed profile '" + name + "' (normal, high_speed)");
}

ControllerConfig loadControllerConfig(ConfigReader r, const std::string& profile_override,
                                      const std::string& mode_override) {
  ControllerConfig c;
  c.profile = r.get<std::string>("profile", c.profile);
  if (!profile_override.empty()) c.profile = profile_override;
  try {
    c.law = speedProfile(c.profile);
  } catch (const std::invalid_argument& e) {
    r.fail("profile", std::string("names ") + e.what());
  }
  auto& p = c.law;
  {
    ConfigReader box = r.child("box");
    p.box_x_min_m = box.getInRange("x_min_m", p.box_x_min_m, -5.0, 5.0);
    p.box_x_max_m = box.getInRange("x_max_m", p.box_x_max_m, -5.0, 5.0);
    p.box_y_min_m = box.getInRange("y_min_m", p.box_y_min_m, -5.0, 5.0);
    p.box_y_max_m = box.getInRange("y_max_m", p.box_y_max_m, -5.0, 5.0);
    if (p.box_x_max_m <= p.box_x_min_m) box.fail("x_max_m", "must exceed x_min_m");
    if (p.box_y_max_m <= p.box_y_min_m) box.fail("y_max_m", "must exceed y_min_m");
    box.finish();
  }
  p.max_linear_mps = r.getInRange("max_linear_mps", p.max_linear_mps, 0.0, 1.2);
  p.max_angular_radps = r.getInRange("max_angular_radps", p.max_angular_radps, 0.0, 10.0);
  p.linear_gain_per_s = r.getInRange("linear_gain_per_s", p.linear_gain_per_s, 0.0, 10.0);
  p.angular_gain_per_s = r.getInRange("angular_gain_per_s", p.angular_gain_per_s, 0.0, 50.0);
  p.min_avoid_angular_radps = r.getInRange("min_avoid_angular_radps", p.min_avoid_angular_radps, 0.0, 10.0);
  p.turn_side_look_m = r.getInRange("turn_side_look_m", p.turn_side_look_m, 0.0, 10.0);
  p.turn_side_open = r.get<bool>("turn_side_open", p.turn_side_open);
  {
    ConfigReader o = r.child("open_side");
    auto& q = p.open_side;
    q.max_ray_m = o.getInRange("max_ray_m", q.max_ray_m, 0.1, 10.0);
    q.first_ray_rad = o.getInRange("first_ray_rad", q.first_ray_rad, 0.0, M_PI);
    q.last_ray_rad = o.getInRange("last_ray_rad", q.last_ray_rad, q.first_ray_rad, M_PI);
    q.rays = o.getIntInRange("rays", q.rays, 1, 64);
    q.prefer_share = o.getInRange("prefer_share", q.prefer_share, 0.0, 10.0);
    o.finish();
  }
  p.stop_distance_m = r.getInRange("stop_distance_m", p.stop_distance_m, 0.0, 5.0);
  p.linear_accel_mps2 = r.getInRange("linear_accel_mps2", p.linear_accel_mps2, 0.01, 20.0);
  p.angular_accel_radps2 = r.getInRange("angular_accel_radps2", p.angular_accel_radps2, 0.01, 100.0);
  p.motion_check.linear_accel_mps2 = p.linear_accel_mps2;
  p.motion_check.angular_accel_radps2 = p.angular_accel_radps2;
  p.blind_invalid_ratio = r.getInRange("blind_invalid_ratio", p.blind_invalid_ratio, 0.0, 1.0);
  p.blind_stop_s = r.getInRange("blind_stop_s", p.blind_stop_s, 0.0, 10.0);
  p.blind_turn_radps = r.getInRange("blind_turn_radps", p.blind_turn_radps, 0.0, 10.0);
  p.blind_turn_min_rad = r.getInRange("blind_turn_min_rad", p.blind_turn_min_rad, 0.0, 2 * M_PI);
  p.blind_back_off = r.get<bool>("blind_back_off", p.blind_back_off);
  p.stale_after_s = r.getInRange("stale_after_s", p.stale_after_s, 0.01, 5.0);
  p.guard_sweep = r.get<bool>("guard_sweep", p.guard_sweep);
  {
    ConfigReader m = r.child("near_memory");
    auto& n = p.near_memory;
    n.centre_behind_origin_m = m.getInRange("centre_behind_sensor_m", n.centre_behind_origin_m, -1.0, 1.0);
    n.half_length_m = m.getInRange("robot_length_m", 2 * n.half_length_m, 0.1, 2.0) / 2;
    n.half_width_m = m.getInRange("robot_width_m", 2 * n.half_width_m, 0.1, 2.0) / 2;
    n.margin_m = m.getInRange("margin_m", n.margin_m, 0.0, 0.5);
    n.keep_s = m.getInRange("keep_s", n.keep_s, 0.0, 30.0);
    n.region_m = m.getInRange("region_m", n.region_m, 0.3, 5.0);
    n.horizon_s = m.getInRange("horizon_s", n.horizon_s, 0.05, 3.0);
    m.finish();
  }
  {
    ConfigReader m = r.child("local_map");
    auto& l = p.local_map;
    p.use_local_map = m.get<bool>("enabled", p.use_local_map);
    l.resolution_m = m.getInRange("resolution_m", l.resolution_m, 0.01, 0.5);
    l.size_cells = m.getIntInRange("size_cells", l.size_cells, 16, 1024);
    l.recentre_after_m = m.getInRange("recentre_after_m", l.recentre_after_m, 0.0, 10.0);
    l.clear_after_frames = m.getIntInRange("clear_after_frames", l.clear_after_frames, 1, 255);
    l.near_clear_range_m = m.getInRange("near_clear_range_m", l.near_clear_range_m, 0.0, 3.0);
    l.start_disc_free = m.get<bool>("start_disc_free", l.start_disc_free);
    l.turning_disc_free = m.get<bool>("turning_disc_free", l.turning_disc_free);
    l.turning_disc_ahead_free = m.get<bool>("turning_disc_ahead_free", l.turning_disc_ahead_free);
    l.near_clear_in_front = m.get<bool>("near_clear_in_front", l.near_clear_in_front);
    l.mover_speed_mps = m.getInRange("mover_speed_mps", l.mover_speed_mps, 0.0, 5.0);
    l.mover_reach_m = m.getInRange("mover_reach_m", l.mover_reach_m, 0.0, 2.0);
    l.mover_reach_max_m = m.getInRange("mover_reach_max_m", l.mover_reach_max_m, 0.0, 5.0);
    l.mover_memory_s = m.getInRange("mover_memory_s", l.mover_memory_s, 0.0, 30.0);
    l.mover_min_cells = m.getIntInRange("mover_min_cells", l.mover_min_cells, 1, 1000);
    l.mover_bin_m = m.getInRange("mover_bin_m", l.mover_bin_m, 0.05, 2.0);
    l.mover_fresh_s = m.getInRange("mover_fresh_s", l.mover_fresh_s, 0.0, 60.0);
    l.mover_window_m = m.getInRange("mover_window_m", l.mover_window_m, 0.1, 4.0);
    l.sonar_use_within_m = m.getInRange("sonar_use_within_m", l.sonar_use_within_m, 0.0, 5.0);
    l.sonar_min_bearing_rad = m.getInRange("sonar_min_bearing_deg", l.sonar_min_bearing_rad * 180.0 / M_PI, 0.0, 180.0) * M_PI / 180.0;
    l.poles_when_blind = m.get<bool>("poles_when_blind", l.poles_when_blind);
    l.floor_behind_obstacle_share = m.getInRange("floor_behind_obstacle_share", l.floor_behind_obstacle_share, 0.0, 1.0);
    p.law_sees_map = m.get<bool>("law_sees_map", p.law_sees_map);
    if (l.recentre_after_m > l.resolution_m * l.size_cells / 4) m.fail("recentre_after_m", "must be at most a quarter of the window's side");
    m.finish();
  }
  {
    ConfigReader m = r.child("motion_check");
    auto& k = p.motion_check;
    k.margin_m = m.getInRange("margin_m", k.margin_m, 0.0, 0.5);
    k.latency_s = m.getInRange("latency_s", k.latency_s, 0.0, 2.0);
    k.commit_s = m.getInRange("commit_s", k.commit_s, 0.0, 3.0);
    k.linear_decel_mps2 = m.getInRange("linear_decel_mps2", k.linear_decel_mps2, 0.05, 20.0);
    m.finish();
  }
  const std::vector<std::pair<std::string, ControlMode>> modes = {{"wander", ControlMode::kWander},
                                                                   {"guard", ControlMode::kGuard},
                                                                   {"goal", ControlMode::kGoal}};
  p.mode = r.getChoice<ControlMode>("mode", p.mode, modes);
  for (const auto& [name, mode] : modes)
    if (name == mode_override) p.mode = mode;
  {
    ConfigReader g = r.child("guard");
    auto& z = p.guard;
    z.stop_m = g.getInRange("stop_m", z.stop_m, 0.0, 2.0);
    z.slowdown_m = g.getInRange("slowdown_m", z.slowdown_m, 0.0, 5.0);
    z.slowdown_share = g.getInRange("slowdown_share", z.slowdown_share, 0.0, 1.0);
    z.time_to_collision_s = g.getInRange("time_to_collision_s", z.time_to_collision_s, 0.1, 10.0);
    z.look_ahead_m = g.getInRange("look_ahead_m", z.look_ahead_m, 0.1, 5.0);
    z.steer_max_radps = g.getInRange("steer_max_radps", z.steer_max_radps, 0.0, 5.0);
    z.around_max_rad = g.getInRange("around_max_deg", z.around_max_rad * 180.0 / M_PI, 0.0, 180.0) * M_PI / 180.0;
    z.heading_back_per_s = g.getInRange("heading_back_per_s", z.heading_back_per_s, 0.0, 10.0);
    z.look_again_after_s = g.getInRange("look_again_after_s", z.look_again_after_s, 0.0, 60.0);
    z.look_back_m = g.getInRange("look_back_m", z.look_back_m, 0.0, 2.0);
    z.look_back_mps = g.getInRange("look_back_mps", z.look_back_mps, 0.01, 0.5);
    p.request_max_hold_s = g.getInRange("request_max_hold_s", p.request_max_hold_s, 0.02, 2.0);
    if (z.slowdown_m < z.stop_m) g.fail("slowdown_m", "must be at least stop_m");
    g.finish();
  }
  {
    ConfigReader g = r.child("goal");
    auto& q = p.goal;
    q.tolerance_m = g.getInRange("tolerance_m", q.tolerance_m, 0.05, 2.0);
    q.heading_tolerance_rad = g.getInRange("heading_tolerance_deg", q.heading_tolerance_rad * 180.0 / M_PI, 1.0, 90.0) * M_PI / 180.0;
    q.inflate_m = g.getInRange("inflate_m", q.inflate_m, 0.0, 2.0);
    q.goal_inflate_m = g.getInRange("goal_inflate_m", q.goal_inflate_m, 0.0, q.inflate_m);
    q.keep_off_m = g.getInRange("keep_off_m", q.keep_off_m, q.inflate_m, 3.0);
    q.near_cost = g.getInRange("near_cost", q.near_cost, 0.0, 100.0);
    q.unknown_cost = g.getInRange("unknown_cost", q.unknown_cost, 1.0, 100.0);
    q.unknown_closed_within_m = g.getInRange("unknown_closed_within_m", q.unknown_closed_within_m, 0.0, 5.0);
    q.lookahead_m = g.getInRange("lookahead_m", q.lookahead_m, 0.1, 3.0);
    q.speed_share = g.getInRange("speed_share", q.speed_share, 0.05, 1.0);
    q.turn_in_place_rad = g.getInRange("turn_in_place_deg", q.turn_in_place_rad * 180.0 / M_PI, 5.0, 180.0) * M_PI / 180.0;
    q.turn_gain_per_s = g.getInRange("turn_gain_per_s", q.turn_gain_per_s, 0.1, 20.0);
    q.blocked_after_s = g.getInRange("blocked_after_s", q.blocked_after_s, 1.0, 600.0);
    q.goal_judged_within_m = g.getInRange("goal_judged_within_m", q.goal_judged_within_m, 0.5, 10.0);
    q.goal_closed_after_s = g.getInRange("goal_closed_after_s", q.goal_closed_after_s, 0.0, 60.0);
    g.finish();
  }
  if (p.mode != ControlMode::kWander && !(p.use_local_map && p.guard_sweep))
    r.fail("mode", "guard and goal need the local map and the guard's sweep (local_map.enabled and guard_sweep true)");
  p.trapped_after_s = r.getInRange("trapped_after_s", p.trapped_after_s, 0.0, 60.0);
  p.in_place_turn_discount = r.getInRange("in_place_turn_discount", p.in_place_turn_discount, 0.0, 5.0);
  p.straight_creep_min_share = r.getInRange("straight_creep_min_share", p.straight_creep_min_share, 0.0, 1.0);
  p.other_way_cost = r.getInRange("other_way_cost", p.other_way_cost, 0.0, 10.0);
  p.escape_turn_radps = r.getInRange("escape_turn_radps", p.escape_turn_radps, 0.1, 10.0);
  p.frame_period_s = r.getInRange("frame_period_s", p.frame_period_s, 0.001, 1.0);
  p.odometry_max_age_s = r.getInRange("odometry_max_age_s", p.odometry_max_age_s, 0.0, 5.0);
  {
    ConfigReader k = r.child("recovery");
    p.recover_when_stuck = k.get<bool>("enabled", p.recover_when_stuck);
    p.stuck_after_s = k.getInRange("stuck_after_s", p.stuck_after_s, 0.1, 10.0);
    p.stuck_min_command_mps = k.getInRange("stuck_min_command_mps", p.stuck_min_command_mps, 0.0, 1.0);
    p.stuck_max_speed_mps = k.getInRange("stuck_max_speed_mps", p.stuck_max_speed_mps, 0.0, 0.5);
    p.backoff_mps = k.getInRange("backoff_mps", p.backoff_mps, 0.0, 0.5);
    p.backoff_s = k.getInRange("backoff_s", p.backoff_s, 0.0, 10.0);
    p.recover_turn_rad = k.getInRange("turn_rad", p.recover_turn_rad, 0.0, 2 * M_PI);
    k.finish();
  }
  if (p.min_avoid_angular_radps > p.max_angular_radps)
    r.fail("min_avoid_angular_radps", "must not exceed max_angular_radps");
  if (p.local_map.mover_speed_mps > 0.0) {
    const double reach = sweepReachM(p.motion_check, p.max_linear_mps, footprintOf(p.near_memory));
    if (p.local_map.mover_window_m < reach)
      r.fail("local_map.mover_window_m", "must be at least " + std::to_string(reach) +
                                             " m, as far as a command's sweep reaches at max_linear_mps");
  }
  c.lcm_url = r.get<std::string>("lcm_url", "");
  c.stale_check_period_s = r.getInRange("stale_check_period_s", c.stale_check_period_s, 0.005, 1.0);
  c.status_period_s = r.getInRange("status_period_s", c.status_period_s, 0.05, 60.0);
  c.map_period_s = r.getInRange("map_period_s", c.map_period_s, 0.0, 60.0);
  c.message_clock = r.getChoice<bool>("clock", false, {{"wall", false}, {"message", true}});
  c.auth = auth::readSettings(r);
  r.finish();
  return c;
}

ControllerConfig loadControllerConfigFile(const std::string& path) {
  return loadControllerConfig(ConfigReader::fromFile(path));
}

}  // namespace poleguard
