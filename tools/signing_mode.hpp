#pragma once
// The --sign option of the test senders (poleguard_send_velocity, poleguard_send_plane): "key" signs
// with the bus key, "none" sends unsigned and "own-key" signs with a random key (both forgeries).
// --sender names the signer: the detector and base driver keep each sender's newest message and
// refuse anything older as a replay, so two senders running at once need two names.
#include <CLI/CLI.hpp>

#include <optional>
#include <string>

#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/process_shell.hpp"

namespace poleguard {

struct SigningOptions {
  std::string sign = "key";
  std::string key_file;
  std::string sender;
  void addTo(CLI::App& app, const std::string& default_sender) {
    sender = default_sender;
    app.add_option("--sender", sender, "the name signed messages carry (default " + default_sender + ")")
        ->check([](const std::string& name) { return name.empty() ? std::string("the sender name is empty") : std::string(); });
    app.add_option("--sign", sign, "key: with the bus key; none: unsigned (a forgery); own-key: with a random key (a forgery)")
        ->check(CLI::IsMember({"key", "none", "own-key"}));
    app.add_option("--key-file", key_file, "bus key (default $POLEGUARD_KEY_FILE, else ~/.config/poleguard/bus.key)");
  }
  std::optional<auth::Signer> signer() const {
    if (sign == "none") return std::nullopt;
    return auth::Signer(sign == "key" ? auth::readKeyFile(auth::keyPath(key_file)) : auth::generateKey(), sender,
                        wallClockMicros());
  }
};

}  // namespace poleguard
