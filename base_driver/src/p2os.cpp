#include "poleguard/base_driver/p2os.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace poleguard::p2os {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

std::uint16_t checksum(const std::uint8_t* data, std::size_t size) {
  std::uint16_t sum = 0;
  std::size_t i = 0;
  for (; i + 1 < size; i += 2) sum = static_cast<std::uint16_t>(sum + ((data[i] << 8) | data[i + 1]));
  if (i < size) sum = static_cast<std::uint16_t>(sum ^ data[i]);
  return sum;
}

Bytes frame(const Bytes& body) {
  if (body.empty() || body.size() + 2 > static_cast<std::size_t>(kMaxLength))
    throw std::invalid_argument("a P2OS packet body must hold 1 to " + std::to_string(kMaxLength - 2) + " bytes");
  Bytes out;
  out.reserve(body.size() + 5);
  out.push_back(kHeader0);
  out.push_back(kHeader1);
  out.push_back(static_cast<std::uint8_t>(body.size() + 2));
  for (std::uint8_t b : body) out.push_back(b);
  const std::uint16_t sum = checksum(body.data(), body.size());
  out.push_back(static_cast<std::uint8_t>(sum >> 8));
  out.push_back(static_cast<std::uint8_t>(sum & 0xFF));
  return out;
}

Bytes command(Command cmd) { return frame({static_cast<std::uint8_t>(cmd)}); }

Bytes command(Command cmd, int value) {
  const int magnitude = std::abs(value);
  if (magnitude > 0xFFFF) throw std::invalid_argument("a P2OS integer argument must be below 65536 in magnitude");
  return frame({static_cast<std::uint8_t>(cmd), value < 0 ? kArgNegative : kArgPositive,
                static_cast<std::uint8_t>(magnitude & 0xFF), static_cast<std::uint8_t>(magnitude >> 8)});
}

Bytes command(Command cmd, const std::string& text) {
  if (text.size() > 255) throw std::invalid_argument("a P2OS string argument holds at most 255 characters");
  Bytes body{static_cast<std::uint8_t>(cmd), kArgString, static_cast<std::uint8_t>(text.size())};
  body.insert(body.end(), text.begin(), text.end());
  return frame(body);
}

Bytes vel2(int left, int right) {
  if (left < -128 || left > 127 || right < -128 || right > 127)
    throw std::invalid_argument("VEL2 wheel speeds must be in [-128, 127]");
  // The two signed bytes form one argument: high byte left, low byte right, sent as a positive int.
  return frame({static_cast<std::uint8_t>(Command::kVel2), kArgPositive, static_cast<std::uint8_t>(right & 0xFF),
                static_cast<std::uint8_t>(left & 0xFF)});
}

std::vector<Packet> PacketParser::feed(const std::uint8_t* data, std::size_t size) {
  buffer_.insert(buffer_.end(), data, data + size);
  std::vector<Packet> packets;
  std::size_t start = 0;
  while (true) {
    // Find a header.
    std::size_t header = start;
    while (header + 1 < buffer_.size() && !(buffer_[header] == kHeader0 && buffer_[header + 1] == kHeader1)) ++header;
    if (header + 1 >= buffer_.size()) {
      // Keep a trailing 0xFA: it may begin a header.
      const std::size_t keep_from = (!buffer_.empty() && buffer_.back() == kHeader0 && buffer_.size() > start)
                                        ? buffer_.size() - 1
                                        : buffer_.size();
      counters_.skipped_bytes += static_cast<std::int64_t>(keep_from - start);
      start = keep_from;
      break;
    }
    counters_.skipped_bytes += static_cast<std::int64_t>(header - start);
    if (header + 2 >= buffer_.size()) {  // no length byte yet
      start = header;
      break;
    }
    const int length = buffer_[header + 2];
    if (length < kMinLength || length > kMaxLength) {
      ++counters_.bad_lengths;
      start = header + 1;
      continue;
    }
    const std::size_t end = header + 3 + static_cast<std::size_t>(length);
    if (end > buffer_.size()) {  // incomplete
      start = header;
      break;
    }
    const std::uint8_t* body = buffer_.data() + header + 3;
    const std::size_t body_size = static_cast<std::size_t>(length) - 2;
    const std::uint16_t sent = static_cast<std::uint16_t>((body[body_size] << 8) | body[body_size + 1]);
    if (checksum(body, body_size) != sent) {
      ++counters_.bad_checksums;
      start = header + 1;
      continue;
    }
    packets.push_back(Packet{Bytes(body, body + body_size)});
    ++counters_.packets;
    start = end;
  }
  buffer_.erase(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(start));
  return packets;
}

std::optional<RobotParams> builtInRobotParams(const std::string& subclass) {
  RobotParams p;
  p.subclass = subclass;
  if (subclass == "p3at") {
    p.dist_conv_mm = 0.465;
    return p;
  }
  if (subclass == "p3at-sh") {
    p.dist_conv_mm = 1.0;
    return p;
  }
  return std::nullopt;
}

std::optional<RobotIdentity> parseSync2Reply(const Packet& packet) {
  if (packet.type() != static_cast<std::uint8_t>(Command::kClose)) return std::nullopt;
  std::vector<std::string> fields;
  std::string current;
  for (std::size_t i = 1; i < packet.body.size(); ++i) {
    if (packet.body[i] == 0) {
      fields.push_back(current);
      current.clear();
    } else {
      current.push_back(static_cast<char>(packet.body[i]));
    }
  }
  if (fields.size() < 3) return std::nullopt;
  return RobotIdentity{fields[0], fields[1], fields[2]};
}

namespace {
std::uint16_t u16(const Bytes& b, std::size_t at) { return static_cast<std::uint16_t>(b[at] | (b[at + 1] << 8)); }
std::int16_t i16(const Bytes& b, std::size_t at) { return static_cast<std::int16_t>(u16(b, at)); }
void put16(Bytes& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v & 0xFF));
  b.push_back(static_cast<std::uint8_t>(v >> 8));
}
constexpr std::size_t kSipFixedBytes = 20;  // type .. sonar count
// After the sonar readings: grip, analog port, analog, digin, digout (u8 each), battery x10 (u16),
// charge state (u8), then the rotational velocity (i16, 0.1 deg/s).
constexpr std::size_t kRotVelAfterSonar = 8;
}  // namespace

std::optional<Sip> decodeSip(const Packet& packet) {
  const Bytes& b = packet.body;
  if (packet.type() != kSipStopped && packet.type() != kSipMoving) return std::nullopt;
  if (b.size() < kSipFixedBytes) return std::nullopt;
  Sip s;
  s.moving = packet.type() == kSipMoving;
  s.x_raw = u16(b, 1) & 0x7FFF;
  s.y_raw = u16(b, 3) & 0x7FFF;
  s.theta_raw = i16(b, 5);
  s.left_vel_raw = i16(b, 7);
  s.right_vel_raw = i16(b, 9);
  s.battery_decivolts = b[11];
  s.left_stalled = (b[12] & 0x01) != 0;
  s.rear_bumpers = static_cast<std::uint8_t>(b[12] >> 1);
  s.right_stalled = (b[13] & 0x01) != 0;
  s.front_bumpers = static_cast<std::uint8_t>(b[13] >> 1);
  const std::uint16_t flags = u16(b, 16);
  s.motors_enabled = (flags & 0x0001) != 0;
  s.estop = (flags & 0x0020) != 0;
  const std::size_t sonar_count = b[19];
  if (b.size() < kSipFixedBytes + 3 * sonar_count) return std::nullopt;
  for (std::size_t i = 0; i < sonar_count; ++i) {
    const std::size_t at = kSipFixedBytes + 3 * i;
    s.sonar.emplace_back(b[at], u16(b, at + 1));
  }
  const std::size_t rot_vel_at = kSipFixedBytes + 3 * sonar_count + kRotVelAfterSonar;
  if (b.size() >= rot_vel_at + 2) s.rot_vel_decidegps = i16(b, rot_vel_at);
  return s;
}

Packet encodeSip(const Sip& s) {
  Packet p;
  Bytes& b = p.body;
  b.push_back(s.moving ? kSipMoving : kSipStopped);
  put16(b, s.x_raw & 0x7FFF);
  put16(b, s.y_raw & 0x7FFF);
  put16(b, static_cast<std::uint16_t>(s.theta_raw));
  put16(b, static_cast<std::uint16_t>(s.left_vel_raw));
  put16(b, static_cast<std::uint16_t>(s.right_vel_raw));
  b.push_back(s.battery_decivolts);
  b.push_back(static_cast<std::uint8_t>((s.left_stalled ? 1 : 0) | (s.rear_bumpers << 1)));
  b.push_back(static_cast<std::uint8_t>((s.right_stalled ? 1 : 0) | (s.front_bumpers << 1)));
  put16(b, 0);  // control (heading setpoint)
  put16(b, static_cast<std::uint16_t>((s.motors_enabled ? 0x0001 : 0) | (s.estop ? 0x0020 : 0)));
  b.push_back(0);  // compass
  b.push_back(static_cast<std::uint8_t>(s.sonar.size()));
  for (const auto& [index, range] : s.sonar) {
    b.push_back(index);
    put16(b, range);
  }
  if (s.rot_vel_decidegps) {
    b.insert(b.end(), 5, 0);  // grip, analog port, analog, digin, digout
    put16(b, static_cast<std::uint16_t>(s.battery_decivolts * 10));
    b.push_back(0);  // charge state: none
    put16(b, static_cast<std::uint16_t>(*s.rot_vel_decidegps));
  }
  return p;
}

namespace {
// Reads the configuration packet's fields in order; every read checks the bounds.
struct FieldReader {
  const Bytes& b;
  std::size_t at = 1;  // after the type byte
  bool ok = true;
  int u8() {
    if (at + 1 > b.size()) return ok = false, 0;
    return b[at++];
  }
  int u16() {
    if (at + 2 > b.size()) return ok = false, 0;
    const int v = b[at] | (b[at + 1] << 8);
    at += 2;
    return v;
  }
  std::string str() {
    std::string s;
    while (at < b.size() && b[at] != 0) s.push_back(static_cast<char>(b[at++]));
    if (at >= b.size()) return ok = false, s;
    ++at;  // the NUL
    return s;
  }
};
}  // namespace

std::optional<RobotConfig> decodeConfig(const Packet& packet) {
  if (packet.type() != kConfigPacket) return std::nullopt;
  FieldReader r{packet.body};
  RobotConfig c;
  c.type = r.str();
  c.subtype = r.str();
  c.serial = r.str();
  r.u8();
  c.rot_vel_top_degps = r.u16();
  c.trans_vel_top_mmps = r.u16();
  c.rot_accel_top = r.u16();
  c.trans_accel_top = r.u16();
  r.u16();  // PwmMax
  c.name = r.str();
  c.sip_cycle_ms = r.u8();
  r.u8();   // HostBaud
  r.u8();   // AuxBaud
  r.u16();  // HasGripper
  r.u16();  // FrontSonar
  r.u8();   // RearSonar
  r.u16();  // LowBattery
  r.u16();  // RevCount
  c.watchdog_ms = r.u16();
  if (!r.ok) return std::nullopt;
  // Later fields are read only as far as bytes are present.
  FieldReader rest = r;
  rest.u8();   // NormalMPacs
  rest.u16();  // StallVal
  rest.u16();  // StallCount
  rest.u16();  // JoyVel
  rest.u16();  // JoyRotVel
  const int rot_vel_max = rest.u16();
  const int trans_vel_max = rest.u16();
  if (rest.ok) {
    c.rot_vel_max_degps = rot_vel_max;
    c.trans_vel_max_mmps = trans_vel_max;
  }
  return c;
}

Packet encodeConfig(const RobotConfig& c) {
  Packet p;
  Bytes& b = p.body;
  b.push_back(kConfigPacket);
  auto str = [&](const std::string& s) {
    b.insert(b.end(), s.begin(), s.end());
    b.push_back(0);
  };
  auto u8 = [&](int v) { b.push_back(static_cast<std::uint8_t>(v)); };
  auto u16 = [&](int v) { put16(b, static_cast<std::uint16_t>(v)); };
  str(c.type);
  str(c.subtype);
  str(c.serial);
  u8(0);
  u16(c.rot_vel_top_degps);
  u16(c.trans_vel_top_mmps);
  u16(c.rot_accel_top);
  u16(c.trans_accel_top);
  u16(0);
  str(c.name);
  u8(c.sip_cycle_ms);
  u8(0);
  u8(0);
  u16(0);
  u16(0);
  u8(0);
  u16(0);
  u16(0);
  u16(c.watchdog_ms);
  u8(0);
  u16(0);
  u16(0);
  u16(0);
  u16(0);
  u16(c.rot_vel_max_degps);
  u16(c.trans_vel_max_mmps);
  return p;
}

void OdometryIntegrator::update(const Sip& sip) {
  theta_raw_ = sip.theta_raw;
  if (!started_) {
    started_ = true;
    last_x_ = sip.x_raw;
    last_y_ = sip.y_raw;
    x_units_ = sip.x_raw;
    y_units_ = sip.y_raw;
    return;
  }
  auto step = [](std::uint16_t now, std::uint16_t before) {
    int d = static_cast<int>(now) - static_cast<int>(before);
    if (d > 0x1000) d -= 0x8000;
    else if (d < -0x1000) d += 0x8000;
    return d;
  };
  x_units_ += step(sip.x_raw, last_x_);
  y_units_ += step(sip.y_raw, last_y_);
  last_x_ = sip.x_raw;
  last_y_ = sip.y_raw;
}

double OdometryIntegrator::thetaRadians() const {
  return std::remainder(theta_raw_ * params_.angle_conv_rad, 2.0 * 3.14159265358979323846);
}

double OdometryIntegrator::linearMps(const Sip& sip) const {
  return (sip.left_vel_raw + sip.right_vel_raw) / 2.0 * params_.vel_conv / 1000.0;
}

double OdometryIntegrator::angularRadps(const Sip& sip) const {
  if (sip.rot_vel_decidegps) return *sip.rot_vel_decidegps * 0.1 * kPi / 180.0;
  return (sip.right_vel_raw - sip.left_vel_raw) / 2.0 * params_.diff_conv;
}

}  // namespace poleguard::p2os
