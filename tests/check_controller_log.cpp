// Checks a bus recording of the controller made while the detector's expected outputs played:
// a command for every frame, each carrying its frame's utime; zero "stale" commands within 300 ms of
// the last input; a STOP when it was told to stop; and its PROCESS_STATUS. With --stale-only (the
// log played as recorded, its frames long captured): no command but zero ones.
#include <cstdio>
#include <set>
#include <string>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/tool_main.hpp"
#include "poleguard/obstacle_grid_t.hpp"
#include "poleguard/process_status_t.hpp"
#include "poleguard/velocity_command_t.hpp"

static int run(int argc, char** argv) {
  using namespace poleguard;
  const bool stale_only = argc == 3 && std::string(argv[2]) == "--stale-only";
  if (argc != 2 && !stale_only) {
    std::fprintf(stderr, "usage: %s RECORDED.lcmlog [--stale-only]\n", argv[0]);
    return 2;
  }
  int passed = 0, failed = 0;
  auto check = [&](bool ok, const std::string& what) {
    (ok ? passed : failed)++;
    std::printf("%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
  };
  std::set<std::int64_t> frame_utimes, commanded_utimes;
  std::int64_t last_input_us = 0, first_stale_after_input_us = -1;
  int law_commands = 0, stops = 0, statuses = 0, stale = 0, moving = 0;
  bool nan = false;
  forEachLogEvent(argv[1], [&](const lcm::LogEvent& e) {
    if (e.channel == channels::kObstacleGrid) {
      obstacle_grid_t g;
      if (decodeMessage(g, e.data, e.datalen)) frame_utimes.insert(g.utime);
      last_input_us = e.timestamp;
      first_stale_after_input_us = -1;
    } else if (e.channel == channels::kVelocityCommand) {
      velocity_command_t c;
      if (!decodeMessage(c, e.data, e.datalen)) return;
      nan |= !(c.linear_mps == c.linear_mps) || !(c.angular_radps == c.angular_radps);
      stale += c.reason == velocity_command_t::REASON_STALE;
      moving += c.linear_mps != 0.0f || c.angular_radps != 0.0f;
      if (c.reason == velocity_command_t::REASON_CRUISE || c.reason == velocity_command_t::REASON_AVOID) {
        ++law_commands;
        commanded_utimes.insert(c.utime);
      } else if (c.reason == velocity_command_t::REASON_STALE && last_input_us > 0 && first_stale_after_input_us < 0 &&
                 c.linear_mps == 0.0f && c.angular_radps == 0.0f) {
        first_stale_after_input_us = e.timestamp;
      } else if (c.reason == velocity_command_t::REASON_STOP && c.linear_mps == 0.0f) {
        ++stops;
      }
    } else if (e.channel == channels::kProcessStatus) {
      process_status_t s;
      if (decodeMessage(s, e.data, e.datalen) && s.name == "controller") ++statuses;
    }
  });
  check(!frame_utimes.empty(), std::to_string(frame_utimes.size()) + " frames played");
  if (stale_only) {
    check(law_commands == 0 && moving == 0 && stale > 0,
          std::to_string(stale) + " stale commands, " + std::to_string(moving) + " that move: stale input steers nothing");
    std::printf("%d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
  }
  check(commanded_utimes == frame_utimes,
        std::to_string(commanded_utimes.size()) + " frames commanded, each with its frame's utime");
  check(first_stale_after_input_us > 0 && first_stale_after_input_us - last_input_us <= 300'000,
        "zero stale command " + std::to_string((first_stale_after_input_us - last_input_us) / 1000) +
            " ms after the last input");
  check(stops >= 1, "a STOP command at shutdown");
  check(statuses >= 1, "PROCESS_STATUS from the controller");
  check(!nan, "no NaN in any command");
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}

int main(int argc, char** argv) { return poleguard::mainReportingErrors(argc, argv, run); }
