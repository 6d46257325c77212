#pragma once
// What runProcess (process_shell.hpp) runs: a process's behaviour between the bus and its core. A node
// subscribes its inputs when attached, publishes from its handlers and its tick, and goes by the
// bus's clock, so that the same node runs live on LCM and in replay on a log (bus.hpp). No LCM here.
#include <cstdint>
#include <string>

#include "poleguard/common/bus.hpp"
#include "poleguard/common/process_counters.hpp"

namespace poleguard {

class ProcessNode {
 public:
  virtual ~ProcessNode() = default;
  // Subscribes the node's inputs on `bus`, on which it also publishes, for as long as it runs.
  virtual void attach(Bus& bus) = 0;
  // After every delivery, and at least every tickPeriodMs() while nothing arrives.
  virtual void tick(std::int64_t now_us) { (void)now_us; }
  virtual int tickPeriodMs() const { return 100; }
  // PROCESS_STATUS: what the node is doing and its counts.
  virtual std::string state(std::int64_t now_us) const = 0;
  virtual ProcessCounters counters() const = 0;
  // Its last words on the bus as the process stops (the controller's stop), and what it logs.
  virtual void finish(std::int64_t now_us) { (void)now_us; }
  // A node that ends of itself (the simulator after its duration) says so; and what the process
  // then exits with.
  virtual bool done() const { return false; }
  virtual int exitCode() const { return 0; }
};

}  // namespace poleguard
