#include "poleguard/base_driver/base_driver_process.hpp"

#include <spdlog/spdlog.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include "poleguard/base_driver/transport.hpp"
#include "poleguard/base_state_t.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/common/sonar_message.hpp"

namespace poleguard {
namespace {
using namespace poleguard::p2os;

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
  setSonar(msg, r.sonar, SonarBeam{});  // the P3-AT's beam
  return msg;
}

constexpr std::int64_t kLinkTickUs = 50'000;

}  // namespace

int Endpoint::open() const { return serial_port.empty() ? connectTcp(tcp_host, tcp_port) : openSerialPort(serial_port, baud); }

std::string Endpoint::describe() const {
  return serial_port.empty() ? tcp_host + ":" + std::to_string(tcp_port) : serial_port + " at " + std::to_string(baud);
}

Endpoint endpointOf(const BaseDriverConfig& config, const std::string& serial, int baud, const std::string& tcp) {
  if (!serial.empty() && !tcp.empty()) throw std::invalid_argument("give --serial or --tcp, not both");
  if (baud != 0 && baud != 9600 && baud != 19200 && baud != 38400 && baud != 57600 && baud != 115200)
    throw std::invalid_argument("--baud must be 9600, 19200, 38400, 57600 or 115200, got " + std::to_string(baud));
  Endpoint endpoint{config.serial_port, config.baud, config.tcp_host, config.tcp_port};
  if (!serial.empty()) endpoint.serial_port = serial;
  if (baud != 0) endpoint.baud = baud;
  if (!tcp.empty()) {
    const auto colon = tcp.rfind(':');
    const std::string port = colon == std::string::npos ? "" : tcp.substr(colon + 1);
    char* end = nullptr;
    const long number = port.empty() ? 0 : std::strtol(port.c_str(), &end, 10);
    if (colon == 0 || port.empty() || *end != '\0' || number < 1 || number > 65535)
      throw std::invalid_argument("--tcp wants host:port (a port 1 to 65535), got '" + tcp + "'");
    endpoint.serial_port.clear();
    endpoint.tcp_host = tcp.substr(0, colon);
    endpoint.tcp_port = static_cast<int>(number);
  }
  if (baud != 0 && endpoint.serial_port.empty())
    throw std::invalid_argument("--baud " + std::to_string(baud) +
                                " is a serial port's speed, but the base is reached over TCP (" + endpoint.tcp_host + ":" +
                                std::to_string(endpoint.tcp_port) + "): give --serial PORT with it");
  return endpoint;
}

BaseDriverProcess::BaseDriverProcess(const BaseDriverConfig& config, Endpoint endpoint)
    : endpoint_(std::move(endpoint)),
      state_period_us_(static_cast<std::int64_t>(config.state_period_s * 1e6)),
      link_(config.link),
      intake_(auth::readKeyFile(config.auth.resolvedKeyPath()), intakeParamsFor(config.link.command_timeout_s, config.auth)),
      warnings_(std::make_unique<WarningLimiter>()) {}

BaseDriverProcess::~BaseDriverProcess() {
  if (fd_ >= 0) ::close(fd_);
}

void BaseDriverProcess::attach(Bus& bus) {
  bus_ = &bus;
  // Room for seconds of commands: after a stall every queued one is seen (and dropped as stale),
  // none discarded uncounted by LCM's queue (its default holds 30).
  bus.subscribe(channels::kVelocityCommand, [this](const void* data, int size) { onCommand(data, size); }, 5000);
}

void BaseDriverProcess::warn(const std::string& what) { warnLimited(*warnings_, what); }

// The link acts on the newest command accepted, for the rest of its life by its utime.
void BaseDriverProcess::onCommand(const void* data, int size) {
  ++counters_.received;
  const IntakeResult result = intake_.onMessage(data, size, bus_->now());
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
  ++accepted_this_delivery_;
}

void BaseDriverProcess::dropLink(const std::string& why) {
  spdlog::warn("link to {} lost: {}", endpoint_.describe(), why);
  bus_->unwatch(fd_);
  ::close(fd_);
  fd_ = -1;
  link_.disconnected();
  next_connect_us_ = steadyClockMicros() + 1'000'000;
}

// BASE_STATE: its utime is when the newest status packet was read (not when it is published), and
// while the link is down it still goes out, saying so.
void BaseDriverProcess::publishState() {
  bus_->publish(channels::kBaseState, toMessage(link_.report(), last_sip_wall_us_));
  ++counters_.published;
  last_state_us_ = steadyClockMicros();
}

void BaseDriverProcess::onRobotReadable() {
  std::uint8_t buffer[512];
  const long n = readSome(fd_, buffer, sizeof buffer, 0);
  if (n < 0) return dropLink("closed by the robot");
  const std::int64_t read_wall_us = bus_->now();
  bool sip = false;
  const Bytes answer = link_.receive(buffer, static_cast<std::size_t>(n), steadyClockMicros(), &sip);
  if (!answer.empty() && !writeAll(fd_, answer.data(), answer.size())) return dropLink("write failed");
  if (link_.state() == LinkState::kOpen && !announced_) {
    announced_ = true;
    spdlog::info("robot '{}' subclass '{}'", link_.report().robot_name, link_.report().robot_subclass);
    if (!link_.report().robot_known)
      spdlog::warn("no conversion factors for subclass '{}' (give them under robots: in the config); using p3at's",
                   link_.report().robot_subclass);
  }
  if (link_.state() != LinkState::kOpen) announced_ = false;
  if (link_.state() == LinkState::kOpen && sip) {
    last_sip_wall_us_ = read_wall_us;
    publishState();
  }
}

int BaseDriverProcess::tickPeriodMs() const {
  const std::int64_t now = steadyClockMicros();
  std::int64_t due = now + 50'000;
  if (fd_ < 0) due = std::min(due, next_connect_us_);
  else due = std::min(due, next_tick_us_);
  if (const auto stale_stop_due = link_.staleStopDueUs()) due = std::min(due, *stale_stop_due);
  if (link_.state() != LinkState::kOpen) due = std::min(due, last_state_us_ + state_period_us_);
  return static_cast<int>(std::clamp<std::int64_t>((due - now + 999) / 1000, 0, 50));
}

void BaseDriverProcess::tick(std::int64_t) {
  // Of the commands one delivery accepted, all but the newest were superseded before reaching the wheels.
  if (accepted_this_delivery_ > 1) counters_.dropped += accepted_this_delivery_ - 1;
  accepted_this_delivery_ = 0;
  std::int64_t now = steadyClockMicros();
  if (fd_ < 0 && now >= next_connect_us_) {
    try {
      fd_ = endpoint_.open();
      spdlog::info("connected to {}", endpoint_.describe());
      bus_->watch(fd_, [this] { onRobotReadable(); });
      const Bytes hello = link_.connected(now);
      if (!writeAll(fd_, hello.data(), hello.size())) dropLink("write failed");
    } catch (const std::exception& e) {
      spdlog::warn("{}; retrying in 1 s", e.what());
      next_connect_us_ = now + 1'000'000;
    }
  }
  now = steadyClockMicros();
  if (fd_ >= 0) {
    const auto stale_stop_due = link_.staleStopDueUs();
    if (now >= next_tick_us_ || (stale_stop_due && now >= *stale_stop_due)) {
      next_tick_us_ = now + kLinkTickUs;
      const Bytes out = link_.tick(now);
      if (!out.empty() && !writeAll(fd_, out.data(), out.size())) dropLink("write failed");
      else if (link_.linkLost(now)) dropLink("no SIP for 2 s");
    }
  }
  if (steadyClockMicros() - last_state_us_ >= state_period_us_) publishState();
}

void BaseDriverProcess::finish(std::int64_t) {
  if (fd_ >= 0) {
    const Bytes bye = link_.shutdown();
    writeAll(fd_, bye.data(), bye.size());
    tcdrain(fd_);
    bus_->unwatch(fd_);
    ::close(fd_);
    fd_ = -1;
    spdlog::info("stopped the robot, disabled the motors and closed the session");
  }
  spdlog::info("VELOCITY_COMMAND: received {}, dropped {}, rejected {}, lost {}", counters_.received, counters_.dropped,
               counters_.rejected, counters_.lost);
}

}  // namespace poleguard
