#include "poleguard/simulator/simulator_process.hpp"

#include <opencv2/imgcodecs.hpp>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "poleguard/base_driver/command_intake.hpp"
#include "poleguard/base_driver/emulated_pioneer.hpp"
#include "poleguard/base_driver/transport.hpp"
#include "poleguard/base_state_t.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/common/sonar_message.hpp"
#include "poleguard/detector/calibration.hpp"
#include "poleguard/detector/plane_file.hpp"
#include "poleguard/sim_truth_t.hpp"
#include "poleguard/goal_t.hpp"
#include "poleguard/velocity_request_t.hpp"

namespace poleguard {

// The newest command the simulated base acts on, as base_driver would (CommandIntake: signed with
// the bus key, fresh by its utime on the simulator's clock, newer than the last).
struct SimulatorProcess::Command {
  Command(const auth::Key& key, CommandIntakeParams params) : intake(key, params) {}
  CommandIntake intake;
  std::int64_t now_us = 0;  // the clock utimes are read on: simulated in lockstep, the wall clock in real time
  double linear = 0.0, angular = 0.0;
  std::int64_t utime = -1;
  ProcessCounters counters;
  WarningLimiter log_limit;
  void onMessage(const void* data, int size) {
    ++counters.received;
    const IntakeResult result = intake.onMessage(data, size, now_us);
    counters.lost += result.lost;
    if (result.outcome != IntakeOutcome::kAccepted) {
      ++(result.outcome == IntakeOutcome::kDropped ? counters.dropped : counters.rejected);
      warnLimited(log_limit, "VELOCITY_COMMAND of " + std::to_string(size) + " bytes " +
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
class SimulatorProcess::PioneerLink {
 public:
  PioneerLink(const std::string& host_port, p2os::EmulatorParams params) : robot_(params) {
    const auto [host, port] = p2os::loopbackHostPort(host_port);
    listener_ = p2os::listenTcp(host, port);
  }
  ~PioneerLink() {
    if (client_ >= 0) close(client_);
    if (listener_ >= 0) close(listener_);
  }
  // Takes a waiting client, reads what base_driver sent, answers, and sends a SIP when due.
  void poll(std::int64_t now_us) {
    if (client_ < 0) {
      client_ = p2os::acceptClient(listener_);
      if (client_ >= 0) spdlog::info("P2OS client connected");
    }
    if (client_ >= 0) {
      std::uint8_t buffer[512];
      const long n = p2os::readSome(client_, buffer, sizeof buffer, 0);
      if (n < 0) {
        spdlog::info("P2OS client gone");
        close(client_);
        client_ = -1;
      } else if (n > 0) {
        const p2os::Bytes reply = robot_.receive(buffer, static_cast<std::size_t>(n), now_us);
        if (!reply.empty()) p2os::writeAll(client_, reply.data(), reply.size());
      }
    }
    const p2os::Bytes sip = robot_.advance(now_us);
    if (!sip.empty() && client_ >= 0) p2os::writeAll(client_, sip.data(), sip.size());
  }
  // What the bus should wake on: the client, or while there is none the listener.
  int fd() const { return client_ >= 0 ? client_ : listener_; }
  p2os::EmulatedPioneer& robot() { return robot_; }

 private:
  p2os::EmulatedPioneer robot_;
  int listener_ = -1, client_ = -1;
};

namespace {

// The wheels' odometry and the sonar fired since the last, as base_driver would publish them, when
// the simulator is the base.
base_state_t baseStateMessage(const Simulation& sim, const std::vector<SonarReading>& sonar, std::int64_t utime) {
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
  setSonar(m, sonar, sim.robotParams().sonar.beam);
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
  m.falls_total = t.falls_total;
  m.contact_kind = static_cast<std::int8_t>(t.contact.kind);
  m.contact_index = t.contact.index;
  m.contact_specular = t.contact.specular;
  m.distance_travelled_m = t.distance_travelled_m;
  return m;
}

void writeSnapshot(const std::string& dir, const DepthImage& frame) {
  cv::Mat samples(frame.height, frame.width, CV_16UC1, const_cast<std::uint16_t*>(frame.pixels.data()));
  char name[64];
  std::snprintf(name, sizeof name, "depth_%06lld.png", static_cast<long long>(frame.seq));
  cv::imwrite((std::filesystem::path(dir) / name).string(), samples);
}

const SimulatorRun& checked(const SimulatorRun& run) {
  const char* why = " needs --mode realtime (lockstep waits for commands to its frames)";
  if (run.lockstep && run.no_depth) throw std::invalid_argument(std::string("--no-depth") + why);
  if (run.lockstep && run.freeze_depth_after_s >= 0) throw std::invalid_argument(std::string("--freeze-depth-after-s") + why);
  if (run.lockstep && !run.p2os_tcp.empty())
    throw std::invalid_argument("--p2os-tcp needs --mode realtime (base_driver keeps wall-clock time)");
  return run;
}

}  // namespace

int writeStartCalibration(const World& world, const SimulatorConfig& config, std::uint64_t seed, const std::string& path) {
  World empty;
  empty.name = world.name + " (clear)";
  empty.robot_start = world.robot_start;
  empty.floor_dropout = world.floor_dropout;
  Simulation sim(empty, config.robot, config.sensor, seed);
  std::vector<DepthImage> frames(10);
  for (std::size_t i = 0; i < frames.size(); ++i)
    sim.renderFrame(kLockstepStartUtime, static_cast<std::int64_t>(i), frames[i]);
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

SimulatorProcess::SimulatorProcess(const World& world, const SimulatorConfig& config, const SimulatorRun& run)
    : config_(config),
      run_(checked(run)),
      sim_(world, config.robot, config.sensor, run.seed),
      period_s_(1.0 / config.frame_rate_hz),
      period_us_(static_cast<std::int64_t>(std::llround(period_s_ * 1e6))),
      compression_(config.compress_depth ? depth_image_t::COMPRESSION_ZSTD : depth_image_t::COMPRESSION_NONE),
      next_snapshot_s_(run.snapshot_from_s),
      drop_random_(run.seed ^ 0x5DEECE66Dull) {
  // The simulated base takes VELOCITY_COMMAND only when no base_driver is in the loop, and then only
  // signed with the bus key: without it the simulator does not start.
  const bool needs_key = run_.p2os_tcp.empty() || !run_.operator_script.empty();
  const auth::Key key = needs_key ? auth::readKeyFile(config.auth.resolvedKeyPath()) : auth::Key{};
  command_ = std::make_unique<Command>(key, intakeParamsFor(config.command_timeout_s, config.auth));
  if (!run_.operator_script.empty()) {
    operator_ = loadOperatorScript(run_.operator_script);
    // Lockstep: the same session every run, so that the same run gives the same bytes.
    operator_signer_.emplace(key, "operator_script", run_.lockstep ? kLockstepStartUtime : wallClockMicros());
    spdlog::info("scripted operator {}: {} steps as '{}' (priority {}){}", run_.operator_script, operator_->steps.size(),
                 operator_->source, operator_->priority, operator_->goal ? ", a goal" : "");
  }
  if (!run_.snapshot_dir.empty()) std::filesystem::create_directories(run_.snapshot_dir);
  if (!run_.p2os_tcp.empty()) {
    p2os::EmulatorParams params;
    params.subclass = "p3at";
    pioneer_ = std::make_unique<PioneerLink>(run_.p2os_tcp, params);
    spdlog::info("the robot's P2OS side listens on {}", run_.p2os_tcp);
  }
  spdlog::info("world {} ({} boxes, {} cylinders, {} people), {} mode, seed {}; rendering with the {} path", world.name,
               world.boxes.size(), world.cylinders.size(), world.people.size(), run_.lockstep ? "lockstep" : "realtime",
               run_.seed, toString(DepthRenderer::bestVectorPath()));
}

SimulatorProcess::~SimulatorProcess() = default;

void SimulatorProcess::attach(Bus& bus) {
  bus_ = &bus;
  if (!pioneer_) bus.subscribe(channels::kVelocityCommand, [this](const void* data, int size) { command_->onMessage(data, size); });
  wall_start_us_ = bus.now();
  next_tick_us_ = steadyClockMicros();
  watchPioneer();
}

// The bus wakes on the P2OS client (or the listener while there is none): base_driver's bytes are
// answered at once, not at the next tick.
void SimulatorProcess::watchPioneer() {
  if (!pioneer_ || pioneer_->fd() == watched_fd_) return;
  if (watched_fd_ >= 0) bus_->unwatch(watched_fd_);
  watched_fd_ = pioneer_->fd();
  bus_->watch(watched_fd_, [this] {
    pioneer_->poll(steadyClockMicros());
    watchPioneer();
  });
}

ProcessCounters SimulatorProcess::counters() const {
  ProcessCounters out = command_->counters;
  out.published += published_;
  return out;
}

int SimulatorProcess::tickPeriodMs() const {
  if (phase_ == Phase::kFrameDue) return 0;
  if (phase_ == Phase::kWaitingForCommand) return 50;
  const std::int64_t left_ms = std::max<std::int64_t>(0, (next_tick_us_ - steadyClockMicros()) / 1000);
  return static_cast<int>(std::min<std::int64_t>(left_ms, pioneer_ ? 5 : 1000));
}

void SimulatorProcess::publishFrame() {
  const std::int64_t t0 = steadyClockMicros();
  const bool frozen = run_.freeze_depth_after_s >= 0 && seq_ > 0 && sim_.timeS() >= run_.freeze_depth_after_s - 1e-9;
  if (frozen && !announced_freeze_) {
    announced_freeze_ = true;
    spdlog::warn("DEPTH frozen from frame {} on (wall clock {} us): the same pixels with new seq and utime", seq_,
                 wallClockMicros());
  }
  if (!run_.no_depth && !frozen) sim_.renderFrame(0, seq_, frame_);
  const std::int64_t t1 = steadyClockMicros();
  // Real time: the frame is "captured" as it goes out, so that latency downstream starts at DEPTH.
  frame_utime_ = run_.lockstep ? kLockstepStartUtime + seq_ * period_us_ : bus_->now();
  frame_.utime = frame_utime_;
  frame_.seq = seq_;  // a frozen camera still counts its frames
  if (operator_) publishOperatorRequest();
  if (!pioneer_) {
    // The base's odometry as of this frame, before the frame: the controller has it when the
    // frame's grid arrives (with base_driver in the loop, base_driver publishes it).
    bus_->publish(channels::kBaseState, baseStateMessage(sim_, sim_.takeSonarReadings(), frame_utime_));
    ++published_;
  } else {
    for (const SonarReading& r : sim_.takeSonarReadings()) pioneer_->robot().hearSonar(r.index, r.range_m);  // its next SIP
  }
  frame_dropped_ = false;
  if (!run_.no_depth) {
    depthToMessage(frame_, compression_, depth_msg_);
    // Message loss, if asked for: the frame is rendered (the noise stream stays the same) but not sent.
    frame_dropped_ = run_.drop_depth > 0.0 && static_cast<double>(drop_random_() >> 11) * 0x1.0p-53 < run_.drop_depth;
    if (!frame_dropped_) {
      bus_->publish(channels::kDepth, depth_msg_);
      ++published_;
    }
    dropped_frames_ += frame_dropped_;
  }
  render_us_ += t1 - t0;
  publish_us_ += steadyClockMicros() - t1;
  bus_->publish(channels::kSimTruth, truthMessage(sim_, frame_utime_, seq_));
  ++published_;
  if (!run_.no_depth && !run_.snapshot_dir.empty() && sim_.timeS() >= next_snapshot_s_ - 1e-9 &&
      (run_.snapshot_to_s < 0 || sim_.timeS() <= run_.snapshot_to_s + 1e-9)) {
    writeSnapshot(run_.snapshot_dir, frame_);
    next_snapshot_s_ += run_.snapshot_every_s;
  }
}

void SimulatorProcess::publishOperatorRequest() {
  if (const auto& g = operator_->goal) {
    goal_t msg{};
    msg.utime = frame_utime_;
    msg.seq = 1;
    msg.source = operator_->source;
    msg.x_m = g->x_m;
    msg.y_m = g->y_m;
    msg.has_heading = g->heading_rad.has_value();
    msg.heading_rad = static_cast<float>(g->heading_rad.value_or(0.0));
    msg.tolerance_m = static_cast<float>(g->tolerance_m);
    operator_signer_->sign(msg, frame_utime_);
    bus_->publish(channels::kGoal, msg);
    ++published_;
  }
  const std::optional<RequestStep> step = operator_->at(sim_.timeS());
  if (!step) return;  // the operator has let go
  velocity_request_t msg{};
  msg.utime = frame_utime_;
  msg.seq = operator_seq_++;
  msg.source = operator_->source;
  msg.priority = operator_->priority;
  msg.linear_mps = static_cast<float>(step->linear_mps);
  msg.angular_radps = static_cast<float>(step->angular_radps);
  msg.hold_s = static_cast<float>(operator_->hold_s);
  operator_signer_->sign(msg, frame_utime_);
  bus_->publish(channels::kVelocityRequest, msg);
  ++published_;
}

void SimulatorProcess::endFrame(double linear, double angular) {
  const int collisions_before = sim_.truth().collisions_total;
  sim_.advance(linear, angular, period_s_);
  if (sim_.truth().collisions_total != collisions_before)
    spdlog::warn("collision {} at {:.3f} s: {}", sim_.truth().collisions_total, sim_.timeS(), sim_.truth().contact_place);
  ++seq_;
  state_ = run_.lockstep ? "lockstep" : "realtime";
  phase_ = Phase::kFrameDue;
}

void SimulatorProcess::tick(std::int64_t) {
  if (phase_ == Phase::kWaitingForCommand) {
    const std::int64_t now = steadyClockMicros();
    if (command_->utime == frame_utime_) {
      wait_us_ += now - waited_from_us_;
      last_linear_ = command_->linear;
      last_angular_ = command_->angular;
      last_command_seq_ = seq_;
      endFrame(last_linear_, last_angular_);
    } else if (now - waited_from_us_ > static_cast<std::int64_t>(config_.lockstep_give_up_s * 1e6)) {
      spdlog::error("no VELOCITY_COMMAND for frame {} within {:.0f} s: is the detector and controller running?", seq_,
                    config_.lockstep_give_up_s);
      exit_code_ = 3;
      done_ = true;
      return;
    } else {
      // Send the frame again now and then: at start-up the pipeline may not be listening yet, and
      // UDP may lose a frame.
      if (now - last_send_us_ > static_cast<std::int64_t>(config_.lockstep_republish_s * 1e6)) {
        bus_->publish(channels::kDepth, depth_msg_);
        last_send_us_ = now;
      }
      state_ = "waiting";
      return;
    }
  } else if (phase_ == Phase::kServing) {
    // Commands and the P2OS link are served at least once a frame (a delivery came before this
    // tick), even when rendering is late (a loaded machine, a sanitized build): else base_driver's
    // handshake and the Pioneer's watchdog would wait for a frame that is never early.
    if (pioneer_) pioneer_->poll(steadyClockMicros());
    if (steadyClockMicros() < next_tick_us_ - 999) return;
    double linear = 0.0, angular = 0.0;
    if (pioneer_) {
      // The wheels, as the emulated Pioneer turns them (its own limits and watchdog); they stall
      // against an obstacle.
      pioneer_->robot().setStalled(sim_.truth().in_collision);
      linear = pioneer_->robot().linearMps();
      angular = pioneer_->robot().angularRadps();
    } else if (command_->fresh(bus_->now(), config_.command_timeout_s)) {
      linear = command_->linear;
      angular = command_->angular;
    }
    endFrame(linear, angular);
  }
  // Frames due now, one after another until one waits: a dropped frame in lockstep keeps the last
  // command until it is stale, as base_driver does.
  while (phase_ == Phase::kFrameDue) {
    if (run_.duration_s != 0.0 && sim_.timeS() >= run_.duration_s - 1e-9) {
      done_ = true;
      return;
    }
    publishFrame();
    if (!run_.lockstep) {
      next_tick_us_ += period_us_;
      command_->now_us = bus_->now();
      phase_ = Phase::kServing;
    } else if (frame_dropped_) {
      const bool fresh = (seq_ - last_command_seq_) * period_s_ <= config_.command_timeout_s;
      endFrame(fresh ? last_linear_ : 0.0, fresh ? last_angular_ : 0.0);
    } else {
      waited_from_us_ = last_send_us_ = steadyClockMicros();
      command_->now_us = frame_utime_;
      phase_ = Phase::kWaitingForCommand;
    }
  }
}

void SimulatorProcess::finish(std::int64_t now_us) {
  const auto& t = sim_.truth();
  const double wall_s = (now_us - wall_start_us_) * 1e-6;
  spdlog::info("{:.1f} s simulated in {:.1f} s ({:.1f}x real time): {:.2f} m travelled, {} collisions", sim_.timeS(),
               wall_s, wall_s > 0 ? sim_.timeS() / wall_s : 0.0, t.distance_travelled_m, t.collisions_total);
  if (run_.drop_depth > 0.0) spdlog::info("{} of {} DEPTH frames dropped on purpose", dropped_frames_, seq_);
  if (!pioneer_) {
    const ProcessCounters& c = command_->counters;
    spdlog::info("VELOCITY_COMMAND: received {}, dropped {}, rejected {}, lost {}", c.received, c.dropped, c.rejected, c.lost);
  }
  if (seq_ > 0)
    spdlog::info("per frame: {:.2f} ms rendering, {:.2f} ms publishing DEPTH, {:.2f} ms waiting for the command",
                 render_us_ * 1e-3 / seq_, publish_us_ * 1e-3 / seq_, wait_us_ * 1e-3 / seq_);
}

}  // namespace poleguard
