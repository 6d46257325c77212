#include <gtest/gtest.h>

#include <random>

#include "poleguard/base_driver/p2os.hpp"

namespace poleguard::p2os {
namespace {

Bytes hex(std::initializer_list<int> values) {
  Bytes b;
  for (int v : values) b.push_back(static_cast<std::uint8_t>(v));
  return b;
}

// Every packet of shared/P2OS.md's table, byte for byte.
TEST(P2osPackets, MatchTheProtocolTable) {
  EXPECT_EQ(command(Command::kPulse), hex({0xfa, 0xfb, 0x03, 0x00, 0x00, 0x00}));
  EXPECT_EQ(command(Command::kOpen), hex({0xfa, 0xfb, 0x03, 0x01, 0x00, 0x01}));
  EXPECT_EQ(command(Command::kClose), hex({0xfa, 0xfb, 0x03, 0x02, 0x00, 0x02}));
  EXPECT_EQ(command(Command::kEnable, 1), hex({0xfa, 0xfb, 0x06, 0x04, 0x3b, 0x01, 0x00, 0x05, 0x3b}));
  EXPECT_EQ(command(Command::kVel, 200), hex({0xfa, 0xfb, 0x06, 0x0b, 0x3b, 0xc8, 0x00, 0xd3, 0x3b}));
  EXPECT_EQ(command(Command::kVel, -200), hex({0xfa, 0xfb, 0x06, 0x0b, 0x1b, 0xc8, 0x00, 0xd3, 0x1b}));
  EXPECT_EQ(command(Command::kRotVel, -30), hex({0xfa, 0xfb, 0x06, 0x15, 0x1b, 0x1e, 0x00, 0x33, 0x1b}));
  EXPECT_EQ(vel2(5, 5), hex({0xfa, 0xfb, 0x06, 0x20, 0x3b, 0x05, 0x05, 0x25, 0x40}));
  EXPECT_EQ(command(Command::kResetOdometry), hex({0xfa, 0xfb, 0x03, 0x07, 0x00, 0x07}));
  EXPECT_EQ(command(Command::kEStop), hex({0xfa, 0xfb, 0x03, 0x37, 0x00, 0x37}));
}

TEST(P2osPackets, ChecksumAddsBigEndianPairsAndXorsAnOddByte) {
  // VEL 200: 0x0B3B + 0xC800 = 0xD33B.
  const Bytes vel = hex({0x0b, 0x3b, 0xc8, 0x00});
  EXPECT_EQ(checksum(vel.data(), vel.size()), 0xD33B);
  // Wraps at 16 bits: 0xFFFF + 0x0002 = 0x0001.
  const Bytes wrap = hex({0xff, 0xff, 0x00, 0x02});
  EXPECT_EQ(checksum(wrap.data(), wrap.size()), 0x0001);
  // Odd length: 0x1234 ^ 0x56 = 0x1262.
  const Bytes odd = hex({0x12, 0x34, 0x56});
  EXPECT_EQ(checksum(odd.data(), odd.size()), 0x1262);
}

TEST(P2osPackets, ArgumentsAndLimits) {
  EXPECT_EQ(command(Command::kSetAccel, -300), frame(hex({0x05, 0x1b, 0x2c, 0x01})));
  EXPECT_EQ(command(Command::kSonar, 0), frame(hex({0x1c, 0x3b, 0x00, 0x00})));
  EXPECT_EQ(command(Command::kVel, "ab"), frame(hex({0x0b, 0x2b, 0x02, 'a', 'b'})));
  // VEL2 left -1, right 2: high byte 0xff (left), low byte 0x02 (right).
  EXPECT_EQ(vel2(-1, 2), frame(hex({0x20, 0x3b, 0x02, 0xff})));
  EXPECT_THROW(command(Command::kVel, 70000), std::invalid_argument);
  EXPECT_THROW(vel2(200, 0), std::invalid_argument);
  EXPECT_THROW(frame(Bytes(198, 0)), std::invalid_argument);
  EXPECT_THROW(frame(Bytes{}), std::invalid_argument);
}

TEST(P2osParser, RoundTripsEveryCommand) {
  PacketParser parser;
  Bytes stream;
  for (auto c : {Command::kPulse, Command::kOpen, Command::kEnable, Command::kVel, Command::kRotVel, Command::kStop}) {
    const Bytes p = command(c, 123);
    stream.insert(stream.end(), p.begin(), p.end());
  }
  const auto packets = parser.feed(stream);
  ASSERT_EQ(packets.size(), 6u);
  EXPECT_EQ(packets[3].body, hex({0x0b, 0x3b, 123, 0}));
  EXPECT_EQ(parser.buffered(), 0u);
}

TEST(P2osParser, ResynchronisesOnGarbageAndRejectsBadPackets) {
  PacketParser parser;
  Bytes stream = hex({0x00, 0xfa, 0x13, 0xfb, 0xfa});  // garbage, including a lone 0xFA
  Bytes corrupted = command(Command::kVel, 200);
  corrupted[6] ^= 0x01;  // payload bit flipped: checksum fails
  Bytes impossible = hex({0xfa, 0xfb, 0x02, 0x00, 0x00});  // LEN 2 < 3
  Bytes too_long = hex({0xfa, 0xfb, 0xff});                // LEN 255 > 197
  const Bytes good = command(Command::kRotVel, -30);
  for (const Bytes* part : std::initializer_list<const Bytes*>{&corrupted, &impossible, &too_long, &good}) stream.insert(stream.end(), part->begin(), part->end());
  const auto packets = parser.feed(stream);
  ASSERT_EQ(packets.size(), 1u);
  EXPECT_EQ(packets[0].body, hex({0x15, 0x1b, 0x1e, 0x00}));
  EXPECT_EQ(parser.counters().bad_checksums, 1);
  EXPECT_EQ(parser.counters().bad_lengths, 2);
  EXPECT_GT(parser.counters().skipped_bytes, 0);
}

TEST(P2osParser, PacketsSplitAcrossReadsAreReassembled) {
  const Bytes p = command(Command::kVel, -200);
  for (std::size_t cut = 0; cut <= p.size(); ++cut) {
    PacketParser parser;
    auto first = parser.feed(Bytes(p.begin(), p.begin() + cut));
    auto second = parser.feed(Bytes(p.begin() + cut, p.end()));
    first.insert(first.end(), second.begin(), second.end());
    ASSERT_EQ(first.size(), 1u) << "cut at " << cut;
    EXPECT_EQ(first[0].body, hex({0x0b, 0x1b, 0xc8, 0x00}));
  }
}

TEST(P2osParser, RandomBytesNeverCrashAndGoodPacketsSurviveBetweenThem) {
  std::mt19937 rng(42);
  std::uniform_int_distribution<int> byte(0, 255);
  PacketParser parser;
  int good_sent = 0, good_found = 0;
  for (int round = 0; round < 2000; ++round) {
    Bytes chunk(static_cast<std::size_t>(byte(rng) % 64));
    for (auto& b : chunk) b = static_cast<std::uint8_t>(byte(rng));
    if (round % 4 == 0) {
      const Bytes p = command(Command::kVel, round);
      chunk.insert(chunk.end(), p.begin(), p.end());
      ++good_sent;
    }
    for (const auto& packet : parser.feed(chunk))
      if (packet.body.size() == 4 && packet.body[0] == 0x0b && packet.body[1] == 0x3b) ++good_found;
    ASSERT_LE(parser.buffered(), static_cast<std::size_t>(kMaxPacketBytes + 64));
  }
  // A random header can swallow a good packet that follows it; nearly all get through.
  EXPECT_GT(good_found, good_sent * 9 / 10);
}

TEST(P2osSync, Sync2ReplyNamesTheRobot) {
  Packet reply{hex({0x02, 'M', 'o', 'b', 'i', 'l', 'e', 'S', 'i', 'm', 0, 'P', 'i', 'o', 'n', 'e', 'e', 'r', 0,
                    'p', '3', 'a', 't', 0})};
  const auto id = parseSync2Reply(reply);
  ASSERT_TRUE(id);
  EXPECT_EQ(id->name, "MobileSim");
  EXPECT_EQ(id->robot_class, "Pioneer");
  EXPECT_EQ(id->subclass, "p3at");
  EXPECT_FALSE(parseSync2Reply(Packet{hex({0x02, 'x', 0})}));
  EXPECT_FALSE(parseSync2Reply(Packet{hex({0x32})}));
}

TEST(P2osSip, DecodesAHandBuiltPacket) {
  // Type 0x32; x 0x1234; y 0x7FF0; th -1024; lvel 100; rvel 300; battery 12.5 V; left stall, front
  // bumper 1; flags: motors on; 2 sonar readings.
  Packet sip{hex({0x32, 0x34, 0x12, 0xf0, 0x7f, 0x00, 0xfc, 0x64, 0x00, 0x2c, 0x01, 125, 0x01, 0x02, 0x00, 0x00,
                  0x01, 0x00, 0x00, 2, 0, 0xe8, 0x03, 7, 0x10, 0x00})};
  const auto s = decodeSip(sip);
  ASSERT_TRUE(s);
  EXPECT_FALSE(s->moving);
  EXPECT_EQ(s->x_raw, 0x1234);
  EXPECT_EQ(s->y_raw, 0x7FF0);
  EXPECT_EQ(s->theta_raw, -1024);
  EXPECT_EQ(s->left_vel_raw, 100);
  EXPECT_EQ(s->right_vel_raw, 300);
  EXPECT_EQ(s->battery_decivolts, 125);
  EXPECT_TRUE(s->left_stalled);
  EXPECT_FALSE(s->right_stalled);
  EXPECT_EQ(s->front_bumpers, 1);
  EXPECT_TRUE(s->motors_enabled);
  ASSERT_EQ(s->sonar.size(), 2u);
  EXPECT_EQ(s->sonar[1], (std::pair<std::uint8_t, std::uint16_t>(7, 16)));
  // Round trip through the encoder.
  EXPECT_EQ(decodeSip(encodeSip(*s))->x_raw, 0x1234);
  // Truncated: the fixed part, or the announced sonar readings, missing.
  EXPECT_FALSE(decodeSip(Packet{Bytes(sip.body.begin(), sip.body.begin() + 15)}));
  EXPECT_FALSE(decodeSip(Packet{Bytes(sip.body.begin(), sip.body.end() - 1)}));
  EXPECT_FALSE(decodeSip(Packet{hex({0x20, 0, 0})}));
}

TEST(P2osConfig, DecodesTheFieldsInTheRobotsOrder) {
  // Type 0x20; "Pioneer" "p3at-sh" "SN7"; a byte; RotVelTop 300; TransVelTop 1200; RotAccTop 500;
  // TransAccTop 1000; PwmMax 500; name "p3"; SipCycle 100; bauds 1, 2; HasGripper 0; FrontSonar 1;
  // RearSonar 1; LowBattery 110; RevCount 16570; Watchdog 2000; then NormalMPacs, StallVal,
  // StallCount, JoyVel, JoyRotVel, RotVelMax 100, TransVelMax 400.
  Bytes b = hex({0x20});
  auto str = [&](const char* s) {
    for (; *s; ++s) b.push_back(static_cast<std::uint8_t>(*s));
    b.push_back(0);
  };
  auto u16 = [&](int v) {
    b.push_back(static_cast<std::uint8_t>(v & 0xFF));
    b.push_back(static_cast<std::uint8_t>(v >> 8));
  };
  str("Pioneer");
  str("p3at-sh");
  str("SN7");
  b.push_back(0);
  for (int v : {300, 1200, 500, 1000, 500}) u16(v);
  str("p3");
  for (int v : {100, 1, 2}) b.push_back(static_cast<std::uint8_t>(v));
  u16(0);
  u16(1);
  b.push_back(1);
  for (int v : {110, 16570, 2000}) u16(v);
  const std::size_t up_to_watchdog = b.size();
  b.push_back(0);
  for (int v : {0, 0, 300, 50, 100, 400}) u16(v);
  const auto config = decodeConfig(Packet{b});
  ASSERT_TRUE(config);
  EXPECT_EQ(config->type, "Pioneer");
  EXPECT_EQ(config->subtype, "p3at-sh");
  EXPECT_EQ(config->serial, "SN7");
  EXPECT_EQ(config->name, "p3");
  EXPECT_EQ(config->rot_vel_top_degps, 300);
  EXPECT_EQ(config->trans_vel_top_mmps, 1200);
  EXPECT_EQ(config->sip_cycle_ms, 100);
  EXPECT_EQ(config->watchdog_ms, 2000);
  EXPECT_EQ(config->rot_vel_max_degps, 100);
  EXPECT_EQ(config->trans_vel_max_mmps, 400);
  // Ending after Watchdog is fine (older firmware); before it, or unterminated strings, are not.
  const auto short_config = decodeConfig(Packet{Bytes(b.begin(), b.begin() + up_to_watchdog)});
  ASSERT_TRUE(short_config);
  EXPECT_EQ(short_config->trans_vel_max_mmps, 0);
  EXPECT_FALSE(decodeConfig(Packet{Bytes(b.begin(), b.begin() + up_to_watchdog - 1)}));
  EXPECT_FALSE(decodeConfig(Packet{hex({0x20, 'P', 'i'})}));
  EXPECT_FALSE(decodeConfig(Packet{hex({0x32})}));
  // Round trip through the encoder the emulated robot uses.
  EXPECT_EQ(decodeConfig(encodeConfig(*config))->watchdog_ms, 2000);
  EXPECT_EQ(decodeConfig(encodeConfig(*config))->trans_vel_max_mmps, 400);
}

TEST(P2osSip, OdometryUnwrapsFifteenBitPositions) {
  OdometryIntegrator odometry(*builtInRobotParams("p3at-sh"));
  Sip s;
  s.x_raw = 0x7F00;  // near the top of 15 bits
  odometry.update(s);
  s.x_raw = 0x0100;  // wrapped: +0x200 units
  odometry.update(s);
  EXPECT_NEAR(odometry.xMetres(), (0x7F00 + 0x200) / 1000.0, 1e-9);
  s.x_raw = 0x7F80;  // wrapped back: -0x180
  odometry.update(s);
  EXPECT_NEAR(odometry.xMetres(), (0x7F00 + 0x200 - 0x180) / 1000.0, 1e-9);
  // Angles: 4096 units a turn; 1024 units is a quarter turn.
  s.theta_raw = 1024;
  odometry.update(s);
  EXPECT_NEAR(odometry.thetaRadians(), 1024 * 0.001534, 1e-9);
  // Velocities: mm/s and (rvel - lvel) / 2 * DiffConv.
  s.left_vel_raw = 100;
  s.right_vel_raw = 300;
  EXPECT_NEAR(odometry.linearMps(s), 0.2, 1e-12);
  EXPECT_NEAR(odometry.angularRadps(s), 100 * 0.0034, 1e-12);
  // The older p3at firmware counts 0.465 mm a unit.
  OdometryIntegrator old(*builtInRobotParams("p3at"));
  Sip t;
  t.x_raw = 1000;
  old.update(t);
  EXPECT_NEAR(old.xMetres(), 0.465, 1e-12);
  EXPECT_FALSE(builtInRobotParams("p2dx"));
}

}  // namespace
}  // namespace poleguard::p2os
