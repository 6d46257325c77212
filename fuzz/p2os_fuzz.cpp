// libFuzzer target: arbitrary bytes through the P2OS parser and every decoder behind it, and through
// both ends' state machines. Built by scripts/run_fuzzers.sh with clang.
#include <cstddef>
#include <cstdint>

#include "poleguard/base_driver/base_link.hpp"
#include "poleguard/base_driver/emulated_pioneer.hpp"
#include "poleguard/base_driver/p2os.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace poleguard::p2os;
  // The first byte picks how the stream is cut into reads.
  const std::size_t chunk = size > 0 ? 1 + data[0] % 64 : 1;
  PacketParser parser;
  BaseLink link(BaseLinkParams{});
  EmulatedPioneer robot;
  std::int64_t now = 0;
  link.connected(now);
  for (std::size_t at = 0; at < size; at += chunk) {
    const std::size_t n = std::min(chunk, size - at);
    now += 10'000;
    for (const Packet& p : parser.feed(data + at, n)) {
      decodeSip(p);
      decodeConfig(p);
      parseSync2Reply(p);
    }
    link.receive(data + at, n, now);
    link.tick(now);
    robot.receive(data + at, n, now);
    robot.advance(now);
  }
  link.shutdown();
  return 0;
}
