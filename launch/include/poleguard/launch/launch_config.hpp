#pragma once
// poleguard_launch's config (one YAML file for the whole stack) and its restart policy.
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "poleguard/common/config_reader.hpp"

namespace poleguard {

struct LaunchedProcess {
  std::string name;
  std::vector<std::string> command;  // argv; it runs in the config's root, so relative paths are from there
  bool restart = true;               // start it again when it dies
  bool once = false;                 // run to completion (exit 0) before starting the next; never restarted
  std::string status_name;           // the name it reports in PROCESS_STATUS (default: name)
  bool recorder = false;             // lcm-logger: its end is said, and never stops the stack
};

struct LaunchConfig {
  std::vector<LaunchedProcess> processes;  // started in this order, stopped in the reverse
  // The folder the processes run in, from which relative paths (programs, their arguments, log_dir,
  // record.file) are taken; itself relative to the launch file's folder.
  std::string root = ".";
  std::string log_dir = "out/launch";      // <log_dir>/<name>.log: each process's stdout and stderr
  bool record = false;                     // lcm-logger into record_file (a new file each start)
  std::string record_file = "${log_dir}/bus.lcmlog";
  std::string record_channels = ".*";
  double restart_delay_s = 1.0;
  int max_restarts = 5;                    // within restart_window_s; then it stays down
  double restart_window_s = 60.0;
  double stop_timeout_s = 3.0;             // SIGTERM, then SIGKILL after this long
  // A process that has reported PROCESS_STATUS and then sends none for this long is hung (frozen,
  // deadlocked, SIGSTOPped): it is killed and restarted. 0: never.
  double hang_timeout_s = 3.0;
};

// Throws ConfigError naming the key. Paths are left as written (resolveLaunchPaths).
LaunchConfig loadLaunchConfig(ConfigReader reader);

// The config's paths made absolute: root from `launch_file_dir`; log_dir (or `log_dir_override`,
// taken from the working directory, when not empty), record_file and programs named with a '/' from
// root. "${log_dir}" in an argument or in record_file is the log folder; "${HOME}" in root, log_dir or
// record_file is $HOME (a ConfigError if it is not set).
void resolveLaunchPaths(LaunchConfig& config, const std::filesystem::path& launch_file_dir,
                        const std::string& log_dir_override = "");

// The launch file read and resolved: loadLaunchConfig, then resolveLaunchPaths. Throws ConfigError.
LaunchConfig loadLaunchFile(const std::string& path, const std::string& log_dir_override = "");

// What keeps a resolved config from starting, one line each: a program that is not there or not
// executable (a name without '/' is looked up in PATH), a YAML file a command names that is missing or
// is not YAML; not those in the log folder or named by a process run `once` (they write them, as
// calibration its plane). Empty: it can start.
std::vector<std::string> launchProblems(const LaunchConfig& config);

// How a process ended. It refused to run when it exited 2 (a bad config or flag: exitCodeOf), with a
// usage error of CLI11 (100 to 125) or could not be run (126, 127) before it ever reported
// PROCESS_STATUS: starting it again changes nothing. Any other end is a crash (restarted), or clean.
enum class ProcessEnd { clean, refused, crashed };
ProcessEnd classifyEnd(int wait_status, bool reported_since_start);

// `path` if nothing is there, else the first of <stem>-1<ext>, <stem>-2<ext>, ... that is free:
// a recording never overwrites one.
std::string freshRecordingPath(const std::string& path,
                               const std::function<bool(const std::string&)>& exists);

// The last `lines` lines of a text file from byte `from` on (fewer if it is shorter; empty if it
// cannot be read).
std::vector<std::string> lastLinesOf(const std::string& path, std::size_t lines, std::uintmax_t from = 0);

// Whether a process that died at `now_us` is started again, and when.
class RestartPolicy {
 public:
  RestartPolicy(double delay_s, int max_restarts, double window_s)
      : delay_us_(static_cast<std::int64_t>(delay_s * 1e6)), max_(max_restarts),
        window_us_(static_cast<std::int64_t>(window_s * 1e6)) {}
  // The time to restart at, or -1 if it has crashed too often.
  std::int64_t onExit(std::int64_t now_us);
  int restarts() const { return static_cast<int>(recent_.size()); }

 private:
  std::int64_t delay_us_;
  int max_;
  std::int64_t window_us_;
  std::deque<std::int64_t> recent_;
};

// Which processes have stopped reporting. A process is watched once it has sent its first
// PROCESS_STATUS after its (re)start; one that never reports (lcm-logger) is never taken as hung.
class HangWatch {
 public:
  explicit HangWatch(double timeout_s) : timeout_us_(static_cast<std::int64_t>(timeout_s * 1e6)) {}
  void started(const std::string& status_name) { last_report_us_.erase(status_name); }
  void reported(const std::string& status_name, std::int64_t now_us) { last_report_us_[status_name] = now_us; }
  // True if `status_name` reported since its start and then not for the timeout.
  bool hasReported(const std::string& status_name) const { return last_report_us_.count(status_name) > 0; }
  bool hung(const std::string& status_name, std::int64_t now_us) const {
    const auto it = last_report_us_.find(status_name);
    return timeout_us_ > 0 && it != last_report_us_.end() && now_us - it->second > timeout_us_;
  }
  // How long since its last report, in seconds (0 if none).
  double silentS(const std::string& status_name, std::int64_t now_us) const {
    const auto it = last_report_us_.find(status_name);
    return it == last_report_us_.end() ? 0.0 : (now_us - it->second) * 1e-6;
  }

 private:
  std::int64_t timeout_us_;
  std::map<std::string, std::int64_t> last_report_us_;
};

}  // namespace poleguard
