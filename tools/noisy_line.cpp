// poleguard_noisy_line: a TCP relay on loopback that spoils the bytes it carries, for testing a
// P2OS link over a bad serial line: each byte is, with the given probabilities, dropped, sent twice,
// or sent with one bit flipped, for the first --noise-s seconds; clean after that. Seeded.
//   poleguard_noisy_line --listen 127.0.0.1:8110 --to 127.0.0.1:8111 [--flip 0.002] [--drop 0.002]
//       [--duplicate 0.002] [--noise-s 4] [--seed 1]
#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cstdio>
#include <random>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/base_driver/transport.hpp"
#include "poleguard/common/process_shell.hpp"

namespace {
using namespace poleguard;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"A lossy, noisy loopback relay for P2OS link tests"};
  poleguard::standardFlags(app);
  std::string listen = "127.0.0.1:8110", to = "127.0.0.1:8111";
  double flip = 0.002, drop = 0.002, duplicate = 0.002, noise_s = 4.0;
  std::uint64_t seed = 1;
  app.add_option("--listen", listen, "host:port the client connects to");
  app.add_option("--to", to, "host:port of the robot's side");
  app.add_option("--flip", flip, "share of bytes with a bit flipped")->check(CLI::Range(0.0, 1.0));
  app.add_option("--drop", drop, "share of bytes lost")->check(CLI::Range(0.0, 1.0));
  app.add_option("--duplicate", duplicate, "share of bytes sent twice")->check(CLI::Range(0.0, 1.0));
  app.add_option("--noise-s", noise_s, "seconds of noise from the first connection; clean afterwards");
  app.add_option("--seed", seed, "seed");
  CLI11_PARSE(app, argc, argv);
  try {
    const auto [listen_host, listen_port] = p2os::loopbackHostPort(listen);
    const auto [to_host, to_port] = p2os::loopbackHostPort(to);
    const int listener = p2os::listenTcp(listen_host, listen_port);
    installStopSignalHandlers();
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    std::int64_t flipped = 0, dropped = 0, duplicated = 0, carried = 0;
    int client = -1, robot = -1;
    std::int64_t noisy_until = -1;
    auto spoil = [&](const std::uint8_t* in, long n, std::vector<std::uint8_t>& out) {
      out.clear();
      const bool noisy = steadyClockMicros() < noisy_until;
      for (long i = 0; i < n; ++i) {
        std::uint8_t b = in[i];
        ++carried;
        if (noisy && unit(rng) < drop) {
          ++dropped;
          continue;
        }
        if (noisy && unit(rng) < flip) {
          b ^= static_cast<std::uint8_t>(1u << (rng() % 8));
          ++flipped;
        }
        out.push_back(b);
        if (noisy && unit(rng) < duplicate) {
          out.push_back(b);
          ++duplicated;
        }
      }
    };
    std::vector<std::uint8_t> out;
    std::uint8_t buffer[512];
    while (!stopRequested()) {
      if (client < 0) {
        client = p2os::acceptClient(listener);
        if (client < 0) {
          usleep(10'000);
          continue;
        }
        robot = p2os::connectTcp(to_host, to_port);
        if (noisy_until < 0) noisy_until = steadyClockMicros() + static_cast<std::int64_t>(noise_s * 1e6);
      }
      bool gone = false;
      for (auto [from, dest] : {std::pair{client, robot}, std::pair{robot, client}}) {
        const long n = p2os::readSome(from, buffer, sizeof buffer, 2);
        if (n < 0) {
          gone = true;
          break;
        }
        spoil(buffer, n, out);
        if (!out.empty() && !p2os::writeAll(dest, out.data(), out.size())) gone = true;
      }
      if (gone) {
        close(client);
        close(robot);
        client = robot = -1;
      }
    }
    std::printf("carried %lld bytes: %lld flipped, %lld dropped, %lld duplicated\n", static_cast<long long>(carried),
                static_cast<long long>(flipped), static_cast<long long>(dropped), static_cast<long long>(duplicated));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poleguard_noisy_line: %s\n", e.what());
    return 2;
  }
}
