#pragma once
// poleguard_launch's supervisor as a node on a bus (process_node.hpp): starts the stack of a launch
// config (resolved: launch_config.hpp) in its root, writes each process's output to its log, restarts
// what crashes, optionally records the bus with lcm-logger (a new file each start), and as the
// process stops, stops everything: SIGTERM in reverse order, SIGKILL after stop_timeout_s.
// Children never outlive it: they get SIGTERM when it dies (the parent-death signal), and its
// destructor stops whatever still runs, on every way out. A process that refuses to run (a config
// error: classifyEnd) is not restarted: its log's last lines are printed and the stack is stopped
// (exit 2); so is a restart that cannot be made. A process that stops sending PROCESS_STATUS for
// hang_timeout_s (frozen, deadlocked, SIGSTOPped) is killed and restarted like one that crashed.
// lcm-logger's end is said and never stops the stack; on a full disk (under 1 MB free) it is not
// restarted, elsewhere restarted into a new file. While a process is down the
// robot stops by itself: base_driver halts the base 200 ms after the last command's frame, and the
// Pioneer's own watchdog halts it 2 s after base_driver.
#include <sys/types.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "poleguard/common/process_node.hpp"
#include "poleguard/common/status_board.hpp"
#include "poleguard/launch/launch_config.hpp"

namespace poleguard {

class Supervisor : public ProcessNode {
 public:
  // Makes the log folder (and the recording's). Throws std::runtime_error naming what it cannot.
  // `show_table`, when given, gets the status table every `table_period_s`.
  explicit Supervisor(const LaunchConfig& config, std::function<void(const std::string&)> show_table = {},
                      double table_period_s = 1.0);
  ~Supervisor() override;
  Supervisor(const Supervisor&) = delete;
  Supervisor& operator=(const Supervisor&) = delete;

  // Listens to PROCESS_STATUS, for the hang watch.
  void attach(Bus& bus) override;
  // The first tick starts the stack (a `once` process run to its end first; one that fails throws,
  // naming its log); later ones reap, restart when due, and kill what hangs.
  void tick(std::int64_t now_us) override;
  int tickPeriodMs() const override { return 20; }
  std::string state(std::int64_t) const override { return started_ ? "supervising" : "starting"; }
  ProcessCounters counters() const override { return counters_; }
  // Stops the stack: the sources last, so that the controller's STOP still reaches the base.
  void finish(std::int64_t now_us) override;
  // A process refused to run, or could not be restarted: the stack stops, and the launcher exits 2.
  bool done() const override { return failed_; }
  int exitCode() const override { return failed_ ? 2 : 0; }

  // The status table: each process as the launcher sees it (running, restarting, down; its pid and
  // restarts) and as it says (PROCESS_STATUS).
  std::string statusTable(std::int64_t now_us) const;

 private:
  struct Running {
    LaunchedProcess spec;
    pid_t pid = -1;
    RestartPolicy policy;
    std::int64_t restart_at_us = -1;  // when down and to be started again
    int starts = 0;
    std::uintmax_t log_start = 0;  // the log's size at its last start: what this run wrote follows
  };
  void start(Running& r);
  std::string logOf(const Running& r) const;
  void onExit(pid_t pid, int status, std::int64_t now);
  void stopAll();
  // What runs now: the first tick starts the stack, later ones watch it.
  void startStack();
  void superviseStack(std::int64_t now);

  LaunchConfig config_;
  std::vector<Running> running_;
  HangWatch hang_watch_;
  StatusBoard board_;
  bool started_ = false;
  bool failed_ = false;
  std::function<void(const std::string&)> show_table_;
  std::int64_t table_period_us_;
  std::int64_t table_shown_us_ = 0;
  ProcessCounters counters_;
};

}  // namespace poleguard
