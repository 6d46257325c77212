// poleguard_teleop: drive the robot by hand through the controller's safety layer. The keyboard of
// this terminal (teleop_core.hpp says which keys), or a Linux joystick with a dead-man button; both
// publish VELOCITY_REQUEST, which the controller in guard mode follows, made safe. The line under
// the keys shows what was asked, what the controller commands and why.
#include <CLI/CLI.hpp>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/lcm_bus.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/teleop/teleop_process.hpp"

namespace {

// The terminal in raw mode (keys as they are pressed, not echoed) for as long as this lives.
class RawTerminal {
 public:
  explicit RawTerminal(int fd) : fd_(fd) {
    if (!isatty(fd_) || tcgetattr(fd_, &saved_) != 0) return;
    termios raw = saved_;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO | ISIG);  // Ctrl-C arrives as a key: q's
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    active_ = tcsetattr(fd_, TCSANOW, &raw) == 0;
  }
  ~RawTerminal() {
    if (active_) tcsetattr(fd_, TCSANOW, &saved_);
  }
  RawTerminal(const RawTerminal&) = delete;
  RawTerminal& operator=(const RawTerminal&) = delete;

 private:
  int fd_;
  termios saved_{};
  bool active_ = false;
};

}  // namespace

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"poleguard teleop: the keyboard (w a s d or the arrows, space stops, q quits) or a joystick, "
               "as VELOCITY_REQUEST through the controller's safety layer (its guard mode)"};
  poleguard::standardFlags(app);
  TeleopConfig config;
  std::string lcm_url, key_file, joystick;
  app.add_option("--joystick", joystick, "a Linux joystick device, e.g. /dev/input/js0 (instead of the keyboard)");
  app.add_option("--deadman-button", config.joystick.deadman_button, "the joystick's button that must be held to move")
      ->capture_default_str()->check(CLI::Range(0, 255));
  app.add_option("--linear-axis", config.joystick.linear_axis, "the joystick's axis for forward and back")
      ->capture_default_str()->check(CLI::Range(0, 255));
  app.add_option("--angular-axis", config.joystick.angular_axis, "the joystick's axis for turning")
      ->capture_default_str()->check(CLI::Range(0, 255));
  app.add_option("--max-linear", config.limits.max_linear_mps, "the fastest asked for, m/s (the controller's profile may allow less)")
      ->capture_default_str()->check(CLI::Range(0.0, 1.2));
  app.add_option("--max-angular", config.limits.max_angular_radps, "the fastest turn asked for, rad/s")
      ->capture_default_str()->check(CLI::Range(0.0, 5.6));
  app.add_option("--source", config.source, "the requests' source name")->capture_default_str();
  app.add_option("--priority", config.priority, "the requests' priority (higher wins: a planner's is lower)")->capture_default_str();
  app.add_option("--rate", config.rate_hz, "requests a second")->capture_default_str()->check(CLI::Range(5.0, 100.0));
  app.add_option("--hold-s", config.hold_s, "each request holds this long (the controller refuses over 0.5 s)")
      ->capture_default_str()->check(CLI::Range(0.02, 0.5));
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  app.add_option("--key-file", key_file, "bus key (default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
  CLI11_PARSE(app, argc, argv);
  if (config.hold_s * config.rate_hz < 1.5) {
    std::fprintf(stderr, "poleguard_teleop: --hold-s %.3f at --rate %.1f holds under 1.5 requests: one late request would stop the robot\n",
                 config.hold_s, config.rate_hz);
    return 2;
  }
  return exitCodeOf([&] {
    if (!joystick.empty()) {
      config.joystick_fd = ::open(joystick.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
      if (config.joystick_fd < 0) throw std::runtime_error("cannot open the joystick " + joystick + ": " + std::strerror(errno));
      config.keys_fd = -1;
    }
    auth::Signer signer(auth::readKeyFile(auth::keyPath(key_file)), config.source, wallClockMicros());
    const bool terminal = isatty(STDOUT_FILENO);
    RawTerminal raw(config.keys_fd >= 0 ? config.keys_fd : STDIN_FILENO);
    if (terminal && config.keys_fd >= 0)
      std::printf("w/up faster, s/down slower or back, a/left d/right turn, space stops, q quits\n");
    auto show = [terminal](const std::string& line) {
      if (terminal) std::printf("\r\033[K%.*s", 150, line.c_str());
      else std::printf("%s\n", line.c_str());
      std::fflush(stdout);
    };
    LcmBus bus(lcm_url);
    TeleopProcess teleop(config, std::move(signer), show);
    const int code = runProcess("teleop", teleop, bus);
    if (terminal) std::printf("\n");
    return code;
  });
}
