// poleguard_send_velocity: publishes a constant VELOCITY_COMMAND at a fixed rate, for tests and
// for trying a base by hand.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <thread>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/velocity_command_t.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"Publish a constant velocity command"};
  double linear = 0.0, angular = 0.0, rate_hz = 20.0, duration_s = 1.0;
  std::string lcm_url;
  app.add_option("--linear", linear, "m/s");
  app.add_option("--angular", angular, "rad/s, positive left");
  app.add_option("--rate", rate_hz, "messages per second")->check(CLI::Range(0.1, 1000.0));
  app.add_option("--duration", duration_s, "seconds")->check(CLI::Range(0.0, 3600.0));
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  CLI11_PARSE(app, argc, argv);
  try {
    auto lcm = openLcm(lcm_url);
    installStopSignalHandlers();
    const auto period = std::chrono::duration<double>(1.0 / rate_hz);
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
    std::int64_t seq = 0;
    while (std::chrono::steady_clock::now() < end && !stopRequested()) {
      velocity_command_t msg{};
      msg.utime = wallClockMicros();
      msg.seq = seq++;
      msg.linear_mps = static_cast<float>(linear);
      msg.angular_radps = static_cast<float>(angular);
      msg.reason = velocity_command_t::REASON_CRUISE;
      msg.reason_text = "poleguard_send_velocity";
      lcm->publish(channels::kVelocityCommand, &msg);
      std::this_thread::sleep_for(period);
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poleguard_send_velocity: %s\n", e.what());
    return 2;
  }
}
