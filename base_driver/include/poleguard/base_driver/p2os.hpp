#pragma once
// The Pioneer's client-server protocol (shared/P2OS.md) as bytes in and out: no I/O, no clock.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace poleguard::p2os {

using Bytes = std::vector<std::uint8_t>;

inline constexpr std::uint8_t kHeader0 = 0xFA;
inline constexpr std::uint8_t kHeader1 = 0xFB;
inline constexpr int kMaxPacketBytes = 200;  // header + LEN + LEN bytes
inline constexpr int kMinLength = 3;          // LEN: command byte and the two checksum bytes
inline constexpr int kMaxLength = kMaxPacketBytes - 3;

enum class Command : std::uint8_t {
  kPulse = 0,
  kOpen = 1,
  kClose = 2,
  kEnable = 4,
  kSetAccel = 5,
  kSetMaxVel = 6,
  kResetOdometry = 7,
  kSetMaxRotVel = 10,
  kVel = 11,
  kConfig = 18,
  kRotVel = 21,
  kSetRotAccel = 23,
  kSonar = 28,
  kStop = 29,
  kVel2 = 32,
  kEStop = 55,
};

// Argument type bytes.
inline constexpr std::uint8_t kArgPositive = 0x3B;
inline constexpr std::uint8_t kArgNegative = 0x1B;
inline constexpr std::uint8_t kArgString = 0x2B;

// Packet types the robot sends.
inline constexpr std::uint8_t kSipStopped = 0x32;
inline constexpr std::uint8_t kSipMoving = 0x33;
inline constexpr std::uint8_t kConfigPacket = 0x20;

// Sum of big-endian 16-bit pairs of `data` (16-bit wrap), an odd last byte XORed in.
std::uint16_t checksum(const std::uint8_t* data, std::size_t size);

// A whole packet (header to checksum) around `body`, the command or type byte and its data.
// Throws std::invalid_argument if the body does not fit in a packet.
Bytes frame(const Bytes& body);

Bytes command(Command cmd);
// An integer argument: sign in the type byte, magnitude as uint16; |value| must be below 65536.
Bytes command(Command cmd, int value);
// A string argument: length byte and characters (at most 255, and the packet's limit).
Bytes command(Command cmd, const std::string& text);
// VEL2: left and right wheel speeds in units of Vel2Divisor mm/s, each in [-128, 127].
Bytes vel2(int left, int right);

// One packet's body (type byte first, checksum removed).
struct Packet {
  Bytes body;
  std::uint8_t type() const { return body.empty() ? 0 : body[0]; }
};

struct ParserCounters {
  std::int64_t packets = 0;
  std::int64_t bad_checksums = 0;
  std::int64_t bad_lengths = 0;
  std::int64_t skipped_bytes = 0;  // bytes dropped while looking for a header
};

// Cuts a byte stream into packets. On garbage it skips to the next header; a packet with an
// impossible length or a wrong checksum is dropped and counted, and the search resumes one byte
// after its header, so that a header inside it is not lost.
class PacketParser {
 public:
  // Appends `size` bytes and returns the packets completed by them.
  std::vector<Packet> feed(const std::uint8_t* data, std::size_t size);
  std::vector<Packet> feed(const Bytes& data) { return feed(data.data(), data.size()); }
  const ParserCounters& counters() const { return counters_; }
  std::size_t buffered() const { return buffer_.size(); }

 private:
  Bytes buffer_;
  ParserCounters counters_;
};

// Unit conversion of one robot subclass (shared/P2OS.md, P3-AT table).
struct RobotParams {
  std::string subclass;
  double angle_conv_rad = 0.001534;  // rad per angle unit
  double dist_conv_mm = 1.0;         // mm per distance unit
  double vel_conv = 1.0;             // mm/s per velocity unit
  double range_conv = 1.0;           // mm per sonar unit
  double diff_conv = 0.0034;         // rad/s per (rvel - lvel) / 2, in velocity units
  int vel2_divisor = 20;
  double max_vel_mps = 1.2;          // absolute cap
  double max_rot_vel_radps = 300.0 * 3.14159265358979323846 / 180.0;
};

// The built-in subclasses: "p3at" and "p3at-sh". Returns nullopt for others (take them from config).
std::optional<RobotParams> builtInRobotParams(const std::string& subclass);

// The SYNC2 reply: three NUL-terminated strings.
struct RobotIdentity {
  std::string name, robot_class, subclass;
};
std::optional<RobotIdentity> parseSync2Reply(const Packet& packet);

// What a standard SIP says, in the robot's units.
struct Sip {
  bool moving = false;
  std::uint16_t x_raw = 0, y_raw = 0;  // 15-bit, wrapping
  std::int16_t theta_raw = 0;
  std::int16_t left_vel_raw = 0, right_vel_raw = 0;
  std::uint8_t battery_decivolts = 0;
  bool left_stalled = false, right_stalled = false;
  std::uint8_t rear_bumpers = 0, front_bumpers = 0;
  bool motors_enabled = false;
  bool estop = false;
  std::vector<std::pair<std::uint8_t, std::uint16_t>> sonar;  // index, range (units)
  // The robot's own turn rate, 0.1 deg/s, from the tail after the sonar readings when it is there
  // (ARIA reads it; the wheels' difference times DiffConv is only an estimate).
  std::optional<std::int16_t> rot_vel_decidegps;
};
// Nullopt if the packet is not a SIP or is shorter than its fixed part and sonar readings.
std::optional<Sip> decodeSip(const Packet& packet);
// Builds a SIP (for the emulated robot); of the fields after the sonar readings, those up to the
// rotational velocity are sent when it is set.
Packet encodeSip(const Sip& sip);

// The configuration packet (type 0x20, the answer to CONFIG), as far as the client uses it. Fields
// in the robot's order: type, subtype and serial number (strings), one byte, RotVelTop (deg/s),
// TransVelTop (mm/s), RotAccTop, TransAccTop, PwmMax, name (string), SipCycle, HostBaud, AuxBaud
// (bytes), HasGripper, FrontSonar (u16), RearSonar (byte), LowBattery, RevCount, Watchdog (ms) (u16),
// NormalMPacs (byte), StallVal, StallCount, JoyVel, JoyRotVel, RotVelMax, TransVelMax (u16), ...
struct RobotConfig {
  std::string type, subtype, serial, name;
  int rot_vel_top_degps = 0, trans_vel_top_mmps = 0;
  int rot_accel_top = 0, trans_accel_top = 0;
  int sip_cycle_ms = 0;
  int watchdog_ms = 0;
  int rot_vel_max_degps = 0, trans_vel_max_mmps = 0;  // 0 when the packet ends before them
};
// Nullopt unless the packet is a configuration packet holding at least the fields up to Watchdog.
std::optional<RobotConfig> decodeConfig(const Packet& packet);
Packet encodeConfig(const RobotConfig& config);

// Odometry from successive SIPs: undoes the 15-bit wrap of x and y (a jump of more than 0x1000
// units is a wrap) and converts to metres and radians.
class OdometryIntegrator {
 public:
  explicit OdometryIntegrator(RobotParams params) : params_(std::move(params)) {}
  void update(const Sip& sip);
  double xMetres() const { return x_units_ * params_.dist_conv_mm / 1000.0; }
  double yMetres() const { return y_units_ * params_.dist_conv_mm / 1000.0; }
  double thetaRadians() const;
  double linearMps(const Sip& sip) const;
  // The SIP's rotational velocity when present, else from the wheels (DiffConv).
  double angularRadps(const Sip& sip) const;
  void reset() { started_ = false; }

 private:
  RobotParams params_;
  bool started_ = false;
  std::uint16_t last_x_ = 0, last_y_ = 0;
  std::int64_t x_units_ = 0, y_units_ = 0;
  std::int16_t theta_raw_ = 0;
};

}  // namespace poleguard::p2os
