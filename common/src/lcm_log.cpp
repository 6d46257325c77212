#include "poleguard/common/lcm_log.hpp"

#include <stdexcept>

namespace poleguard {

void forEachLogEvent(const std::string& path, const std::function<void(const lcm::LogEvent&)>& each) {
  lcm::LogFile log(path, "r");
  if (!log.good()) throw std::runtime_error(path + ": cannot open the LCM log");
  while (const lcm::LogEvent* e = log.readNextEvent()) each(*e);
}

}  // namespace poleguard
