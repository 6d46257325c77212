// poleguard_keygen: writes a new bus key (32 random bytes as hex, mode 0600). Every host whose
// processes sign or check commands and planes needs the same file (copy it with scp, keep it 0600).
#include <CLI/CLI.hpp>

#include <cstdio>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/message_auth.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"poleguard keygen: a new key for authenticated commands and planes"};
  poleguard::standardFlags(app);
  std::string output;
  bool force = false;
  app.add_option("-o,--output", output,
                 "key file to write (default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
  app.add_flag("--force", force, "replace an existing key file (every host then needs the new one)");
  CLI11_PARSE(app, argc, argv);
  try {
    const std::string path = auth::keyPath(output);
    auth::writeKeyFile(path, auth::generateKey(), force);
    auth::readKeyFile(path);  // as every process will
    std::printf("wrote %s (mode 0600): copy it to every host of this robot, e.g. scp -p %s robot:%s\n", path.c_str(),
                path.c_str(), path.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "poleguard_keygen: %s\n", e.what());
    return 2;
  }
}
