// poleguard_viewer: watches the bus and shows depth (classified with the plane), the grid with the
// control box, the local map, the command and the validity ratio in a window; without a display (or
// --headless) it writes PNG snapshots instead.
#include <CLI/CLI.hpp>

#include <cstdlib>

#include "poleguard/common/process_shell.hpp"
#include "poleguard/detector/plane_file.hpp"
#include "poleguard/viewer/viewer_process.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"poleguard viewer: depth, grid, control box, command and validity, live"};
  std::string plane_path, lcm_url;
  ViewerOptions options;
  bool headless = false;
  app.add_option("-p,--plane", plane_path, "plane file, to colour floor and poles (else GROUND_PLANE from the bus)")
      ->check(CLI::ExistingFile);
  app.add_option("--box", options.box, "the controller's box: x_min x_max y_min y_max (metres)")->expected(4);
  app.add_flag("--headless", headless, "no window even if there is a display");
  app.add_option("--snapshot-dir", options.snapshot_dir, "write PNG snapshots here (always when headless)");
  app.add_option("--every-s", options.every_s, "seconds between snapshots")->check(CLI::PositiveNumber);
  app.add_option("--duration-s", options.duration_s, "stop after this long (0: until stopped)")->check(CLI::NonNegativeNumber);
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  CLI11_PARSE(app, argc, argv);
  return exitCodeOf([&] {
    options.window = !headless && std::getenv("DISPLAY") != nullptr && *std::getenv("DISPLAY") != '\0';
    if (!options.window && options.snapshot_dir.empty()) options.snapshot_dir = "out/viewer";
    ViewerProcess viewer(options, plane_path.empty() ? std::nullopt : std::optional(readPlaneFile(plane_path)));
    keepFreedMemoryForFrames();
    LcmBus bus(lcm_url);
    return runProcess("viewer", viewer, bus);
  });
}
