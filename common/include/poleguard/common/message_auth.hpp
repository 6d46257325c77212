#pragma once
// Who may steer the robot or move its floor: messages that carry an auth_tag_t as their last field
// (VELOCITY_COMMAND, GROUND_PLANE) are signed with HMAC-SHA256 (libsodium) under a 32-byte key that
// every host of the robot shares in a file only its owner can read. A receiver accepts a message
// when its MAC is right, its (session, seq) is newer than the last one received from that sender,
// and it was signed within a window around the receiver's clock. Time is an argument.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "poleguard/auth_tag_t.hpp"
#include "poleguard/common/config_reader.hpp"
#include "poleguard/common/message_bytes.hpp"

namespace poleguard::auth {

inline constexpr std::size_t kKeyBytes = 32;
inline constexpr std::size_t kMacBytes = 32;

struct Key {
  std::array<std::uint8_t, kKeyBytes> bytes{};
};

// A new random key (libsodium's CSPRNG).
Key generateKey();
// Writes `key` as 64 hex digits and a newline into a new file readable by its owner only (mode 0600).
// Throws std::runtime_error naming the path if it exists (unless `overwrite`) or cannot be written.
void writeKeyFile(const std::string& path, const Key& key, bool overwrite);
// Reads a key file. Throws std::runtime_error naming the path and the fault: missing, not a regular
// file, readable or writable by group or others, owned by another user, or not 64 hex digits.
Key readKeyFile(const std::string& path);
// `configured` if not empty, else $POLEGUARD_KEY_FILE, else $XDG_CONFIG_HOME/poleguard/bus.key,
// else ~/.config/poleguard/bus.key.
std::string keyPath(const std::string& configured);

// HMAC-SHA256 of `size` bytes.
std::array<std::uint8_t, kMacBytes> mac(const Key& key, const std::uint8_t* data, std::size_t size);

// Signs messages as one sender. `session` should be unique per start of the sender (its start
// time on the wall clock in microseconds): a receiver takes a newer session as a restart.
class Signer {
 public:
  Signer(const Key& key, std::string sender, std::int64_t session)
      : key_(key), sender_(std::move(sender)), session_(session) {}

  // Fills msg.auth (sender, session, the next seq, sent_utime = now_us) and its MAC.
  template <typename Message>
  void sign(Message& msg, std::int64_t now_us) {
    msg.auth.sender = sender_;
    msg.auth.session = session_;
    msg.auth.seq = ++seq_;
    msg.auth.sent_utime = now_us;
    // The encoding's last 32 bytes are the MAC: sign what precedes them.
    const std::vector<std::uint8_t> bytes = encodeMessage(msg);
    const auto tag = mac(key_, bytes.data(), bytes.size() - kMacBytes);
    for (std::size_t i = 0; i < kMacBytes; ++i) msg.auth.mac[i] = tag[i];
  }
  const std::string& sender() const { return sender_; }

 private:
  Key key_;
  std::string sender_;
  std::int64_t session_;
  std::int64_t seq_ = 0;
};

// How far a message's sent_utime may lie from the receiver's clock.
struct Window {
  double max_age_s = 1.0;   // signed longer ago than this: a replay, or a stalled path
  double max_skew_s = 0.1;  // signed later than now by more than this: clocks apart (two hosts: raise it)
};

// The keys every process that signs or checks shares in its YAML: key_file (empty: keyPath's
// default), auth_window_s (max_age_s), clock_skew_s (max_skew_s, also for utimes from another host).
struct Settings {
  std::string key_file;
  Window window;
  std::string resolvedKeyPath() const { return keyPath(key_file); }
};
Settings readSettings(ConfigReader& reader);

enum class Verdict {
  kAuthentic,
  kMalformed,      // not exactly one encoded message with its tag last
  kBadMac,         // unsigned, signed with another key, or altered
  kOutsideWindow,  // genuine, but signed too long ago (stale), or in the future
  kReplayed,       // a (session, seq) at or below the newest received from its sender
};
const char* toString(Verdict verdict);

struct Check {
  Verdict verdict = Verdict::kMalformed;
  std::string why;       // empty when authentic
  std::int64_t lost = 0;  // messages of this sender skipped since the last one received
  bool too_old = false;   // outside the window because it was signed too long ago (else: in the future)
  bool authentic() const { return verdict == Verdict::kAuthentic; }
};

class Verifier {
 public:
  Verifier(const Key& key, Window window) : key_(key), window_(window) {}

  // `data` and `size`: the message as received; `decoded`: the same bytes decoded (decodeMessage).
  template <typename Message>
  Check verify(const Message& decoded, const void* data, int size, std::int64_t now_us) {
    return verifyBytes(decoded.auth, static_cast<const std::uint8_t*>(data), size, decoded.getEncodedSize(), now_us);
  }
  std::int64_t lost() const { return lost_; }

 private:
  Check verifyBytes(const auth_tag_t& tag, const std::uint8_t* data, int size, int encoded_size, std::int64_t now_us);

  struct Newest {
    std::int64_t session = 0, seq = 0;
  };
  Key key_;
  Window window_;
  std::map<std::string, Newest> newest_;
  std::int64_t lost_ = 0;
};

}  // namespace poleguard::auth
