// poleguard_detector: DEPTH (+ GROUND_PLANE) in, OBSTACLE_GRID and DEPTH_VALIDITY out, one of each per frame.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/detector/detector_process.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"poleguard detector: depth frames to obstacle grids and validity ratios"};
  poleguard::standardFlags(app);
  std::string config_path, plane_path, lcm_url, key_file;
  bool plane_from_bus = false, plane_path_given = false;
  app.add_option("-c,--config", config_path, "detector YAML config (defaults apply to missing keys)")->check(CLI::ExistingFile);
  app.add_option("-p,--plane", plane_path, "plane file from poleguard_calibrate (overrides the config's plane_file; \"\": none)")
      ->each([&](const std::string&) { plane_path_given = true; });
  app.add_flag("--plane-from-bus", plane_from_bus,
               "also take GROUND_PLANE from the bus, signed with the bus key (without a plane file: wait for one)");
  app.add_option("--key-file", key_file, "bus key for --plane-from-bus (default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
  app.add_option("--lcm-url", lcm_url, "LCM URL (overrides the config and LCM_DEFAULT_URL)");
  CLI11_PARSE(app, argc, argv);
  return exitCodeOf([&] {
    DetectorConfig config = config_path.empty() ? loadDetectorConfig(ConfigReader::fromString("{}"))
                                                : loadDetectorConfigFile(config_path);
    if (plane_path_given) config.plane_file = plane_path;
    if (!lcm_url.empty()) config.lcm_url = lcm_url;
    if (plane_from_bus) config.plane_from_bus = true;
    if (!key_file.empty()) config.auth.key_file = key_file;
    DetectorProcess detector(config);
    spdlog::info("vector path: {}", toString(ObstacleDetector::bestVectorPath()));
    keepFreedMemoryForFrames();
    // DEPTH on a bus of its own (depth_lcm_url), when set: its 614 KB frames then reach only the
    // processes that want them, not every LCM process on the host.
    LcmBus bus(config.lcm_url, {{channels::kDepth, config.depth_lcm_url}});
    return runProcess("detector", detector, bus, config.status_period_s);
  });
}
