#pragma once
// poleguard_logplayer as a node on a bus (process_node.hpp): replays an lcm-logger file onto the bus
// with a speed factor, loops, a time window, a channel filter and renames (playback.hpp plans it),
// step by step, or in lockstep with the detector (the next DEPTH frame only once the last one's
// DEPTH_VALIDITY has come back). Shows its progress on stderr. Live only: its input is the file.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "poleguard/common/process_node.hpp"
#include "poleguard/logplayer/playback.hpp"

namespace lcm {
class LogFile;
struct LogEvent;
}  // namespace lcm

namespace poleguard {

struct Pacing {
  bool step = false;      // wait for Enter before each paced message
  bool lockstep = false;  // the next paced message only when the last one's answer came back
  std::string paced_channel = "DEPTH";             // by its name in the log
  std::string answer_channel = "DEPTH_VALIDITY";   // matched by utime
  double lockstep_timeout_s = 2.0;
  // Each pass, every message's utime moves by the same amount, so that it is as old when it goes
  // out as it was when logged (a live stack refuses stale input).
  bool restamp = false;
  bool quiet = false;  // no progress line
};

class LogplayerProcess : public ProcessNode {
 public:
  // Reads the log's index and plans a pass. Throws std::invalid_argument or std::runtime_error
  // naming what is wrong: options that do not mix, a log that cannot be read, nothing to send.
  LogplayerProcess(std::string log_path, const PlaybackOptions& options, const Pacing& pacing);
  ~LogplayerProcess() override;

  void attach(Bus& bus) override;
  // Sends the next event once it is due (or answered, or stepped to).
  void tick(std::int64_t now_us) override;
  int tickPeriodMs() const override;
  std::string state(std::int64_t) const override { return "playing"; }
  ProcessCounters counters() const override { return counters_; }
  // After the last pass (or Enter's input ends).
  bool done() const override { return done_; }
  void finish(std::int64_t now_us) override;

 private:
  bool startPassIfDue();
  const lcm::LogEvent* nextPlannedEvent();
  void send(const lcm::LogEvent& event, const PlannedEvent& planned);
  void showProgress(const PlannedEvent& planned);

  std::string log_path_;
  PlaybackOptions options_;
  Pacing pacing_;
  std::vector<LoggedEvent> index_;
  std::vector<PlannedEvent> plan_;
  std::int64_t pass_us_ = 0;
  Bus* bus_ = nullptr;
  std::unique_ptr<lcm::LogFile> log_;  // the pass being played
  const lcm::LogEvent* pending_ = nullptr;  // read, not yet sent; valid until the next read
  int pass_ = 0;
  std::size_t next_ = 0, position_ = 0;
  std::int64_t started_us_ = -1, pass_start_us_ = 0, pass_start_wall_us_ = 0, last_progress_us_ = 0;
  std::int64_t latest_answered_ = -1;
  std::int64_t awaited_utime_ = -1, give_up_us_ = 0;  // lockstep: the answer waited for
  std::int64_t unanswered_ = 0;
  bool done_ = false;
  ProcessCounters counters_;
};

}  // namespace poleguard
