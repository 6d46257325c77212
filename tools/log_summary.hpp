#pragma once
// What a bus recording holds (poleguard_log_summary): each channel's type, count, rate, size and seq
// gaps; PROCESS_STATUS over time; the controller's command reasons; and any channel's fields as CSV.
// Events in, text out: no LCM, no files.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace poleguard {

// One message's scalar fields, by name, as text (nested ones as "auth.seq"); empty if the bytes are
// not a poleguard type or do not decode. `type` gets the type's name ("" if unknown).
struct MessageFields {
  std::string type;
  std::vector<std::string> names;
  std::vector<std::string> values;
  bool decoded = false;
};
MessageFields fieldsOf(const void* data, int size);

class LogSummary {
 public:
  explicit LogSummary(double status_every_s = 10.0) : status_every_us_(static_cast<std::int64_t>(status_every_s * 1e6)) {}
  void add(const std::string& channel, std::int64_t timestamp_us, const void* data, int size);
  std::string text() const;

 private:
  struct Channel {
    std::string type;
    std::int64_t count = 0, undecodable = 0, bytes = 0;
    std::int64_t first_us = 0, last_us = 0;
    bool has_seq = false;
    std::int64_t last_seq = 0, seq_missing = 0, seq_restarts = 0;
    std::map<std::string, std::int64_t> notes;  // e.g. DEPTH's compressions
  };
  std::int64_t status_every_us_;
  std::int64_t first_us_ = -1;  // the first event's: status windows count from it
  std::int64_t earliest_us_ = 0, latest_us_ = 0, events_ = 0;
  std::map<std::string, Channel> channels_;
  // PROCESS_STATUS: per window start (from the log's start), per process, its last report's fields.
  std::map<std::int64_t, std::map<std::string, std::vector<std::string>>> status_windows_;
  std::map<std::string, std::int64_t> reasons_;  // VELOCITY_COMMAND's reason, by name
  std::int64_t commands_ = 0;
};

// A header line and a line per message on `channel`, comma-separated: log_utime, then its fields.
// Messages that do not decode are left out.
class CsvExport {
 public:
  explicit CsvExport(std::string channel) : channel_(std::move(channel)) {}
  // The line for this event, with the header first the first time; "" if it is not on the channel.
  std::string add(const std::string& channel, std::int64_t timestamp_us, const void* data, int size);
  std::int64_t rows() const { return rows_; }

 private:
  std::string channel_;
  bool header_done_ = false;
  std::int64_t rows_ = 0;
};

}  // namespace poleguard
