// poleguard_emulated_pioneer: the robot's side of P2OS on loopback TCP or a pseudo-terminal, for
// tests and the simulator. Prints what it does (session, motors, watchdog) and, at exit, the pose
// it integrated.
#include <CLI/CLI.hpp>

#include <algorithm>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <exception>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/base_driver/emulated_pioneer.hpp"
#include "poleguard/base_driver/transport.hpp"
#include "poleguard/common/process_shell.hpp"

namespace {
using namespace poleguard;
using namespace poleguard::p2os;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Emulated Pioneer: the robot's side of P2OS"};
  poleguard::standardFlags(app);
  std::string tcp = "127.0.0.1:8101";
  bool use_pty = false;
  EmulatorParams params;
  app.add_option("--tcp", tcp, "listen on host:port (loopback only)");
  app.add_flag("--pty", use_pty, "serve on a pseudo-terminal instead; its path is printed");
  app.add_option("--subclass", params.subclass, "robot subclass to announce (p3at, p3at-sh)");
  app.add_option("--watchdog-s", params.watchdog_s, "halt when no command has come for this long");
  CLI11_PARSE(app, argc, argv);
  try {
    int listener = -1, client = -1;
    if (use_pty) {
      std::string device;
      client = openPseudoTerminal(&device);
      std::printf("pty %s\n", device.c_str());
    } else {
      const auto [host, port] = loopbackHostPort(tcp);
      listener = listenTcp(host, port);
      std::printf("listening on %s\n", tcp.c_str());
    }
    std::fflush(stdout);

    EmulatedPioneer robot(params);
    installStopSignalHandlers();
    bool was_open = false, was_enabled = false, was_expired = false, was_moving = false;
    double max_linear = 0.0;
    const std::int64_t start = steadyClockMicros();
    std::uint8_t buffer[512];
    while (!stopRequested()) {
      if (client < 0) {
        client = acceptClient(listener);
        if (client < 0) {
          usleep(10'000);
        } else {
          std::printf("client connected\n");
        }
      }
      if (client >= 0) {
        const long n = readSome(client, buffer, sizeof buffer, 10);
        if (n < 0) {
          std::printf("client gone\n");
          close(client);
          client = -1;
        } else if (n > 0) {
          const Bytes reply = robot.receive(buffer, static_cast<std::size_t>(n), steadyClockMicros());
          if (!reply.empty()) writeAll(client, reply.data(), reply.size());
        }
      }
      const Bytes sip = robot.advance(steadyClockMicros());
      if (!sip.empty() && client >= 0) writeAll(client, sip.data(), sip.size());
      if (robot.sessionOpen() != was_open) std::printf("session %s\n", robot.sessionOpen() ? "open" : "closed");
      if (robot.motorsEnabled() != was_enabled) std::printf("motors %s\n", robot.motorsEnabled() ? "enabled" : "disabled");
      if (robot.watchdogExpired() != was_expired)
        std::printf("watchdog %s\n", robot.watchdogExpired() ? "expired: halting" : "cleared");
      max_linear = std::max(max_linear, std::abs(robot.linearMps()));
      const bool moving = std::abs(robot.linearMps()) > 1e-6 || std::abs(robot.angularRadps()) > 1e-6;
      if (moving != was_moving)
        std::printf("%s at %.3f s\n", moving ? "moving" : "stopped", (steadyClockMicros() - start) * 1e-6);
      was_moving = moving;
      was_open = robot.sessionOpen();
      was_enabled = robot.motorsEnabled();
      was_expired = robot.watchdogExpired();
      std::fflush(stdout);
    }
    const auto& pc = robot.parserCounters();
    std::printf("final x_m %.4f y_m %.4f theta_rad %.4f linear_mps %.4f commands %d max_linear_mps %.4f "
                "bad_checksums %lld bad_lengths %lld skipped_bytes %lld motion_dropped %d\n",
                robot.xMetres(), robot.yMetres(), robot.thetaRadians(), robot.linearMps(), robot.commandsReceived(),
                max_linear, static_cast<long long>(pc.bad_checksums), static_cast<long long>(pc.bad_lengths),
                static_cast<long long>(pc.skipped_bytes), robot.motionCommandsDropped());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poleguard_emulated_pioneer: %s\n", e.what());
    return 2;
  }
}
