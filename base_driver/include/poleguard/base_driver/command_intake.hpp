#pragma once
// Which VELOCITY_COMMANDs a base (base_driver, or the simulator standing in for it) acts on. A
// command must decode, carry a valid MAC from the bus key, be signed within the window around the
// base's clock, be newer than its sender's last, hold velocities a base could mean, and be fresh by
// its own utime (the capture time of its source frame, not its arrival): at most max_age_s old and
// not from the future. A stop is obeyed whatever its age. Time is an argument: the clock utimes are
// read on (the wall clock on a robot, the simulated clock in lockstep).
#include <cstdint>
#include <optional>
#include <string>

#include "poleguard/common/message_auth.hpp"

namespace poleguard {

struct CommandIntakeParams {
  double max_age_s = 0.2;   // older by its utime: never acted on (DESIGN: stop within 250 ms)
  double max_skew_s = 0.1;  // a utime this far in the future is still taken as now (two hosts' clocks)
  auth::Window window;      // for the MAC's sent_utime
};
// A base's intake (base_driver's, the simulator's when it is the base): commands older than the
// base's command timeout are never acted on; the skew and the MAC window are the bus's.
inline CommandIntakeParams intakeParamsFor(double command_timeout_s, const auth::Settings& auth) {
  CommandIntakeParams params;
  params.max_age_s = command_timeout_s;
  params.max_skew_s = auth.window.max_skew_s;
  params.window = auth.window;
  return params;
}

struct AcceptedCommand {
  double linear_mps = 0.0, angular_radps = 0.0;
  std::int64_t utime = 0;
  std::int64_t age_us = 0;  // now - utime, at least 0
  bool stop = false;        // zero velocities
  std::string sender;
};

enum class IntakeOutcome {
  kAccepted,
  kDropped,   // authentic but not to be acted on: stale (by its frame or its signature), older than the newest
  kRejected,  // malformed, unauthenticated, replayed, from the future, absurd
};

struct IntakeResult {
  IntakeOutcome outcome = IntakeOutcome::kRejected;
  std::optional<AcceptedCommand> command;  // when accepted
  std::string why;                         // when not
  std::int64_t lost = 0;                   // of the sender's messages, skipped before this one
};

class CommandIntake {
 public:
  static constexpr double kAbsurdLinearMps = 10.0;
  static constexpr double kAbsurdAngularRadps = 50.0;

  CommandIntake(const auth::Key& key, CommandIntakeParams params) : params_(params), verifier_(key, params.window) {}

  // One VELOCITY_COMMAND payload as received. Never throws.
  IntakeResult onMessage(const void* data, int size, std::int64_t now_us);

 private:
  CommandIntakeParams params_;
  auth::Verifier verifier_;
  std::optional<std::int64_t> newest_utime_;
};

}  // namespace poleguard
