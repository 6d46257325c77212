#pragma once
// What every process counts of its messages, the numbers PROCESS_STATUS carries. LCM-free: the nodes'
// cores count, the shells report.
#include <cstdint>

namespace poleguard {

struct ProcessCounters {
  std::int64_t received = 0;
  std::int64_t published = 0;
  std::int64_t dropped = 0;   // well-formed but unusable now
  std::int64_t rejected = 0;  // malformed or refused
  std::int64_t lost = 0;      // known lost in transit (gaps in authenticated senders' seq)
};

}  // namespace poleguard
