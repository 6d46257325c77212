// poleguard_fakenect_dump: DEPTH in an LCM log to a fakenect dump (INDEX.txt and d-*.pgm) and back,
// so that any recording, simulated or real, can be replayed through the real sensor driver.
//   poleguard_fakenect_dump to-dump LOG DIR     millimetre frames are turned into raw 11-bit values
//   poleguard_fakenect_dump to-log DIR LOG      intrinsics and the raw conversion from the options
#include <CLI/CLI.hpp>
#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/depth_file.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/message_bytes.hpp"

namespace {
using namespace poleguard;

// A millimetre frame as the raw values the conversion maps back to it (nearest raw value).
DepthImage toRaw(const DepthImage& frame, const DepthEncoding& raw_encoding) {
  if (frame.encoding.format == DepthFormat::kRaw11Bit) return frame;
  DepthImage raw = frame;
  raw.encoding = raw_encoding;
  for (std::uint16_t& s : raw.pixels) {
    if (s == 0) {
      s = DepthEncoding::kRawNoReading;
      continue;
    }
    const double value = std::round((1000.0 / s - raw_encoding.raw_inverse_depth_offset) / raw_encoding.raw_inverse_depth_slope);
    s = static_cast<std::uint16_t>(std::clamp(value, 0.0, double(DepthEncoding::kRawNoReading - 1)));
  }
  return raw;
}

int toDump(const std::string& log_path, const std::string& dir) {
  std::filesystem::create_directories(dir);
  std::ofstream index(dir + "/INDEX.txt");
  int written = 0, skipped = 0;
  skipped += forEachLogMessage<depth_image_t>(log_path, channels::kDepth, [&](const depth_image_t& msg, std::int64_t) {
    DepthImage frame;
    if (!depthFromMessage(msg, frame).empty()) {
      ++skipped;
      return;
    }
    const DepthImage raw = toRaw(frame, DepthEncoding::kinectRaw());
    char name[96];
    std::snprintf(name, sizeof name, "d-%.6f-%u.pgm", raw.utime / 1e6, static_cast<unsigned>((raw.utime / 1000) & 0xFFFFFFFFu));
    writeFakenectDepth(dir + "/" + name, raw);
    index << name << "\n";
    ++written;
  });
  std::printf("%d frames written to %s, %d unusable DEPTH messages skipped\n", written, dir.c_str(), skipped);
  return written > 0 ? 0 : 1;
}

int toLog(const std::string& dir, const std::string& log_path, const CameraIntrinsics& intrinsics,
          const DepthEncoding& encoding) {
  std::ifstream index(dir + "/INDEX.txt");
  if (!index) throw std::runtime_error(dir + "/INDEX.txt: cannot be read");
  lcm::LogFile log(log_path, "w");
  if (!log.good()) throw std::runtime_error(log_path + ": cannot create");
  DepthFileSpec spec;
  spec.format = DepthFileFormat::kFakenectRaw11Bit;
  spec.raw_encoding = encoding;
  std::string line;
  std::int64_t seq = 0;
  while (std::getline(index, line)) {
    if (line.rfind("d-", 0) != 0) continue;  // RGB and accelerometer entries
    const auto dash = line.find('-', 2);
    if (dash == std::string::npos) throw std::runtime_error(dir + ": malformed INDEX line '" + line + "'");
    DepthImage frame = readDepthFile(dir + "/" + line, spec, intrinsics);
    frame.utime = std::llround(std::stod(line.substr(2, dash - 2)) * 1e6);
    frame.seq = seq++;
    const depth_image_t msg = depthToMessage(frame, depth_image_t::COMPRESSION_ZSTD);
    std::vector<std::uint8_t> bytes = encodeMessage(msg);
    lcm::LogEvent event;
    event.eventnum = 0;
    event.timestamp = frame.utime;
    event.channel = channels::kDepth;
    event.datalen = static_cast<std::int32_t>(bytes.size());
    event.data = bytes.data();
    if (log.writeEvent(&event) != 0) throw std::runtime_error(log_path + ": write failed");
  }
  std::printf("%lld frames written to %s\n", static_cast<long long>(seq), log_path.c_str());
  return seq > 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"DEPTH in an LCM log to a fakenect dump and back"};
  poleguard::standardFlags(app);
  app.require_subcommand(1);
  std::string log_path, dir;
  std::vector<double> k{594.2, 591.0, 339.3, 242.7};
  auto* to_dump = app.add_subcommand("to-dump", "LCM log to a fakenect dump");
  to_dump->add_option("log", log_path)->required();
  to_dump->add_option("dir", dir)->required();
  auto* to_log = app.add_subcommand("to-log", "fakenect dump to an LCM log (zstd-compressed DEPTH)");
  to_log->add_option("dir", dir)->required();
  to_log->add_option("log", log_path)->required();
  to_log->add_option("--intrinsics", k, "fx fy cx cy of the depth camera")->expected(4);
  CLI11_PARSE(app, argc, argv);
  try {
    if (*to_dump) return toDump(log_path, dir);
    return toLog(dir, log_path, {k[0], k[1], k[2], k[3]}, DepthEncoding::kinectRaw());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poleguard_fakenect_dump: %s\n", e.what());
    return 2;
  }
}
