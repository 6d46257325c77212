// Compares a replay, as lcm-logger recorded it, with the log it replayed, by the log's clock: the
// gaps between successive messages of CHANNEL must be the original gaps divided by SPEED. With
// SPEED 0 it only counts RECORDED_CHANNEL's messages.
//   poleguard_check_replay_timing ORIGINAL RECORDED CHANNEL RECORDED_CHANNEL SPEED EXPECTED_COUNT|any
#include <lcm/lcm-cpp.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

static std::vector<std::int64_t> stamps(const char* path, const std::string& channel) {
  lcm::LogFile log(path, "r");
  std::vector<std::int64_t> out;
  if (!log.good()) return out;
  for (const lcm::LogEvent* e = log.readNextEvent(); e; e = log.readNextEvent())
    if (e->channel == channel) out.push_back(e->timestamp);
  return out;
}

int main(int argc, char** argv) {
  if (argc != 7) {
    std::fprintf(stderr, "usage: %s ORIGINAL RECORDED CHANNEL RECORDED_CHANNEL SPEED EXPECTED_COUNT\n", argv[0]);
    return 2;
  }
  const auto original = stamps(argv[1], argv[3]);
  const auto recorded = stamps(argv[2], argv[4]);
  const double speed = std::stod(argv[5]);
  const bool any_count = std::string(argv[6]) == "any";  // with SPEED 0: just print the count
  const std::size_t expected = any_count ? recorded.size() : std::stoul(argv[6]);
  if (recorded.size() != expected || (speed != 0.0 && original.size() < expected)) {
    std::printf("FAILED: %zu messages recorded on %s, expected %zu (the log has %zu on %s)\n", recorded.size(), argv[4],
                expected, original.size(), argv[3]);
    return 1;
  }
  if (speed == 0.0) {
    std::printf("%zu messages on %s\n", recorded.size(), argv[4]);
    return 0;
  }
  std::vector<double> errors_ms;
  for (std::size_t i = 1; i < recorded.size(); ++i) {
    const double want = (original[i] - original[i - 1]) / speed, got = double(recorded[i] - recorded[i - 1]);
    errors_ms.push_back(std::abs(got - want) / 1000.0);
  }
  std::sort(errors_ms.begin(), errors_ms.end());
  const double median = errors_ms[errors_ms.size() / 2], worst = errors_ms.back();
  const double span_want = (original[expected - 1] - original[0]) / speed / 1e3;
  const double span_got = (recorded.back() - recorded.front()) / 1e3;
  std::printf("%zu gaps: median error %.2f ms, worst %.2f ms; span %.1f ms, the log's / %.1f: %.1f ms\n",
              errors_ms.size(), median, worst, span_got, speed, span_want);
  if (median > 3.0 || worst > 20.0 || std::abs(span_got - span_want) > 20.0) {
    std::printf("FAILED: the replay does not keep the log's clock\n");
    return 1;
  }
  return 0;
}
