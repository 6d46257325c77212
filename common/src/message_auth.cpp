#include "poleguard/common/message_auth.hpp"

#include <fcntl.h>
#include <sodium.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace poleguard::auth {

static_assert(crypto_auth_hmacsha256_KEYBYTES == kKeyBytes && crypto_auth_hmacsha256_BYTES == kMacBytes);

namespace {

void initSodium() {
  if (sodium_init() < 0) throw std::runtime_error("libsodium failed to initialise");
}

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

Key generateKey() {
  initSodium();
  Key key;
  randombytes_buf(key.bytes.data(), key.bytes.size());
  return key;
}

void writeKeyFile(const std::string& path, const Key& key, bool overwrite) {
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) throw std::runtime_error(path + ": cannot create its folder: " + ec.message());
  }
  if (overwrite) unlink(path.c_str());
  const int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0)
    throw std::runtime_error(path + ": " + (errno == EEXIST ? std::string("exists already (--force replaces it)")
                                                            : std::string("cannot create: ") + std::strerror(errno)));
  static const char* const kHex = "0123456789abcdef";
  std::string text;
  for (const std::uint8_t b : key.bytes) {
    text += kHex[b >> 4];
    text += kHex[b & 15];
  }
  text += '\n';
  const bool written = fchmod(fd, 0600) == 0 && write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  const bool closed = close(fd) == 0;
  if (!written || !closed) throw std::runtime_error(path + ": cannot write the key: " + std::strerror(errno));
}

Key readKeyFile(const std::string& path) {
  struct stat st {};
  if (stat(path.c_str(), &st) != 0)
    throw std::runtime_error("key file " + path + ": " + std::strerror(errno) +
                             " (make one with poleguard_keygen and copy it to every host that sends or obeys commands)");
  if (!S_ISREG(st.st_mode)) throw std::runtime_error("key file " + path + ": not a regular file");
  if ((st.st_mode & 077) != 0) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%03o", static_cast<unsigned>(st.st_mode & 0777));
    throw std::runtime_error("key file " + path + ": mode " + mode +
                             " lets others read or change it; refused (chmod 600 " + path + ")");
  }
  if (st.st_uid != geteuid())
    throw std::runtime_error("key file " + path + ": owned by uid " + std::to_string(st.st_uid) + ", not by this user (uid " +
                             std::to_string(geteuid()) + "); refused");
  std::ifstream file(path);
  std::string text;
  std::getline(file, text);
  while (!text.empty() && (text.back() == '\r' || text.back() == ' ')) text.pop_back();
  Key key;
  bool ok = text.size() == 2 * kKeyBytes;
  for (std::size_t i = 0; ok && i < kKeyBytes; ++i) {
    const int hi = hexDigit(text[2 * i]), lo = hexDigit(text[2 * i + 1]);
    ok = hi >= 0 && lo >= 0;
    key.bytes[i] = static_cast<std::uint8_t>(hi * 16 + lo);
  }
  if (!ok) throw std::runtime_error("key file " + path + ": its first line must be 64 hex digits (poleguard_keygen writes one)");
  return key;
}

std::string keyPath(const std::string& configured) {
  if (!configured.empty()) return configured;
  if (const char* env = std::getenv("POLEGUARD_KEY_FILE"); env && *env) return env;
  if (const char* xdg = std::getenv("XDG_CONFIG_HOME"); xdg && *xdg) return std::string(xdg) + "/poleguard/bus.key";
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.config/poleguard/bus.key";
}

Settings readSettings(ConfigReader& r) {
  Settings s;
  s.key_file = r.get<std::string>("key_file", "");
  s.window.max_age_s = r.getInRange("auth_window_s", s.window.max_age_s, 0.05, 60.0);
  s.window.max_skew_s = r.getInRange("clock_skew_s", s.window.max_skew_s, 0.0, 10.0);
  return s;
}

std::array<std::uint8_t, kMacBytes> mac(const Key& key, const std::uint8_t* data, std::size_t size) {
  std::array<std::uint8_t, kMacBytes> out{};
  crypto_auth_hmacsha256(out.data(), data, size, key.bytes.data());
  return out;
}

const char* toString(Verdict verdict) {
  switch (verdict) {
    case Verdict::kAuthentic: return "authentic";
    case Verdict::kMalformed: return "malformed";
    case Verdict::kBadMac: return "unauthenticated";
    case Verdict::kOutsideWindow: return "outside the time window";
    case Verdict::kReplayed: return "replayed";
  }
  return "unknown";
}

Check Verifier::verifyBytes(const auth_tag_t& tag, const std::uint8_t* data, int size, int encoded_size,
                            std::int64_t now_us) {
  Check check;
  if (data == nullptr || size != encoded_size || size < static_cast<int>(kMacBytes)) {
    check.why = "is not exactly one message (" + std::to_string(size) + " bytes, " + std::to_string(encoded_size) +
                " decoded)";
    return check;
  }
  const std::size_t signed_size = static_cast<std::size_t>(size) - kMacBytes;
  if (crypto_auth_hmacsha256_verify(data + signed_size, data, signed_size, key_.bytes.data()) != 0) {
    check.verdict = Verdict::kBadMac;
    check.why = "has no valid MAC (sender '" + tag.sender + "'): unsigned, another key, or altered";
    return check;
  }
  // Replays first: a genuine message seen before (or from an older session) is refused whenever it
  // comes. One not seen before moves its sender's newest on, even if it is then too old to use: it
  // was received, and the gaps before it were lost.
  auto it = newest_.find(tag.sender);
  if (it != newest_.end()) {
    Newest& newest = it->second;
    if (tag.session < newest.session || (tag.session == newest.session && tag.seq <= newest.seq)) {
      check.verdict = Verdict::kReplayed;
      check.why = "from '" + tag.sender + "' was seen before (session " + std::to_string(tag.session) + ", seq " +
                  std::to_string(tag.seq) + "; newest accepted: session " + std::to_string(newest.session) + ", seq " +
                  std::to_string(newest.seq) + ")";
      return check;
    }
    if (tag.session == newest.session) check.lost = tag.seq - newest.seq - 1;
    newest = {tag.session, tag.seq};
  } else {
    newest_.emplace(tag.sender, Newest{tag.session, tag.seq});
  }
  lost_ += check.lost;
  const auto max_age_us = static_cast<std::int64_t>(window_.max_age_s * 1e6);
  const auto max_skew_us = static_cast<std::int64_t>(window_.max_skew_s * 1e6);
  // Written so that no extreme utime overflows.
  if (tag.sent_utime < now_us - max_age_us || tag.sent_utime > now_us + max_skew_us) {
    check.verdict = Verdict::kOutsideWindow;
    check.too_old = tag.sent_utime < now_us;
    const double off_ms = (static_cast<double>(now_us) - static_cast<double>(tag.sent_utime)) / 1000.0;
    check.why = "was signed by '" + tag.sender + "' " +
                (off_ms >= 0 ? std::to_string(static_cast<long long>(off_ms)) + " ms ago (window " +
                                   std::to_string(max_age_us / 1000) + " ms)"
                             : std::to_string(static_cast<long long>(-off_ms)) + " ms in the future (skew allowed " +
                                   std::to_string(max_skew_us / 1000) + " ms)");
    return check;
  }
  check.verdict = Verdict::kAuthentic;
  return check;
}

}  // namespace poleguard::auth
