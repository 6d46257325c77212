// Compares a replay, as lcm-logger recorded it, with the log it replayed, by the log's clock: the
// messages of CHANNEL must go out at the log's times divided by SPEED. With
// SPEED 0 it only counts RECORDED_CHANNEL's messages.
//   poleguard_check_replay_timing ORIGINAL RECORDED CHANNEL RECORDED_CHANNEL SPEED EXPECTED_COUNT|any
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/tool_main.hpp"

static std::vector<std::int64_t> stamps(const char* path, const std::string& channel) {
  std::vector<std::int64_t> out;
  poleguard::forEachLogEvent(path, [&](const lcm::LogEvent& e) {
    if (e.channel == channel) out.push_back(e.timestamp);
  });
  return out;
}

static int run(int argc, char** argv) {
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
  // Each message's offset from the first, recorded against the log's divided by SPEED. The player
  // schedules every message from its start, so the points lie on a line of slope 1 with scatter
  // from scheduling alone. The fit is Theil-Sen's (the median of every pairwise slope) and the
  // residuals are taken about the median intercept, so a few messages delayed by a busy machine
  // move neither: a wrong speed, a clock ignored (everything at once) or drift that builds up
  // (sleeping a gap after each send) do. How precisely it keeps time is measured, not bounded here.
  std::vector<double> want_ms, got_ms;
  for (std::size_t i = 0; i < recorded.size(); ++i) {
    want_ms.push_back((original[i] - original[0]) / speed / 1e3);
    got_ms.push_back((recorded[i] - recorded[0]) / 1e3);
  }
  std::vector<double> slopes;
  for (std::size_t i = 0; i < want_ms.size(); ++i)
    for (std::size_t j = i + 1; j < want_ms.size(); ++j)
      if (want_ms[j] - want_ms[i] > 1.0) slopes.push_back((got_ms[j] - got_ms[i]) / (want_ms[j] - want_ms[i]));
  if (slopes.empty()) {
    std::printf("FAILED: the log's %s messages span no time to compare with\n", argv[3]);
    return 1;
  }
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
    return v[v.size() / 2];
  };
  const double slope = median(slopes);
  std::vector<double> offsets;
  for (std::size_t i = 0; i < want_ms.size(); ++i) offsets.push_back(got_ms[i] - want_ms[i]);
  const double intercept = median(offsets);
  std::vector<double> residuals_ms;
  for (double o : offsets) residuals_ms.push_back(std::abs(o - intercept));
  const double median_residual = median(residuals_ms);
  const double worst = *std::max_element(residuals_ms.begin(), residuals_ms.end());
  std::printf("%zu messages: rate %.3f of the log's / %.1f, median %.2f ms off it, worst %.2f ms; span %.1f ms, "
              "the log's / %.1f: %.1f ms\n",
              recorded.size(), slope, speed, median_residual, worst, got_ms.back(), speed, want_ms.back());
  if (std::abs(slope - 1.0) > 0.05 || median_residual > 10.0) {
    std::printf("FAILED: the replay does not keep the log's clock (rate within 5 %%, median within 10 ms)\n");
    return 1;
  }
  return 0;
}

int main(int argc, char** argv) { return poleguard::mainReportingErrors(argc, argv, run); }
