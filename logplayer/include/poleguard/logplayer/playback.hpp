#pragma once
// What logplayer sends when: the plan of a replay, from the log's own clock. Pure; the process shell
// sleeps until each event is due and publishes it.
#include <cstdint>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

namespace poleguard {

struct LoggedEvent {
  std::int64_t timestamp_us = 0;  // lcm-logger's receive time
  std::string channel;
};

struct PlaybackOptions {
  double speed = 1.0;                    // 2: twice as fast as recorded
  std::optional<double> start_s;         // from the log's first event
  std::optional<double> end_s;
  std::string channel_regex = ".*";      // which channels (whole-name match, as lcm-logger's -c)
  std::map<std::string, std::string> rename;  // channel -> channel it is published on
  int loops = 1;                         // times through the window (0: until stopped)
};

struct PlannedEvent {
  std::size_t index;            // into the log's events
  std::string channel;          // published on (renamed)
  std::int64_t due_us;          // from the start of playback
};

// Throws std::invalid_argument naming the option at fault (speed <= 0, end before start, a bad regex).
void validate(const PlaybackOptions& options);

// One pass through the window: the events to send and when, from the first one in the window, at
// the log's pace divided by the speed. (Each loop is planned again from its own start.)
std::vector<PlannedEvent> planPass(const std::vector<LoggedEvent>& events, const PlaybackOptions& options);
// How long a pass lasts: the window's span in the log (whatever the channel filter lets through),
// divided by the speed; a loop's next pass starts then. A log of one event spans 1 s.
std::int64_t passDurationUs(const std::vector<LoggedEvent>& events, const PlaybackOptions& options);

// "FROM=TO" into the map; throws std::invalid_argument for anything else.
void addRename(std::map<std::string, std::string>& rename, const std::string& spec);

}  // namespace poleguard
