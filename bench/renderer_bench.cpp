// The simulator's Kinect renderer: 640x480 frames of every shipped world (and a generated room) on
// one thread, from the robot's start pose and from poses along its way. Target: >= 300 frames/s.
#include <benchmark/benchmark.h>

#include "median_collector.hpp"

#include <cstdio>
#include <filesystem>
#include <map>

#include "poleguard/simulator/world_file.hpp"

namespace {
using namespace poleguard;

std::vector<std::string> worldSpecs() {
  std::vector<std::string> specs;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(POLEGUARD_SOURCE_DIR) / "worlds"))
    if (e.path().extension() == ".yaml") specs.push_back(e.path().string());
  std::sort(specs.begin(), specs.end());
  specs.push_back("random:7");
  return specs;
}

void BM_RenderFrame(benchmark::State& state, const std::string& spec, int threads) {
  SensorModel sensor;
  sensor.render_threads = threads;
  Simulation sim(loadWorld(spec), RobotParams{}, sensor, 1);
  // Poses along a drive: straight on, then turning (what the renderer sees varies).
  std::vector<Simulation> poses;
  for (int i = 0; i < 8; ++i) {
    poses.push_back(sim);
    sim.advance(0.3, i % 2 ? 0.6 : -0.4, 1.0);
  }
  DepthImage frame;
  std::int64_t seq = 0;
  for (auto _ : state) {
    poses[seq % poses.size()].renderFrame(0, seq, frame);
    ++seq;
    benchmark::DoNotOptimize(frame.pixels.data());
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// The same frames through one vector path (the renderer picks the widest; all give the same bits).
void BM_RenderPath(benchmark::State& state, const std::string& spec, DepthRenderer::VectorPath path) {
  Simulation sim(loadWorld(spec), RobotParams{}, SensorModel{}, 1);
  std::vector<std::pair<Scene, CameraPose>> views;
  for (int i = 0; i < 8; ++i) {
    views.emplace_back(sim.scene(), sim.cameraPose());
    sim.advance(0.3, i % 2 ? 0.6 : -0.4, 1.0);
  }
  DepthRenderer renderer{SensorModel{}};
  renderer.setVectorPath(path);
  DepthImage frame;
  std::int64_t seq = 0;
  for (auto _ : state) {
    const auto& [scene, pose] = views[seq % views.size()];
    renderer.renderInto(scene, pose, 1, 0, seq, frame);
    ++seq;
    benchmark::DoNotOptimize(frame.pixels.data());
  }
}

}  // namespace


constexpr double kTargetFramesPerS = 300.0;

int main(int argc, char** argv) {
  // --check: exit 1 when a world's median misses 300 frames/s on one core (run under taskset -c 0).
  bool check = false;
  std::vector<char*> args = withoutFlag(argc, argv, "--check", check);
  for (const auto& spec : worldSpecs()) {
    const std::string name = std::filesystem::path(spec).stem().string();
    benchmark::RegisterBenchmark(("render/" + name).c_str(), BM_RenderFrame, spec, 1)
        ->Unit(benchmark::kMillisecond)
        ->Repetitions(15)
        ->ReportAggregatesOnly(true);
  }
  // Rows shared by two threads (config/simulator.yaml: render_threads), for the lockstep stack; not
  // the one-core target.
  benchmark::RegisterBenchmark("render_2_threads/open_room", BM_RenderFrame,
                               std::string(POLEGUARD_SOURCE_DIR) + "/worlds/open_room.yaml", 2)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->Repetitions(15)
      ->ReportAggregatesOnly(true);
  for (const auto path : DepthRenderer::availableVectorPaths()) {
    std::string name = toString(path);
    name = name.substr(0, name.find(' '));
    benchmark::RegisterBenchmark(("render_path/" + name + "/random:7").c_str(), BM_RenderPath, std::string("random:7"), path)
        ->Unit(benchmark::kMillisecond)
        ->Repetitions(15)
        ->ReportAggregatesOnly(true);
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  MedianCollector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  int missed = 0;
  for (const auto& [name, ms] : reporter.median) {
    if (name.rfind("render/", 0) != 0) continue;
    const double fps = 1000.0 / ms;
    std::printf("%-32s %7.1f frames/s: %s\n", name.c_str(), fps, fps >= kTargetFramesPerS ? "met" : "MISSED");
    missed += fps < kTargetFramesPerS;
  }
  std::printf("target: >= 300 frames/s (<= 3.33 ms a frame) on one core: %s\n", missed == 0 ? "met" : "MISSED");
  return check && missed > 0 ? 1 : 0;
}
