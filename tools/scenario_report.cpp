// poleguard_scenario_report: what happened in a simulated run, from its lcm-logger file (SIM_TRUTH,
// VELOCITY_COMMAND) and the world: a summary (collisions, distance, share of time moving, stops,
// minimum clearance, passes under bridges), a top-down picture of the run and a strip of depth
// frames with the detector's grid. With --require-* it checks the run and exits 1 if it fails.
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/detector/detection_pictures.hpp"
#include "poleguard/detector/plane_file.hpp"
#include "poleguard/sim_truth_t.hpp"
#include "poleguard/simulator/simulator_config.hpp"
#include "poleguard/simulator/world_file.hpp"
#include "poleguard/simulator/world_picture.hpp"
#include "poleguard/velocity_command_t.hpp"

namespace {
using namespace poleguard;

constexpr double kMovingMps = 0.02;

struct RunSummary {
  int frames = 0;
  double duration_s = 0.0;
  int collisions = 0;
  double distance_m = 0.0;
  double moving_share = 0.0;
  int stops = 0;
  double min_clearance_m = 1e9;
  int passes_under = 0;      // entries under something higher than the robot
  double blind_share = 0.0;  // of commands, blind stop or blind turn
  std::vector<sim_truth_t> truth;
  std::map<std::int64_t, velocity_command_t> commands;  // by the frame's seq
  std::vector<Eigen::Vector2d> collision_points;
  std::vector<std::string> hits;  // per collision: when, and what (SIM_TRUTH's contact)
  double first_collision_s = -1.0;
  double stuck_s = 0.0;  // time spent pushing against something (in contact, blocked)
  int rejected_truth = 0, rejected_commands = 0;  // bad input on the bus, recorded with the run
};

// The simulator's truth, not bad input on the bus (fault tests publish that on every channel): finite,
// and counting up.
bool plausibleTruth(const sim_truth_t& t) {
  return t.utime > 0 && t.seq >= 0 && t.collisions_total >= 0 && std::isfinite(t.x_m) && std::isfinite(t.y_m) &&
         std::isfinite(t.theta_rad) && std::isfinite(t.linear_mps) && std::isfinite(t.angular_radps) &&
         !std::isnan(t.clearance_m) && std::isfinite(t.distance_travelled_m) && t.distance_travelled_m >= 0.0;
}

RunSummary summarise(const std::string& log_path, const World& world, const RobotParams& robot) {
  lcm::LogFile log(log_path, "r");
  if (!log.good()) throw std::runtime_error("cannot read the log " + log_path);
  RunSummary s;
  int commands = 0, blind = 0;
  for (const lcm::LogEvent* e = log.readNextEvent(); e; e = log.readNextEvent()) {
    if (e->channel == channels::kSimTruth) {
      sim_truth_t t;
      if (decodeMessage(t, e->data, e->datalen) && plausibleTruth(t)) s.truth.push_back(t);
      else ++s.rejected_truth;
    } else if (e->channel == channels::kVelocityCommand) {
      velocity_command_t c;
      if (!decodeMessage(c, e->data, e->datalen)) {
        ++s.rejected_commands;
        continue;
      }
      if (c.utime != 0) s.commands[c.seq] = c;  // checked against the frames' utime below
    }
  }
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
  }
  s.collisions = s.truth.back().collisions_total;
  s.distance_m = s.truth.back().distance_travelled_m;
  s.moving_share = double(moving) / s.frames;
  s.blind_share = commands ? double(blind) / commands : 0.0;
  return s;
}

std::vector<Eigen::Vector2d> trajectoryOf(const RunSummary& s) {
  std::vector<Eigen::Vector2d> path;
  for (const auto& t : s.truth) path.push_back({t.x_m, t.y_m});
  return path;
}

// Each snapshot's depth with the detector's classes, beside its grid.
cv::Mat snapshotStrip(const std::string& dir, const std::string& plane_path, const SimulatorConfig& config, int max_frames) {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".png" && e.path().filename().string().rfind("depth_", 0) == 0) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) return {};
  if (static_cast<int>(files.size()) > max_frames) {
    std::vector<std::filesystem::path> picked;
    for (int i = 0; i < max_frames; ++i) picked.push_back(files[i * files.size() / max_frames]);
    files = picked;
  }
  const Calibration calibration = readPlaneFile(plane_path);
  ObstacleDetector detector(DetectorParams{}, calibration.plane, calibration.mask);
  std::vector<cv::Mat> tiles;
  for (const auto& f : files) {
    const cv::Mat samples = cv::imread(f.string(), cv::IMREAD_ANYDEPTH);
    if (samples.empty() || samples.type() != CV_16UC1) throw std::runtime_error("cannot read the snapshot " + f.string());
    DepthImage frame;
    frame.width = samples.cols;
    frame.height = samples.rows;
    frame.intrinsics = config.sensor.intrinsics;
    frame.encoding = config.sensor.encoding;
    frame.pixels.assign(samples.ptr<std::uint16_t>(), samples.ptr<std::uint16_t>() + samples.total());
    FrameDetection detection;
    std::vector<PixelClass> classes;
    detector.detect(frame, detection, &classes);
    cv::Mat depth = classifiedDepthPicture(frame, classes);
    cv::Mat grid = gridPicture(detection.grid, cellFlags(detection, 1), gridPixelsPerCell(detection.grid));
    cv::Mat tile(std::max(depth.rows, grid.rows) + 24, depth.cols + grid.cols + 6, CV_8UC3, cv::Scalar(255, 255, 255));
    depth.copyTo(tile(cv::Rect(0, 24, depth.cols, depth.rows)));
    grid.copyTo(tile(cv::Rect(depth.cols + 6, 24, grid.cols, grid.rows)));
    cv::putText(tile, f.stem().string(), {4, 17}, cv::FONT_HERSHEY_SIMPLEX, 0.5, {0, 0, 0}, 1, cv::LINE_AA);
    cv::resize(tile, tile, {}, 0.5, 0.5, cv::INTER_AREA);
    tiles.push_back(tile);
  }
  cv::Mat strip;
  cv::vconcat(tiles, strip);
  return strip;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Summary and pictures of a simulated run, and checks on it"};
  std::string world_spec, log_path, out_dir, config_path, plane_path, snapshot_dir, title;
  double min_distance = -1, min_moving_share = -1;
  bool require_no_collisions = false, require_collisions = false, require_pass_under = false;
  app.add_option("-w,--world", world_spec, "the run's world")->required();
  app.add_option("-l,--log", log_path, "the run's lcm-logger file (SIM_TRUTH, VELOCITY_COMMAND)")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output-dir", out_dir, "where summary.txt, topdown.png and strip.png go")->required();
  app.add_option("-c,--config", config_path, "the simulator's config (robot size)")->check(CLI::ExistingFile);
  app.add_option("--plane", plane_path, "the detector's plane file (for the strip)")->check(CLI::ExistingFile);
  app.add_option("--snapshots", snapshot_dir, "the simulator's --snapshot-dir (for the strip)");
  app.add_option("--title", title, "the pictures' title");
  app.add_flag("--require-no-collisions", require_no_collisions);
  app.add_flag("--require-collisions", require_collisions, "for ablations: the run must collide");
  std::string first_hit;
  app.add_option("--require-first-hit", first_hit,
                 "for ablations: the first collision must be with this (box, cylinder, person, mover; "
                 "'specular cylinder' for a specular one)");
  app.add_flag("--require-pass-under", require_pass_under, "the robot must pass under something at least once");
  app.add_option("--min-distance-m", min_distance);
  std::string row_csv, row_prefix;
  app.add_option("--row-csv", row_csv,
                 "append the run's figures as one CSV row: collisions, distance_m, moving_pct, mean_speed_mps, stops, "
                 "min_clearance_m, passes_under, stuck_s, first_collision_s (empty without one), first_hit");
  app.add_option("--row-prefix", row_prefix, "fields to put first in that row (already comma-separated)");
  app.add_option("--min-moving-share", min_moving_share);
  CLI11_PARSE(app, argc, argv);
  try {
    const SimulatorConfig config =
        loadSimulatorConfig(config_path.empty() ? ConfigReader::fromString("{}") : ConfigReader::fromFile(config_path));
    const World world = loadWorld(world_spec);
    const RunSummary s = summarise(log_path, world, config.robot);
    std::filesystem::create_directories(out_dir);
    char text[1024];
    std::snprintf(text, sizeof text,
                  "world %s: %.1f s simulated (%d frames)\n"
                  "  collisions        %d\n"
                  "  distance          %.2f m\n"
                  "  time moving       %.0f %%\n"
                  "  stops             %d\n"
                  "  minimum clearance %.3f m\n"
                  "  passes under      %d\n"
                  "  blind commands    %.0f %%\n",
                  world.name.c_str(), s.duration_s, s.frames, s.collisions, s.distance_m, s.moving_share * 100, s.stops,
                  s.min_clearance_m, s.passes_under, s.blind_share * 100);
    std::string hit_lines;
    for (const auto& hit : s.hits) hit_lines += "  hit at " + hit + "\n";
    std::fputs(text, stdout);
    std::fputs(hit_lines.c_str(), stdout);
    if (s.rejected_truth + s.rejected_commands > 0)
      std::printf("  (left out as bad input recorded with the run: %d SIM_TRUTH, %d VELOCITY_COMMAND)\n",
                  s.rejected_truth, s.rejected_commands);
    std::ofstream(std::filesystem::path(out_dir) / "summary.txt") << text << hit_lines;
    if (!row_csv.empty()) {
      char row[512];
      std::snprintf(row, sizeof row, "%d,%.3f,%.1f,%.4f,%d,%.3f,%d,%.2f,", s.collisions, s.distance_m, s.moving_share * 100,
                    s.duration_s > 0 ? s.distance_m / s.duration_s : 0.0, s.stops, s.min_clearance_m, s.passes_under,
                    s.stuck_s);
      std::string first = s.first_collision_s >= 0 ? std::to_string(s.first_collision_s).substr(0, 6) : "";
      const std::string hit = s.hits.empty() ? "" : s.hits.front().substr(s.hits.front().find(": ") + 2);
      std::ofstream(row_csv, std::ios::app) << (row_prefix.empty() ? "" : row_prefix + ",") << row << first << ",\"" << hit << "\"\n";
    }
    {
      // Frame by frame: the truth, and the command that frame led to.
      std::ofstream csv(std::filesystem::path(out_dir) / "timeline.csv");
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
    if (title.empty()) title = world.name;
    char caption[256];
    std::snprintf(caption, sizeof caption, "%s: %d collisions, %.1f m, moving %.0f %%, %d stops, min clearance %.2f m",
                  title.c_str(), s.collisions, s.distance_m, s.moving_share * 100, s.stops, s.min_clearance_m);
    cv::imwrite((std::filesystem::path(out_dir) / "topdown.png").string(), topDownPicture(world, config.robot, trajectoryOf(s), s.collision_points, caption));
    if (!snapshot_dir.empty() && !plane_path.empty()) {
      const cv::Mat strip = snapshotStrip(snapshot_dir, plane_path, config, 6);
      if (!strip.empty()) cv::imwrite((std::filesystem::path(out_dir) / "strip.png").string(), strip);
    }

    std::vector<std::string> failures;
    if (require_no_collisions && s.collisions != 0) {
      std::string what;
      for (const auto& hit : s.hits) what += (what.empty() ? ": " : "; ") + hit;
      failures.push_back(std::to_string(s.collisions) + " collisions" + what);
    }
    if (require_collisions && s.collisions == 0) failures.push_back("no collision, but this run was to collide");
    if (!first_hit.empty()) {
      const std::string got = s.hits.empty() ? "" : s.hits.front().substr(s.hits.front().find(": ") + 2);
      const bool specular_wanted = first_hit.rfind("specular ", 0) == 0;
      const std::string kind = specular_wanted ? first_hit.substr(9) : first_hit;
      const bool ok = !got.empty() && got.rfind(kind + " ", 0) == 0 && (!specular_wanted || got.find("(specular)") != std::string::npos);
      if (!ok) failures.push_back("the first collision was with " + (got.empty() ? std::string("nothing") : got) + ", not a " + first_hit);
    }
    if (require_pass_under && s.passes_under == 0) failures.push_back("never passed under anything");
    if (min_distance >= 0 && s.distance_m < min_distance)
      failures.push_back("travelled " + std::to_string(s.distance_m) + " m < " + std::to_string(min_distance));
    if (min_moving_share >= 0 && s.moving_share < min_moving_share)
      failures.push_back("moving " + std::to_string(s.moving_share) + " of the time < " + std::to_string(min_moving_share));
    for (const auto& f : failures) std::printf("FAILED: %s\n", f.c_str());
    return failures.empty() ? 0 : 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poleguard_scenario_report: %s\n", e.what());
    return 2;
  }
}
