// poleguard_send_plane: publishes a plane file's plane on GROUND_PLANE, signed with the bus key, for
// a detector run with --plane-from-bus (a plane fitted elsewhere, or a re-calibration pushed to a
// running robot). For fault tests it can also forge: unsigned or with a key of its own, the floor
// flipped or raised.
#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/detector/detector_messages.hpp"
#include "poleguard/detector/plane_file.hpp"
#include "poleguard/ground_plane_t.hpp"
#include "signing_mode.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"Publish a ground plane from a plane file"};
  poleguard::standardFlags(app);
  std::string plane_path, lcm_url;
  SigningOptions signing;
  double rate_hz = 1.0, duration_s = 0.0, raise_m = 0.0;
  bool flip = false;
  app.add_option("plane", plane_path, "plane file (from poleguard_calibrate)")->required()->check(CLI::ExistingFile);
  app.add_option("--rate", rate_hz, "messages per second")->check(CLI::Range(0.1, 1000.0));
  app.add_option("--duration", duration_s, "seconds (0: one message)")->check(CLI::Range(0.0, 3600.0));
  app.add_option("--raise-m", raise_m, "move the floor up by this much (a forgery: what is lower is no longer seen)");
  app.add_flag("--flip", flip, "turn the normal upside down (a forgery)");
  signing.addTo(app, "send_plane");
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  CLI11_PARSE(app, argc, argv);
  try {
    Calibration calibration = readPlaneFile(plane_path);
    calibration.plane.offset -= raise_m;  // height = n . p + d: a higher floor is a smaller d
    if (flip) calibration.plane.normal = -calibration.plane.normal;
    std::optional<auth::Signer> signer = signing.signer();
    auto lcm = openLcm(lcm_url);
    installStopSignalHandlers();
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(1.0 / rate_hz));
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(duration_s);
    std::int64_t sent = 0;
    for (auto next = std::chrono::steady_clock::now(); !stopRequested(); next += period) {
      ground_plane_t msg = planeToMessage(calibration);
      msg.utime = wallClockMicros();
      if (signer) signer->sign(msg, msg.utime);
      lcm->publish(channels::kGroundPlane, &msg);
      ++sent;
      if (std::chrono::steady_clock::now() + period >= end) break;
      std::this_thread::sleep_until(next + period);
    }
    std::printf("sent %lld planes (%s%s%s)\n", static_cast<long long>(sent), signing.sign.c_str(), flip ? ", flipped" : "",
                raise_m != 0.0 ? (", raised " + std::to_string(raise_m) + " m").c_str() : "");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poleguard_send_plane: %s\n", e.what());
    return 2;
  }
}
