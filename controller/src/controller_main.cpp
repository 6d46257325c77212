// poleguard_controller: OBSTACLE_GRID and DEPTH_VALIDITY in, VELOCITY_COMMAND out.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <exception>

#include "poleguard/common/channels.hpp"
#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/controller/controller_node.hpp"

namespace {
using namespace poleguard;

class ControllerShell {
 public:
  ControllerShell(lcm::LCM& lcm, ControllerNode& node, auth::Signer signer)
      : lcm_(lcm), node_(node), signer_(std::move(signer)) {}
  void onGrid(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    std::string problem;
    node_.onGrid(rbuf->data, static_cast<int>(rbuf->data_size), wallClockMicros(), &problem);
    afterInput(problem);
  }
  void onValidity(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    std::string problem;
    node_.onValidity(rbuf->data, static_cast<int>(rbuf->data_size), wallClockMicros(), &problem);
    afterInput(problem);
  }
  void onBaseState(const lcm::ReceiveBuffer* rbuf, const std::string&) {
    std::string problem;
    node_.onBaseState(rbuf->data, static_cast<int>(rbuf->data_size), wallClockMicros(), &problem);
    if (!problem.empty()) warnLimited(log_limit_, problem);
  }
  void publishDue() {
    const std::int64_t wall_us = wallClockMicros();
    if (auto command = node_.poll(wall_us)) publish(*command, node_.now(wall_us));
    if (auto map = node_.localMapDue(wall_us)) lcm_.publish(channels::kLocalMap, &*map);
  }
  // Signed on the node's clock (the simulated one in lockstep), which the base checks it against.
  void publish(velocity_command_t& command, std::int64_t now_us) {
    signer_.sign(command, now_us);
    lcm_.publish(channels::kVelocityCommand, &command);
  }

 private:
  void afterInput(const std::string& problem) {
    if (!problem.empty()) warnLimited(log_limit_, problem);
    publishDue();
  }
  lcm::LCM& lcm_;
  ControllerNode& node_;
  auth::Signer signer_;
  WarningLimiter log_limit_;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"poleguard controller: obstacle grids and validity ratios to velocity commands"};
  std::string config_path, lcm_url, profile, key_file;
  app.add_option("-c,--config", config_path, "controller YAML config")->check(CLI::ExistingFile);
  app.add_option("--profile", profile, "speed profile: normal or high_speed (overrides the config's)");
  app.add_option("--lcm-url", lcm_url, "LCM URL (overrides the config and LCM_DEFAULT_URL)");
  app.add_option("--key-file", key_file, "bus key (overrides the config; default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
  CLI11_PARSE(app, argc, argv);
  try {
    ControllerConfig config = loadControllerConfig(
        config_path.empty() ? ConfigReader::fromString("{}") : ConfigReader::fromFile(config_path), profile);
    if (!lcm_url.empty()) config.lcm_url = lcm_url;
    if (!key_file.empty()) config.auth.key_file = key_file;
    auth::Signer signer(auth::readKeyFile(config.auth.resolvedKeyPath()), "controller", wallClockMicros());
    spdlog::info("profile {}: {:.2f} m/s, {:.2f} rad/s", config.profile, config.law.max_linear_mps,
                 config.law.max_angular_radps);

    auto lcm = openLcm(config.lcm_url);
    ControllerNode node(config);
    ControllerShell shell(*lcm, node, std::move(signer));
    lcm->subscribe(channels::kObstacleGrid, &ControllerShell::onGrid, &shell);
    lcm->subscribe(channels::kDepthValidity, &ControllerShell::onValidity, &shell);
    lcm->subscribe(channels::kBaseState, &ControllerShell::onBaseState, &shell);
    StatusReporter status(*lcm, "controller", static_cast<std::int64_t>(config.status_period_s * 1e6));
    installStopSignalHandlers();
    const int wait_ms = std::max(1, static_cast<int>(config.stale_check_period_s * 1000));
    auto counters = [&] { return node.counters(); };
    while (!stopRequested()) {
      if (lcm->handleTimeout(wait_ms) < 0 && !stopRequested()) throw std::runtime_error("LCM receive failed");
      shell.publishDue();
      status.update(wallClockMicros(), node.state(node.now(wallClockMicros())), counters());
    }
    // Leave the robot a stop.
    velocity_command_t stop{};
    stop.reason = velocity_command_t::REASON_STOP;
    stop.reason_text = "controller stopping";
    shell.publish(stop, node.now(wallClockMicros()));
    status.update(wallClockMicros(), "stopped", counters(), true);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 2;
  }
}
