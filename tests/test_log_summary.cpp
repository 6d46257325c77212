// poleguard_log_summary's core: channels, seq gaps, command reasons, PROCESS_STATUS over time, CSV.
#include <gtest/gtest.h>

#include <sstream>

#include "log_summary.hpp"
#include "poleguard/common/message_bytes.hpp"
#include "poleguard/depth_image_t.hpp"
#include "poleguard/process_status_t.hpp"
#include "poleguard/velocity_command_t.hpp"

namespace poleguard {
namespace {

velocity_command_t command(std::int64_t seq, std::int8_t reason) {
  velocity_command_t c{};
  c.utime = 1000 + seq;
  c.seq = seq;
  c.linear_mps = 0.25f;
  c.reason = reason;
  c.reason_text = "say \"why\"";
  return c;
}

// The whitespace-separated cells of the first line of `text` that starts with `first`.
std::vector<std::string> row(const std::string& text, const std::string& first) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind(first + " ", 0) != 0) continue;
    std::istringstream cells(line);
    std::vector<std::string> out;
    for (std::string cell; cells >> cell;) out.push_back(cell);
    return out;
  }
  return {};
}

template <class M>
void add(LogSummary& s, const std::string& channel, std::int64_t t, const M& m) {
  const auto bytes = encodeMessage(m);
  s.add(channel, t, bytes.data(), static_cast<int>(bytes.size()));
}

TEST(LogSummary, ChannelsSeqGapsReasonsAndStatusOverTime) {
  LogSummary summary(10.0);
  // Commands 0, 1, 4 (two missing), then 0 again (a restart); a second of them.
  add(summary, "VELOCITY_COMMAND", 0, command(0, velocity_command_t::REASON_CRUISE));
  add(summary, "VELOCITY_COMMAND", 100'000, command(0, velocity_command_t::REASON_CRUISE));  // the same seq: no restart
  add(summary, "VELOCITY_COMMAND", 250'000, command(1, velocity_command_t::REASON_CRUISE));
  add(summary, "VELOCITY_COMMAND", 500'000, command(4, velocity_command_t::REASON_AVOID));
  add(summary, "VELOCITY_COMMAND", 1'000'000, command(0, velocity_command_t::REASON_STALE));
  depth_image_t depth{};
  depth.compression = depth_image_t::COMPRESSION_ZSTD;
  add(summary, "DEPTH", 100'000, depth);
  process_status_t status{};
  status.name = "detector";
  status.state = "running";
  status.rejected = 3;
  add(summary, "PROCESS_STATUS", 200'000, status);
  status.state = "waiting_for_plane";
  add(summary, "PROCESS_STATUS", 12'000'000, status);
  const std::uint8_t junk[4] = {1, 2, 3, 4};
  summary.add("NOISE", 300'000, junk, 4);
  const std::string text = summary.text();
  EXPECT_NE(text.find("9 events over 12.0 s on 4 channels"), std::string::npos) << text;
  // Five in a second: 4 Hz between the first and the last; seq 0, 0, 1, 4, 0: two missing, one restart.
  EXPECT_EQ(row(text, "VELOCITY_COMMAND"),
            (std::vector<std::string>{"VELOCITY_COMMAND", "velocity_command_t", "5", "4.0", "108", "2", "1"}));
  EXPECT_EQ(row(text, "DEPTH").back(), "1");  // "zstd 1"
  EXPECT_EQ(row(text, "DEPTH").at(7), "zstd");
  EXPECT_EQ(row(text, "NOISE").at(1), "(not");
  EXPECT_EQ(row(text, "CRUISE"), (std::vector<std::string>{"CRUISE", "3", "60.0", "%"}));
  EXPECT_EQ(row(text, "STALE"), (std::vector<std::string>{"STALE", "1", "20.0", "%"}));
  EXPECT_EQ(row(text, "0"), (std::vector<std::string>{"0", "s", "detector", "running", "0", "0", "0", "3", "0"}));
  EXPECT_EQ(row(text, "10").at(3), "waiting_for_plane");
}

TEST(LogSummary, CsvHasAHeaderAndALinePerMessageOfTheChannel) {
  CsvExport csv("VELOCITY_COMMAND");
  const auto bytes = encodeMessage(command(7, velocity_command_t::REASON_AVOID));
  const std::string first = csv.add("VELOCITY_COMMAND", 42, bytes.data(), static_cast<int>(bytes.size()));
  EXPECT_EQ(first.substr(0, first.find('\n')),
            "log_utime,utime,seq,linear_mps,angular_radps,reason,reason_text,auth.sender,auth.session,auth.seq,auth.sent_utime");
  EXPECT_EQ(first.substr(first.find('\n') + 1), "42,1007,7,0.25,0,1,\"say \"\"why\"\"\",\"\",0,0,0\n");
  EXPECT_EQ(csv.add("OTHER", 43, bytes.data(), static_cast<int>(bytes.size())), "");
  EXPECT_EQ(csv.add("VELOCITY_COMMAND", 44, bytes.data(), 5), "");  // cut short: left out
  EXPECT_EQ(csv.rows(), 1);
}

}  // namespace
}  // namespace poleguard
