#pragma once
// poleguard_simulator as a node on a bus (process_node.hpp): a robot, a Kinect and a world. Publishes
// BASE_STATE (when it is the base), DEPTH and SIM_TRUTH, takes VELOCITY_COMMAND (or, with
// p2os_tcp, is the robot's side of P2OS for base_driver). Lockstep: a frame, then wait for the
// command derived from it, then one frame period on. Real time: 30 Hz by the wall clock with the
// latest command.
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>

#include "poleguard/common/depth_image.hpp"
#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/process_node.hpp"
#include "poleguard/depth_image_t.hpp"
#include "poleguard/simulator/operator_script.hpp"
#include "poleguard/simulator/simulation.hpp"
#include "poleguard/simulator/simulator_config.hpp"

namespace poleguard {

// How one run goes: what the flags say.
struct SimulatorRun {
  bool lockstep = true;
  std::uint64_t seed = 1;
  double duration_s = 60.0;          // simulated; 0: until stopped
  double drop_depth = 0.0;           // lose this share of DEPTH frames, at random (seeded)
  bool no_depth = false;             // real time: another process is the sensor
  double freeze_depth_after_s = -1;  // real time: DEPTH repeats its pixels from then on (< 0: never)
  std::string p2os_tcp;              // real time: the robot's P2OS side on 127.0.0.1:PORT
  std::string snapshot_dir;          // a 16-bit PNG of the depth every snapshot_every_s
  double snapshot_every_s = 5.0, snapshot_from_s = 0.0, snapshot_to_s = -1.0;
  std::string operator_script;       // publish this scripted operator's VELOCITY_REQUEST before each frame
};

// The time lockstep runs start at, whatever the date.
inline constexpr std::int64_t kLockstepStartUtime = 1'700'000'000'000'000;

// The clear floor at the start pose, calibrated as poleguard_calibrate would, written as a plane
// file. Returns 0, or 3 when the calibration refuses the floor (said why).
int writeStartCalibration(const World& world, const SimulatorConfig& config, std::uint64_t seed, const std::string& path);

class SimulatorProcess : public ProcessNode {
 public:
  // Throws std::invalid_argument for a run that cannot be (a real-time option in lockstep), and
  // without p2os_tcp what auth::readKeyFile throws: the simulated base takes only signed commands.
  SimulatorProcess(const World& world, const SimulatorConfig& config, const SimulatorRun& run);
  ~SimulatorProcess() override;

  void attach(Bus& bus) override;
  // The next frame when it is due; lockstep: its command, or republish and give up; real time: the
  // P2OS link served.
  void tick(std::int64_t now_us) override;
  int tickPeriodMs() const override;
  std::string state(std::int64_t) const override { return state_; }
  ProcessCounters counters() const override;
  bool done() const override { return done_; }
  int exitCode() const override { return exit_code_; }
  // Logs the run: time, distance, collisions, where a frame's time went.
  void finish(std::int64_t now_us) override;

 private:
  enum class Phase { kFrameDue, kWaitingForCommand, kServing };
  struct Command;
  class PioneerLink;
  void publishFrame();
  void publishOperatorRequest();
  void endFrame(double linear, double angular);
  void watchPioneer();

  SimulatorConfig config_;
  SimulatorRun run_;
  Simulation sim_;
  std::unique_ptr<Command> command_;
  std::unique_ptr<PioneerLink> pioneer_;
  std::optional<OperatorScript> operator_;
  std::optional<auth::Signer> operator_signer_;
  std::int64_t operator_seq_ = 0;
  Bus* bus_ = nullptr;
  Phase phase_ = Phase::kFrameDue;
  std::string state_ = "starting";
  bool done_ = false;
  int exit_code_ = 0;
  double period_s_;
  std::int64_t period_us_;
  std::int8_t compression_;
  DepthImage frame_;
  depth_image_t depth_msg_{};  // reused frame after frame
  std::int64_t seq_ = 0, frame_utime_ = 0;
  bool frame_dropped_ = false, announced_freeze_ = false;
  double next_snapshot_s_;
  std::int64_t next_tick_us_ = 0;  // real time, steady clock
  std::int64_t waited_from_us_ = 0, last_send_us_ = 0;
  std::int64_t wall_start_us_ = 0;
  std::int64_t render_us_ = 0, publish_us_ = 0, wait_us_ = 0;  // where a frame's time goes
  std::mt19937_64 drop_random_;
  std::int64_t dropped_frames_ = 0, last_command_seq_ = 0, published_ = 0;
  double last_linear_ = 0.0, last_angular_ = 0.0;
  int watched_fd_ = -1;
};

}  // namespace poleguard
