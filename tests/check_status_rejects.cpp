// Every named process reported rejected messages in PROCESS_STATUS (fault tests with bad input).
//   poleguard_check_status_rejects LOG NAME...
#include <lcm/lcm-cpp.hpp>

#include <cstdio>
#include <map>
#include <string>

#include "poleguard/common/message_checks.hpp"
#include "poleguard/process_status_t.hpp"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s LOG NAME...\n", argv[0]);
    return 2;
  }
  lcm::LogFile log(argv[1], "r");
  std::map<std::string, long long> rejected;
  for (const lcm::LogEvent* e = log.readNextEvent(); e; e = log.readNextEvent()) {
    if (e->channel != "PROCESS_STATUS") continue;
    poleguard::process_status_t s{};
    if (!poleguard::decodeMessage(s, e->data, e->datalen)) continue;
    rejected[s.name] = std::max(rejected[s.name], static_cast<long long>(s.rejected));
  }
  int failures = 0;
  for (int i = 2; i < argc; ++i) {
    const long long n = rejected.count(argv[i]) ? rejected[argv[i]] : -1;
    std::printf("%s: %lld rejected\n", argv[i], n);
    if (n <= 0) ++failures;
  }
  return failures == 0 ? 0 : 1;
}
