#include "poleguard/launch/supervisor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/process_status_t.hpp"

namespace poleguard {
namespace {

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

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited with " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by ") + strsignal(WTERMSIG(status));
  return "stopped";
}

}  // namespace

Supervisor::Supervisor(const LaunchConfig& config) : config_(config), hang_watch_(config.hang_timeout_s) {
  std::filesystem::create_directories(config_.log_dir);
  const RestartPolicy policy(config_.restart_delay_s, config_.max_restarts, config_.restart_window_s);
  for (const auto& p : config_.processes) running_.push_back({p, -1, policy});
  if (config_.record) {
    const auto folder = std::filesystem::path(config_.record_file).parent_path();
    std::filesystem::create_directories(folder.empty() ? "." : folder);
    running_.insert(running_.begin(),
                    {{"lcm-logger", {"lcm-logger", "-q", "-c", config_.record_channels, "-f", config_.record_file}, true, false, "lcm-logger"},
                     -1,
                     policy});
  }
}

void Supervisor::attach(Bus& bus) {
  bus.subscribe(channels::kProcessStatus, [this](const void* data, int size) {
    ++counters_.received;
    process_status_t msg;
    if (decodeMessage(msg, data, size)) hang_watch_.reported(msg.name, steadyClockMicros());
    else ++counters_.rejected;
  });
}

std::string Supervisor::logOf(const Running& r) const {
  return (std::filesystem::path(config_.log_dir) / (r.spec.name + ".log")).string();
}

void Supervisor::start(Running& r) {
  r.pid = spawn(r.spec.command, logOf(r));
  ++r.starts;
  hang_watch_.started(r.spec.status_name);
  spdlog::info("{} started (pid {}{})", r.spec.name, r.pid, r.starts > 1 ? ", again" : "");
}

void Supervisor::onExit(pid_t pid, int status, std::int64_t now) {
  for (auto& r : running_) {
    if (r.pid != pid) continue;
    r.pid = -1;
    if (!r.spec.restart) {
      spdlog::warn("{} {}; not restarted (restart: false)", r.spec.name, describe(status));
    } else if ((r.restart_at_us = r.policy.onExit(now)) < 0) {
      spdlog::error("{} {}; it crashed {} times within {:.0f} s: left down", r.spec.name, describe(status),
                    config_.max_restarts, config_.restart_window_s);
    } else {
      spdlog::warn("{} {}; restarting in {:.1f} s (the base stops meanwhile)", r.spec.name, describe(status),
                   config_.restart_delay_s);
    }
  }
}

void Supervisor::tick(std::int64_t) {
  if (!started_) {
    started_ = true;
    for (auto& r : running_) {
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
    return;
  }
  const std::int64_t now = steadyClockMicros();
  // Every child that ended since the last tick.
  for (int status = 0;;) {
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) break;
    onExit(pid, status, now);
  }
  for (auto& r : running_)
    if (r.pid < 0 && r.restart_at_us >= 0 && now >= r.restart_at_us) {
      r.restart_at_us = -1;
      start(r);
    }
  for (auto& r : running_)
    if (r.pid > 0 && !r.spec.once && hang_watch_.hung(r.spec.status_name, now)) {
      spdlog::error("{} sent no {} for {:.1f} s: hung; killing it (the base stops meanwhile)", r.spec.name,
                    channels::kProcessStatus, hang_watch_.silentS(r.spec.status_name, now));
      hang_watch_.started(r.spec.status_name);  // killed once; watched again when it reports after its restart
      kill(r.pid, SIGKILL);
    }
}

void Supervisor::finish(std::int64_t) {
  spdlog::info("stopping");
  for (auto it = running_.rbegin(); it != running_.rend(); ++it)
    if (it->pid > 0) kill(it->pid, it->spec.name == "lcm-logger" ? SIGINT : SIGTERM);
  const std::int64_t give_up = steadyClockMicros() + static_cast<std::int64_t>(config_.stop_timeout_s * 1e6);
  int left = 0;
  do {
    left = 0;
    for (auto& r : running_) {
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
  for (auto& r : running_)
    if (r.pid > 0) {
      spdlog::warn("{} did not stop within {:.1f} s: killed", r.spec.name, config_.stop_timeout_s);
      kill(r.pid, SIGKILL);
      waitpid(r.pid, nullptr, 0);
    }
}

}  // namespace poleguard
