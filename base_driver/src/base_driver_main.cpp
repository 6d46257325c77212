// poleguard_base_driver: VELOCITY_COMMAND in, P2OS to the Pioneer (serial port or TCP), BASE_STATE out.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <termios.h>
#include <unistd.h>

#include <cmath>
#include <exception>
#include <optional>

#include "poleguard/base_driver/base_driver_config.hpp"
#include "poleguard/base_driver/base_link.hpp"
#include "poleguard/base_driver/transport.hpp"
#include "poleguard/base_state_t.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/velocity_command_t.hpp"

namespace {
using namespace poleguard;
using namespace poleguard::p2os;

struct Endpoint {
  std::string serial_port;
  int baud = 9600;
  std::string tcp_host = "127.0.0.1";
  int tcp_port = 8101;
  int open() const { return serial_port.empty() ? connectTcp(tcp_host, tcp_port) : openSerialPort(serial_port, baud); }
  std::string describe() const {
    return serial_port.empty() ? tcp_host + ":" + std::to_string(tcp_port) : serial_port + " at " + std::to_string(baud);
  }
};

class CommandInput {
 public:
  CommandInput(BaseLink& link, ProcessCounters& counters) : link_(link), counters_(counters) {}
  void onCommand(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    ++counters_.received;
    velocity_command_t msg;
    if (!decodeMessage(msg, rbuf->data, static_cast<int>(rbuf->data_size))) {
      ++counters_.rejected;
      warn("VELOCITY_COMMAND does not decode");
      return;
    }
    const std::int64_t now = steadyClockMicros();
    const std::string why =
        gate_.check(msg.utime, msg.linear_mps, msg.angular_radps, now);
    if (!why.empty() || !link_.setCommand(msg.linear_mps, msg.angular_radps, now)) {
      ++counters_.rejected;
      warn("VELOCITY_COMMAND rejected: " + (why.empty() ? std::string("holds NaN or an infinite velocity") : why));
    }
  }

 private:
  void warn(const std::string& what) { warnLimited(limit_, what); }
  BaseLink& link_;
  CommandGate gate_;
  ProcessCounters& counters_;
  LogRateLimiter limit_;
};

base_state_t toMessage(const BaseReport& r, std::int64_t utime) {
  base_state_t msg;
  msg.utime = utime;
  msg.x_m = r.x_m;
  msg.y_m = r.y_m;
  msg.theta_rad = r.theta_rad;
  msg.linear_mps = static_cast<float>(r.linear_mps);
  msg.angular_radps = static_cast<float>(r.angular_radps);
  msg.battery_v = static_cast<float>(r.battery_v);
  msg.stall_left = r.left_stalled;
  msg.stall_right = r.right_stalled;
  msg.motors_enabled = r.motors_enabled;
  msg.link_state = r.link == LinkState::kOpen           ? base_state_t::LINK_CONNECTED
                   : r.link == LinkState::kDisconnected ? base_state_t::LINK_DISCONNECTED
                                                        : base_state_t::LINK_CONNECTING;
  return msg;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poleguard base driver: velocity commands to a Pioneer over P2OS"};
  std::string config_path, serial, tcp, lcm_url;
  int baud = 0;
  app.add_option("-c,--config", config_path, "base_driver YAML config")->check(CLI::ExistingFile);
  app.add_option("--serial", serial, "serial port, e.g. /dev/ttyUSB0 (overrides the config)");
  app.add_option("--baud", baud, "serial speed: 9600 (older controllers) or 115200 (ARCOS)");
  app.add_option("--tcp", tcp, "host:port of a MobileSim-compatible server (overrides the config)");
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  CLI11_PARSE(app, argc, argv);
  try {
    BaseDriverConfig config = config_path.empty() ? loadBaseDriverConfig(ConfigReader::fromString("{}"))
                                                  : loadBaseDriverConfigFile(config_path);
    Endpoint endpoint{config.serial_port, config.baud, config.tcp_host, config.tcp_port};
    if (!serial.empty()) endpoint.serial_port = serial;
    if (baud != 0) endpoint.baud = baud;
    if (!tcp.empty()) {
      const auto colon = tcp.rfind(':');
      if (colon == std::string::npos) throw std::invalid_argument("--tcp wants host:port, got '" + tcp + "'");
      endpoint.serial_port.clear();
      endpoint.tcp_host = tcp.substr(0, colon);
      endpoint.tcp_port = std::stoi(tcp.substr(colon + 1));
    }
    if (lcm_url.empty()) lcm_url = config.lcm_url;
    const BaseLinkParams params = config.link;

    auto lcm = openLcm(lcm_url);
    ProcessCounters counters;
    BaseLink link(params);
    CommandInput input(link, counters);
    lcm->subscribe(channels::kVelocityCommand, &CommandInput::onCommand, &input);
    StatusReporter status(*lcm, "base_driver");
    installStopSignalHandlers();

    int fd = -1;
    bool announced = false;
    std::int64_t next_connect_us = 0, next_tick_us = 0;
    std::uint8_t buffer[512];
    auto drop_link = [&](const std::string& why) {
      spdlog::warn("link to {} lost: {}", endpoint.describe(), why);
      close(fd);
      fd = -1;
      link.disconnected();
      next_connect_us = steadyClockMicros() + 1'000'000;
    };
    while (!stopRequested()) {
      const std::int64_t now = steadyClockMicros();
      if (fd < 0 && now >= next_connect_us) {
        try {
          fd = endpoint.open();
          spdlog::info("connected to {}", endpoint.describe());
          const Bytes hello = link.connected(now);
          if (!writeAll(fd, hello.data(), hello.size())) drop_link("write failed");
        } catch (const std::exception& e) {
          spdlog::warn("{}; retrying in 1 s", e.what());
          next_connect_us = now + 1'000'000;
        }
      }
      lcm->handleTimeout(fd < 0 ? 50 : 1);
      if (fd >= 0) {
        const long n = readSome(fd, buffer, sizeof buffer, 5);
        if (n < 0) {
          drop_link("closed by the robot");
          continue;
        }
        bool sip = false;
        const Bytes answer = link.receive(buffer, static_cast<std::size_t>(n), steadyClockMicros(), &sip);
        if (!answer.empty() && !writeAll(fd, answer.data(), answer.size())) {
          drop_link("write failed");
          continue;
        }
        if (link.state() == LinkState::kOpen && !announced) {
          announced = true;
          spdlog::info("robot '{}' subclass '{}'", link.report().robot_name, link.report().robot_subclass);
          if (!link.report().robot_known)
            spdlog::warn("no conversion factors for subclass '{}' (give them under robots: in the config); "
                         "using p3at's", link.report().robot_subclass);
        }
        if (link.state() != LinkState::kOpen) announced = false;
        if (link.state() == LinkState::kOpen && sip) {
          const base_state_t state = toMessage(link.report(), wallClockMicros());
          lcm->publish(channels::kBaseState, &state);
          ++counters.published;
        }
        const auto stale_stop_due = link.staleStopDueUs();
        if (steadyClockMicros() >= next_tick_us || (stale_stop_due && steadyClockMicros() >= *stale_stop_due)) {
          next_tick_us = steadyClockMicros() + 50'000;
          const Bytes out = link.tick(steadyClockMicros());
          if (!out.empty() && !writeAll(fd, out.data(), out.size())) {
            drop_link("write failed");
            continue;
          }
          if (link.linkLost(steadyClockMicros())) drop_link("no SIP for 2 s");
        }
      }
      status.update(wallClockMicros(), toString(link.state()), counters);
    }
    if (fd >= 0) {
      const Bytes bye = link.shutdown();
      writeAll(fd, bye.data(), bye.size());
      tcdrain(fd);
      close(fd);
      spdlog::info("stopped the robot, disabled the motors and closed the session");
    }
    status.update(wallClockMicros(), "stopped", counters, true);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
