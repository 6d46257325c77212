// Per-frame detector cost on a real 640x480 Kinect frame, beside (a) the paper's eq. 4-7 applied
// literally per pixel and (b) one read of the frame (the memory floor). Prints medians and ratios.
#include <benchmark/benchmark.h>

#include "median_collector.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <numeric>
#include <string>

#include "poleguard/common/real_frames.hpp"
#include "poleguard/detector/obstacle_detector.hpp"
#include "poleguard/detector/plane_fit.hpp"

namespace {
using namespace poleguard;

struct Fixture {
  DepthImage frame;
  GroundPlane plane;
  CalibrationMask mask;
  DetectorParams params;
};

Fixture& fixture(const std::string& name) {
  static std::map<std::string, Fixture> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Fixture f;
  f.frame = loadRealFrame(realFrame(name));
  PointList points;
  for (int v = f.frame.height / 2; v < f.frame.height; v += 2)
    for (int u = 0; u < f.frame.width; u += 2)
      if (const double z = f.frame.metresAt(u, v); z > 0) points.push_back(deproject(u, v, z, f.frame.intrinsics));
  f.plane = fitFloor(points, FloorFitParams{}).plane;
  // As after calibration: the frame's never-valid border masked.
  f.mask = CalibrationMask::borderFromFrames({f.frame}, 0.95, 0.3, 10.0);
  return cache.emplace(name, std::move(f)).first->second;
}

void BM_Detector(benchmark::State& state, const std::string& name, ObstacleDetector::VectorPath path) {
  Fixture& f = fixture(name);
  ObstacleDetector detector(f.params, f.plane, f.mask);
  detector.setVectorPath(path);
  FrameDetection out;
  for (auto _ : state) {
    detector.detect(f.frame, out);
    benchmark::DoNotOptimize(out.counts.data());
  }
}

void BM_PaperLiteral(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  for (auto _ : state) {
    FrameDetection out = detectObstaclesLiteral(f.frame, f.params, f.plane, f.mask);
    benchmark::DoNotOptimize(out.counts.data());
  }
}

void BM_ReadFrameOnce(benchmark::State& state, const std::string& name) {
  Fixture& f = fixture(name);
  for (auto _ : state) {
    std::uint32_t sum = 0;
    for (std::uint16_t s : f.frame.pixels) sum += s;
    benchmark::DoNotOptimize(sum);
  }
}

}  // namespace

// The target, a median of at most 150 us a frame on one thread, was set and met on a Sapphire
// Rapids Xeon's AVX-512 path, where 150 us was 9.4 reads of the frame and 1/36 of the literal
// eq. 4-7. --check=ratios checks it as ratios measured in one run with the repetitions interleaved
// (a loaded machine slows both sides), of each side's fastest repetition (the one least slowed):
// at most 10 reads and at least 30 times faster than the literal equations. It exits by a looser
// bound on reads, 16: on the AMD EPYC CI runs on, one read of the frame took 18-19 us in some runs
// and 27-30 us in others (same binary, same arguments), which moved the same detector between 8.5
// and 13 reads; the literal equations, compute like the detector, moved with it (README).
constexpr double kTargetUs = 150.0;
constexpr double kMaxDetectorOverRead = 10.0;
constexpr double kMinLiteralOverDetector = 30.0;
constexpr double kCheckedMaxDetectorOverRead = 16.0;

int main(int argc, char** argv) {
  // --check=absolute: exit 1 when a median misses 150 us. --check=ratios: exit 1 when the detector
  // is more than 16 reads of the frame, or less than 30 times faster than the literal equations.
  std::string check;
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--check=", 0) == 0) check = a.substr(8);
    else args.push_back(argv[i]);
  }
  if (!check.empty() && check != "absolute" && check != "ratios") {
    std::fprintf(stderr, "--check takes absolute or ratios, not '%s'\n", check.c_str());
    return 2;
  }
  const std::vector<std::string> frames = {"nyu_raw_basement", "cape_tunnel"};
  const auto paths = ObstacleDetector::availableVectorPaths();
  const auto best = ObstacleDetector::bestVectorPath();
  auto path_name = [](ObstacleDetector::VectorPath p) {
    switch (p) {
      case ObstacleDetector::VectorPath::kBaseline: return std::string("baseline");
      case ObstacleDetector::VectorPath::kAvx2: return std::string("avx2");
      case ObstacleDetector::VectorPath::kAvx512: return std::string("avx512");
    }
    return std::string("?");
  };
  for (const auto& name : frames) {
    // "detector/" is the path the detector picks on this CPU; the others are for comparison.
    addMinimum(benchmark::RegisterBenchmark(("detector/" + name).c_str(), BM_Detector, name, best))
        ->Unit(benchmark::kMicrosecond);
    for (auto path : paths)
      if (path != best)
        addMinimum(benchmark::RegisterBenchmark(("detector_" + path_name(path) + "/" + name).c_str(), BM_Detector, name, path))
            ->Unit(benchmark::kMicrosecond);
    addMinimum(benchmark::RegisterBenchmark(("paper_literal/" + name).c_str(), BM_PaperLiteral, name))
        ->Unit(benchmark::kMicrosecond);
    addMinimum(benchmark::RegisterBenchmark(("read_frame_once/" + name).c_str(), BM_ReadFrameOnce, name))
        ->Unit(benchmark::kMicrosecond);
  }
  std::string reps = "--benchmark_repetitions=15";
  std::string only_aggregates = "--benchmark_report_aggregates_only=true";
  // Checking ratios, the repetitions of all benchmarks are interleaved: a burst of load then falls
  // on both sides of a ratio alike.
  std::string interleave = "--benchmark_enable_random_interleaving=true";
  args.insert(args.begin() + 1, {reps.data(), only_aggregates.data()});
  if (check == "ratios") args.insert(args.begin() + 1, interleave.data());
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  MedianCollector reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::printf("\ndetector vector path on this CPU: %s\n", toString(best));
  std::printf("%-18s %14s %16s %16s   %s\n", "frame", "detector_us", "paper_literal_us", "read_once_us",
              "ratios of the fastest repetitions");
  int failures = 0;
  for (const auto& name : frames) {
    const double det = reporter.median["detector/" + name];
    const double lit = reporter.median["paper_literal/" + name];
    const double mem = reporter.median["read_frame_once/" + name];
    if (det == 0.0) continue;  // filtered out
    const double literal_over_det = reporter.minimum["paper_literal/" + name] / reporter.minimum["detector/" + name];
    const double det_over_read = reporter.minimum["detector/" + name] / reporter.minimum["read_frame_once/" + name];
    const bool absolute_met = det <= kTargetUs;
    const bool literal_met = literal_over_det >= kMinLiteralOverDetector;
    const bool target_ratios_met = det_over_read <= kMaxDetectorOverRead && literal_met;
    const bool ratios_met = det_over_read <= kCheckedMaxDetectorOverRead && literal_met;
    std::printf("%-18s %14.1f %16.1f %16.1f   literal/det %.1f, det/read %.1f\n", name.c_str(), det, lit, mem,
                literal_over_det, det_over_read);
    std::printf("%-18s target: median <= %.0f us %s; as ratios, <= %.0f reads and >= %.0fx literal %s\n", "",
                kTargetUs, absolute_met ? "met" : "MISSED", kMaxDetectorOverRead, kMinLiteralOverDetector,
                target_ratios_met ? "met" : "MISSED");
    std::printf("%-18s --check=ratios: <= %.0f reads and >= %.0fx literal %s\n", "", kCheckedMaxDetectorOverRead,
                kMinLiteralOverDetector, ratios_met ? "met" : "MISSED");
    failures += check == "absolute" ? !absolute_met : check == "ratios" ? !ratios_met : 0;
    for (auto path : paths)
      if (path != best)
        if (const double other = reporter.median["detector_" + path_name(path) + "/" + name]; other > 0)
          std::printf("%-18s %14.1f   (the %s path)\n", "", other, toString(path));
  }
  benchmark::Shutdown();
  if (!check.empty())
    std::printf("--check=%s: %s\n", check.c_str(), failures == 0 ? "every bound met" : "a bound MISSED");
  return failures == 0 ? 0 : 1;
}
