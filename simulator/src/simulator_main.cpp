// poleguard_simulator: a robot, a Kinect and a world. Publishes DEPTH and SIM_TRUTH, takes
// VELOCITY_COMMAND. Lockstep: a frame, then wait for the command derived from it, then one frame
// period on; real time: 30 Hz by the wall clock with the latest command.
#include <CLI/CLI.hpp>
#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>

#include <unistd.h>

#include "poleguard/base_driver/command_intake.hpp"
#include "poleguard/base_driver/emulated_pioneer.hpp"
#include "poleguard/base_driver/transport.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/detector/calibration.hpp"
#include "poleguard/detector/plane_file.hpp"
#include "poleguard/base_state_t.hpp"
#include "poleguard/sim_truth_t.hpp"
#include "poleguard/simulator/simulator_config.hpp"
#include "poleguard/simulator/world_file.hpp"
#include "poleguard/velocity_command_t.hpp"

namespace {
using namespace poleguard;

constexpr std::int64_t kStartUtime = 1'700'000'000'000'000;  // lockstep runs start here, whatever the date

// The newest command the simulated base acts on, as base_driver would (CommandIntake: signed with
// the bus key, fresh by its utime on the simulator's clock, newer than the last).
struct LatestCommand {
  explicit LatestCommand(const auth::Key& key, CommandIntakeParams params) : intake(key, params) {}
  CommandIntake intake;
  std::int64_t now_us = 0;  // the clock utimes are read on: simulated in lockstep, the wall clock in real time
  double linear = 0.0, angular = 0.0;
  std::int64_t utime = -1;
  ProcessCounters counters;
  WarningLimiter log_limit;
  void onCommand(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    ++counters.received;
    const IntakeResult result = intake.onMessage(rbuf->data, static_cast<int>(rbuf->data_size), now_us);
    counters.lost += result.lost;
    if (result.outcome != IntakeOutcome::kAccepted) {
      ++(result.outcome == IntakeOutcome::kDropped ? counters.dropped : counters.rejected);
      warnLimited(log_limit, "VELOCITY_COMMAND of " + std::to_string(rbuf->data_size) + " bytes " +
                                 (result.outcome == IntakeOutcome::kDropped ? "dropped" : "rejected") + ": it " + result.why);
      return;
    }
    linear = result.command->linear_mps;
    angular = result.command->angular_radps;
    // A controller's STOP as it exits has no source frame (utime 0): obeyed at once, waited for by nobody.
    if (!(result.command->stop && result.command->utime == 0)) utime = result.command->utime;
  }
  // Real time: the command while its source frame is younger than the timeout.
  bool fresh(std::int64_t now, double timeout_s) const {
    return utime >= 0 && now - utime <= static_cast<std::int64_t>(timeout_s * 1e6);
  }
};

// The robot's side of P2OS on loopback TCP, as MobileSim offers it: base_driver connects, and the
// simulated robot moves as the emulated Pioneer's wheels do.
class PioneerLink {
 public:
  PioneerLink(const std::string& host_port, p2os::EmulatorParams params) : robot_(params) {
    const auto [host, port] = p2os::loopbackHostPort(host_port);
    listener_ = p2os::listenTcp(host, port);
  }
  ~PioneerLink() {
    if (client_ >= 0) close(client_);
    if (listener_ >= 0) close(listener_);
  }
  // Reads what base_driver sent (waiting up to timeout_ms), answers, and sends a SIP when due.
  void poll(int timeout_ms, std::int64_t now_us) {
    if (client_ < 0) {
      client_ = p2os::acceptClient(listener_);
      if (client_ >= 0) spdlog::info("P2OS client connected");
    }
    if (client_ >= 0) {
      std::uint8_t buffer[512];
      const long n = p2os::readSome(client_, buffer, sizeof buffer, timeout_ms);
      if (n < 0) {
        spdlog::info("P2OS client gone");
        close(client_);
        client_ = -1;
      } else if (n > 0) {
        const p2os::Bytes reply = robot_.receive(buffer, static_cast<std::size_t>(n), now_us);
        if (!reply.empty()) p2os::writeAll(client_, reply.data(), reply.size());
      }
    } else if (timeout_ms > 0) {
      usleep(static_cast<useconds_t>(timeout_ms) * 1000);
    }
    const p2os::Bytes sip = robot_.advance(now_us);
    if (!sip.empty() && client_ >= 0) p2os::writeAll(client_, sip.data(), sip.size());
  }
  p2os::EmulatedPioneer& robot() { return robot_; }

 private:
  p2os::EmulatedPioneer robot_;
  int listener_ = -1, client_ = -1;
};

// The wheels' odometry as base_driver would publish it, when the simulator is the base.
base_state_t baseStateMessage(const Simulation& sim, std::int64_t utime) {
  const Odometry& o = sim.truth().odometry;
  base_state_t m{};
  m.utime = utime;
  m.x_m = o.x;
  m.y_m = o.y;
  m.theta_rad = o.theta;
  m.linear_mps = static_cast<float>(o.linear_mps);
  m.angular_radps = static_cast<float>(o.angular_radps);
  m.battery_v = 12.5f;
  m.stall_left = m.stall_right = o.stalled;
  m.motors_enabled = true;
  m.link_state = base_state_t::LINK_CONNECTED;
  return m;
}

sim_truth_t truthMessage(const Simulation& sim, std::int64_t utime, std::int64_t seq) {
  const auto& t = sim.truth();
  sim_truth_t m{};
  m.utime = utime;
  m.seq = seq;
  m.x_m = t.robot.x;
  m.y_m = t.robot.y;
  m.theta_rad = t.robot.theta;
  m.linear_mps = static_cast<float>(t.robot.linear_mps);
  m.angular_radps = static_cast<float>(t.robot.angular_radps);
  m.clearance_m = static_cast<float>(std::min(t.clearance_m, 1e6));
  m.in_collision = t.in_collision;
  m.collisions_total = t.collisions_total;
  m.contact_kind = static_cast<std::int8_t>(t.contact.kind);
  m.contact_index = t.contact.index;
  m.contact_specular = t.contact.specular;
  m.distance_travelled_m = t.distance_travelled_m;
  return m;
}

// The clear floor at the start pose, calibrated as poleguard_calibrate would, written as a plane file.
int writeCalibration(const World& world, const SimulatorConfig& config, std::uint64_t seed, const std::string& path) {
  World empty;
  empty.name = world.name + " (clear)";
  empty.robot_start = world.robot_start;
  empty.floor_dropout = world.floor_dropout;
  Simulation sim(empty, config.robot, config.sensor, seed);
  std::vector<DepthImage> frames(10);
  for (std::size_t i = 0; i < frames.size(); ++i) sim.renderFrame(kStartUtime, static_cast<std::int64_t>(i), frames[i]);
  const CalibrationResult result = calibrate(frames, CalibrationParams{});
  if (!result.fit.acceptable()) {
    std::string why;
    for (const auto& problem : result.fit.problems) why += (why.empty() ? "" : "; ") + problem;
    spdlog::error("calibration on the clear floor refused: {}", why.empty() ? "no floor found" : why);
    return 3;
  }
  writePlaneFile(path, result.calibration);
  const auto& q = result.calibration.quality;
  spdlog::info("wrote {}: camera {:.3f} m above the floor (truth {:.3f}), RMS {:.1f} mm", path, q.camera_height_m,
               config.robot.sensor_height_m, q.rms_residual_m * 1000);
  return 0;
}

void writeSnapshot(const std::string& dir, const DepthImage& frame) {
  cv::Mat samples(frame.height, frame.width, CV_16UC1, const_cast<std::uint16_t*>(frame.pixels.data()));
  char name[64];
  std::snprintf(name, sizeof name, "depth_%06lld.png", static_cast<long long>(frame.seq));
  cv::imwrite((std::filesystem::path(dir) / name).string(), samples);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poleguard simulator: a robot, a Kinect v1 and a world, on LCM"};
  std::string world_spec, config_path, lcm_url, mode = "lockstep", calibration_path, snapshot_dir;
  std::uint64_t seed = 1;
  double duration_s = 60.0, snapshot_every_s = 5.0;
  app.add_option("-w,--world", world_spec, "world file (worlds/*.yaml) or random:SEED")->required();
  app.add_option("-c,--config", config_path, "simulator YAML config")->check(CLI::ExistingFile);
  app.add_option("--seed", seed, "seed of the sensor noise and drop-outs");
  app.add_option("--mode", mode, "lockstep or realtime")->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--duration-s", duration_s, "simulated time to run (0: until stopped)")->check(CLI::NonNegativeNumber);
  app.add_option("--lcm-url", lcm_url, "LCM URL (overrides the config and LCM_DEFAULT_URL)");
  app.add_option("--write-calibration", calibration_path,
                 "calibrate on the clear floor at the start pose, write this plane file and exit");
  app.add_option("--snapshot-dir", snapshot_dir, "write a depth frame (16-bit PNG) here every --snapshot-every-s");
  std::string p2os_tcp;
  double drop_depth = 0.0;
  app.add_option("--drop-depth", drop_depth, "lose this share of DEPTH frames, at random (seeded), to test message loss")
      ->check(CLI::Range(0.0, 0.9));
  bool no_depth = false;
  app.add_flag("--no-depth", no_depth,
               "real time: render and publish no DEPTH (another process is the sensor, e.g. sensor_driver under fakenect)");
  app.add_option("--p2os-tcp", p2os_tcp,
                 "real time: be the robot's side of P2OS on 127.0.0.1:PORT for base_driver (instead of VELOCITY_COMMAND)");
  app.add_option("--snapshot-every-s", snapshot_every_s, "simulated seconds between snapshots")->check(CLI::PositiveNumber);
  double snapshot_from_s = 0.0, snapshot_to_s = -1.0;
  app.add_option("--snapshot-from-s", snapshot_from_s, "no snapshot before this simulated time")->check(CLI::NonNegativeNumber);
  app.add_option("--snapshot-to-s", snapshot_to_s, "no snapshot after this simulated time")->check(CLI::NonNegativeNumber);
  double freeze_depth_after_s = -1.0;
  app.add_option("--freeze-depth-after-s", freeze_depth_after_s,
                 "real time: from this simulated time on, DEPTH repeats the last frame's pixels with new seq and utime "
                 "(a stuck camera, for fault tests)")
      ->check(CLI::NonNegativeNumber);
  std::string key_file;
  app.add_option("--key-file", key_file,
                 "bus key commands must be signed with (default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
  CLI11_PARSE(app, argc, argv);
  try {
    SimulatorConfig config =
        loadSimulatorConfig(config_path.empty() ? ConfigReader::fromString("{}") : ConfigReader::fromFile(config_path));
    if (!lcm_url.empty()) config.lcm_url = lcm_url;
    const World world = loadWorld(world_spec);
    if (!calibration_path.empty()) return writeCalibration(world, config, seed, calibration_path);
    if (!snapshot_dir.empty()) std::filesystem::create_directories(snapshot_dir);

    if (no_depth && mode != "realtime") throw std::invalid_argument("--no-depth needs --mode realtime (lockstep waits for commands to its frames)");
    if (freeze_depth_after_s >= 0 && mode != "realtime")
      throw std::invalid_argument("--freeze-depth-after-s needs --mode realtime (lockstep waits for commands to its frames)");
    if (!key_file.empty()) config.auth.key_file = key_file;
    // The simulated base takes VELOCITY_COMMAND only when no base_driver is in the loop, and then
    // only signed with the bus key: without it the simulator does not start.
    CommandIntakeParams intake_params;
    intake_params.max_age_s = config.command_timeout_s;
    intake_params.max_skew_s = config.auth.window.max_skew_s;
    intake_params.window = config.auth.window;
    const auth::Key key = p2os_tcp.empty() ? auth::readKeyFile(config.auth.resolvedKeyPath()) : auth::Key{};
    LatestCommand command(key, intake_params);

    keepFreedMemoryForFrames();
    LcmBus bus(config.lcm_url);
    lcm::LCM* lcm = &bus.lcm();
    // DEPTH on a bus of its own, when set: only the detector takes its 614 KB frames.
    std::unique_ptr<lcm::LCM> depth_bus;
    if (!config.depth_lcm_url.empty()) depth_bus = openLcm(config.depth_lcm_url);
    lcm::LCM& depth_lcm = depth_bus ? *depth_bus : *lcm;
    if (p2os_tcp.empty()) lcm->subscribe(channels::kVelocityCommand, &LatestCommand::onCommand, &command);
    StatusReporter status(bus, "simulator", static_cast<std::int64_t>(config.status_period_s * 1e6));
    installStopSignalHandlers();
    ProcessCounters& counters = command.counters;
    auto report = [&](const std::string& state, bool force = false) { status.update(wallClockMicros(), state, counters, force); };

    Simulation sim(world, config.robot, config.sensor, seed);
    std::unique_ptr<PioneerLink> pioneer;
    if (!p2os_tcp.empty()) {
      if (mode != "realtime") throw std::invalid_argument("--p2os-tcp needs --mode realtime (base_driver keeps wall-clock time)");
      p2os::EmulatorParams params;
      params.subclass = "p3at";
      pioneer = std::make_unique<PioneerLink>(p2os_tcp, params);
      spdlog::info("the robot's P2OS side listens on {}", p2os_tcp);
    }
    spdlog::info("world {} ({} boxes, {} cylinders, {} people), {} mode, seed {}; rendering with the {} path", world.name,
                 world.boxes.size(), world.cylinders.size(), world.people.size(), mode, seed,
                 toString(DepthRenderer::bestVectorPath()));
    const bool lockstep = mode == "lockstep";
    const double period_s = 1.0 / config.frame_rate_hz;
    const auto period_us = static_cast<std::int64_t>(std::llround(period_s * 1e6));
    const std::int8_t compression =
        config.compress_depth ? depth_image_t::COMPRESSION_ZSTD : depth_image_t::COMPRESSION_NONE;
    DepthImage frame;
    depth_image_t depth_msg{};  // reused frame after frame
    std::int64_t seq = 0;
    double next_snapshot_s = snapshot_from_s;
    auto next_tick = std::chrono::steady_clock::now();
    const std::int64_t wall_start = wallClockMicros();
    int exit_code = 0;
    std::int64_t render_us = 0, publish_us = 0, wait_us = 0;  // where a frame's time goes
    std::mt19937_64 drop_random(seed ^ 0x5DEECE66Dull);
    std::int64_t dropped_frames = 0, last_command_seq = 0;
    double last_linear = 0.0, last_angular = 0.0;
    bool announced_freeze = false;
    while (!stopRequested() && (duration_s == 0.0 || sim.timeS() < duration_s - 1e-9)) {
      const std::int64_t t0 = steadyClockMicros();
      const bool frozen = freeze_depth_after_s >= 0 && seq > 0 && sim.timeS() >= freeze_depth_after_s - 1e-9;
      if (frozen && !announced_freeze) {
        announced_freeze = true;
        spdlog::warn("DEPTH frozen from frame {} on (wall clock {} us): the same pixels with new seq and utime", seq,
                     wallClockMicros());
      }
      if (!no_depth && !frozen) sim.renderFrame(0, seq, frame);
      const std::int64_t t1 = steadyClockMicros();
      // Real time: the frame is "captured" as it goes out, so that latency downstream starts at DEPTH.
      const std::int64_t utime = lockstep ? kStartUtime + seq * period_us : wallClockMicros();
      frame.utime = utime;
      frame.seq = seq;  // a frozen camera still counts its frames
      if (!pioneer) {
        // The base's odometry as of this frame, before the frame: the controller has it when the
        // frame's grid arrives (with base_driver in the loop, base_driver publishes it).
        const base_state_t base = baseStateMessage(sim, utime);
        lcm->publish(channels::kBaseState, &base);
        ++counters.published;
      }
      bool dropped = false;
      if (!no_depth) {
        depthToMessage(frame, compression, depth_msg);
        // Message loss, if asked for: the frame is rendered (the noise stream stays the same) but not sent.
        dropped = drop_depth > 0.0 && static_cast<double>(drop_random() >> 11) * 0x1.0p-53 < drop_depth;
        if (!dropped) {
          depth_lcm.publish(channels::kDepth, &depth_msg);
          ++counters.published;
        }
        dropped_frames += dropped;
      }
      render_us += t1 - t0;
      publish_us += steadyClockMicros() - t1;
      const sim_truth_t truth = truthMessage(sim, utime, seq);
      lcm->publish(channels::kSimTruth, &truth);
      ++counters.published;
      if (!no_depth && !snapshot_dir.empty() && sim.timeS() >= next_snapshot_s - 1e-9 &&
          (snapshot_to_s < 0 || sim.timeS() <= snapshot_to_s + 1e-9)) {
        writeSnapshot(snapshot_dir, frame);
        next_snapshot_s += snapshot_every_s;
      }
      double linear = 0.0, angular = 0.0;
      if (lockstep && dropped) {
        // No frame, no command: the base keeps the last one until it is stale, as base_driver does.
        const bool fresh = (seq - last_command_seq) * period_s <= config.command_timeout_s;
        linear = fresh ? last_linear : 0.0;
        angular = fresh ? last_angular : 0.0;
      } else if (lockstep) {
        // Wait for this frame's command; send the frame again now and then (at start-up the
        // pipeline may not be listening yet, and UDP may lose a frame).
        const std::int64_t waited_from = steadyClockMicros();
        std::int64_t last_send = waited_from;
        command.now_us = utime;
        while (command.utime != utime && !stopRequested()) {
          if (lcm->handleTimeout(50) < 0 && !stopRequested()) throw std::runtime_error("LCM receive failed");
          const std::int64_t now = steadyClockMicros();
          if (now - waited_from > static_cast<std::int64_t>(config.lockstep_give_up_s * 1e6)) {
            spdlog::error("no VELOCITY_COMMAND for frame {} within {:.0f} s: is the detector and controller running?",
                          seq, config.lockstep_give_up_s);
            exit_code = 3;
            break;
          }
          if (now - last_send > static_cast<std::int64_t>(config.lockstep_republish_s * 1e6)) {
            depth_lcm.publish(channels::kDepth, &depth_msg);
            last_send = now;
          }
          report("waiting");
        }
        if (exit_code != 0) break;
        wait_us += steadyClockMicros() - waited_from;
        linear = last_linear = command.linear;
        angular = last_angular = command.angular;
        last_command_seq = seq;
      } else {
        next_tick += std::chrono::microseconds(period_us);
        command.now_us = wallClockMicros();
        // Commands and the P2OS link are served at least once a frame, even when rendering is late
        // (a loaded machine, a sanitized build): else base_driver's handshake and the Pioneer's
        // watchdog would wait for a frame that is never early.
        for (bool served = false; !stopRequested(); served = true) {
          const long left = std::max<long>(
              0, std::chrono::duration_cast<std::chrono::milliseconds>(next_tick - std::chrono::steady_clock::now()).count());
          if (left == 0 && served) break;
          if (pioneer) {
            lcm->handleTimeout(0);
            pioneer->poll(static_cast<int>(std::min<long>(left, 5)), steadyClockMicros());
          } else {
            lcm->handleTimeout(static_cast<int>(left));
          }
        }
        if (pioneer) {
          // The wheels, as the emulated Pioneer turns them (its own limits and watchdog); they stall
          // against an obstacle.
          pioneer->robot().setStalled(sim.truth().in_collision);
          linear = pioneer->robot().linearMps();
          angular = pioneer->robot().angularRadps();
        } else {
          if (command.fresh(wallClockMicros(), config.command_timeout_s)) {
            linear = command.linear;
            angular = command.angular;
          }
        }
      }
      sim.advance(linear, angular, period_s);
      ++seq;
      report(lockstep ? "lockstep" : "realtime");
    }
    const auto& t = sim.truth();
    const double wall_s = (wallClockMicros() - wall_start) * 1e-6;
    spdlog::info("{:.1f} s simulated in {:.1f} s ({:.1f}x real time): {:.2f} m travelled, {} collisions", sim.timeS(),
                 wall_s, wall_s > 0 ? sim.timeS() / wall_s : 0.0, t.distance_travelled_m, t.collisions_total);
    if (drop_depth > 0.0) spdlog::info("{} of {} DEPTH frames dropped on purpose", dropped_frames, seq);
    if (p2os_tcp.empty())
      spdlog::info("VELOCITY_COMMAND: received {}, dropped {}, rejected {}, lost {}", counters.received, counters.dropped,
                   counters.rejected, counters.lost);
    if (seq > 0)
      spdlog::info("per frame: {:.2f} ms rendering, {:.2f} ms publishing DEPTH, {:.2f} ms waiting for the command",
                   render_us * 1e-3 / seq, publish_us * 1e-3 / seq, wait_us * 1e-3 / seq);
    report("stopped", true);
    return exit_code;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
