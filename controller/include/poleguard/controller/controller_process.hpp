#pragma once
// poleguard_controller as a node on a bus (process_node.hpp): OBSTACLE_GRID, DEPTH_VALIDITY and
// BASE_STATE in; VELOCITY_COMMAND (signed) and LOCAL_MAP out. Live on LCM or in replay on a log.
#include <functional>
#include <optional>
#include <string>

#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/process_node.hpp"
#include "poleguard/controller/controller_node.hpp"

namespace poleguard {

class ControllerProcess : public ProcessNode {
 public:
  // What a malformed or dropped input is reported to; by default a rate-limited warning.
  using ProblemReport = std::function<void(const std::string&)>;
  // With `request_verifier`, VELOCITY_REQUEST and GOAL are heard (guard and goal mode follow them)
  // when their MAC is right.
  ControllerProcess(const ControllerConfig& config, auth::Signer signer, ProblemReport report = {},
                    std::optional<auth::Verifier> request_verifier = std::nullopt);

  void attach(Bus& bus) override;
  // Publishes the command due (one per frame, or a stale stop) and LOCAL_MAP when due.
  void tick(std::int64_t now_us) override;
  int tickPeriodMs() const override { return tick_period_ms_; }
  std::string state(std::int64_t now_us) const override { return node_.state(node_.now(now_us)); }
  ProcessCounters counters() const override;
  // Leaves the robot a stop.
  void finish(std::int64_t now_us) override;

 private:
  using Input = void (ControllerNode::*)(const void*, int, std::int64_t, std::string*);
  void take(Input input, const void* data, int size);
  // VELOCITY_REQUEST and GOAL: taken by the node only when their MAC is right.
  template <typename Message>
  void takeSigned(const char* channel, Input input, const void* data, int size);
  // Signed on the node's clock (the simulated one in lockstep), which the base checks it against.
  void publishCommand(velocity_command_t& command, std::int64_t bus_now_us);

  ControllerNode node_;
  auth::Signer signer_;
  ProblemReport report_;
  std::optional<auth::Verifier> request_verifier_;
  std::int64_t unauthenticated_ = 0, lost_ = 0;  // requests refused for their MAC, and lost (seq gaps)
  int tick_period_ms_;
  Bus* bus_ = nullptr;
};

}  // namespace poleguard
