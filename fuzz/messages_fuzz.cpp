// libFuzzer target: arbitrary bytes as every message the processes decode (DEPTH, OBSTACLE_GRID,
// DEPTH_VALIDITY, VELOCITY_COMMAND) and through their translation, as the live handlers do.
#include <cstddef>
#include <cstdint>
#include <string>

#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/controller/controller_node.hpp"
#include "poleguard/velocity_command_t.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace poleguard;
  const int n = static_cast<int>(size);
  depth_image_t depth;
  if (decodeMessage(depth, data, n)) {
    DepthImage frame;
    depthFromMessage(depth, frame);
  }
  velocity_command_t command;
  decodeMessage(command, data, n);
  static ControllerNode node(loadControllerConfig(ConfigReader::fromString("{}")));
  static std::int64_t now = 0;
  now += 33'333;
  std::string problem;
  node.onGrid(data, n, now, &problem);
  node.onValidity(data, n, now, &problem);
  node.poll(now);
  return 0;
}
