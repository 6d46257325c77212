// poleguard_bad_input: publishes bad messages on every poleguard channel at a given rate, for fault
// tests: random bytes, another type's message (wrong fingerprint), truncated messages, array lengths
// that claim more than is there, and well-formed messages holding NaN or absurd values. Seeded.
//   poleguard_bad_input [--rate 500] [--duration 10] [--seed 1] [--lcm-url URL]
#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <thread>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/depth_image_t.hpp"
#include "poleguard/depth_validity_t.hpp"
#include "poleguard/ground_plane_t.hpp"
#include "poleguard/obstacle_grid_t.hpp"
#include "poleguard/base_state_t.hpp"
#include "poleguard/process_status_t.hpp"
#include "poleguard/sim_truth_t.hpp"
#include "poleguard/velocity_command_t.hpp"

namespace {
using namespace poleguard;
using Bytes = std::vector<std::uint8_t>;

template <typename Message>
Bytes encode(const Message& m) {
  Bytes b(static_cast<std::size_t>(m.getEncodedSize()));
  m.encode(b.data(), 0, static_cast<int>(b.size()));
  return b;
}

constexpr const char* kTargets[] = {channels::kDepth,          channels::kGroundPlane,  channels::kObstacleGrid,
                                    channels::kDepthValidity,  channels::kVelocityCommand, channels::kBaseState,
                                    channels::kSimTruth,       channels::kProcessStatus};
constexpr int kTargetCount = sizeof kTargets / sizeof kTargets[0];

// Well-formed messages with values no part may act on. utime 1: no frame of a run has it.
Bytes absurd(const std::string& channel, std::mt19937_64& rng) {
  const float nan = std::nanf("");
  const bool use_nan = rng() % 2 == 0;
  if (channel == channels::kVelocityCommand) {
    velocity_command_t m{};
    m.utime = 1;
    m.linear_mps = use_nan ? nan : 1e6f;
    m.angular_radps = use_nan ? nan : -1e6f;
    m.reason_text = "bad input";
    return encode(m);
  }
  if (channel == channels::kDepthValidity) {
    depth_validity_t m{};
    m.utime = 1;
    m.invalid_ratio = use_nan ? nan : 7.0f;
    m.invalid_ratio_unmasked = -3.0f;
    return encode(m);
  }
  if (channel == channels::kObstacleGrid) {
    obstacle_grid_t m{};
    m.utime = 1;
    m.cell_size_m = use_nan ? nan : -0.125f;
    m.num_x = 40;
    m.num_y = 40;
    m.num_cells = 1600;
    m.cells.assign(1600, 0x7f);
    return encode(m);
  }
  if (channel == channels::kBaseState) {
    base_state_t m{};
    m.utime = 1;
    m.x_m = use_nan ? std::nan("") : 1e300;
    m.linear_mps = use_nan ? nan : 1e30f;
    m.battery_v = -12.0f;
    m.link_state = 99;
    m.sonar.resize(1);
    m.sonar[0].range_m = use_nan ? nan : -1.0f;
    m.sonar_count = 1;
    return encode(m);
  }
  if (channel == channels::kSimTruth) {
    sim_truth_t m{};
    m.utime = 1;
    m.seq = static_cast<std::int64_t>(rng() % 100000);
    m.x_m = use_nan ? std::nan("") : 1e300;
    m.clearance_m = use_nan ? nan : -1.0f;
    m.in_collision = true;
    m.collisions_total = use_nan ? -5 : 1000000;
    m.distance_travelled_m = use_nan ? std::nan("") : -1.0;
    return encode(m);
  }
  if (channel == channels::kProcessStatus) {
    process_status_t m{};  // no process's name: status checks must not be fooled
    m.utime = 1;
    m.name = use_nan ? "" : std::string(300, '\x7f');
    m.state = "bad input";
    m.received = m.published = m.dropped = m.rejected = -1;
    return encode(m);
  }
  if (channel == channels::kGroundPlane) {
    ground_plane_t m{};
    m.utime = 1;
    return encode(m);  // a zero normal: no plane
  }
  depth_image_t m{};  // DEPTH: a size that matches nothing, or NaN intrinsics
  m.utime = 1;
  m.width = use_nan ? 640 : 3;
  m.height = use_nan ? 480 : 2;
  m.fx = use_nan ? nan : 500.0f;
  m.fy = 500.0f;
  m.format = use_nan ? 0 : 9;
  m.data_size = 12;
  m.data.assign(12, 0);
  return encode(m);
}

Bytes anotherTypes(const std::string& channel, std::mt19937_64& rng) {
  std::string other;
  do other = kTargets[rng() % kTargetCount];
  while (other == channel);
  return absurd(other, rng);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Publishes bad messages on every poleguard channel"};
  poleguard::standardFlags(app);
  double rate = 500.0, duration = 10.0;
  std::uint64_t seed = 1;
  std::string lcm_url;
  app.add_option("--rate", rate, "messages per second, all channels together")->check(CLI::Range(1.0, 100000.0));
  app.add_option("--duration", duration, "seconds")->check(CLI::Range(0.0, 3600.0));
  app.add_option("--seed", seed, "seed");
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  std::string depth_lcm_url;
  app.add_option("--depth-lcm-url", depth_lcm_url, "DEPTH's own bus, where the stack has one (run_scenario.sh)");
  CLI11_PARSE(app, argc, argv);
  auto lcm = openLcm(lcm_url);
  auto depth_lcm = depth_lcm_url.empty() ? nullptr : openLcm(depth_lcm_url);
  installStopSignalHandlers();
  std::mt19937_64 rng(seed);
  std::int64_t sent[kTargetCount] = {};
  const auto period = std::chrono::duration<double>(1.0 / rate);
  const auto start = std::chrono::steady_clock::now();
  auto next = start;
  while (!stopRequested() && std::chrono::steady_clock::now() - start < std::chrono::duration<double>(duration)) {
    const int target = static_cast<int>(rng() % kTargetCount);
    const std::string channel = kTargets[target];
    Bytes b;
    switch (rng() % 5) {
      case 0:  // random bytes, 0 to 2000 of them
        b.resize(rng() % 2001);
        for (auto& x : b) x = static_cast<std::uint8_t>(rng());
        break;
      case 1:
        b = anotherTypes(channel, rng);
        break;
      case 2:  // truncated
        b = absurd(channel, rng);
        b.resize(rng() % b.size());
        break;
      case 3:  // an array length that claims far more than is there
        b = absurd(channel, rng);
        if (b.size() > 12) {
          for (int i = 0; i < 4; ++i) b[b.size() - 8 - i] = 0x7f;
        }
        break;
      default:
        b = absurd(channel, rng);
    }
    (depth_lcm && channel == std::string(channels::kDepth) ? *depth_lcm : *lcm).publish(channel, b.data(), static_cast<unsigned>(b.size()));
    ++sent[target];
    next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
    std::this_thread::sleep_until(next);
  }
  std::printf("sent bad messages:");
  for (int i = 0; i < kTargetCount; ++i) std::printf("%s %s %lld", i ? "," : "", kTargets[i], static_cast<long long>(sent[i]));
  std::printf("\n");
  return 0;
}
