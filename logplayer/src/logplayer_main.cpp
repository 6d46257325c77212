// poleguard_logplayer: replays an lcm-logger file on LCM, with a speed factor, loops, a time window,
// a channel filter and renames, step by step, or in lockstep with the detector (the next DEPTH frame
// only once the last one's DEPTH_VALIDITY has come back). Shows its progress on stderr.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <thread>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/logplayer/playback.hpp"

namespace {
using namespace poleguard;

// Every message type of ours starts with int64 utime, big-endian, after the 8-byte fingerprint.
std::optional<std::int64_t> messageUtime(const void* data, int size) {
  if (size < 16) return std::nullopt;
  const auto* b = static_cast<const std::uint8_t*>(data) + 8;
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | b[i];
  return static_cast<std::int64_t>(v);
}

void writeUtime(std::vector<std::uint8_t>& data, std::int64_t utime) {
  for (int i = 0; i < 8; ++i) data[8 + i] = static_cast<std::uint8_t>(static_cast<std::uint64_t>(utime) >> (56 - 8 * i));
}

struct AnswerWatch {
  std::int64_t latest_answered = -1;
  void onAnswer(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    if (auto u = messageUtime(rbuf->data, static_cast<int>(rbuf->data_size))) latest_answered = *u;
  }
};

std::vector<LoggedEvent> readIndex(const std::string& path) {
  lcm::LogFile log(path, "r");
  if (!log.good()) throw std::runtime_error("cannot read the log " + path);
  std::vector<LoggedEvent> events;
  for (const lcm::LogEvent* e = log.readNextEvent(); e; e = log.readNextEvent())
    events.push_back({e->timestamp, e->channel});
  return events;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poleguard logplayer: replay an lcm-logger file"};
  std::string log_path, lcm_url, lockstep_channel = channels::kDepth, answer_channel = channels::kDepthValidity;
  PlaybackOptions options;
  double start_s = -1, end_s = -1, lockstep_timeout_s = 2.0;
  std::vector<std::string> renames;
  bool step = false, lockstep = false, quiet = false, restamp = false;
  app.add_option("log", log_path, "lcm-logger file")->required()->check(CLI::ExistingFile);
  app.add_option("-s,--speed", options.speed, "speed factor (2: twice as fast as recorded)");
  app.add_option("--loop", options.loops, "times through the log (0: until stopped)")->expected(0, 1)->default_str("1");
  app.add_option("--start", start_s, "start this many seconds into the log");
  app.add_option("--end", end_s, "end this many seconds into the log");
  app.add_option("-c,--channels", options.channel_regex, "only channels matching this regular expression");
  app.add_option("--rename", renames, "FROM=TO: publish channel FROM as TO (repeatable)");
  app.add_flag("--step", step, "wait for Enter before each lockstep-channel message (DEPTH)");
  app.add_flag("--lockstep", lockstep, "send the next DEPTH only when the last one's DEPTH_VALIDITY came back");
  app.add_option("--lockstep-channel", lockstep_channel, "the channel paced by --lockstep and --step (its name in the log)");
  app.add_option("--answer-channel", answer_channel, "what --lockstep waits for, matched by utime");
  app.add_option("--lockstep-timeout-s", lockstep_timeout_s, "give up waiting for an answer after this long");
  app.add_flag("-q,--quiet", quiet, "no progress line");
  app.add_flag("--restamp", restamp,
               "map the log's clock onto now, each pass: every message's utime moves by the same amount, so that it "
               "is as old when it goes out as it was when logged (a live stack refuses stale input; signed messages "
               "then fail their MAC and are refused)");
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  CLI11_PARSE(app, argc, argv);
  try {
    if (start_s >= 0) options.start_s = start_s;
    if (end_s >= 0) options.end_s = end_s;
    for (const auto& r : renames) addRename(options.rename, r);
    validate(options);
    if (restamp && lockstep) throw std::invalid_argument("--restamp and --lockstep do not mix (lockstep matches answers by utime)");
    const std::vector<LoggedEvent> index = readIndex(log_path);
    auto lcm = openLcm(lcm_url);
    AnswerWatch answers;
    lcm->subscribe(answer_channel, &AnswerWatch::onAnswer, &answers);
    installStopSignalHandlers();

    std::int64_t sent = 0, unanswered = 0;
    const auto started = std::chrono::steady_clock::now();
    auto last_progress = started;
    const std::int64_t pass_us = passDurationUs(index, options);
    // Every pass sends the same events at the same offsets from its own start.
    const std::vector<PlannedEvent> plan = planPass(index, options);
    if (plan.empty()) throw std::runtime_error("no event of the log is in the window and the channel filter");
    const double span_s = plan.back().due_us * 1e-6;
    for (int pass = 0; !stopRequested() && (options.loops == 0 || pass < options.loops); ++pass) {
      if (pass > 0 && !lockstep && !step) {
        // The next pass starts one window's span after the last began.
        const auto due = started + std::chrono::microseconds(pass * pass_us);
        while (!stopRequested() && std::chrono::steady_clock::now() < due) lcm->handleTimeout(20);
      }
      lcm::LogFile log(log_path, "r");
      const auto pass_start = std::chrono::steady_clock::now();
      const std::int64_t pass_start_wall_us = wallClockMicros();
      const std::int64_t first_timestamp = index[plan.front().index].timestamp_us;
      std::size_t next = 0, position = 0;
      for (const lcm::LogEvent* e = log.readNextEvent(); e && next < plan.size() && !stopRequested();
           e = log.readNextEvent(), ++position) {
        if (position != plan[next].index) continue;
        const PlannedEvent& p = plan[next++];
        const bool paced = e->channel == lockstep_channel;  // by its name in the log
        if (step && paced) {
          std::fprintf(stderr, "\n%s at %.3f s: Enter to send ", p.channel.c_str(), p.due_us * 1e-6 * options.speed);
          std::string line;
          if (!std::getline(std::cin, line)) break;
        }
        if (!lockstep && !step) {
          // Keep the log's clock: wait until this event is due, handling LCM meanwhile.
          const auto due = pass_start + std::chrono::microseconds(p.due_us);
          while (!stopRequested()) {
            const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(due - std::chrono::steady_clock::now());
            if (left.count() <= 0) break;
            lcm->handleTimeout(static_cast<int>(std::min<long>(left.count(), 100)));
          }
        }
        const auto utime_recorded = messageUtime(e->data, e->datalen);
        if (restamp && utime_recorded && *utime_recorded != 0) {
          std::vector<std::uint8_t> data(static_cast<const std::uint8_t*>(e->data),
                                         static_cast<const std::uint8_t*>(e->data) + e->datalen);
          // One mapping a pass, a function of the recorded utime alone: a grid and its validity
          // keep one utime, and a message is as old when it goes out as it was when logged.
          writeUtime(data, pass_start_wall_us + static_cast<std::int64_t>((*utime_recorded - first_timestamp) / options.speed));
          lcm->publish(p.channel, data.data(), static_cast<unsigned>(data.size()));
        } else {
          lcm->publish(p.channel, e->data, static_cast<unsigned>(e->datalen));
        }
        ++sent;
        if (lockstep && paced) {
          const auto utime = messageUtime(e->data, e->datalen);  // (as recorded: --restamp and --lockstep do not mix)
          const auto give_up = std::chrono::steady_clock::now() + std::chrono::duration<double>(lockstep_timeout_s);
          while (utime && answers.latest_answered != *utime && !stopRequested() &&
                 std::chrono::steady_clock::now() < give_up)
            lcm->handleTimeout(20);
          if (utime && answers.latest_answered != *utime) ++unanswered;
        } else {
          lcm->handleTimeout(0);
        }
        const auto now = std::chrono::steady_clock::now();
        if (!quiet && now - last_progress > std::chrono::milliseconds(500)) {
          const double at = p.due_us * 1e-6;
          std::fprintf(stderr, "\rpass %d: %6.1f / %.1f s of the log (%3.0f %%), %lld sent", pass + 1, at * options.speed,
                       span_s * options.speed, span_s > 0 ? 100.0 * at / span_s : 100.0, static_cast<long long>(sent));
          last_progress = now;
        }
      }
    }
    const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    if (!quiet) std::fprintf(stderr, "\n");
    spdlog::info("sent {} messages in {:.2f} s{}", sent, wall_s,
                 lockstep ? ", " + std::to_string(unanswered) + " frames unanswered" : std::string());
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
