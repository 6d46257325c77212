// poleguard_base_driver: VELOCITY_COMMAND in, P2OS to the Pioneer (serial port or TCP), BASE_STATE out.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cmath>
#include <exception>
#include <optional>

#include "poleguard/base_driver/base_driver_config.hpp"
#include "poleguard/base_driver/base_link.hpp"
#include "poleguard/base_driver/command_intake.hpp"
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

// VELOCITY_COMMAND to the link: every message of a loop turn is taken (the queue is drained), and
// the link acts on the newest accepted, for the rest of its life by its utime.
class CommandInput {
 public:
  CommandInput(BaseLink& link, CommandIntake& intake, ProcessCounters& counters)
      : link_(link), intake_(intake), counters_(counters) {}
  void onCommand(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    ++counters_.received;
    const IntakeResult result = intake_.onMessage(rbuf->data, static_cast<int>(rbuf->data_size), wallClockMicros());
    counters_.lost += result.lost;
    if (result.outcome == IntakeOutcome::kRejected) {
      ++counters_.rejected;
      return warn("VELOCITY_COMMAND rejected: it " + result.why);
    }
    if (result.outcome == IntakeOutcome::kDropped) {
      ++counters_.dropped;
      return warn("VELOCITY_COMMAND dropped: it " + result.why);
    }
    const AcceptedCommand& c = *result.command;
    const auto timeout_us = static_cast<std::int64_t>(link_.params().command_timeout_s * 1e6);
    const std::int64_t valid_for = c.stop ? timeout_us : std::max<std::int64_t>(0, timeout_us - c.age_us);
    if (!link_.setCommand(c.linear_mps, c.angular_radps, steadyClockMicros(), valid_for)) {
      ++counters_.rejected;
      return warn("VELOCITY_COMMAND rejected: it holds NaN or an infinite velocity");
    }
    ++accepted_this_turn_;
  }
  // Called once a loop turn has drained the queue: of what it accepted, all but the newest were
  // superseded before reaching the wheels.
  void endTurn() {
    if (accepted_this_turn_ > 1) counters_.dropped += accepted_this_turn_ - 1;
    accepted_this_turn_ = 0;
  }

 private:
  void warn(const std::string& what) { warnLimited(limit_, what); }
  BaseLink& link_;
  CommandIntake& intake_;
  ProcessCounters& counters_;
  WarningLimiter limit_;
  int accepted_this_turn_ = 0;
};

base_state_t toMessage(const BaseReport& r, std::int64_t utime) {
  base_state_t msg{};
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
  std::string config_path, serial, tcp, lcm_url, key_file;
  int baud = 0;
  app.add_option("-c,--config", config_path, "base_driver YAML config")->check(CLI::ExistingFile);
  app.add_option("--serial", serial, "serial port, e.g. /dev/ttyUSB0 (overrides the config)");
  app.add_option("--baud", baud, "serial speed: 9600 (older controllers) or 115200 (ARCOS)");
  app.add_option("--tcp", tcp, "host:port of a MobileSim-compatible server (overrides the config)");
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  app.add_option("--key-file", key_file, "bus key (overrides the config; default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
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
    if (!key_file.empty()) config.auth.key_file = key_file;
    const BaseLinkParams params = config.link;
    // Refuse to start without the bus key: nothing unauthenticated ever reaches the wheels.
    const auth::Key key = auth::readKeyFile(config.auth.resolvedKeyPath());
    CommandIntakeParams intake_params;
    intake_params.max_age_s = params.command_timeout_s;
    intake_params.max_skew_s = config.auth.window.max_skew_s;
    intake_params.window = config.auth.window;

    LcmBus bus(lcm_url);
    lcm::LCM* lcm = &bus.lcm();
    ProcessCounters counters;
    BaseLink link(params);
    CommandIntake intake(key, intake_params);
    CommandInput input(link, intake, counters);
    // Room for seconds of commands: after a stall every queued one is seen (and dropped as stale),
    // none discarded uncounted by LCM's queue (its default holds 30).
    lcm->subscribe(channels::kVelocityCommand, &CommandInput::onCommand, &input)->setQueueCapacity(5000);
    StatusReporter status(bus, "base_driver");
    installStopSignalHandlers();

    int fd = -1;
    bool announced = false;
    std::int64_t next_connect_us = 0, next_tick_us = 0, last_state_us = 0, last_sip_wall_us = 0;
    const auto state_period_us = static_cast<std::int64_t>(config.state_period_s * 1e6);
    std::uint8_t buffer[512];
    auto drop_link = [&](const std::string& why) {
      spdlog::warn("link to {} lost: {}", endpoint.describe(), why);
      close(fd);
      fd = -1;
      link.disconnected();
      next_connect_us = steadyClockMicros() + 1'000'000;
    };
    // BASE_STATE: its utime is when the newest status packet was read (not when it is published),
    // and while the link is down it still goes out, saying so.
    auto publish_state = [&] {
      const base_state_t state = toMessage(link.report(), last_sip_wall_us);
      lcm->publish(channels::kBaseState, &state);
      ++counters.published;
      last_state_us = steadyClockMicros();
    };
    while (!stopRequested()) {
      std::int64_t now = steadyClockMicros();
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
      // Wait for commands or the robot, no longer than the next thing due.
      std::int64_t due = now + 50'000;
      if (fd >= 0) due = std::min(due, next_tick_us);
      if (const auto stale_stop_due = link.staleStopDueUs()) due = std::min(due, *stale_stop_due);
      if (link.state() != LinkState::kOpen) due = std::min(due, last_state_us + state_period_us);
      pollfd fds[2] = {{lcm->getFileno(), POLLIN, 0}, {fd, POLLIN, 0}};
      const int wait_ms = static_cast<int>(std::clamp<std::int64_t>((due - now + 999) / 1000, 0, 50));
      if (poll(fds, fd >= 0 ? 2 : 1, wait_ms) < 0 && errno != EINTR) throw std::runtime_error("poll failed");
      if (fds[0].revents & POLLIN) {
        // Everything queued, not one message a turn: the link acts on the newest.
        for (int i = 0; i < 10'000 && lcm->handleTimeout(0) > 0; ++i) {
        }
        input.endTurn();
      }
      if (fd >= 0 && (fds[1].revents & (POLLIN | POLLHUP | POLLERR))) {
        const long n = readSome(fd, buffer, sizeof buffer, 0);
        if (n < 0) {
          drop_link("closed by the robot");
          continue;
        }
        const std::int64_t read_wall_us = wallClockMicros();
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
          last_sip_wall_us = read_wall_us;
          publish_state();
        }
      }
      now = steadyClockMicros();
      if (fd >= 0) {
        const auto stale_stop_due = link.staleStopDueUs();
        if (now >= next_tick_us || (stale_stop_due && now >= *stale_stop_due)) {
          next_tick_us = now + 50'000;
          const Bytes out = link.tick(now);
          if (!out.empty() && !writeAll(fd, out.data(), out.size())) {
            drop_link("write failed");
            continue;
          }
          if (link.linkLost(now)) drop_link("no SIP for 2 s");
        }
      }
      if (steadyClockMicros() - last_state_us >= state_period_us) publish_state();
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
    spdlog::info("VELOCITY_COMMAND: received {}, dropped {}, rejected {}, lost {}", counters.received, counters.dropped,
                 counters.rejected, counters.lost);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
