#pragma once
// The --sign option of the test senders (poleguard_send_velocity, poleguard_send_plane): "key" signs
// with the bus key, "none" sends unsigned and "own-key" signs with a random key (both forgeries).
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/process_shell.hpp"

namespace poleguard {

struct SigningOptions {
  std::string sign = "key";
  std::string key_file;
  void addTo(CLI::App& app) {
    app.add_option("--sign", sign, "key: with the bus key; none: unsigned (a forgery); own-key: with a random key (a forgery)")
        ->check(CLI::IsMember({"key", "none", "own-key"}));
    app.add_option("--key-file", key_file, "bus key (default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
  }
  std::optional<auth::Signer> signer(const std::string& sender) const {
    if (sign == "none") return std::nullopt;
    return auth::Signer(sign == "key" ? auth::readKeyFile(auth::keyPath(key_file)) : auth::generateKey(), sender,
                        wallClockMicros());
  }
};

}  // namespace poleguard
