// poleguard_controller: OBSTACLE_GRID, DEPTH_VALIDITY and BASE_STATE in, VELOCITY_COMMAND out.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/controller/controller_process.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"poleguard controller: obstacle grids and validity ratios to velocity commands"};
  poleguard::standardFlags(app);
  std::string config_path, lcm_url, profile, key_file, mode, clock;
  app.add_option("-c,--config", config_path, "controller YAML config")->check(CLI::ExistingFile);
  app.add_option("--profile", profile, "speed profile: normal or high_speed (overrides the config's)");
  app.add_option("--mode", mode,
                 "wander (the paper's law drives), guard (VELOCITY_REQUEST drives, made safe) or goal (to GOAL's point, "
                 "status on GOAL_STATUS); overrides the config's")
      ->check(CLI::IsMember({"wander", "guard", "goal"}));
  app.add_option("--clock", clock,
                 "wall (the host's) or message (the inputs' utime: a lockstep simulation or a --lockstep replay runs the "
                 "same at any speed); overrides the config's clock")
      ->check(CLI::IsMember({"wall", "message"}));
  app.add_option("--lcm-url", lcm_url, "LCM URL (overrides the config and LCM_DEFAULT_URL)");
  app.add_option("--key-file", key_file, "bus key (overrides the config; default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
  CLI11_PARSE(app, argc, argv);
  return exitCodeOf([&] {
    ControllerConfig config = loadControllerConfig(
        config_path.empty() ? ConfigReader::fromString("{}") : ConfigReader::fromFile(config_path), profile, mode);
    if (!lcm_url.empty()) config.lcm_url = lcm_url;
    if (!key_file.empty()) config.auth.key_file = key_file;
    if (!clock.empty()) config.message_clock = clock == "message";
    const auth::Key key = auth::readKeyFile(config.auth.resolvedKeyPath());
    auth::Signer signer(key, "controller", wallClockMicros());
    spdlog::info("mode {}, profile {}: {:.2f} m/s, {:.2f} rad/s", config.law.mode == ControlMode::kGuard ? "guard" : config.law.mode == ControlMode::kGoal ? "goal" : "wander", config.profile, config.law.max_linear_mps,
                 config.law.max_angular_radps);
    LcmBus bus(config.lcm_url);
    ControllerProcess controller(config, std::move(signer), {}, auth::Verifier(key, config.auth.window));
    return runProcess("controller", controller, bus, config.status_period_s);
  });
}
