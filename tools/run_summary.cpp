#include "run_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/message_checks.hpp"

namespace poleguard {
namespace {

// The simulator's truth, not bad input on the bus (fault tests publish that on every channel): finite,
// and counting up.
bool plausibleTruth(const sim_truth_t& t) {
  return t.utime > 0 && t.seq >= 0 && t.collisions_total >= 0 && std::isfinite(t.x_m) && std::isfinite(t.y_m) &&
         std::isfinite(t.theta_rad) && std::isfinite(t.linear_mps) && std::isfinite(t.angular_radps) &&
         !std::isnan(t.clearance_m) && std::isfinite(t.distance_travelled_m) && t.distance_travelled_m >= 0.0;
}

}  // namespace

RunSummary summarise(const std::string& log_path, const World& world, const RobotParams& robot) {
  RunSummary s;
  int commands = 0, blind = 0;
  forEachLogEvent(log_path, [&](const lcm::LogEvent& e) {
    if (e.channel == channels::kSimTruth) {
      sim_truth_t t;
      if (decodeMessage(t, e.data, e.datalen) && plausibleTruth(t)) s.truth.push_back(t);
      else ++s.rejected_truth;
    } else if (e.channel == channels::kVelocityCommand) {
      velocity_command_t c;
      if (!decodeMessage(c, e.data, e.datalen)) ++s.rejected_commands;
      else if (c.utime != 0) s.commands[c.seq] = c;  // checked against the frames' utime below
    } else if (e.channel == channels::kGoalStatus) {
      goal_status_t g;
      if (!decodeMessage(g, e.data, e.datalen)) return;
      // The first word of an end (reached or blocked) counts: the time it took and why.
      if (s.goal_state != goal_status_t::STATE_REACHED && s.goal_state != goal_status_t::STATE_BLOCKED) {
        s.goal_state = g.state;
        s.goal_elapsed_s = g.elapsed_s;
        s.goal_reason = g.reason;
        s.goal_distance_m = g.distance_m;
      }
    }
  });
  // A republished frame (lockstep) repeats its truth: keep one per sequence number.
  std::sort(s.truth.begin(), s.truth.end(), [](const auto& a, const auto& b) { return a.seq < b.seq; });
  s.truth.erase(std::unique(s.truth.begin(), s.truth.end(), [](const auto& a, const auto& b) { return a.seq == b.seq; }),
                s.truth.end());
  // Frames count up in time as in sequence: one whose utime breaks that order did not come from the
  // simulator (nor does a command whose utime is not its frame's).
  std::vector<sim_truth_t> ordered;
  for (std::size_t i = 0; i < s.truth.size(); ++i) {
    const bool after_previous = ordered.empty() || s.truth[i].utime > ordered.back().utime;
    const bool before_next = i + 1 == s.truth.size() || s.truth[i].utime < s.truth[i + 1].utime;
    if (after_previous && before_next) ordered.push_back(s.truth[i]);
    else ++s.rejected_truth;
  }
  s.truth = std::move(ordered);
  std::map<std::int64_t, std::int64_t> frame_utime;
  for (const auto& t : s.truth) frame_utime[t.seq] = t.utime;
  for (auto it = s.commands.begin(); it != s.commands.end();) {
    const auto f = frame_utime.find(it->first);
    if (f == frame_utime.end() || f->second != it->second.utime) {
      ++s.rejected_commands;
      it = s.commands.erase(it);
      continue;
    }
    ++commands;
    blind += it->second.reason == velocity_command_t::REASON_BLIND_STOP ||
             it->second.reason == velocity_command_t::REASON_BLIND_TURN;
    ++it;
  }
  if (s.truth.empty()) throw std::runtime_error(log_path + " holds no SIM_TRUTH");
  s.frames = static_cast<int>(s.truth.size());
  s.duration_s = (s.truth.back().utime - s.truth.front().utime) * 1e-6;
  int moving = 0;
  bool was_moving = false, was_under = false;
  int last_collisions = 0;
  // Ramps and thresholds driven: a ramp when the centre stood on its foot (its bottom), a threshold
  // when the centre has been on one side of it and then on the other.
  std::vector<bool> ramp_done(world.openings.size(), false);
  std::vector<int> threshold_side(world.boxes.size(), 0);
  std::vector<bool> threshold_done(world.boxes.size(), false);
  for (const auto& t : s.truth) {
    const bool is_moving = std::abs(t.linear_mps) > kMovingMps;
    moving += is_moving;
    if (was_moving && !is_moving) ++s.stops;
    was_moving = is_moving;
    s.min_clearance_m = std::min(s.min_clearance_m, double(t.clearance_m));
    if (t.in_collision && &t != &s.truth.front()) s.stuck_s += (t.utime - (&t - 1)->utime) * 1e-6;
    if (t.collisions_total > last_collisions) {
      if (s.first_collision_s < 0) s.first_collision_s = (t.utime - s.truth.front().utime) * 1e-6;
      s.collision_points.push_back({t.x_m, t.y_m});
      char when[32];
      std::snprintf(when, sizeof when, "%.1f s: ", (t.utime - s.truth.front().utime) * 1e-6);
      s.hits.push_back(when + ObstacleRef{static_cast<ObstacleKind>(t.contact_kind), t.contact_index, t.contact_specular != 0}.describe());
    }
    last_collisions = t.collisions_total;
    const RobotState state{t.x_m, t.y_m, t.theta_rad, 0.0, 0.0};
    bool under = false;
    for (const Box& b : world.boxes)
      under |= b.min_corner.z() >= robot.height_m &&
               footprintDistanceToRectangle(robot, state, b.min_corner.head<2>(), b.max_corner.head<2>()) <= 0.0;
    if (under && !was_under) ++s.passes_under;
    was_under = under;
    const Eigen::Vector2d centre(t.x_m, t.y_m);
    for (std::size_t k = 0; k < world.openings.size(); ++k) {
      const FloorOpening& o = world.openings[k];
      if (o.ramp_slope > 0.0 && !ramp_done[k] && o.contains(centre) && o.bottomAt(centre) <= o.bottom_m + 1e-9 &&
          floorHeightAt(world.openings, centre) == o.bottomAt(centre)) {
        ramp_done[k] = true;
        ++s.ramps_descended;
      }
    }
    for (std::size_t i = 0; i < world.boxes.size(); ++i) {
      const Box& b = world.boxes[i];
      if (threshold_done[i] || !drivenOver(b, robot)) continue;
      // Which side of the strip the centre is on, across its narrow way.
      const Eigen::Vector2d size = (b.max_corner - b.min_corner).head<2>();
      const int axis = size.x() < size.y() ? 0 : 1;
      const int side = centre[axis] < b.min_corner[axis] ? -1 : centre[axis] > b.max_corner[axis] ? 1 : 0;
      if (side != 0 && threshold_side[i] != 0 && side != threshold_side[i]) {
        threshold_done[i] = true;
        ++s.thresholds_crossed;
      }
      if (side != 0) threshold_side[i] = side;
    }
  }
  s.falls = s.truth.back().falls_total;
  s.collisions = s.truth.back().collisions_total;
  s.distance_m = s.truth.back().distance_travelled_m;
  const sim_truth_t &first = s.truth.front(), &last = s.truth.back();
  s.made_good_m = (last.x_m - first.x_m) * std::cos(first.theta_rad) + (last.y_m - first.y_m) * std::sin(first.theta_rad);
  s.moving_share = double(moving) / s.frames;
  s.blind_share = commands ? double(blind) / commands : 0.0;
  return s;
}

std::string summaryText(const RunSummary& s, const std::string& world_name) {
  char text[1024];
  std::snprintf(text, sizeof text,
                "world %s: %.1f s simulated (%d frames)\n"
                "  collisions        %d\n"
                "  distance          %.2f m\n"
                "  made good         %.2f m\n"
                "  time moving       %.0f %%\n"
                "  stops             %d\n"
                "  minimum clearance %.3f m\n"
                "  passes under      %d\n"
                "  blind commands    %.0f %%\n"
                "  falls             %d\n"
                "  ramps descended   %d\n"
                "  thresholds driven %d\n",
                world_name.c_str(), s.duration_s, s.frames, s.collisions, s.distance_m, s.made_good_m, s.moving_share * 100,
                s.stops, s.min_clearance_m, s.passes_under, s.blind_share * 100, s.falls, s.ramps_descended, s.thresholds_crossed);
  std::string out = text;
  if (s.goal_state >= 0) {
    static const char* kStates[] = {"none", "active", "reached", "blocked"};
    char goal[160];
    std::snprintf(goal, sizeof goal, "  goal              %s after %.1f s, %.2f m from it: ",
                  s.goal_state <= 3 ? kStates[s.goal_state] : "?", s.goal_elapsed_s, s.goal_distance_m);
    out += goal + s.goal_reason + "\n";
  }
  for (const auto& hit : s.hits) out += "  hit at " + hit + "\n";
  return out;
}

std::string firstHit(const RunSummary& s) {
  return s.hits.empty() ? "" : s.hits.front().substr(s.hits.front().find(": ") + 2);
}

void appendRow(const RunSummary& s, const std::string& prefix, const std::string& path) {
  char row[512];
  std::snprintf(row, sizeof row, "%d,%.3f,%.1f,%.4f,%d,%.3f,%d,%.2f,", s.collisions, s.distance_m, s.moving_share * 100,
                s.duration_s > 0 ? s.distance_m / s.duration_s : 0.0, s.stops, s.min_clearance_m, s.passes_under,
                s.stuck_s);
  const std::string first = s.first_collision_s >= 0 ? std::to_string(s.first_collision_s).substr(0, 6) : "";
  std::ofstream(path, std::ios::app) << (prefix.empty() ? "" : prefix + ",") << row << first << ",\"" << firstHit(s) << "\","
                                     << s.falls << ',' << s.ramps_descended << ',' << s.thresholds_crossed << "\n";
}

void writeTimeline(const RunSummary& s, const std::string& path) {
  std::ofstream csv(path);
  csv << "seq,t_s,x_m,y_m,theta_rad,linear_mps,angular_radps,clearance_m,collisions,command_reason,"
         "command_linear_mps,command_angular_radps,command_detail\n";
  for (const auto& t : s.truth) {
    csv << t.seq << ',' << (t.utime - s.truth.front().utime) * 1e-6 << ',' << t.x_m << ',' << t.y_m << ','
        << t.theta_rad << ',' << t.linear_mps << ',' << t.angular_radps << ',' << t.clearance_m << ','
        << t.collisions_total;
    if (auto it = s.commands.find(t.seq); it != s.commands.end())
      csv << ',' << int(it->second.reason) << ',' << it->second.linear_mps << ',' << it->second.angular_radps << ",\""
          << it->second.reason_text << '"';
    csv << '\n';
  }
}

std::vector<std::string> failedRequirements(const RunSummary& s, const RunRequirements& required) {
  std::vector<std::string> failures;
  if (required.no_collisions && s.collisions != 0) {
    std::string what;
    for (const auto& hit : s.hits) what += (what.empty() ? ": " : "; ") + hit;
    failures.push_back(std::to_string(s.collisions) + " collisions" + what);
  }
  if (required.collisions && s.collisions == 0) failures.push_back("no collision, but this run was to collide");
  if (!required.first_hit.empty()) {
    const std::string got = firstHit(s);
    const bool specular_wanted = required.first_hit.rfind("specular ", 0) == 0;
    const std::string kind = specular_wanted ? required.first_hit.substr(9) : required.first_hit;
    const bool ok = !got.empty() && got.rfind(kind + " ", 0) == 0 && (!specular_wanted || got.find("(specular)") != std::string::npos);
    if (!ok)
      failures.push_back("the first collision was with " + (got.empty() ? std::string("nothing") : got) + ", not a " +
                         required.first_hit);
  }
  if (required.pass_under && s.passes_under == 0) failures.push_back("never passed under anything");
  if (!required.goal.empty()) {
    const bool reached = s.goal_state == goal_status_t::STATE_REACHED, blocked = s.goal_state == goal_status_t::STATE_BLOCKED;
    if (!(reached || (required.goal == "reached_or_blocked" && blocked && !s.goal_reason.empty())))
      failures.push_back("the goal was not " + required.goal + " (state " + std::to_string(s.goal_state) + ": " + s.goal_reason + ")");
    else if (reached && s.goal_elapsed_s > required.goal_within_s)
      failures.push_back("the goal was reached after " + std::to_string(s.goal_elapsed_s) + " s > " +
                         std::to_string(required.goal_within_s));
  }
  if (s.made_good_m < required.min_made_good_m)
    failures.push_back("made good " + std::to_string(s.made_good_m) + " m < " + std::to_string(required.min_made_good_m));
  if (s.made_good_m > required.max_made_good_m)
    failures.push_back("made good " + std::to_string(s.made_good_m) + " m > " + std::to_string(required.max_made_good_m));
  if (required.min_distance_m >= 0 && s.distance_m < required.min_distance_m)
    failures.push_back("travelled " + std::to_string(s.distance_m) + " m < " + std::to_string(required.min_distance_m));
  if (required.min_moving_share >= 0 && s.moving_share < required.min_moving_share)
    failures.push_back("moving " + std::to_string(s.moving_share) + " of the time < " + std::to_string(required.min_moving_share));
  return failures;
}

}  // namespace poleguard
