// poleguard_launch: the stack from one YAML file (config/launch_sim.yaml, config/launch_robot.yaml),
// supervised until Ctrl-C (SIGINT) or SIGTERM (supervisor.hpp says how).
#include <CLI/CLI.hpp>

#include "poleguard/common/process_shell.hpp"
#include "poleguard/launch/supervisor.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"poleguard launch: the whole stack from one config, restarted when it crashes"};
  std::string config_path;
  bool record = false;
  app.add_option("config", config_path, "launch YAML (config/launch_sim.yaml or config/launch_robot.yaml)")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_flag("--record", record, "record the bus with lcm-logger (as record.enabled)");
  CLI11_PARSE(app, argc, argv);
  return exitCodeOf([&] {
    LaunchConfig config = loadLaunchConfig(ConfigReader::fromFile(config_path));
    if (record) config.record = true;
    Supervisor supervisor(config);
    LcmBus bus("");
    return runProcess("launch", supervisor, bus);
  });
}
