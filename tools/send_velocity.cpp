// poleguard_send_velocity: publishes a constant VELOCITY_COMMAND at a fixed rate, signed with the
// bus key, for tests and for trying a base by hand. For fault tests it can also forge: unsigned,
// signed with a key of its own, or with a utime shifted or fixed.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/velocity_command_t.hpp"
#include "signing_mode.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"Publish a constant velocity command"};
  poleguard::standardFlags(app);
  double linear = 0.0, angular = 0.0, rate_hz = 20.0, duration_s = 1.0, utime_offset_s = 0.0;
  std::string lcm_url;
  SigningOptions signing;
  std::optional<std::int64_t> fixed_utime;
  app.add_option("--linear", linear, "m/s");
  app.add_option("--angular", angular, "rad/s, positive left");
  app.add_option("--rate", rate_hz, "messages per second")->check(CLI::Range(0.1, 5000.0));
  app.add_option("--duration", duration_s, "seconds")->check(CLI::Range(0.0, 3600.0));
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  signing.addTo(app, "send_velocity");
  app.add_option("--utime-offset-s", utime_offset_s, "shift each command's utime from now by this much (stale or future)");
  app.add_option("--fixed-utime", fixed_utime, "give every command this utime");
  CLI11_PARSE(app, argc, argv);
  try {
    std::optional<auth::Signer> signer = signing.signer();
    auto lcm = openLcm(lcm_url);
    installStopSignalHandlers();
    const auto period = std::chrono::duration<double>(1.0 / rate_hz);
    const auto start = std::chrono::steady_clock::now();
    const auto end = start + std::chrono::duration<double>(duration_s);
    std::int64_t seq = 0;
    for (auto next = start; std::chrono::steady_clock::now() < end && !stopRequested(); next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period)) {
      velocity_command_t msg{};
      const std::int64_t now = wallClockMicros();
      msg.utime = fixed_utime ? *fixed_utime : now + static_cast<std::int64_t>(utime_offset_s * 1e6);
      msg.seq = seq++;
      msg.linear_mps = static_cast<float>(linear);
      msg.angular_radps = static_cast<float>(angular);
      msg.reason = velocity_command_t::REASON_CRUISE;
      msg.reason_text = "poleguard_send_velocity";
      if (signer) signer->sign(msg, now);
      lcm->publish(channels::kVelocityCommand, &msg);
      std::this_thread::sleep_until(next + std::chrono::duration_cast<std::chrono::steady_clock::duration>(period));
    }
    std::printf("sent %lld commands (%s)\n", static_cast<long long>(seq), signing.sign.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poleguard_send_velocity: %s\n", e.what());
    return 2;
  }
}
