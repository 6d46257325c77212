// poleguard_sensor_driver: the Kinect (libfreenect, or a fakenect dump) to DEPTH.
#include <CLI/CLI.hpp>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/sensor_driver/kinect_process.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"poleguard sensor driver: Kinect depth frames to DEPTH"};
  poleguard::standardFlags(app);
  std::string config_path, lcm_url;
  app.add_option("-c,--config", config_path, "sensor_driver YAML config")->check(CLI::ExistingFile);
  app.add_option("--lcm-url", lcm_url, "LCM URL (overrides the config)");
  CLI11_PARSE(app, argc, argv);
  return exitCodeOf([&] {
    SensorDriverConfig config = loadSensorDriverConfig(config_path.empty() ? ConfigReader::fromString("{}")
                                                                          : ConfigReader::fromFile(config_path));
    if (!lcm_url.empty()) config.lcm_url = lcm_url;
    keepFreedMemoryForFrames();
    LcmBus bus(config.lcm_url);
    KinectProcess kinect(config);
    return runProcess("sensor_driver", kinect, bus);
  });
}
