#pragma once
// A console reporter that also keeps each benchmark's median (in the benchmark's time unit), and its
// minimum when the benchmark computes one (addMinimum), for the ratios and target checks a
// benchmark's main() prints after the run.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <map>
#include <string>
#include <vector>

namespace poleguard {

class MedianCollector : public benchmark::ConsoleReporter {
 public:
  std::map<std::string, double> median;   // by the benchmark's name
  std::map<std::string, double> minimum;  // by the benchmark's name
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& run : runs) {
      if (run.aggregate_name == "median") median[run.run_name.function_name] = run.GetAdjustedRealTime();
      if (run.aggregate_name == "min") minimum[run.run_name.function_name] = run.GetAdjustedRealTime();
    }
  }
};

// The fastest repetition as an aggregate ("min"), beside Google Benchmark's mean, median and stddev.
inline benchmark::internal::Benchmark* addMinimum(benchmark::internal::Benchmark* b) {
  return b->ComputeStatistics("min", [](const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); });
}

// Takes `flag` out of argv (before benchmark::Initialize sees it): the arguments left, and whether
// it was there.
inline std::vector<char*> withoutFlag(int argc, char** argv, const std::string& flag, bool& present) {
  std::vector<char*> args;
  present = false;
  for (int i = 0; i < argc; ++i) {
    if (argv[i] == flag) present = true;
    else args.push_back(argv[i]);
  }
  return args;
}

}  // namespace poleguard
