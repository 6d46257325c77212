// poleguard_launch: the stack from one YAML file (config/launch_sim.yaml, config/launch_robot.yaml),
// supervised until Ctrl-C, SIGTERM, SIGHUP or a closed output (supervisor.hpp says how). Its own
// log goes to the terminal and to <log_dir>/launch.log; on a terminal, a live status table.
#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/ringbuffer_sink.h>
#include <spdlog/sinks/stdout_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/launch/supervisor.hpp"

namespace {
using namespace poleguard;

constexpr std::size_t kEventsUnderTable = 12;

// The launcher's log: to the terminal (or, under a live table, the last events kept to show
// beneath it) and to <log_dir>/launch.log.
std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> routeLog(const std::string& log_dir, bool live_table) {
  std::vector<spdlog::sink_ptr> sinks{std::make_shared<spdlog::sinks::basic_file_sink_mt>(log_dir + "/launch.log")};
  std::shared_ptr<spdlog::sinks::ringbuffer_sink_mt> recent;
  if (live_table) sinks.push_back(recent = std::make_shared<spdlog::sinks::ringbuffer_sink_mt>(kEventsUnderTable));
  else sinks.push_back(std::make_shared<spdlog::sinks::stdout_sink_mt>());
  spdlog::set_default_logger(std::make_shared<spdlog::logger>("", sinks.begin(), sinks.end()));
  spdlog::flush_on(spdlog::level::info);
  return recent;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poleguard launch: the whole stack from one config, restarted when it crashes"};
  poleguard::standardFlags(app);
  std::string config_path, log_dir, table = "auto";
  bool record = false;
  app.add_option("config", config_path, "launch YAML (config/launch_sim.yaml, config/launch_robot.yaml, ...)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_flag("--record", record, "record the bus with lcm-logger (as record.enabled), a new file each start");
  app.add_option("--log-dir", log_dir, "the processes' logs here (default: the config's log_dir, from its root)");
  app.add_option("--table", table, "the status table: auto (live, on a terminal), on (printed every --table-every-s), off")
      ->check(CLI::IsMember({"auto", "on", "off"}))
      ->capture_default_str();
  double table_every_s = 1.0;
  app.add_option("--table-every-s", table_every_s, "seconds between tables")->check(CLI::Range(0.2, 3600.0))->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  // Before anything starts: a closed output (`| head`) or a lost terminal stops the stack as Ctrl-C.
  installStopSignalHandlers(/*stop_on_sigpipe=*/true);
  return exitCodeOf([&] {
    LaunchConfig config = loadLaunchFile(config_path, log_dir);
    if (record) config.record = true;
    const auto problems = launchProblems(config);
    if (!problems.empty()) {
      for (const auto& p : problems) spdlog::error("{}", p);
      throw std::runtime_error(config_path + ": nothing started (" + std::to_string(problems.size()) + " problems above)");
    }
    const bool live = table == "auto" && isatty(STDOUT_FILENO);
    std::filesystem::create_directories(config.log_dir);
    const auto recent = routeLog(config.log_dir, live);
    std::function<void(const std::string&)> show;
    if (live) {
      show = [recent, &config](const std::string& status) {
        std::string events;
        for (const auto& line : recent->last_formatted()) events += line;
        std::printf("\033[H\033[2J%s\n%s(logs in %s)\n", status.c_str(), events.c_str(), config.log_dir.c_str());
        std::fflush(stdout);
      };
    } else if (table == "on") {
      show = [](const std::string& status) { spdlog::info("status:\n{}", status); };
    }
    Supervisor supervisor(config, show, table_every_s);
    LcmBus bus("");
    const int code = runProcess("launch", supervisor, bus);
    if (live)
      for (const auto& line : recent->last_formatted()) std::fputs(line.c_str(), stdout);
    return code;
  });
}
