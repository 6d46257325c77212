// poleguard_launch: starts the stack from one YAML file (config/launch_sim.yaml, config/launch_robot.yaml),
// writes each process's output to its log, restarts what crashes, optionally records the bus with
// lcm-logger, and on Ctrl-C (SIGINT) or SIGTERM stops everything: SIGTERM in reverse order, SIGKILL
// after stop_timeout_s. A process that stops sending PROCESS_STATUS for hang_timeout_s (frozen,
// deadlocked, SIGSTOPped) is killed and restarted like one that crashed. While a process is down
// the robot stops by itself: base_driver halts the base 200 ms after the last command's frame, and
// the Pioneer's own watchdog halts it 2 s after base_driver.
#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <optional>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/launch/launch_config.hpp"
#include "poleguard/process_status_t.hpp"

namespace {
using namespace poleguard;

struct Running {
  LaunchedProcess spec;
  pid_t pid = -1;
  RestartPolicy policy;
  std::int64_t restart_at_us = -1;  // when down and to be started again
  int starts = 0;
};

pid_t spawn(const std::vector<std::string>& command, const std::string& log_path) {
  const int log = open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error("cannot write the log " + log_path + ": " + std::strerror(errno));
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  if (pid == 0) {
    setpgid(0, 0);  // its own group: a Ctrl-C at the terminal reaches the supervisor only
    dup2(log, STDOUT_FILENO);
    dup2(log, STDERR_FILENO);
    std::vector<char*> argv;
    for (const auto& a : command) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execvp(argv[0], argv.data());
    std::fprintf(stderr, "poleguard_launch: cannot run %s: %s\n", argv[0], std::strerror(errno));
    _exit(127);
  }
  close(log);
  return pid;
}

struct StatusListener {
  HangWatch* watch;
  void onStatus(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    process_status_t msg;
    if (decodeMessage(msg, rbuf->data, static_cast<int>(rbuf->data_size))) watch->reported(msg.name, steadyClockMicros());
  }
};

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited with " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by ") + strsignal(WTERMSIG(status));
  return "stopped";
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poleguard launch: the whole stack from one config, restarted when it crashes"};
  std::string config_path;
  bool record = false;
  app.add_option("config", config_path, "launch YAML (config/launch_sim.yaml or config/launch_robot.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_flag("--record", record, "record the bus with lcm-logger (as record.enabled)");
  CLI11_PARSE(app, argc, argv);
  try {
    LaunchConfig config = loadLaunchConfig(ConfigReader::fromFile(config_path));
    if (record) config.record = true;
    std::filesystem::create_directories(config.log_dir);
    std::vector<Running> running;
    for (const auto& p : config.processes)
      running.push_back({p, -1, RestartPolicy(config.restart_delay_s, config.max_restarts, config.restart_window_s)});
    if (config.record) {
      std::filesystem::create_directories(std::filesystem::path(config.record_file).parent_path().empty()
                                              ? "."
                                              : std::filesystem::path(config.record_file).parent_path());
      running.insert(running.begin(),
                     {{"lcm-logger", {"lcm-logger", "-q", "-c", config.record_channels, "-f", config.record_file}, true, false, "lcm-logger"},
                      -1,
                      RestartPolicy(config.restart_delay_s, config.max_restarts, config.restart_window_s)});
    }
    installStopSignalHandlers();
    auto lcm = openLcm("");
    HangWatch hang_watch(config.hang_timeout_s);
    StatusListener listener{&hang_watch};
    lcm->subscribe(channels::kProcessStatus, &StatusListener::onStatus, &listener);
    auto logOf = [&](const Running& r) { return (std::filesystem::path(config.log_dir) / (r.spec.name + ".log")).string(); };
    auto start = [&](Running& r) {
      r.pid = spawn(r.spec.command, logOf(r));
      ++r.starts;
      hang_watch.started(r.spec.status_name);
      spdlog::info("{} started (pid {}{})", r.spec.name, r.pid, r.starts > 1 ? ", again" : "");
    };
    for (auto& r : running) {
      start(r);
      if (!r.spec.once) continue;
      int status = 0;
      while (waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
      }
      r.pid = -1;
      if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0))
        throw std::runtime_error(r.spec.name + " " + describe(status) + " (see " + logOf(r) + ")");
      spdlog::info("{} done", r.spec.name);
    }

    while (!stopRequested()) {
      int status = 0;
      const pid_t pid = waitpid(-1, &status, WNOHANG);
      const std::int64_t now = steadyClockMicros();
      if (pid > 0) {
        for (auto& r : running) {
          if (r.pid != pid) continue;
          r.pid = -1;
          if (!r.spec.restart) {
            spdlog::warn("{} {}; not restarted (restart: false)", r.spec.name, describe(status));
          } else if ((r.restart_at_us = r.policy.onExit(now)) < 0) {
            spdlog::error("{} {}; it crashed {} times within {:.0f} s: left down", r.spec.name, describe(status),
                          config.max_restarts, config.restart_window_s);
          } else {
            spdlog::warn("{} {}; restarting in {:.1f} s (the base stops meanwhile)", r.spec.name, describe(status),
                         config.restart_delay_s);
          }
        }
        continue;
      }
      for (auto& r : running)
        if (r.pid < 0 && r.restart_at_us >= 0 && now >= r.restart_at_us) {
          r.restart_at_us = -1;
          start(r);
        }
      for (auto& r : running)
        if (r.pid > 0 && !r.spec.once && hang_watch.hung(r.spec.status_name, now)) {
          spdlog::error("{} sent no {} for {:.1f} s: hung; killing it (the base stops meanwhile)", r.spec.name,
                        channels::kProcessStatus, hang_watch.silentS(r.spec.status_name, now));
          hang_watch.started(r.spec.status_name);  // killed once; watched again when it reports after its restart
          kill(r.pid, SIGKILL);
        }
      lcm->handleTimeout(20);
    }

    // Stop in reverse order: the sources last, so that the controller's STOP still reaches the base.
    spdlog::info("stopping");
    for (auto it = running.rbegin(); it != running.rend(); ++it)
      if (it->pid > 0) kill(it->pid, it->spec.name == "lcm-logger" ? SIGINT : SIGTERM);
    const std::int64_t give_up = steadyClockMicros() + static_cast<std::int64_t>(config.stop_timeout_s * 1e6);
    int left = 0;
    do {
      left = 0;
      for (auto& r : running) {
        if (r.pid <= 0) continue;
        int status = 0;
        if (waitpid(r.pid, &status, WNOHANG) == r.pid) {
          spdlog::info("{} {}", r.spec.name, describe(status));
          r.pid = -1;
        } else {
          ++left;
        }
      }
      if (left > 0) usleep(20'000);
    } while (left > 0 && steadyClockMicros() < give_up);
    for (auto& r : running)
      if (r.pid > 0) {
        spdlog::warn("{} did not stop within {:.1f} s: killed", r.spec.name, config.stop_timeout_s);
        kill(r.pid, SIGKILL);
        waitpid(r.pid, nullptr, 0);
      }
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
