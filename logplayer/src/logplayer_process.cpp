#include "poleguard/logplayer/logplayer_process.hpp"

#include <lcm/lcm-cpp.hpp>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/process_shell.hpp"

namespace poleguard {
namespace {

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

std::vector<LoggedEvent> readIndex(const std::string& path) {
  std::vector<LoggedEvent> events;
  forEachLogEvent(path, [&](const lcm::LogEvent& e) { events.push_back({e.timestamp, e.channel}); });
  return events;
}

}  // namespace

LogplayerProcess::LogplayerProcess(std::string log_path, const PlaybackOptions& options, const Pacing& pacing)
    : log_path_(std::move(log_path)), options_(options), pacing_(pacing) {
  validate(options_);
  if (pacing_.restamp && pacing_.lockstep)
    throw std::invalid_argument("--restamp and --lockstep do not mix (lockstep matches answers by utime)");
  index_ = readIndex(log_path_);
  pass_us_ = passDurationUs(index_, options_);
  // Every pass sends the same events at the same offsets from its own start.
  plan_ = planPass(index_, options_);
  if (plan_.empty()) throw std::runtime_error("no event of the log is in the window and the channel filter");
}

LogplayerProcess::~LogplayerProcess() = default;

void LogplayerProcess::attach(Bus& bus) {
  bus_ = &bus;
  bus.subscribe(pacing_.answer_channel, [this](const void* data, int size) {
    if (auto u = messageUtime(data, size)) latest_answered_ = *u;
  });
}

int LogplayerProcess::tickPeriodMs() const {
  if (awaited_utime_ >= 0) return 20;
  const std::int64_t now = steadyClockMicros();
  if (!log_) {
    if (pass_ == 0 || pacing_.lockstep || pacing_.step) return 0;
    return static_cast<int>(std::clamp<std::int64_t>((started_us_ + pass_ * pass_us_ - now) / 1000, 0, 20));
  }
  if (pacing_.lockstep || pacing_.step || !pending_) return 0;
  return static_cast<int>(std::clamp<std::int64_t>((pass_start_us_ + plan_[next_].due_us - now) / 1000, 0, 100));
}

// The next pass starts one window's span after the last began (at once when paced by answers or Enter).
bool LogplayerProcess::startPassIfDue() {
  if (options_.loops != 0 && pass_ >= options_.loops) {
    done_ = true;
    return false;
  }
  const std::int64_t now = steadyClockMicros();
  if (started_us_ < 0) started_us_ = last_progress_us_ = now;
  if (pass_ > 0 && !pacing_.lockstep && !pacing_.step && now < started_us_ + pass_ * pass_us_) return false;
  log_ = std::make_unique<lcm::LogFile>(log_path_, "r");
  if (!log_->good()) throw std::runtime_error("cannot read the log " + log_path_);
  pass_start_us_ = steadyClockMicros();
  pass_start_wall_us_ = bus_->now();
  next_ = position_ = 0;
  pending_ = nullptr;
  return true;
}

const lcm::LogEvent* LogplayerProcess::nextPlannedEvent() {
  while (!pending_ && next_ < plan_.size()) {
    const lcm::LogEvent* e = log_->readNextEvent();
    if (!e) break;
    if (position_++ == plan_[next_].index) pending_ = e;
  }
  return pending_;
}

void LogplayerProcess::tick(std::int64_t) {
  if (awaited_utime_ >= 0) {
    if (latest_answered_ != awaited_utime_ && steadyClockMicros() < give_up_us_) return;
    if (latest_answered_ != awaited_utime_) {
      // Said at the first and then every tenth: with nobody listening, each frame waits the timeout.
      if (unanswered_++ % 10 == 0)
        spdlog::warn("no {} answered the {} of utime {} within {:.1f} s: is a detector listening? ({} unanswered so far; "
                     "--lockstep-timeout-s sets the wait)",
                     pacing_.answer_channel, pacing_.paced_channel, awaited_utime_, pacing_.lockstep_timeout_s, unanswered_);
    }
    awaited_utime_ = -1;
  }
  if (!log_ && !startPassIfDue()) return;
  const lcm::LogEvent* e = nextPlannedEvent();
  if (!e) {  // the pass is over
    log_.reset();
    ++pass_;
    return;
  }
  const PlannedEvent& planned = plan_[next_];
  const bool paced = e->channel == pacing_.paced_channel;
  if (pacing_.step && paced) {
    std::fprintf(stderr, "\n%s at %.3f s: Enter to send ", planned.channel.c_str(), planned.due_us * 1e-6 * options_.speed);
    std::string line;
    if (!std::getline(std::cin, line)) {
      done_ = true;
      return;
    }
  }
  // Keep the log's clock: wait until this event is due, the bus served meanwhile.
  if (!pacing_.lockstep && !pacing_.step && steadyClockMicros() < pass_start_us_ + planned.due_us) return;
  send(*e, planned);
  if (pacing_.lockstep && paced) {
    // (As recorded: --restamp and --lockstep do not mix.)
    if (const auto utime = messageUtime(e->data, e->datalen)) {
      awaited_utime_ = *utime;
      give_up_us_ = steadyClockMicros() + static_cast<std::int64_t>(pacing_.lockstep_timeout_s * 1e6);
    }
  }
  pending_ = nullptr;
  ++next_;
  showProgress(planned);
}

void LogplayerProcess::send(const lcm::LogEvent& e, const PlannedEvent& planned) {
  const auto utime_recorded = messageUtime(e.data, e.datalen);
  if (pacing_.restamp && utime_recorded && *utime_recorded != 0) {
    std::vector<std::uint8_t> data(static_cast<const std::uint8_t*>(e.data), static_cast<const std::uint8_t*>(e.data) + e.datalen);
    // One mapping a pass, a function of the recorded utime alone: a grid and its validity keep one
    // utime, and a message is as old when it goes out as it was when logged.
    const std::int64_t first_timestamp = index_[plan_.front().index].timestamp_us;
    writeUtime(data, pass_start_wall_us_ + static_cast<std::int64_t>((*utime_recorded - first_timestamp) / options_.speed));
    bus_->publishBytes(planned.channel, data.data(), static_cast<int>(data.size()));
  } else {
    bus_->publishBytes(planned.channel, e.data, e.datalen);
  }
  ++counters_.published;
}

void LogplayerProcess::showProgress(const PlannedEvent& planned) {
  const std::int64_t now = steadyClockMicros();
  if (pacing_.quiet || now - last_progress_us_ <= 500'000) return;
  const double at = planned.due_us * 1e-6, span_s = plan_.back().due_us * 1e-6;
  std::fprintf(stderr, "\rpass %d: %6.1f / %.1f s of the log (%3.0f %%), %lld sent", pass_ + 1, at * options_.speed,
               span_s * options_.speed, span_s > 0 ? 100.0 * at / span_s : 100.0,
               static_cast<long long>(counters_.published));
  last_progress_us_ = now;
}

void LogplayerProcess::finish(std::int64_t) {
  const double wall_s = started_us_ < 0 ? 0.0 : (steadyClockMicros() - started_us_) * 1e-6;
  if (!pacing_.quiet) std::fprintf(stderr, "\n");
  spdlog::info("sent {} messages in {:.2f} s{}", counters_.published, wall_s,
               pacing_.lockstep ? ", " + std::to_string(unanswered_) + " frames unanswered" : std::string());
}

}  // namespace poleguard
