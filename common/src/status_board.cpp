#include "poleguard/common/status_board.hpp"

#include <algorithm>
#include <cstdio>

namespace poleguard {
namespace {
std::string fixed(double value, int decimals) {
  char text[32];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}
}  // namespace

void StatusBoard::update(const process_status_t& report, std::int64_t now_us) {
  auto [it, fresh] = by_name_.try_emplace(report.name);
  ReportedStatus& s = it->second;
  const double dt_s = (report.utime - s.last.utime) * 1e-6;
  // Rates from the sender's own clock; a restart (counts going back) or a repeated report gives none.
  if (!fresh && dt_s > 0 && report.received >= s.last.received && report.published >= s.last.published) {
    s.received_hz = (report.received - s.last.received) / dt_s;
    s.published_hz = (report.published - s.last.published) / dt_s;
  } else if (!fresh) {
    s.received_hz = s.published_hz = 0.0;
  }
  s.last = report;
  s.heard_us = now_us;
}

const ReportedStatus* StatusBoard::find(const std::string& name) const {
  const auto it = by_name_.find(name);
  return it == by_name_.end() ? nullptr : &it->second;
}

std::vector<ReportedStatus> StatusBoard::all() const {
  std::vector<ReportedStatus> out;
  for (const auto& [name, s] : by_name_) out.push_back(s);
  return out;
}

std::vector<std::string> statusColumns() { return {"STATE", "HEARD", "RX/S", "TX/S", "DROPPED", "REJECTED", "LOST"}; }

std::vector<std::string> StatusBoard::cells(const std::string& name, std::int64_t now_us) const {
  const ReportedStatus* s = find(name);
  if (!s) return std::vector<std::string>(statusColumns().size(), "-");
  return {s->last.state,
          fixed((now_us - s->heard_us) * 1e-6, 1) + " s ago",
          fixed(s->received_hz, 1),
          fixed(s->published_hz, 1),
          std::to_string(s->last.dropped),
          std::to_string(s->last.rejected),
          std::to_string(s->last.lost)};
}

std::string formatTable(const std::vector<std::string>& headers, const std::vector<std::vector<std::string>>& rows) {
  std::vector<std::size_t> width(headers.size());
  for (std::size_t c = 0; c < headers.size(); ++c) width[c] = headers[c].size();
  for (const auto& row : rows)
    for (std::size_t c = 0; c < row.size() && c < width.size(); ++c) width[c] = std::max(width[c], row[c].size());
  std::string out;
  auto line = [&](const std::vector<std::string>& cells) {
    std::string text;
    for (std::size_t c = 0; c < width.size(); ++c) {
      const std::string cell = c < cells.size() ? cells[c] : "";
      text += cell;
      if (c + 1 < width.size()) text += std::string(width[c] - cell.size() + 2, ' ');
    }
    while (!text.empty() && text.back() == ' ') text.pop_back();
    out += text + "\n";
  };
  line(headers);
  for (const auto& row : rows) line(row);
  return out;
}

}  // namespace poleguard
