// poleguard_simulator: a robot, a Kinect and a world (simulator_process.hpp says what it does).
#include <CLI/CLI.hpp>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/simulator/simulator_process.hpp"
#include "poleguard/simulator/world_file.hpp"

namespace {
using namespace poleguard;

void addRunOptions(CLI::App& app, SimulatorRun& run, std::string& mode) {
  app.add_option("--seed", run.seed, "seed of the sensor noise and drop-outs");
  app.add_option("--mode", mode, "lockstep or realtime")->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--duration-s", run.duration_s, "simulated time to run (0: until stopped)")->check(CLI::NonNegativeNumber);
  app.add_option("--snapshot-dir", run.snapshot_dir, "write a depth frame (16-bit PNG) here every --snapshot-every-s");
  app.add_option("--drop-depth", run.drop_depth, "lose this share of DEPTH frames, at random (seeded), to test message loss")
      ->check(CLI::Range(0.0, 0.9));
  app.add_flag("--no-depth", run.no_depth,
               "real time: render and publish no DEPTH (another process is the sensor, e.g. sensor_driver under fakenect)");
  app.add_option("--p2os-tcp", run.p2os_tcp,
                 "real time: be the robot's side of P2OS on 127.0.0.1:PORT for base_driver (instead of VELOCITY_COMMAND)");
  app.add_option("--operator-script", run.operator_script,
                 "publish this scripted operator's VELOCITY_REQUEST before each frame (the controller in guard mode follows it)")
      ->check(CLI::ExistingFile);
  app.add_option("--snapshot-every-s", run.snapshot_every_s, "simulated seconds between snapshots")->check(CLI::PositiveNumber);
  app.add_option("--snapshot-from-s", run.snapshot_from_s, "no snapshot before this simulated time")->check(CLI::NonNegativeNumber);
  app.add_option("--snapshot-to-s", run.snapshot_to_s, "no snapshot after this simulated time")
      ->check(CLI::NonNegativeNumber)
      ->default_str("the end");
  app.add_option("--freeze-depth-after-s", run.freeze_depth_after_s,
                 "real time: from this simulated time on, DEPTH repeats the last frame's pixels with new seq and utime "
                 "(a stuck camera, for fault tests)")
      ->check(CLI::NonNegativeNumber)
      ->default_str("never");
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poleguard simulator: a robot, a Kinect v1 and a world, on LCM"};
  poleguard::standardFlags(app);
  std::string world_spec, config_path, lcm_url, mode = "lockstep", calibration_path, key_file;
  bool compress_depth = false;
  SimulatorRun run;
  app.add_option("-w,--world", world_spec, "world file (worlds/*.yaml) or random:SEED")->required();
  app.add_option("-c,--config", config_path, "simulator YAML config")->check(CLI::ExistingFile);
  app.add_option("--lcm-url", lcm_url, "LCM URL (overrides the config and LCM_DEFAULT_URL)");
  app.add_option("--write-calibration", calibration_path,
                 "calibrate on the clear floor at the start pose, write this plane file and exit");
  app.add_option("--key-file", key_file,
                 "bus key commands must be signed with (default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
  app.add_flag("--compress-depth", compress_depth, "zstd on DEPTH, as sensor_driver does (the config's compress_depth)");
  addRunOptions(app, run, mode);
  CLI11_PARSE(app, argc, argv);
  return exitCodeOf([&] {
    SimulatorConfig config =
        loadSimulatorConfig(config_path.empty() ? ConfigReader::fromString("{}") : ConfigReader::fromFile(config_path));
    if (!lcm_url.empty()) config.lcm_url = lcm_url;
    if (!key_file.empty()) config.auth.key_file = key_file;
    if (compress_depth) config.compress_depth = true;
    const World world = loadWorld(world_spec);
    if (!calibration_path.empty()) return writeStartCalibration(world, config, run.seed, calibration_path);
    run.lockstep = mode == "lockstep";
    SimulatorProcess simulator(world, config, run);
    keepFreedMemoryForFrames();
    // DEPTH on a bus of its own, when set: only the detector takes its 614 KB frames.
    LcmBus bus(config.lcm_url, {{channels::kDepth, config.depth_lcm_url}});
    return runProcess("simulator", simulator, bus, config.status_period_s);
  });
}
