#pragma once
// The main of a small command-line tool (the tests' checks, the latency report): what an exception says goes to stderr
// and the tool exits 2 (bad input), as a usage error does; 0 and 1 stay the tool's own verdict.
#include <cstdio>
#include <exception>

namespace poleguard {

inline int mainReportingErrors(int argc, char** argv, int (*body)(int, char**)) {
  try {
    return body(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
}

}  // namespace poleguard
