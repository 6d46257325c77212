// zstd depth compression (level 1, as the sensor driver uses it): encode and decode time and the
// ratio, on real frames (raw 11-bit and millimetres) and on a simulated frame.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>

#include "poleguard/common/depth_compression.hpp"
#include "poleguard/common/real_frames.hpp"
#include "poleguard/simulator/fixture_scene.hpp"

namespace {
using namespace poleguard;

const DepthImage& frame(const std::string& name) {
  static std::map<std::string, DepthImage> cache;
  auto it = cache.find(name);
  if (it == cache.end()) {
    DepthImage f = name == "simulated" ? DepthRenderer{SensorModel{}}.render(fixtureScene(), fixturePose(0), 1, 0, 0)
                                       : loadRealFrame(realFrame(name));
    it = cache.emplace(name, std::move(f)).first;
  }
  return it->second;
}

void BM_Encode(benchmark::State& state, const std::string& name) {
  const DepthImage& f = frame(name);
  std::size_t size = 0;
  for (auto _ : state) {
    const auto packed = compressDepthSamples(f.pixels.data(), f.pixels.size());
    size = packed.size();
    benchmark::DoNotOptimize(packed.data());
  }
  state.counters["ratio"] = double(f.pixels.size() * 2) / double(size);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * f.pixels.size() * 2);
}

void BM_Decode(benchmark::State& state, const std::string& name) {
  const DepthImage& f = frame(name);
  const auto packed = compressDepthSamples(f.pixels.data(), f.pixels.size());
  std::vector<std::uint16_t> out(f.pixels.size());
  for (auto _ : state) {
    const std::string error = decompressDepthSamples(packed.data(), packed.size(), out.data(), out.size());
    benchmark::DoNotOptimize(out.data());
    if (!error.empty()) state.SkipWithError(error.c_str());
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * f.pixels.size() * 2);
}
}  // namespace

int main(int argc, char** argv) {
  for (const std::string name : {"nyu_raw_basement", "cape_tunnel", "nyu_dining_1", "simulated"}) {
    benchmark::RegisterBenchmark(("zstd_encode/" + name).c_str(), BM_Encode, name)->Unit(benchmark::kMicrosecond);
    benchmark::RegisterBenchmark(("zstd_decode/" + name).c_str(), BM_Decode, name)->Unit(benchmark::kMicrosecond);
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
