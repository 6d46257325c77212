// What authentication costs: signing and checking a VELOCITY_COMMAND (what base_driver does per
// command), and the HMAC of a 614 KB DEPTH frame's bytes (what signing the perception channels too
// would cost per frame; README, "Who can drive the robot").
#include <benchmark/benchmark.h>

#include <vector>

#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/velocity_command_t.hpp"

namespace {
using namespace poleguard;

auth::Key benchKey() {
  auth::Key key;
  key.bytes.fill(0x42);
  return key;
}

void BM_SignACommand(benchmark::State& state) {
  auth::Signer signer(benchKey(), "controller", 1);
  velocity_command_t c{};
  c.reason_text = "cruise: box clear";
  std::int64_t now = 1'800'000'000'000'000;
  for (auto _ : state) {
    signer.sign(c, ++now);
    benchmark::DoNotOptimize(c.auth.mac);
  }
}
BENCHMARK(BM_SignACommand);

void BM_CheckACommand(benchmark::State& state) {
  // Decoding included, as base_driver does it; each input a new seq, so that none is a replay.
  auth::Signer signer(benchKey(), "controller", 1);
  std::vector<std::vector<std::uint8_t>> inputs;
  velocity_command_t c{};
  c.reason_text = "cruise: box clear";
  const std::int64_t now = 1'800'000'000'000'000;
  for (int i = 0; i < 100000; ++i) {
    signer.sign(c, now);
    inputs.push_back(encodeMessage(c));
  }
  auth::Verifier verifier(benchKey(), auth::Window{});
  std::size_t next = 0;
  for (auto _ : state) {
    if (next == inputs.size()) {
      state.PauseTiming();
      verifier = auth::Verifier(benchKey(), auth::Window{});
      next = 0;
      state.ResumeTiming();
    }
    const auto& bytes = inputs[next++];
    velocity_command_t decoded;
    decodeMessage(decoded, bytes.data(), static_cast<int>(bytes.size()));
    benchmark::DoNotOptimize(verifier.verify(decoded, bytes.data(), static_cast<int>(bytes.size()), now).verdict);
  }
}
BENCHMARK(BM_CheckACommand);

void BM_HmacOfADepthFrame(benchmark::State& state) {
  const std::vector<std::uint8_t> frame(640 * 480 * 2, 0x5a);
  const auth::Key key = benchKey();
  for (auto _ : state) benchmark::DoNotOptimize(auth::mac(key, frame.data(), frame.size()));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(frame.size()));
}
BENCHMARK(BM_HmacOfADepthFrame)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
