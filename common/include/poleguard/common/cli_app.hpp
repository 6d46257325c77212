#pragma once
// What every poleguard program's command line does besides its own options: --version (the
// project's version and the commit it was built from), and each option's default shown in --help.
// Call it before adding options (the defaults are captured as options are added).
#include <CLI/CLI.hpp>

#include "poleguard/version.hpp"

namespace poleguard {

inline void standardFlags(CLI::App& app) {
  app.set_version_flag("--version", std::string("poleguard ") + kVersion + " (" + kBuiltFrom + ")");
  app.option_defaults()->always_capture_default();
}

}  // namespace poleguard
