// poleguard_log_summary: what a bus recording (lcm-logger's, poleguard_launch --record's) holds:
// channels, types, counts, rates, sizes, seq gaps and restarts, the controller's command reasons and
// PROCESS_STATUS over time (log_summary.hpp). --csv CHANNEL prints that channel's fields instead.
//   poleguard_log_summary out/launch/bus.lcmlog [--status-every-s 10]
//   poleguard_log_summary out/launch/bus.lcmlog --csv VELOCITY_COMMAND > commands.csv
#include <CLI/CLI.hpp>

#include <cstdio>

#include "log_summary.hpp"
#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/lcm_log.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"poleguard log summary: what a bus recording holds"};
  poleguard::standardFlags(app);
  std::string path, csv_channel;
  double status_every_s = 10.0;
  app.add_option("log", path, "the recording (lcm-logger's file)")->required()->check(CLI::ExistingFile);
  app.add_option("--csv", csv_channel, "print this channel's messages as CSV (log_utime, then their fields)");
  app.add_option("--status-every-s", status_every_s, "PROCESS_STATUS over time: a row per process this often")
      ->check(CLI::Range(0.1, 86400.0))
      ->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    if (!csv_channel.empty()) {
      CsvExport csv(csv_channel);
      forEachLogEvent(path, [&](const lcm::LogEvent& e) {
        std::fputs(csv.add(e.channel, e.timestamp, e.data, e.datalen).c_str(), stdout);
      });
      if (csv.rows() > 0) return 0;
      std::fprintf(stderr, "poleguard_log_summary: no message on %s in %s decodes as a poleguard type\n",
                   csv_channel.c_str(), path.c_str());
      return 1;
    }
    LogSummary summary(status_every_s);
    forEachLogEvent(path, [&](const lcm::LogEvent& e) { summary.add(e.channel, e.timestamp, e.data, e.datalen); });
    std::printf("%s: %s", path.c_str(), summary.text().c_str());
    return 0;
  } catch (const std::exception& e) {  // a file that is not a recording, or is cut short
    std::fprintf(stderr, "poleguard_log_summary: %s\n", e.what());
    return 2;
  }
}
