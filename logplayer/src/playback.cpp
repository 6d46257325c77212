#include "poleguard/logplayer/playback.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace poleguard {

void validate(const PlaybackOptions& o) {
  if (!(o.speed > 0.0) || !std::isfinite(o.speed)) throw std::invalid_argument("--speed must be above 0");
  if (o.start_s && *o.start_s < 0.0) throw std::invalid_argument("--start must not be negative");
  if (o.end_s && o.start_s && *o.end_s <= *o.start_s) throw std::invalid_argument("--end must come after --start");
  if (o.loops < 0) throw std::invalid_argument("--loop must not be negative");
  try {
    std::regex check(o.channel_regex);
  } catch (const std::regex_error& e) {
    throw std::invalid_argument("--channels '" + o.channel_regex + "' is not a regular expression: " + e.what());
  }
}

std::vector<PlannedEvent> planPass(const std::vector<LoggedEvent>& events, const PlaybackOptions& o) {
  std::vector<PlannedEvent> plan;
  if (events.empty()) return plan;
  const std::regex wanted(o.channel_regex);
  const std::int64_t log_start = events.front().timestamp_us;
  const std::int64_t from = log_start + (o.start_s ? static_cast<std::int64_t>(std::llround(*o.start_s * 1e6)) : 0);
  const std::int64_t to =
      o.end_s ? log_start + static_cast<std::int64_t>(std::llround(*o.end_s * 1e6)) : events.back().timestamp_us;
  std::int64_t first = -1;
  for (std::size_t i = 0; i < events.size(); ++i) {
    const auto& e = events[i];
    if (e.timestamp_us < from || e.timestamp_us > to || !std::regex_match(e.channel, wanted)) continue;
    if (first < 0) first = e.timestamp_us;
    const auto renamed = o.rename.find(e.channel);
    plan.push_back({i, renamed == o.rename.end() ? e.channel : renamed->second, e.timestamp_us - first});
  }
  for (auto& p : plan) p.due_us = static_cast<std::int64_t>(std::llround(p.due_us / o.speed));
  return plan;
}

std::int64_t passDurationUs(const std::vector<LoggedEvent>& events, const PlaybackOptions& o) {
  if (events.empty()) return 0;
  const std::int64_t log_start = events.front().timestamp_us, log_end = events.back().timestamp_us;
  const std::int64_t from = log_start + (o.start_s ? static_cast<std::int64_t>(std::llround(*o.start_s * 1e6)) : 0);
  const std::int64_t to =
      std::min(log_end, o.end_s ? log_start + static_cast<std::int64_t>(std::llround(*o.end_s * 1e6)) : log_end);
  const std::int64_t span = to > from ? to - from : 1'000'000;
  return static_cast<std::int64_t>(std::llround(span / o.speed));
}

void addRename(std::map<std::string, std::string>& rename, const std::string& spec) {
  const auto eq = spec.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == spec.size())
    throw std::invalid_argument("--rename wants FROM=TO, not '" + spec + "'");
  rename[spec.substr(0, eq)] = spec.substr(eq + 1);
}

}  // namespace poleguard
