// poleguard_base_driver: VELOCITY_COMMAND in, P2OS to the Pioneer (serial port or TCP), BASE_STATE out.
#include <CLI/CLI.hpp>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/base_driver/base_driver_process.hpp"
#include "poleguard/common/process_shell.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"poleguard base driver: velocity commands to a Pioneer over P2OS"};
  poleguard::standardFlags(app);
  std::string config_path, serial, tcp, lcm_url, key_file;
  int baud = 0;
  app.add_option("-c,--config", config_path, "base_driver YAML config")->check(CLI::ExistingFile);
  app.add_option("--serial", serial, "serial port, e.g. /dev/ttyUSB0 (overrides the config)");
  app.add_option("--baud", baud, "serial speed with --serial: 9600 (older controllers) or 115200 (ARCOS)")
      ->default_str("the config's (9600)");
  app.add_option("--tcp", tcp, "host:port of a MobileSim-compatible server (overrides the config)");
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  app.add_option("--key-file", key_file, "bus key (overrides the config; default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
  CLI11_PARSE(app, argc, argv);
  return exitCodeOf([&] {
    BaseDriverConfig config = config_path.empty() ? loadBaseDriverConfig(ConfigReader::fromString("{}"))
                                                  : loadBaseDriverConfigFile(config_path);
    if (!lcm_url.empty()) config.lcm_url = lcm_url;
    if (!key_file.empty()) config.auth.key_file = key_file;
    BaseDriverProcess base(config, endpointOf(config, serial, baud, tcp));
    LcmBus bus(config.lcm_url, {}, /*drain_queues=*/true);  // the link acts on the newest command
    return runProcess("base_driver", base, bus);
  });
}
