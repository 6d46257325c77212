// poleguard_latency_report: end-to-end latency from an lcm-logger file recorded beside base_driver:
// for each VELOCITY_COMMAND, its receive time minus its utime (the DEPTH frame's capture time, which
// the simulator in real time sets as it publishes the frame). Prints count, median, p99 and worst;
// with --check exits 1 when the p99 misses its target of 8 ms.
//   poleguard_latency_report LOG [--check]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/tool_main.hpp"
#include "poleguard/velocity_command_t.hpp"

static int run(int argc, char** argv) {
  CLI::App app{"poleguard latency report: each VELOCITY_COMMAND's arrival minus its frame's capture time, from a log"};
  poleguard::standardFlags(app);
  std::string log;
  bool check = false;
  app.add_option("log", log, "lcm-logger file recorded beside base_driver")->required()->check(CLI::ExistingFile);
  app.add_flag("--check", check, "exit 1 when the p99 misses its 8 ms target");
  CLI11_PARSE(app, argc, argv);
  constexpr double kTargetP99Ms = 8.0;
  std::vector<double> ms;
  poleguard::forEachLogMessage<poleguard::velocity_command_t>(
      log, "VELOCITY_COMMAND", [&](const poleguard::velocity_command_t& c, std::int64_t timestamp) {
        if (c.utime > 0) ms.push_back((timestamp - c.utime) / 1000.0);
      });
  if (ms.empty()) {
    std::printf("no VELOCITY_COMMAND with a source frame in %s\n", log.c_str());
    return 1;
  }
  std::sort(ms.begin(), ms.end());
  auto at = [&](double q) { return ms[std::min(ms.size() - 1, static_cast<std::size_t>(q * ms.size()))]; };
  std::printf("commands %zu  median %.2f ms  p99 %.2f ms  worst %.2f ms  (target p99 <= %.0f ms: %s)\n", ms.size(),
              at(0.5), at(0.99), ms.back(), kTargetP99Ms, at(0.99) <= kTargetP99Ms ? "met" : "MISSED");
  return check && at(0.99) > kTargetP99Ms ? 1 : 0;
}

int main(int argc, char** argv) { return poleguard::mainReportingErrors(argc, argv, run); }
