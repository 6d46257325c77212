#include "log_summary.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <functional>
#include <sstream>

#include "poleguard/auth_tag_t.hpp"
#include "poleguard/base_state_t.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/status_board.hpp"
#include "poleguard/depth_image_t.hpp"
#include "poleguard/depth_validity_t.hpp"
#include "poleguard/goal_status_t.hpp"
#include "poleguard/goal_t.hpp"
#include "poleguard/ground_plane_t.hpp"
#include "poleguard/local_map_t.hpp"
#include "poleguard/obstacle_grid_t.hpp"
#include "poleguard/process_status_t.hpp"
#include "poleguard/sim_truth_t.hpp"
#include "poleguard/velocity_command_t.hpp"
#include "poleguard/velocity_request_t.hpp"

namespace poleguard {
namespace {

std::string text(std::int64_t v) { return std::to_string(v); }
std::string text(double v) {
  char s[40];
  std::snprintf(s, sizeof s, "%.9g", v);
  return s;
}
std::string text(const std::string& v) {
  std::string quoted = "\"";
  for (char c : v) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

// The fields of each type, in its .lcm file's order; arrays by their length.
struct Row {
  std::vector<std::string> names, values;
  void add(const char* name, std::int64_t v) { push(name, text(v)); }
  void add(const char* name, double v) { push(name, text(v)); }
  void add(const char* name, const std::string& v) { push(name, text(v)); }
  void push(const char* name, std::string value) {
    names.emplace_back(name);
    values.push_back(std::move(value));
  }
  void auth(const auth_tag_t& a) {
    add("auth.sender", a.sender);
    add("auth.session", a.session);
    add("auth.seq", a.seq);
    add("auth.sent_utime", a.sent_utime);
  }
};

void fields(const velocity_command_t& m, Row& r) {
  r.add("utime", m.utime), r.add("seq", m.seq), r.add("linear_mps", double{m.linear_mps});
  r.add("angular_radps", double{m.angular_radps}), r.add("reason", std::int64_t{m.reason});
  r.add("reason_text", m.reason_text), r.auth(m.auth);
}
void fields(const sim_truth_t& m, Row& r) {
  r.add("utime", m.utime), r.add("seq", m.seq), r.add("x_m", m.x_m), r.add("y_m", m.y_m);
  r.add("theta_rad", m.theta_rad), r.add("linear_mps", double{m.linear_mps}), r.add("angular_radps", double{m.angular_radps});
  r.add("clearance_m", double{m.clearance_m}), r.add("in_collision", std::int64_t{m.in_collision});
  r.add("collisions_total", std::int64_t{m.collisions_total}), r.add("contact_kind", std::int64_t{m.contact_kind});
  r.add("contact_index", std::int64_t{m.contact_index}), r.add("contact_specular", std::int64_t{m.contact_specular});
  r.add("distance_travelled_m", m.distance_travelled_m), r.add("falls_total", std::int64_t{m.falls_total});
}
void fields(const base_state_t& m, Row& r) {
  r.add("utime", m.utime), r.add("x_m", m.x_m), r.add("y_m", m.y_m), r.add("theta_rad", m.theta_rad);
  r.add("linear_mps", double{m.linear_mps}), r.add("angular_radps", double{m.angular_radps});
  r.add("battery_v", double{m.battery_v}), r.add("stall_left", std::int64_t{m.stall_left});
  r.add("stall_right", std::int64_t{m.stall_right}), r.add("motors_enabled", std::int64_t{m.motors_enabled});
  r.add("link_state", std::int64_t{m.link_state}), r.add("sonar_count", std::int64_t{m.sonar_count});
}
void fields(const depth_validity_t& m, Row& r) {
  r.add("utime", m.utime), r.add("seq", m.seq), r.add("invalid_ratio", double{m.invalid_ratio});
  r.add("invalid_ratio_unmasked", double{m.invalid_ratio_unmasked}), r.add("num_pixels", std::int64_t{m.num_pixels});
  r.add("num_invalid", std::int64_t{m.num_invalid});
}
void fields(const goal_status_t& m, Row& r) {
  r.add("utime", m.utime), r.add("goal_seq", m.goal_seq), r.add("source", m.source), r.add("state", std::int64_t{m.state});
  r.add("goal_x_m", m.goal_x_m), r.add("goal_y_m", m.goal_y_m), r.add("distance_m", double{m.distance_m});
  r.add("path_m", double{m.path_m}), r.add("progress", double{m.progress}), r.add("elapsed_s", double{m.elapsed_s});
  r.add("reason", m.reason);
}
void fields(const velocity_request_t& m, Row& r) {
  r.add("utime", m.utime), r.add("seq", m.seq), r.add("source", m.source), r.add("priority", std::int64_t{m.priority});
  r.add("linear_mps", double{m.linear_mps}), r.add("angular_radps", double{m.angular_radps});
  r.add("hold_s", double{m.hold_s}), r.auth(m.auth);
}
void fields(const goal_t& m, Row& r) {
  r.add("utime", m.utime), r.add("seq", m.seq), r.add("source", m.source), r.add("x_m", m.x_m), r.add("y_m", m.y_m);
  r.add("has_heading", std::int64_t{m.has_heading}), r.add("heading_rad", double{m.heading_rad});
  r.add("tolerance_m", double{m.tolerance_m}), r.auth(m.auth);
}
void fields(const depth_image_t& m, Row& r) {
  r.add("utime", m.utime), r.add("seq", m.seq), r.add("width", std::int64_t{m.width}), r.add("height", std::int64_t{m.height});
  r.add("fx", double{m.fx}), r.add("fy", double{m.fy}), r.add("cx", double{m.cx}), r.add("cy", double{m.cy});
  r.add("format", std::int64_t{m.format}), r.add("compression", std::int64_t{m.compression});
  r.add("tilt_deg", double{m.tilt_deg}), r.add("data_size", std::int64_t{m.data_size});
}
void fields(const obstacle_grid_t& m, Row& r) {
  r.add("utime", m.utime), r.add("seq", m.seq), r.add("cell_size_m", double{m.cell_size_m});
  r.add("x_min_m", double{m.x_min_m}), r.add("y_min_m", double{m.y_min_m}), r.add("num_x", std::int64_t{m.num_x});
  r.add("num_y", std::int64_t{m.num_y}), r.add("num_obstacle_cells", std::int64_t{m.num_obstacle_cells});
  r.add("num_pole_cells", std::int64_t{m.num_pole_cells}), r.add("num_pass_under_pixels", std::int64_t{m.num_pass_under_pixels});
  r.add("num_below_floor_pixels", std::int64_t{m.num_below_floor_pixels});
}
void fields(const ground_plane_t& m, Row& r) {
  r.add("utime", m.utime), r.add("normal_x", double{m.normal[0]}), r.add("normal_y", double{m.normal[1]});
  r.add("normal_z", double{m.normal[2]}), r.add("offset_m", double{m.offset_m});
  r.add("camera_height_m", double{m.camera_height_m}), r.add("pitch_deg", double{m.pitch_deg});
  r.add("roll_deg", double{m.roll_deg}), r.add("rms_residual_m", double{m.rms_residual_m});
  r.add("inlier_ratio", double{m.inlier_ratio}), r.add("num_points", std::int64_t{m.num_points});
  r.add("num_frames", std::int64_t{m.num_frames}), r.auth(m.auth);
}
void fields(const local_map_t& m, Row& r) {
  r.add("utime", m.utime), r.add("seq", m.seq), r.add("resolution_m", double{m.resolution_m});
  r.add("origin_x_m", m.origin_x_m), r.add("origin_y_m", m.origin_y_m), r.add("num_x", std::int64_t{m.num_x});
  r.add("num_y", std::int64_t{m.num_y}), r.add("robot_x_m", m.robot_x_m), r.add("robot_y_m", m.robot_y_m);
  r.add("robot_theta_rad", m.robot_theta_rad);
}
void fields(const process_status_t& m, Row& r) {
  r.add("utime", m.utime), r.add("name", m.name), r.add("state", m.state), r.add("received", m.received);
  r.add("published", m.published), r.add("dropped", m.dropped), r.add("rejected", m.rejected), r.add("lost", m.lost);
}

struct KnownType {
  const char* name;
  std::int64_t hash;
  std::function<bool(const void*, int, Row&)> decode;
};

template <class M>
KnownType known(const char* name) {
  return {name, M::getHash(), [](const void* data, int size, Row& row) {
            M m{};
            if (!decodeMessage(m, data, size)) return false;
            fields(m, row);
            return true;
          }};
}

const std::vector<KnownType>& knownTypes() {
  static const std::vector<KnownType> types{
      known<velocity_command_t>("velocity_command_t"), known<sim_truth_t>("sim_truth_t"),
      known<base_state_t>("base_state_t"),             known<depth_validity_t>("depth_validity_t"),
      known<goal_status_t>("goal_status_t"),           known<velocity_request_t>("velocity_request_t"),
      known<goal_t>("goal_t"),                         known<depth_image_t>("depth_image_t"),
      known<obstacle_grid_t>("obstacle_grid_t"),       known<ground_plane_t>("ground_plane_t"),
      known<local_map_t>("local_map_t"),               known<process_status_t>("process_status_t")};
  return types;
}

std::int64_t fingerprintOf(const void* data, int size) {
  if (size < 8) return 0;
  const auto* b = static_cast<const std::uint8_t*>(data);
  std::uint64_t h = 0;
  for (int i = 0; i < 8; ++i) h = (h << 8) | b[i];
  return static_cast<std::int64_t>(h);
}

std::string valueOf(const MessageFields& f, const std::string& name) {
  for (std::size_t i = 0; i < f.names.size(); ++i)
    if (f.names[i] == name) return f.values[i];
  return "";
}

std::string unquoted(std::string v) {
  if (v.size() >= 2 && v.front() == '"') v = v.substr(1, v.size() - 2);
  return v;
}

const char* reasonName(int reason) {
  static const char* names[] = {"CRUISE",    "AVOID",     "BLIND_STOP", "BLIND_TURN",   "STALE",     "STOP",
                                "RECOVER",   "REQUESTED", "GUARD_SLOW", "GUARD_AROUND", "GUARD_STOP"};
  return reason >= 0 && reason < 11 ? names[reason] : "unknown";
}

std::string fixed(double v, int decimals) {
  char s[40];
  std::snprintf(s, sizeof s, "%.*f", decimals, v);
  return s;
}

}  // namespace

MessageFields fieldsOf(const void* data, int size) {
  MessageFields out;
  const std::int64_t hash = fingerprintOf(data, size);
  for (const auto& t : knownTypes()) {
    if (t.hash != hash) continue;
    out.type = t.name;
    Row row;
    out.decoded = t.decode(data, size, row);
    if (out.decoded) out.names = std::move(row.names), out.values = std::move(row.values);
    break;
  }
  return out;
}

void LogSummary::add(const std::string& channel, std::int64_t t, const void* data, int size) {
  if (first_us_ < 0) first_us_ = earliest_us_ = latest_us_ = t;
  earliest_us_ = std::min(earliest_us_, t);
  latest_us_ = std::max(latest_us_, t);
  ++events_;
  Channel& c = channels_[channel];
  if (c.count == 0) c.first_us = t;
  c.last_us = t;
  ++c.count;
  c.bytes += size;
  const MessageFields f = fieldsOf(data, size);
  if (c.type.empty()) c.type = f.type.empty() ? "(not a poleguard type)" : f.type;
  if (!f.type.empty() && !f.decoded) ++c.undecodable;
  if (!f.decoded) return;
  const std::string seq_text = valueOf(f, "seq");
  if (!seq_text.empty()) {
    const std::int64_t seq = std::stoll(seq_text);
    if (c.has_seq && seq > c.last_seq + 1) c.seq_missing += seq - c.last_seq - 1;
    if (c.has_seq && seq < c.last_seq) ++c.seq_restarts;  // the same again is no restart (a command answers its frame's seq)
    c.has_seq = true;
    c.last_seq = seq;
  }
  if (f.type == "depth_image_t") ++c.notes[valueOf(f, "compression") == "1" ? "zstd" : "uncompressed"];
  if (f.type == "velocity_command_t") {
    ++reasons_[reasonName(std::stoi(valueOf(f, "reason")))];
    ++commands_;
  }
  if (f.type == "process_status_t") {
    const std::int64_t window = (t - first_us_) / status_every_us_;
    status_windows_[window][unquoted(valueOf(f, "name"))] = {
        unquoted(valueOf(f, "state")), valueOf(f, "received"), valueOf(f, "published"),
        valueOf(f, "dropped"),        valueOf(f, "rejected"), valueOf(f, "lost")};
  }
}

std::string LogSummary::text() const {
  std::ostringstream out;
  const double span_s = events_ > 0 ? (latest_us_ - earliest_us_) * 1e-6 : 0.0;
  out << events_ << " events over " << fixed(span_s, 1) << " s on " << channels_.size() << " channels\n\n";
  std::vector<std::vector<std::string>> rows;
  for (const auto& [name, c] : channels_) {
    const double s = (c.last_us - c.first_us) * 1e-6;
    std::string notes;
    for (const auto& [note, n] : c.notes) notes += (notes.empty() ? "" : ", ") + note + " " + std::to_string(n);
    if (c.undecodable > 0) notes += (notes.empty() ? "" : ", ") + std::to_string(c.undecodable) + " undecodable";
    rows.push_back({name, c.type, std::to_string(c.count), c.count > 1 && s > 0 ? fixed((c.count - 1) / s, 1) : "-",
                    std::to_string(c.bytes / c.count), c.has_seq ? std::to_string(c.seq_missing) : "-",
                    c.has_seq ? std::to_string(c.seq_restarts) : "-", notes});
  }
  out << formatTable({"CHANNEL", "TYPE", "COUNT", "RATE_HZ", "BYTES_EACH", "SEQ_MISSING", "SEQ_RESTARTS", "NOTES"}, rows);
  if (commands_ > 0) {
    rows.clear();
    for (const auto& [reason, n] : reasons_)
      rows.push_back({reason, std::to_string(n), fixed(100.0 * n / commands_, 1) + " %"});
    out << "\ncommand reasons (VELOCITY_COMMAND)\n" << formatTable({"REASON", "COUNT", "SHARE"}, rows);
  }
  if (!status_windows_.empty()) {
    rows.clear();
    for (const auto& [window, processes] : status_windows_)
      for (const auto& [process, cells] : processes) {
        std::vector<std::string> row{fixed(window * status_every_us_ * 1e-6, 0) + " s", process};
        row.insert(row.end(), cells.begin(), cells.end());
        rows.push_back(std::move(row));
      }
    out << "\nPROCESS_STATUS over time (the last report in each " << fixed(status_every_us_ * 1e-6, 0) << " s)\n"
        << formatTable({"FROM", "PROCESS", "STATE", "RECEIVED", "PUBLISHED", "DROPPED", "REJECTED", "LOST"}, rows);
  }
  return out.str();
}

std::string CsvExport::add(const std::string& channel, std::int64_t t, const void* data, int size) {
  if (channel != channel_) return "";
  const MessageFields f = fieldsOf(data, size);
  if (!f.decoded) return "";
  std::string line;
  auto join = [](const std::vector<std::string>& cells) {
    std::string s;
    for (const auto& c : cells) s += "," + c;
    return s;
  };
  if (!header_done_) {
    line = "log_utime" + join(f.names) + "\n";
    header_done_ = true;
  }
  ++rows_;
  return line + std::to_string(t) + join(f.values) + "\n";
}

}  // namespace poleguard
