// Checks a bus recording of the detector made while the replay fixture played:
//   check_detector_log RECORDED --expected EXPECTED.lcmlog   every expected output arrived, identical
//   check_detector_log RECORDED --frames N                   an output for each of N frames arrived
// and in both cases the detector's last PROCESS_STATUS says "stopped" and counted the fixture's two
// malformed frames as rejected.
#include <cstdio>
#include <map>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/tool_main.hpp"
#include "poleguard/detector/detector_log.hpp"
#include "poleguard/process_status_t.hpp"

static int run(int argc, char** argv) {
  using namespace poleguard;
  if (argc != 4 || (std::string(argv[2]) != "--expected" && std::string(argv[2]) != "--frames")) {
    std::fprintf(stderr, "usage: %s RECORDED.lcmlog (--expected EXPECTED.lcmlog | --frames N)\n", argv[0]);
    return 2;
  }
  const bool compare = std::string(argv[2]) == "--expected";
  int passed = 0, failed = 0;
  auto check = [&](bool ok, const std::string& what) {
    (ok ? passed : failed)++;
    if (!ok) std::printf("FAILED: %s\n", what.c_str());
  };
  const auto recorded = readDetectorOutputs(argv[1]);
  const auto expected = compare ? readDetectorOutputs(argv[3]) : std::vector<DetectorOutputs>{};
  const std::size_t frames = compare ? expected.size() : std::stoul(argv[3]);
  std::map<std::int64_t, const DetectorOutputs*> by_utime;
  for (const auto& r : recorded) by_utime[r.grid.utime] = &r;
  check(recorded.size() == frames,
        "recorded " + std::to_string(recorded.size()) + " frames, expected " + std::to_string(frames));
  for (const auto& want : expected) {
    const auto it = by_utime.find(want.grid.utime);
    if (it == by_utime.end()) {
      check(false, "no output for frame utime " + std::to_string(want.grid.utime));
      continue;
    }
    const auto& got = *it->second;
    check(got.grid.cells == want.grid.cells && got.grid.seq == want.grid.seq,
          "grid of frame " + std::to_string(want.grid.seq) + " differs");
    check(got.validity.utime == want.validity.utime && got.validity.num_invalid == want.validity.num_invalid,
          "validity of frame " + std::to_string(want.validity.seq) + " differs");
  }
  process_status_t last;
  bool seen = false;
  forEachLogMessage<process_status_t>(argv[1], channels::kProcessStatus, [&](const process_status_t& s, std::int64_t) {
    if (s.name != "detector") return;
    last = s;
    seen = true;
  });
  check(seen, "no PROCESS_STATUS from the detector");
  if (seen) {
    std::printf("detector status: %s, received %lld, published %lld, dropped %lld, rejected %lld\n", last.state.c_str(),
                static_cast<long long>(last.received), static_cast<long long>(last.published),
                static_cast<long long>(last.dropped), static_cast<long long>(last.rejected));
    check(last.state == "stopped", "last status is '" + last.state + "', not 'stopped'");
    check(last.rejected == 2, "detector rejected " + std::to_string(last.rejected) + " messages, expected 2");
    check(last.published == 2 * static_cast<std::int64_t>(frames), "published count");
  }
  std::printf("%d passed, %d failed\n", passed, failed);
  return failed == 0 ? 0 : 1;
}

int main(int argc, char** argv) { return poleguard::mainReportingErrors(argc, argv, run); }
