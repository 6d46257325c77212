// Checks the counters processes reported in PROCESS_STATUS (each one's last report in LOG):
//   poleguard_check_status LOG CHECK...
// A CHECK is "TERM[+TERM...] OP N" as one argument, TERM being NAME.FIELD (FIELD: received,
// published, dropped, rejected, lost) and OP one of == >= <= > <; or a bare NAME, short for
// "NAME.rejected > 0" (the fault tests with bad input).
#include <cstdio>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/tool_main.hpp"
#include "poleguard/process_status_t.hpp"

namespace {

long long field(const poleguard::process_status_t& s, const std::string& name) {
  if (name == "received") return s.received;
  if (name == "published") return s.published;
  if (name == "dropped") return s.dropped;
  if (name == "rejected") return s.rejected;
  if (name == "lost") return s.lost;
  throw std::invalid_argument("unknown field '" + name + "'");
}

}  // namespace

static int run(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s LOG CHECK...   (CHECK: 'NAME.FIELD[+NAME.FIELD] OP N' or NAME)\n", argv[0]);
    return 2;
  }
  std::map<std::string, poleguard::process_status_t> last;
  poleguard::forEachLogMessage<poleguard::process_status_t>(
      argv[1], "PROCESS_STATUS", [&](const poleguard::process_status_t& s, std::int64_t) { last[s.name] = s; });
  int failures = 0;
  try {
    for (int i = 2; i < argc; ++i) {
      std::string text = argv[i];
      if (text.find(' ') == std::string::npos) text += ".rejected > 0";
      std::istringstream in(text);
      std::string terms, op;
      long long wanted = 0;
      if (!(in >> terms >> op >> wanted)) throw std::invalid_argument("cannot read the check '" + text + "'");
      long long value = 0;
      bool reported = true;
      std::stringstream parts(terms);
      for (std::string term; std::getline(parts, term, '+');) {
        const auto dot = term.find('.');
        if (dot == std::string::npos) throw std::invalid_argument("'" + term + "' is not NAME.FIELD");
        const auto it = last.find(term.substr(0, dot));
        if (it == last.end()) reported = false;
        else value += field(it->second, term.substr(dot + 1));
      }
      const bool ok = reported && (op == "==" ? value == wanted
                                   : op == ">=" ? value >= wanted
                                   : op == "<=" ? value <= wanted
                                   : op == ">"  ? value > wanted
                                   : op == "<"  ? value < wanted
                                                : throw std::invalid_argument("unknown operator '" + op + "'"));
      std::printf("%s: %s is %s\n", ok ? "ok" : "FAILED", text.c_str(), reported ? std::to_string(value).c_str() : "never reported");
      failures += !ok;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return failures == 0 ? 0 : 1;
}

int main(int argc, char** argv) { return poleguard::mainReportingErrors(argc, argv, run); }
