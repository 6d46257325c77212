// poleguard_calibrate: fits the floor from DEPTH frames (live, or from files) and writes the plane
// file the detector loads. It refuses an implausible fit and says why.
#include <CLI/CLI.hpp>

#include "calibrate_run.hpp"
#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/process_shell.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"poleguard calibration: fit the floor plane and write the plane file"};
  poleguard::standardFlags(app);
  std::string config_path, lcm_url, key_file;
  CalibrationRequest request;
  int frames_wanted = 0;
  app.add_option("-o,--output", request.output, "plane file to write (YAML; the mask goes beside it)")->required();
  app.add_option("-c,--config", config_path, "calibration YAML config")->check(CLI::ExistingFile);
  app.add_option("--lcm-url", lcm_url, "LCM URL for live capture");
  app.add_option("-n,--frames", frames_wanted, "frames to capture (overrides the config)")->default_str("the config's (30)");
  app.add_option("--from-file", request.files, "depth files instead of live capture (repeatable)")->check(CLI::ExistingFile);
  app.add_option("--file-format", request.file_format,
                 "format of --from-file: mm, units, sun, fakenect (default mm; a frame of shared/data/real: its own)")
      ->check(CLI::IsMember({"mm", "units", "sun", "fakenect"}));
  app.add_option("--units-per-metre", request.units_per_metre, "for --file-format units (required with it)")
      ->check(CLI::PositiveNumber);
  app.add_option("--intrinsics", request.intrinsics,
                 "fx fy cx cy of --from-file's camera (required, but for a frame of shared/data/real)")
      ->expected(4);
  app.add_flag("--publish", request.publish,
               "also publish the plane on GROUND_PLANE, signed with the bus key (for a detector run with --plane-from-bus)");
  app.add_option("--key-file", key_file, "bus key for --publish (default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
  CLI11_PARSE(app, argc, argv);
  return exitCodeOf([&] {
    CalibrateConfig config = config_path.empty() ? loadCalibrateConfig(ConfigReader::fromString("{}"))
                                                 : loadCalibrateConfigFile(config_path);
    if (frames_wanted > 0) config.frames = frames_wanted;
    if (!lcm_url.empty()) config.lcm_url = lcm_url;
    if (!key_file.empty()) config.auth.key_file = key_file;
    return calibrateAndWrite(config, request);
  });
}
