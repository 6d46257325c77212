#pragma once
// What the processes on a bus last said of themselves (PROCESS_STATUS), with the rates their counts
// imply, as a table: the launcher's live table and poleguard_status print it. Time is an argument.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "poleguard/process_status_t.hpp"

namespace poleguard {

struct ReportedStatus {
  process_status_t last;         // the newest report
  std::int64_t heard_us = 0;     // when it arrived (the listener's clock)
  double received_hz = 0.0;      // between the last two reports (0 until there are two)
  double published_hz = 0.0;
};

class StatusBoard {
 public:
  void update(const process_status_t& report, std::int64_t now_us);
  const ReportedStatus* find(const std::string& name) const;
  std::vector<ReportedStatus> all() const;  // by name
  // A process's cells for the columns of statusColumns(): dashes if it never reported.
  std::vector<std::string> cells(const std::string& name, std::int64_t now_us) const;

 private:
  std::map<std::string, ReportedStatus> by_name_;
};

// The columns StatusBoard::cells fills: state, age of the report, rates, dropped, rejected, lost.
std::vector<std::string> statusColumns();

// Rows under headers, each column as wide as its widest cell, two spaces apart; a line each.
std::string formatTable(const std::vector<std::string>& headers, const std::vector<std::vector<std::string>>& rows);

}  // namespace poleguard
