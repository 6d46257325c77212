#include "poleguard/launch/supervisor.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spdlog/spdlog.h>
#include <sys/prctl.h>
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
namespace fs = std::filesystem;

constexpr std::size_t kLogLinesShown = 12;

// The child's side of a start: its own process group (a Ctrl-C at the terminal reaches the
// supervisor only), SIGTERM when the supervisor dies, the default signal handling, its log as stdout
// and stderr, the root as working directory.
[[noreturn]] void becomeChild(const std::vector<std::string>& command, const std::string& root, int log,
                              pid_t supervisor) {
  setpgid(0, 0);
  prctl(PR_SET_PDEATHSIG, SIGTERM);
  if (getppid() != supervisor) _exit(1);  // it died before the line above
  for (const int sig : {SIGPIPE, SIGINT, SIGTERM, SIGHUP}) signal(sig, SIG_DFL);
  sigset_t none;
  sigemptyset(&none);
  sigprocmask(SIG_SETMASK, &none, nullptr);
  dup2(log, STDOUT_FILENO);
  dup2(log, STDERR_FILENO);
  if (chdir(root.c_str()) != 0) {
    std::fprintf(stderr, "poleguard_launch: cannot enter %s: %s\n", root.c_str(), std::strerror(errno));
    _exit(127);
  }
  std::vector<char*> argv;
  for (const auto& a : command) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  execvp(argv[0], argv.data());
  std::fprintf(stderr, "poleguard_launch: cannot run %s: %s\n", argv[0], std::strerror(errno));
  _exit(127);
}

pid_t spawn(const std::vector<std::string>& command, const std::string& root, const std::string& log_path) {
  std::error_code ignored;
  fs::create_directories(fs::path(log_path).parent_path(), ignored);  // again, if it was removed meanwhile
  const int log = open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error("cannot write the log " + log_path + ": " + std::strerror(errno));
  const pid_t supervisor = getpid();
  const pid_t pid = fork();
  if (pid < 0) {
    close(log);
    throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) becomeChild(command, root, log, supervisor);
  close(log);
  return pid;
}

std::string describe(int status) {
  if (WIFEXITED(status)) return "exited with " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) return std::string("was killed by ") + strsignal(WTERMSIG(status));
  return "stopped";
}

void showLogEnd(const std::string& log, std::uintmax_t from) {
  const auto lines = lastLinesOf(log, kLogLinesShown, from);
  spdlog::error("what it wrote last ({}):", log);
  for (const auto& line : lines) spdlog::error("  | {}", line);
}

constexpr std::uintmax_t kFullDiskBytes = 1 << 20;  // less free than this: full, for a recording

std::uintmax_t freeBytesBeside(const std::string& file) {
  std::error_code error;
  const auto space = fs::space(fs::path(file).parent_path(), error);
  return error ? 0 : space.available;
}

}  // namespace

Supervisor::Supervisor(const LaunchConfig& config, std::function<void(const std::string&)> show_table,
                       double table_period_s)
    : config_(config), hang_watch_(config.hang_timeout_s), show_table_(std::move(show_table)),
      table_period_us_(static_cast<std::int64_t>(table_period_s * 1e6)) {
  std::filesystem::create_directories(config_.log_dir);
  const RestartPolicy policy(config_.restart_delay_s, config_.max_restarts, config_.restart_window_s);
  for (const auto& p : config_.processes) running_.push_back({p, -1, policy});
  if (config_.record) {
    const auto folder = std::filesystem::path(config_.record_file).parent_path();
    std::filesystem::create_directories(folder.empty() ? "." : folder);
    LaunchedProcess logger{"lcm-logger", {"lcm-logger", "-q", "-c", config_.record_channels, config_.record_file},
                           true, false, "lcm-logger", true};
    running_.insert(running_.begin(), {logger, -1, policy});
  }
}

Supervisor::~Supervisor() { stopAll(); }

void Supervisor::attach(Bus& bus) {
  bus.subscribe(channels::kProcessStatus, [this](const void* data, int size) {
    ++counters_.received;
    process_status_t msg;
    if (decodeMessage(msg, data, size)) {
      hang_watch_.reported(msg.name, steadyClockMicros());
      board_.update(msg, steadyClockMicros());
    } else {
      ++counters_.rejected;
    }
  });
}

std::string Supervisor::logOf(const Running& r) const {
  return (std::filesystem::path(config_.log_dir) / (r.spec.name + ".log")).string();
}

void Supervisor::start(Running& r) {
  if (r.spec.recorder) {
    // A new file each start: lcm-logger refuses one that is there, and a restart must not empty it.
    r.spec.command.back() = freshRecordingPath(config_.record_file, [](const std::string& p) { return fs::exists(p); });
  }
  std::error_code no_log_yet;
  r.log_start = fs::file_size(logOf(r), no_log_yet);
  if (no_log_yet) r.log_start = 0;
  r.pid = spawn(r.spec.command, config_.root, logOf(r));
  ++r.starts;
  hang_watch_.started(r.spec.status_name);
  spdlog::info("{} started (pid {}{})", r.spec.name, r.pid, r.starts > 1 ? ", again" : "");
  if (r.spec.recorder) spdlog::info("recording into {}", r.spec.command.back());
}

void Supervisor::onExit(pid_t pid, int status, std::int64_t now) {
  for (auto& r : running_) {
    if (r.pid != pid) continue;
    r.pid = -1;
    const ProcessEnd end = classifyEnd(status, hang_watch_.hasReported(r.spec.status_name));
    if (r.spec.recorder && end != ProcessEnd::clean) {
      const auto said = lastLinesOf(logOf(r), 1, r.log_start);
      const std::uintmax_t free_bytes = freeBytesBeside(r.spec.command.back());
      spdlog::error("recording stopped: lcm-logger {} ({}; {} KB free on its disk); the stack goes on", describe(status),
                    said.empty() ? "no word in its log" : said.front(), free_bytes / 1024);
      if (free_bytes < kFullDiskBytes) {
        spdlog::error("the disk of {} is full: no more recording until poleguard_launch is started again", r.spec.command.back());
        continue;
      }
    }
    if (end == ProcessEnd::refused && !r.spec.recorder) {
      spdlog::error("{} {} before it ran: a config or usage error, not restarted; stopping the stack", r.spec.name,
                    describe(status));
      showLogEnd(logOf(r), r.log_start);
      failed_ = true;
    } else if (!r.spec.restart) {
      spdlog::warn("{} {}; not restarted (restart: false)", r.spec.name, describe(status));
    } else if ((r.restart_at_us = r.policy.onExit(now)) < 0) {
      spdlog::error("{} {}; it crashed {} times within {:.0f} s: left down", r.spec.name, describe(status),
                    config_.max_restarts, config_.restart_window_s);
    } else {
      spdlog::warn("{} {}; restarting in {:.1f} s ({})", r.spec.name, describe(status), config_.restart_delay_s,
                   r.spec.recorder ? "into a new file" : "the base stops meanwhile");
    }
  }
}

void Supervisor::startStack() {
  started_ = true;
  for (auto& r : running_) {
    start(r);
    if (!r.spec.once) continue;
    int status = 0;
    while (waitpid(r.pid, &status, 0) < 0 && errno == EINTR) {
    }
    r.pid = -1;
    if (!(WIFEXITED(status) && WEXITSTATUS(status) == 0)) {
      spdlog::error("{} {}; the stack is not started", r.spec.name, describe(status));
      showLogEnd(logOf(r), r.log_start);
      failed_ = true;
      return;
    }
    spdlog::info("{} done", r.spec.name);
  }
}

void Supervisor::superviseStack(std::int64_t now) {
  // Every child that ended since the last tick.
  for (int status = 0;;) {
    const pid_t pid = waitpid(-1, &status, WNOHANG);
    if (pid <= 0) break;
    onExit(pid, status, now);
  }
  if (failed_) return;
  for (auto& r : running_)
    if (r.pid < 0 && r.restart_at_us >= 0 && now >= r.restart_at_us) {
      r.restart_at_us = -1;
      try {
        start(r);
      } catch (const std::exception& e) {
        spdlog::error("{} cannot be restarted: {}; stopping the stack", r.spec.name, e.what());
        failed_ = true;
        return;
      }
    }
  for (auto& r : running_)
    if (r.pid > 0 && !r.spec.once && hang_watch_.hung(r.spec.status_name, now)) {
      spdlog::error("{} sent no {} for {:.1f} s: hung; killing it (the base stops meanwhile)", r.spec.name,
                    channels::kProcessStatus, hang_watch_.silentS(r.spec.status_name, now));
      hang_watch_.started(r.spec.status_name);  // killed once; watched again when it reports after its restart
      kill(r.pid, SIGKILL);
    }
}

void Supervisor::tick(std::int64_t) {
  if (failed_) return;
  if (!started_) {
    try {
      startStack();
    } catch (const std::exception& e) {
      spdlog::error("the stack cannot be started: {}", e.what());
      failed_ = true;
    }
    return;
  }
  const std::int64_t now = steadyClockMicros();
  superviseStack(now);
  if (show_table_ && now - table_shown_us_ >= table_period_us_) {
    table_shown_us_ = now;
    show_table_(statusTable(now));
  }
}

std::string Supervisor::statusTable(std::int64_t now_us) const {
  std::vector<std::string> headers{"PROCESS", "RUN", "PID", "RESTARTS"};
  for (const auto& column : statusColumns()) headers.push_back(column);
  std::vector<std::vector<std::string>> rows;
  for (const auto& r : running_) {
    std::string run = r.pid > 0                 ? "running"
                      : r.restart_at_us >= 0    ? "restarting"
                      : r.spec.once && r.starts ? "done"
                      : r.starts == 0           ? "not started"
                                                : "down";
    std::vector<std::string> row{r.spec.name, run, r.pid > 0 ? std::to_string(r.pid) : "-",
                                 std::to_string(std::max(0, r.starts - 1))};
    for (auto& cell : board_.cells(r.spec.status_name, now_us)) row.push_back(std::move(cell));
    rows.push_back(std::move(row));
  }
  return formatTable(headers, rows);
}

void Supervisor::finish(std::int64_t) {
  spdlog::info("stopping");
  stopAll();
}

void Supervisor::stopAll() {
  for (auto it = running_.rbegin(); it != running_.rend(); ++it)
    if (it->pid > 0) kill(it->pid, it->spec.recorder ? SIGINT : SIGTERM);
  const std::int64_t give_up = steadyClockMicros() + static_cast<std::int64_t>(config_.stop_timeout_s * 1e6);
  int left = 0;
  do {
    left = 0;
    for (auto& r : running_) {
      if (r.pid <= 0) continue;
      int status = 0;
      const pid_t ended = waitpid(r.pid, &status, WNOHANG);
      if (ended == r.pid || (ended < 0 && errno == ECHILD)) {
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
      r.pid = -1;
    }
}

}  // namespace poleguard
