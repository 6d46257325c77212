#pragma once
// poleguard_launch's supervisor as a node on a bus (process_node.hpp): starts the stack of a launch
// config, writes each process's output to its log, restarts what crashes, optionally records the bus
// with lcm-logger, and as the process stops, stops everything: SIGTERM in reverse order, SIGKILL
// after stop_timeout_s. A process that stops sending PROCESS_STATUS for hang_timeout_s (frozen,
// deadlocked, SIGSTOPped) is killed and restarted like one that crashed. While a process is down
// the robot stops by itself: base_driver halts the base 200 ms after the last command's frame, and
// the Pioneer's own watchdog halts it 2 s after base_driver.
#include <sys/types.h>

#include <cstdint>
#include <string>
#include <vector>

#include "poleguard/common/process_node.hpp"
#include "poleguard/launch/launch_config.hpp"

namespace poleguard {

class Supervisor : public ProcessNode {
 public:
  // Makes the log folder (and the recording's). Throws std::runtime_error naming what it cannot.
  explicit Supervisor(const LaunchConfig& config);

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

 private:
  struct Running {
    LaunchedProcess spec;
    pid_t pid = -1;
    RestartPolicy policy;
    std::int64_t restart_at_us = -1;  // when down and to be started again
    int starts = 0;
  };
  void start(Running& r);
  std::string logOf(const Running& r) const;
  void onExit(pid_t pid, int status, std::int64_t now);

  LaunchConfig config_;
  std::vector<Running> running_;
  HangWatch hang_watch_;
  bool started_ = false;
  ProcessCounters counters_;
};

}  // namespace poleguard
