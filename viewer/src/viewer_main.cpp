// poleguard_viewer: watches the bus and shows depth (classified with the plane), the grid with the
// control box, the local map, the command and the validity ratio in a window; without a display, with
// a DISPLAY no X server answers at, or --headless, it writes PNG snapshots instead.
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <spdlog/spdlog.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdlib>
#include <cstring>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/detector/plane_file.hpp"
#include "poleguard/viewer/viewer_process.hpp"

namespace {

// Whether the socket connects within a second.
bool connects(int fd, const sockaddr* address, socklen_t length) {
  fcntl(fd, F_SETFL, O_NONBLOCK);
  bool ok = connect(fd, address, length) == 0;
  if (!ok && errno == EINPROGRESS) {
    pollfd p{fd, POLLOUT, 0};
    int error = 0;
    socklen_t size = sizeof error;
    ok = poll(&p, 1, 1000) == 1 && getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &size) == 0 && error == 0;
  }
  close(fd);
  return ok;
}

// Whether an X server answers at `display` ("[host]:N[.S]"): its socket accepts a connection. OpenCV's
// window aborts the process when it cannot open the display, so it is asked first.
bool xServerAnswers(const std::string& display) {
  const auto colon = display.rfind(':');
  if (colon == std::string::npos) return false;
  const std::string host = display.substr(0, colon);
  const int number = std::atoi(display.c_str() + colon + 1);
  if (host.empty() || host == "unix") {
    const std::string path = "/tmp/.X11-unix/X" + std::to_string(number);
    for (const bool abstract : {false, true}) {
      sockaddr_un address{};
      address.sun_family = AF_UNIX;
      std::memcpy(address.sun_path + (abstract ? 1 : 0), path.c_str(), path.size());
      const socklen_t length = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + path.size() + (abstract ? 1 : 0));
      if (connects(socket(AF_UNIX, SOCK_STREAM, 0), reinterpret_cast<sockaddr*>(&address), length)) return true;
    }
    return false;
  }
  addrinfo hints{}, *found = nullptr;
  hints.ai_socktype = SOCK_STREAM;
  if (getaddrinfo(host.c_str(), std::to_string(6000 + number).c_str(), &hints, &found) != 0) return false;
  bool ok = false;
  for (addrinfo* a = found; a && !ok; a = a->ai_next) ok = connects(socket(a->ai_family, SOCK_STREAM, 0), a->ai_addr, a->ai_addrlen);
  freeaddrinfo(found);
  return ok;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"poleguard viewer: depth, grid, control box, command and validity, live"};
  poleguard::standardFlags(app);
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
    const char* display = std::getenv("DISPLAY");
    options.window = !headless && display != nullptr && *display != '\0';
    if (options.window && !xServerAnswers(display)) {
      spdlog::warn("DISPLAY is {}, but no X server answers there: no window, PNG snapshots instead", display);
      options.window = false;
    }
    if (!options.window && options.snapshot_dir.empty()) options.snapshot_dir = "out/viewer";
    ViewerProcess viewer(options, plane_path.empty() ? std::nullopt : std::optional(readPlaneFile(plane_path)));
    keepFreedMemoryForFrames();
    LcmBus bus(lcm_url);
    return runProcess("viewer", viewer, bus);
  });
}
