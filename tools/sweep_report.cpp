// poleguard_sweep_report: DIR/report.md from a sweep's DIR/summary.csv (scripts/run_sweep.sh): per
// controller, family and profile the runs, the share without a collision, the mean speed and the
// time moving; the same over all families; then every run that collided, with what it hit, its
// top-down picture and the depth and grid of its last 2 s.
//   poleguard_sweep_report --sweep DIR
#include <CLI/CLI.hpp>

#include "poleguard/common/cli_app.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace {

struct Row {
  std::string controller, family, world, profile, first_hit;
  long seed = 0;
  int collisions = 0;
  int falls = 0, ramps_descended = 0, thresholds_crossed = 0;  // summaries before drops lack these: 0
  double distance_m = 0, moving_pct = 0, mean_speed_mps = 0, min_clearance_m = 0, stuck_s = 0, first_collision_s = -1;
};

// A CSV line whose last field may be quoted (it may hold commas).
std::vector<std::string> fields(const std::string& line) {
  std::vector<std::string> out;
  std::string field;
  bool quoted = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    else if (c == ',' && !quoted) out.push_back(field), field.clear();
    else field += c;
  }
  out.push_back(field);
  return out;
}

std::vector<Row> readSummary(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path.string());
  std::string line;
  std::getline(in, line);  // the header
  std::vector<Row> rows;
  while (std::getline(in, line)) {
    const auto f = fields(line);
    if (f.size() < 15) throw std::runtime_error(path.string() + ": a row with " + std::to_string(f.size()) + " fields: " + line);
    Row r;
    r.controller = f[0];
    r.family = f[1];
    r.world = f[2];
    r.profile = f[3];
    r.seed = std::stol(f[4]);
    r.collisions = std::stoi(f[5]);
    r.distance_m = std::stod(f[6]);
    r.moving_pct = std::stod(f[7]);
    r.mean_speed_mps = std::stod(f[8]);
    r.min_clearance_m = std::stod(f[10]);
    r.stuck_s = std::stod(f[12]);
    r.first_collision_s = f[13].empty() ? -1.0 : std::stod(f[13]);
    r.first_hit = f[14];
    if (f.size() >= 18) {
      r.falls = std::stoi(f[15]);
      r.ramps_descended = std::stoi(f[16]);
      r.thresholds_crossed = std::stoi(f[17]);
    }
    rows.push_back(r);
  }
  return rows;
}

struct Tally {
  int runs = 0, clean = 0, collisions = 0;
  double speed = 0, moving = 0, stuck = 0;
  int falls = 0, ramps = 0, thresholds = 0;  // falls; runs that went down a ramp, over a threshold
  void add(const Row& r) {
    ++runs;
    falls += r.falls;
    ramps += r.ramps_descended > 0;
    thresholds += r.thresholds_crossed > 0;
    clean += r.collisions == 0;
    collisions += r.collisions;
    speed += r.mean_speed_mps;
    moving += r.moving_pct;
    stuck += r.stuck_s;
  }
  std::string cells() const {
    char buf[200];
    std::snprintf(buf, sizeof buf, "%d | %d / %d (%.0f %%) | %d | %d | %.3f m/s | %.0f %% | %.1f s | %d | %d", runs, clean, runs,
                  runs ? 100.0 * clean / runs : 0.0, collisions, falls, runs ? speed / runs : 0.0, runs ? moving / runs : 0.0,
                  runs ? stuck / runs : 0.0, ramps, thresholds);
    return buf;
  }
};

// The simulator's log line for a run's first contact says where it was ("collision 1 at 5.200 s:
// person 7, standing where they stepped, centre -0.32 m ahead, ..."): the text after the time (the
// heading above it gives the time), or "" without one.
std::string firstContactPlace(const std::filesystem::path& simulator_log) {
  std::ifstream in(simulator_log);
  const std::string mark = "collision 1 at ";
  for (std::string line; std::getline(in, line);) {
    const auto at = line.find(mark);
    if (at == std::string::npos) continue;
    const auto text = line.find(": ", at + mark.size());
    return text == std::string::npos ? "" : line.substr(text + 2);
  }
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"The report of a scenario sweep"};
  poleguard::standardFlags(app);
  std::string sweep;
  app.add_option("--sweep", sweep, "the sweep's folder (summary.csv in it)")->required()->check(CLI::ExistingDirectory);
  CLI11_PARSE(app, argc, argv);
  try {
    namespace fs = std::filesystem;
    const fs::path dir(sweep);
    const std::vector<Row> rows = readSummary(dir / "summary.csv");
    std::map<std::tuple<std::string, std::string, std::string>, Tally> by_family;  // controller, profile, family
    std::map<std::pair<std::string, std::string>, Tally> overall;                  // controller, profile
    for (const Row& r : rows) {
      by_family[{r.controller, r.profile, r.family}].add(r);
      overall[{r.controller, r.profile}].add(r);
    }
    std::ostringstream md;
    md << "# Scenario sweep\n\n" << rows.size() << " runs (`summary.csv` has one row each). A run is the whole stack "
       << "in lockstep in one generated world (`FAMILY:SEED`); collision-free means no contact at all.\n\n";
    const std::string header =
        "| controller | profile | family | runs | collision-free | collisions | of them falls | mean speed | time moving | "
        "stuck (mean) | runs down a ramp | runs over a threshold |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    md << "## All families\n\n" << header;
    for (const auto& [key, t] : overall) md << "| " << key.first << " | " << key.second << " | all | " << t.cells() << " |\n";
    md << "\n## By family\n\n" << header;
    for (const auto& [key, t] : by_family)
      md << "| " << std::get<0>(key) << " | " << std::get<1>(key) << " | " << std::get<2>(key) << " | " << t.cells() << " |\n";
    md << "\n## Every collision\n\n";
    int collided = 0;
    for (const Row& r : rows) {
      if (r.collisions == 0) continue;
      ++collided;
      const fs::path run = fs::path("runs") / r.controller / r.family / r.profile / ("seed" + std::to_string(r.seed));
      char head[256];
      std::snprintf(head, sizeof head, "### %s:%ld, %s, %s: %d collision%s, the first at %.1f s with %s\n\n", r.family.c_str(),
                    r.seed, r.profile.c_str(), r.controller.c_str(), r.collisions, r.collisions > 1 ? "s" : "",
                    r.first_collision_s, r.first_hit.c_str());
      md << head;
      if (const std::string place = firstContactPlace(dir / run / "run" / "simulator.log"); !place.empty())
        md << "Where: " << place << "\n\n";
      md << "![top-down](" << (run / "run" / "topdown.png").string() << ") ";
      if (fs::exists(dir / run / "last_2s" / "strip.png"))
        md << "![the last 2 s: depth with the detector's classes, and the grid](" << (run / "last_2s" / "strip.png").string()
           << ")";
      md << "\n\n";
    }
    if (collided == 0) md << "None.\n";
    std::ofstream(dir / "report.md") << md.str();
    std::printf("wrote %s (%zu runs, %d with a collision)\n", (dir / "report.md").c_str(), rows.size(), collided);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poleguard_sweep_report: %s\n", e.what());
    return 2;
  }
}
