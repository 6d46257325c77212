// poleguard_send_goal: a GOAL for the controller in goal mode (its odometry frame, as BASE_STATE's
// x, y, theta), signed with the bus key; with --wait, follows GOAL_STATUS until the goal is reached
// (exit 0) or blocked (exit 1, with the reason), or the wait runs out (exit 3).
//   poleguard_send_goal --x 2.0 --y 0.5 [--heading-deg 90] [--tolerance-m 0.25] [--wait 60]
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <thread>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/lcm_bus.hpp"
#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/goal_status_t.hpp"
#include "poleguard/goal_t.hpp"
#include "signing_mode.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"Send a goal to the controller in goal mode, and follow how it goes"};
  poleguard::standardFlags(app);
  double x = 0.0, y = 0.0, tolerance = 0.0, wait_s = 0.0;
  std::optional<double> heading_deg;
  std::int64_t seq = 0;
  std::string lcm_url;
  SigningOptions signing;
  app.add_option("--x", x, "the goal's x, odometry frame, metres")->required()->default_str("");
  app.add_option("--y", y, "the goal's y, odometry frame, metres")->required()->default_str("");
  app.add_option("--heading-deg", heading_deg, "turn to this heading there, degrees counter-clockwise from x");
  app.add_option("--tolerance-m", tolerance, "reached within this (0: the controller's)")->check(CLI::Range(0.0, 2.0));
  app.add_option("--seq", seq, "the goal's number (a new one each send)")->default_str("the time");
  app.add_option("--wait", wait_s, "follow GOAL_STATUS this many seconds (0: send and exit)")->check(CLI::Range(0.0, 3600.0));
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  signing.addTo(app, "send_goal");
  CLI11_PARSE(app, argc, argv);
  if (!std::isfinite(x) || !std::isfinite(y) || (heading_deg && !std::isfinite(*heading_deg))) {
    std::fprintf(stderr, "poleguard_send_goal: the goal must be finite\n");
    return 2;
  }
  try {
    std::optional<auth::Signer> signer = signing.signer();
    LcmBus bus(lcm_url);
    installStopSignalHandlers();
    goal_t goal{};
    goal.seq = seq != 0 ? seq : wallClockMicros();
    goal.source = signing.sender;
    goal.x_m = x;
    goal.y_m = y;
    goal.has_heading = heading_deg.has_value();
    goal.heading_rad = static_cast<float>(heading_deg.value_or(0.0) * M_PI / 180.0);
    goal.tolerance_m = static_cast<float>(tolerance);
    int outcome = 3;
    std::string last;
    int last_state = -1;
    std::chrono::steady_clock::time_point last_print{};
    bus.subscribe(channels::kGoalStatus, [&](const void* data, int size) {
      goal_status_t status;
      if (!decodeMessage(status, data, size)) return;  // malformed: not ours to follow
      const goal_status_t* s = &status;
      if (s->goal_seq != goal.seq || s->source != goal.source) return;
      const char* states[] = {"none", "active", "reached", "blocked"};
      char line[96];
      std::snprintf(line, sizeof line, "%s, %.2f m to go, %.0f %% of the way, %.1f s: ",
                    s->state >= 0 && s->state <= 3 ? states[s->state] : "?", s->distance_m, s->progress * 100.0, s->elapsed_s);
      const std::string text = line + s->reason;
      // A line a second while it goes, and at every change of state.
      const auto now = std::chrono::steady_clock::now();
      if (s->state != last_state || now - last_print >= std::chrono::seconds(1)) {
        std::printf("%s\n", text.c_str());
        std::fflush(stdout);
        last_print = now;
        last_state = s->state;
      }
      last = text;
      if (s->state == goal_status_t::STATE_REACHED) outcome = 0;
      if (s->state == goal_status_t::STATE_BLOCKED) outcome = 1;
    });
    // Sent three times, 0.1 s apart (the same seq is one goal): one lost datagram does not lose it.
    for (int i = 0; i < 3; ++i) {
      goal.utime = wallClockMicros();
      if (signer) signer->sign(goal, goal.utime);
      bus.publish(channels::kGoal, goal);
      bus.deliver(100);
    }
    std::printf("sent goal %lld (%.2f, %.2f)%s\n", static_cast<long long>(goal.seq), x, y, signer ? "" : " unsigned");
    if (wait_s <= 0.0) return 0;
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
    while (outcome == 3 && !stopRequested() && std::chrono::steady_clock::now() < end) bus.deliver(100);
    if (outcome == 3) std::printf("no end within %.0f s (last: %s)\n", wait_s, last.empty() ? "no GOAL_STATUS heard" : last.c_str());
    return outcome;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poleguard_send_goal: %s\n", e.what());
    return 2;
  }
}
