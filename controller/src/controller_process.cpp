#include "poleguard/controller/controller_process.hpp"

#include <algorithm>
#include <memory>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/process_shell.hpp"

namespace poleguard {

ControllerProcess::ControllerProcess(const ControllerConfig& config, auth::Signer signer, ProblemReport report,
                                     std::optional<auth::Verifier> request_verifier)
    : node_(config),
      signer_(std::move(signer)),
      report_(std::move(report)),
      request_verifier_(std::move(request_verifier)),
      tick_period_ms_(std::max(1, static_cast<int>(config.stale_check_period_s * 1000))) {
  if (!report_) {
    auto limiter = std::make_shared<WarningLimiter>();
    report_ = [limiter](const std::string& problem) { warnLimited(*limiter, problem); };
  }
}

void ControllerProcess::attach(Bus& bus) {
  bus_ = &bus;
  bus.subscribe(channels::kObstacleGrid, [this](const void* d, int n) { take(&ControllerNode::onGrid, d, n); });
  bus.subscribe(channels::kDepthValidity, [this](const void* d, int n) { take(&ControllerNode::onValidity, d, n); });
  bus.subscribe(channels::kBaseState, [this](const void* d, int n) { take(&ControllerNode::onBaseState, d, n); });
  if (request_verifier_) {
    bus.subscribe(channels::kVelocityRequest, [this](const void* d, int n) {
      takeSigned<velocity_request_t>(channels::kVelocityRequest, &ControllerNode::onRequest, d, n);
    });
    bus.subscribe(channels::kGoal,
                  [this](const void* d, int n) { takeSigned<goal_t>(channels::kGoal, &ControllerNode::onGoal, d, n); });
  }
}

template <typename Message>
void ControllerProcess::takeSigned(const char* channel, Input input, const void* data, int size) {
  Message msg;
  if (decodeMessage(msg, data, size)) {
    // Signed on the sender's clock; checked on the node's (the simulated one in lockstep).
    const auth::Check check = request_verifier_->verify(msg, data, size, node_.now(bus_->now()));
    lost_ += check.lost;
    if (!check.authentic()) {
      ++unauthenticated_;
      return report_(std::string(channel) + " of '" + msg.source + "' refused: it " + check.why);
    }
  }
  take(input, data, size);
}

ProcessCounters ControllerProcess::counters() const {
  ProcessCounters out = node_.counters();
  out.lost += lost_;
  out.received += unauthenticated_;
  out.rejected += unauthenticated_;
  return out;
}

void ControllerProcess::take(Input input, const void* data, int size) {
  std::string problem;
  (node_.*input)(data, size, bus_->now(), &problem);
  if (!problem.empty()) report_(problem);
}

void ControllerProcess::tick(std::int64_t now_us) {
  if (auto command = node_.poll(now_us)) publishCommand(*command, now_us);
  if (auto status = node_.goalStatusDue()) bus_->publish(channels::kGoalStatus, *status);
  if (auto map = node_.localMapDue(now_us)) bus_->publish(channels::kLocalMap, *map);
}

void ControllerProcess::publishCommand(velocity_command_t& command, std::int64_t bus_now_us) {
  signer_.sign(command, node_.now(bus_now_us));
  bus_->publish(channels::kVelocityCommand, command);
}

void ControllerProcess::finish(std::int64_t now_us) {
  velocity_command_t stop{};
  stop.reason = velocity_command_t::REASON_STOP;
  stop.reason_text = "controller stopping";
  publishCommand(stop, now_us);
}

}  // namespace poleguard
