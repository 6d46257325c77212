// Checks a bus recording of the sensor driver playing a fakenect dump:
//   check_depth_log RECORDED.lcmlog FRAME.pgm (raw_11bit|millimetres) N    a dump of copies of one raw frame
//   check_depth_log RECORDED.lcmlog SOURCE.lcmlog raw_11bit N              a dump made from a log's DEPTH
// N DEPTH messages, sequence 0..N-1, each holding the frame's samples (raw) or their conversion to
// millimetres by the Kinect v1 formula; and the driver's PROCESS_STATUS.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/depth_file.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/tool_main.hpp"
#include "poleguard/process_status_t.hpp"

static int run(int argc, char** argv) {
  using namespace poleguard;
  if (argc != 5 && !(argc == 6 && std::string(argv[5]) == "--no-status")) {
    std::fprintf(stderr, "usage: %s RECORDED.lcmlog (FRAME.pgm | SOURCE.lcmlog) FORMAT N [--no-status]\n", argv[0]);
    return 2;
  }
  const bool want_status = argc == 5;
  DepthFileSpec spec;
  spec.format = DepthFileFormat::kFakenectRaw11Bit;
  spec.raw_encoding = DepthEncoding::kinectRaw();
  const std::string source = argv[2];
  std::vector<DepthImage> expected_frames;
  if (source.size() > 7 && source.substr(source.size() - 7) == ".lcmlog") {
    forEachLogMessage<depth_image_t>(source, channels::kDepth, [&](const depth_image_t& msg, std::int64_t) {
      DepthImage f;
      if (depthFromMessage(msg, f).empty()) expected_frames.push_back(std::move(f));
    });
  }
  const DepthImage expected = expected_frames.empty() ? readDepthFile(argv[2], spec, CameraIntrinsics::kinectV1())
                                                      : DepthImage{};
  const bool millimetres = std::string(argv[3]) == "millimetres";
  const int wanted = std::stoi(argv[4]);
  int passed = 0, failed = 0, frames = 0, statuses = 0;
  auto check = [&](bool ok, const std::string& what) {
    (ok ? passed : failed)++;
    if (!ok) std::printf("FAILED: %s\n", what.c_str());
  };
  forEachLogEvent(argv[1], [&](const lcm::LogEvent& e) {
    if (e.channel == channels::kProcessStatus) {
      process_status_t s;
      statuses += decodeMessage(s, e.data, e.datalen) && s.name == "sensor_driver";
      return;
    }
    if (e.channel != channels::kDepth) return;
    depth_image_t msg;
    DepthImage frame;
    if (!decodeMessage(msg, e.data, e.datalen) || !depthFromMessage(msg, frame).empty()) {
      check(false, "DEPTH message " + std::to_string(frames) + " decodes");
      return;
    }
    check(frame.seq == frames, "frame " + std::to_string(frames) + " has seq " + std::to_string(frame.seq));
    check(frame.width == 640 && frame.height == 480, "640x480");
    if (millimetres) {
      bool same = frame.encoding.format == DepthFormat::kMillimetres;
      for (std::size_t i = 0; same && i < frame.pixels.size(); ++i) {
        const double z = expected.encoding.toMetres(expected.pixels[i]);
        same = frame.pixels[i] == (z > 0 ? static_cast<int>(std::lround(z * 1000)) : 0);
      }
      check(same, "frame " + std::to_string(frames) + " is the dump's frame in millimetres");
    } else {
      const DepthImage& want = expected_frames.empty()
                                   ? expected
                                   : expected_frames[std::min<std::size_t>(frames, expected_frames.size() - 1)];
      check(frame.encoding.format == DepthFormat::kRaw11Bit && frame.pixels == want.pixels,
            "frame " + std::to_string(frames) + " is the dump's raw frame");
    }
    ++frames;
  });
  check(frames == wanted, std::to_string(frames) + " DEPTH frames of " + std::to_string(wanted));
  if (want_status) check(statuses >= 1, "PROCESS_STATUS from the sensor driver");
  std::printf("%d DEPTH frames checked (%s): %d passed, %d failed\n", frames, argv[3], passed, failed);
  return failed == 0 ? 0 : 1;
}

int main(int argc, char** argv) { return poleguard::mainReportingErrors(argc, argv, run); }
