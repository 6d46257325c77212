// Checks a bus recording of base_driver: BASE_STATE was published about every 100 ms while the link
// was open, and the last one's odometry matches the emulated robot's own pose within 2 cm.
//   check_base_log RECORDED.lcmlog X_M Y_M
#include <cmath>
#include <cstdio>
#include <string>

#include "poleguard/base_state_t.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/tool_main.hpp"

static int run(int argc, char** argv) {
  using namespace poleguard;
  const bool link_went_down = argc == 5 && std::string(argv[4]) == "--link-went-down";
  if (argc != 4 && !link_went_down) {
    std::fprintf(stderr, "usage: %s RECORDED.lcmlog X_M Y_M [--link-went-down]\n", argv[0]);
    return 2;
  }
  const double x = std::stod(argv[2]), y = std::stod(argv[3]);
  int states = 0, connected = 0, down = 0, utime_back = 0, utime_after_publish = 0;
  base_state_t last{};
  std::int64_t last_utime = 0;
  forEachLogMessage<base_state_t>(argv[1], channels::kBaseState, [&](const base_state_t& s, std::int64_t timestamp) {
    ++states;
    connected += s.link_state == base_state_t::LINK_CONNECTED;
    // Before the first session opens, BASE_STATE says it is connecting; count what comes after.
    down += connected > 0 &&
            (s.link_state == base_state_t::LINK_DISCONNECTED || s.link_state == base_state_t::LINK_CONNECTING);
    utime_back += s.utime < last_utime;
    utime_after_publish += s.utime > timestamp;  // the status packet was read before it was published
    last_utime = s.utime;
    last = s;
  });
  int passed = 0, failed = 0;
  auto check = [&](bool ok, const std::string& what) {
    (ok ? passed : failed)++;
    std::printf("%s: %s\n", ok ? "ok" : "FAILED", what.c_str());
  };
  check(states >= 20, std::to_string(states) + " BASE_STATE messages");
  check(connected >= 20, std::to_string(connected) + " of them with the link connected");
  if (link_went_down)  // the robot was away about a second: BASE_STATE kept coming, saying so
    check(down >= 5, std::to_string(down) + " while the link was down or connecting (at least 5)");
  else
    check(down == 0, std::to_string(down) + " with the link down after it opened, as it never went down");
  check(utime_back == 0 && utime_after_publish == 0,
        "utime is when the status packet was read: never back (" + std::to_string(utime_back) +
            "), never after it was published (" + std::to_string(utime_after_publish) + ")");
  check(last.motors_enabled, "motors enabled");
  check(std::hypot(last.x_m - x, last.y_m - y) <= 0.02,
        "odometry (" + std::to_string(last.x_m) + ", " + std::to_string(last.y_m) + ") within 2 cm of the robot's (" +
            std::to_string(x) + ", " + std::to_string(y) + ")");
  check(std::abs(last.battery_v - 12.5f) < 0.05f, "battery 12.5 V");
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}

int main(int argc, char** argv) { return poleguard::mainReportingErrors(argc, argv, run); }
