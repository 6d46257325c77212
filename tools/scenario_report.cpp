// poleguard_scenario_report: what happened in a simulated run, from its lcm-logger file (SIM_TRUTH,
// VELOCITY_COMMAND) and the world: a summary (collisions, distance, share of time moving, stops,
// minimum clearance, passes under bridges), a top-down picture of the run and a strip of depth
// frames with the detector's grid. With --require-* it checks the run and exits 1 if it fails.
#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/tool_main.hpp"
#include "run_pictures.hpp"
#include "run_summary.hpp"

namespace {
using namespace poleguard;

int report(int argc, char** argv) {
  CLI::App app{"Summary and pictures of a simulated run, and checks on it"};
  poleguard::standardFlags(app);
  std::string world_spec, log_path, out_dir, config_path, plane_path, snapshot_dir, title, row_csv, row_prefix;
  RunRequirements required;
  app.add_option("-w,--world", world_spec, "the run's world")->required();
  app.add_option("-l,--log", log_path, "the run's lcm-logger file (SIM_TRUTH, VELOCITY_COMMAND)")->required()->check(CLI::ExistingFile);
  app.add_option("-o,--output-dir", out_dir, "where summary.txt, topdown.png and strip.png go")->required();
  app.add_option("-c,--config", config_path, "the simulator's config (robot size)")->check(CLI::ExistingFile);
  app.add_option("--plane", plane_path, "the detector's plane file (for the strip)")->check(CLI::ExistingFile);
  app.add_option("--snapshots", snapshot_dir, "the simulator's --snapshot-dir (for the strip)");
  app.add_option("--title", title, "the pictures' title");
  app.add_flag("--require-no-collisions", required.no_collisions);
  app.add_flag("--require-collisions", required.collisions, "for ablations: the run must collide");
  app.add_option("--require-first-hit", required.first_hit,
                 "for ablations: the first collision must be with this (box, cylinder, person, mover; "
                 "'specular cylinder' for a specular one)");
  app.add_flag("--require-pass-under", required.pass_under, "the robot must pass under something at least once");
  app.add_option("--min-distance-m", required.min_distance_m)->default_str("no check");
  app.add_option("--min-made-good-m", required.min_made_good_m, "the centre's way along the start heading at least this")
      ->default_str("no check");
  app.add_option("--max-made-good-m", required.max_made_good_m, "and at most this");
  app.add_option("--require-goal", required.goal, "goal mode: the goal reached, or reached or blocked with a reason")
      ->check(CLI::IsMember({"reached", "reached_or_blocked"}));
  app.add_option("--goal-within-s", required.goal_within_s, "goal mode: reached no later than this");
  app.add_option("--row-csv", row_csv,
                 "append the run's figures as one CSV row: collisions, distance_m, moving_pct, mean_speed_mps, stops, "
                 "min_clearance_m, passes_under, stuck_s, first_collision_s (empty without one), first_hit");
  app.add_option("--row-prefix", row_prefix, "fields to put first in that row (already comma-separated)");
  app.add_option("--min-moving-share", required.min_moving_share)->default_str("no check");
  CLI11_PARSE(app, argc, argv);
  const SimulatorConfig config =
      loadSimulatorConfig(config_path.empty() ? ConfigReader::fromString("{}") : ConfigReader::fromFile(config_path));
  const World world = loadWorld(world_spec);
  const RunSummary s = summarise(log_path, world, config.robot);
  const std::filesystem::path out(out_dir);
  std::filesystem::create_directories(out);
  const std::string text = summaryText(s, world.name);
  std::fputs(text.c_str(), stdout);
  if (s.rejected_truth + s.rejected_commands > 0)
    std::printf("  (left out as bad input recorded with the run: %d SIM_TRUTH, %d VELOCITY_COMMAND)\n", s.rejected_truth,
                s.rejected_commands);
  std::ofstream(out / "summary.txt") << text;
  if (!row_csv.empty()) appendRow(s, row_prefix, row_csv);
  writeTimeline(s, (out / "timeline.csv").string());
  char caption[256];
  std::snprintf(caption, sizeof caption, "%s: %d collisions, %.1f m, moving %.0f %%, %d stops, min clearance %.2f m",
                (title.empty() ? world.name : title).c_str(), s.collisions, s.distance_m, s.moving_share * 100, s.stops,
                s.min_clearance_m);
  cv::imwrite((out / "topdown.png").string(), runPicture(s, world, config.robot, caption));
  if (!snapshot_dir.empty() && !plane_path.empty()) {
    const cv::Mat strip = snapshotStrip(snapshot_dir, plane_path, config, 6);
    if (!strip.empty()) cv::imwrite((out / "strip.png").string(), strip);
  }
  const std::vector<std::string> failures = failedRequirements(s, required);
  for (const auto& f : failures) std::printf("FAILED: %s\n", f.c_str());
  return failures.empty() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) { return mainReportingErrors(argc, argv, report); }
