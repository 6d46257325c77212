// The client's link state machine against the emulated Pioneer, in memory, on a simulated clock.
#include <gtest/gtest.h>

#include <cmath>

#include "poleguard/base_driver/base_link.hpp"
#include "poleguard/base_driver/emulated_pioneer.hpp"

namespace poleguard::p2os {
namespace {

// Runs both ends in 10 ms steps; the link ticks every 50 ms; bytes cross instantly.
struct Wire {
  Wire(BaseLink& l, EmulatedPioneer& r) : link(l), robot(r) {}
  BaseLink& link;
  EmulatedPioneer& robot;
  std::int64_t now = 0;
  Bytes sent_to_robot;  // everything the link sent, for inspection

  void toRobot(const Bytes& b) {
    sent_to_robot.insert(sent_to_robot.end(), b.begin(), b.end());
    Bytes reply = robot.receive(b, now);
    if (!reply.empty()) toLink(reply);
  }
  void toLink(const Bytes& b) {
    const Bytes answer = link.receive(b, now);
    if (!answer.empty()) toRobot(answer);
  }
  // `command` is called before each tick, for the link's VELOCITY_COMMAND input.
  template <typename OnTick>
  void run(double seconds, OnTick on_tick) {
    const std::int64_t end = now + static_cast<std::int64_t>(seconds * 1e6);
    while (now < end) {
      now += 10'000;
      const Bytes sip = robot.advance(now);
      if (!sip.empty()) toLink(sip);
      const auto stale_stop_due = link.staleStopDueUs();
      if (now % 50'000 == 0 || (stale_stop_due && now >= *stale_stop_due)) {
        on_tick(now);
        const Bytes out = link.tick(now);
        if (!out.empty()) toRobot(out);
      }
    }
  }
  void run(double seconds) {
    run(seconds, [](std::int64_t) {});
  }
  void connect() { toRobot(link.connected(now)); }
};

TEST(BaseLink, HandshakeOpensTheSessionNamesTheRobotAndEnablesTheMotors) {
  BaseLink link(BaseLinkParams{});
  EmulatedPioneer robot;
  Wire wire{link, robot};
  wire.connect();
  EXPECT_EQ(link.state(), LinkState::kOpen);
  EXPECT_TRUE(robot.sessionOpen());
  EXPECT_TRUE(robot.motorsEnabled());
  EXPECT_EQ(link.report().robot_name, "poleguard-emulator");
  EXPECT_EQ(link.report().robot_subclass, "p3at");
  // The session began SYNC0, SYNC1, SYNC2, OPEN, ENABLE 1, then a stop (VEL 0, RVEL 0: after ENABLE,
  // since a robot drops motion commands while its motors are off), and asked for the configuration.
  Bytes expected;
  for (const Bytes& b : {command(Command::kPulse), command(Command::kOpen), command(Command::kClose),
                         command(Command::kOpen), command(Command::kEnable, 1), command(Command::kVel, 0),
                         command(Command::kRotVel, 0), command(Command::kConfig)})
    expected.insert(expected.end(), b.begin(), b.end());
  EXPECT_EQ(wire.sent_to_robot, expected);
  wire.run(0.5);
  EXPECT_GE(link.report().sips, 4);  // every 100 ms
  EXPECT_NEAR(link.report().battery_v, 12.5, 1e-9);
  ASSERT_TRUE(link.report().config);
  EXPECT_EQ(link.report().config->watchdog_ms, 2000);
  EXPECT_EQ(link.report().config->trans_vel_top_mmps, 600);
  EXPECT_EQ(link.report().config->subtype, "p3at");
}

TEST(BaseLink, CommandsAreClampedToTheRobotsOwnTopSpeed) {
  BaseLink link(BaseLinkParams{});  // allows 0.8 m/s; the emulated p3at's firmware says 0.6
  EmulatedPioneer robot;
  Wire wire{link, robot};
  wire.connect();
  wire.run(4.0, [&](std::int64_t now) { link.setCommand(0.8, 0.0, now); });
  const Bytes vel600 = command(Command::kVel, 600), vel800 = command(Command::kVel, 800);
  auto contains = [&](const Bytes& needle) {
    return std::search(wire.sent_to_robot.begin(), wire.sent_to_robot.end(), needle.begin(), needle.end()) !=
           wire.sent_to_robot.end();
  };
  EXPECT_TRUE(contains(vel600));
  EXPECT_FALSE(contains(vel800));
}

TEST(BaseLink, DrivingFor2sGivesOdometryThatMatchesTheRobotWithin2cm) {
  BaseLink link(BaseLinkParams{});
  EmulatedPioneer robot;
  Wire wire{link, robot};
  wire.connect();
  wire.run(2.0, [&](std::int64_t now) { link.setCommand(0.2, 0.0, now); });
  EXPECT_NEAR(link.report().linear_mps, 0.2, 0.01);
  // Commands stop, the robot comes to rest; odometry then says where the emulator put it (a SIP
  // is up to 100 ms old, so the comparison is made at rest).
  wire.run(1.0);
  EXPECT_GT(robot.xMetres(), 0.3);  // accelerated at 0.3 m/s^2, 0.2 m/s, braked at 0.6 m/s^2
  EXPECT_NEAR(link.report().x_m, robot.xMetres(), 0.02);
  EXPECT_NEAR(link.report().y_m, robot.yMetres(), 0.02);
  EXPECT_EQ(link.report().linear_mps, 0.0);
  // Turning too: the heading follows.
  wire.run(1.0, [&](std::int64_t now) { link.setCommand(0.1, 0.5, now); });
  wire.run(1.0);
  EXPECT_GT(robot.thetaRadians(), 0.3);
  EXPECT_NEAR(link.report().theta_rad, robot.thetaRadians(), 0.005);
  EXPECT_NEAR(link.report().x_m, robot.xMetres(), 0.02);
  EXPECT_NEAR(link.report().y_m, robot.yMetres(), 0.02);
}

TEST(BaseLink, SonarHeardByTheRobotReachesTheReportPlacedOnThePioneersRings) {
  BaseLink link(BaseLinkParams{});
  EmulatedPioneer robot;
  Wire wire{link, robot};
  wire.connect();
  wire.run(0.5);
  ASSERT_EQ(link.state(), LinkState::kOpen);
  auto untilTheNextSip = [&] {
    const std::int64_t sips = link.report().sips;
    while (link.report().sips == sips) wire.run(0.01);
  };
  // Two readings, then the next SIP: they come with it (range units of 1 mm), and only with it.
  robot.hearSonar(7, 0.412);
  robot.hearSonar(10, 1.5);
  untilTheNextSip();
  ASSERT_EQ(link.report().sonar.size(), 2u);
  const SonarReading& right = link.report().sonar[0];
  EXPECT_EQ(right.index, 7);
  EXPECT_NEAR(right.range_m, 0.412, 1e-9);
  EXPECT_NEAR(right.at.bearing_rad, -M_PI / 2, 1e-9);  // the front ring's right side
  EXPECT_NEAR(right.at.x_m, 0.147, 1e-9);
  EXPECT_NEAR(link.report().sonar[1].at.bearing_rad, -150.0 * M_PI / 180.0, 1e-9);  // rear ring, right of the tail
  untilTheNextSip();
  EXPECT_TRUE(link.report().sonar.empty());  // the SIP after holds none: nothing fired since
  // A transducer the P3-AT does not have is left out.
  robot.hearSonar(40, 1.0);
  untilTheNextSip();
  EXPECT_TRUE(link.report().sonar.empty());
  // Heard many times between two SIPs (the simulator fires 25 times a second a ring), each
  // transducer goes once, its newest range: the SIP stays a P2OS packet (at most 195 bytes).
  for (int round = 0; round < 40; ++round)
    for (int index = 0; index < kP3atSonarCount; ++index) robot.hearSonar(index, 0.5 + 0.01 * round);
  untilTheNextSip();
  ASSERT_EQ(link.report().sonar.size(), static_cast<std::size_t>(kP3atSonarCount));
  EXPECT_EQ(link.report().sonar[3].index, 3);
  EXPECT_NEAR(link.report().sonar[3].range_m, 0.89, 1e-9);
  // More transducers than any robot has: the newest 32 go (68-99, none of them a P3-AT's), in a
  // packet the link still reads.
  for (int index = 0; index < 100; ++index) robot.hearSonar(index, 1.0);
  const std::int64_t sips = link.report().sips;
  untilTheNextSip();
  EXPECT_EQ(link.report().sips, sips + 1);
  EXPECT_EQ(link.state(), LinkState::kOpen);
  EXPECT_TRUE(link.report().sonar.empty());
}

TEST(BaseLink, StaleCommandsStopTheRobotWithin250ms) {
  BaseLink link(BaseLinkParams{});
  EmulatedPioneer robot;
  Wire wire{link, robot};
  wire.connect();
  wire.run(1.5, [&](std::int64_t now) { link.setCommand(0.2, 0.3, now); });
  ASSERT_GT(robot.linearMps(), 0.15);
  const std::int64_t last_command = wire.now;
  const Bytes stop = [] {
    Bytes b = command(Command::kVel, 0);
    const Bytes r = command(Command::kRotVel, 0);
    b.insert(b.end(), r.begin(), r.end());
    return b;
  }();
  // No more commands: the link sends VEL 0 and RVEL 0 once the last is 200 ms old (the default),
  // on time, not at its next 50 ms tick (the wire steps 10 ms).
  const std::size_t before = wire.sent_to_robot.size();
  std::int64_t stop_sent = -1;
  while (stop_sent < 0 && wire.now - last_command < 1'000'000) {
    wire.run(0.01);
    const Bytes after(wire.sent_to_robot.begin() + static_cast<std::ptrdiff_t>(before), wire.sent_to_robot.end());
    if (std::search(after.begin(), after.end(), stop.begin(), stop.end()) != after.end()) stop_sent = wire.now;
  }
  ASSERT_GE(stop_sent, 0) << "no stop within a second";
  EXPECT_GT(stop_sent - last_command, 200'000);
  EXPECT_LE(stop_sent - last_command, 210'000);
  EXPECT_FALSE(link.staleStopDueUs().has_value());
  // The robot then brakes at its deceleration (0.6 m/s^2): stopped well within a second.
  wire.run(0.7);
  EXPECT_EQ(robot.linearMps(), 0.0);
  // While idle the link keeps the session alive: the watchdog never fires.
  wire.run(3.0);
  EXPECT_FALSE(robot.watchdogExpired());
}

TEST(BaseLink, NanAndInfinityAreRejectedAndOutOfRangeIsClamped) {
  BaseLinkParams params;
  params.max_linear_mps = 0.5;
  BaseLink link(params);
  EmulatedPioneer robot;
  Wire wire{link, robot};
  wire.connect();
  EXPECT_FALSE(link.setCommand(std::nan(""), 0.0, 0));
  EXPECT_FALSE(link.setCommand(0.1, INFINITY, 0));
  EXPECT_EQ(link.rejectedCommands(), 2);
  wire.run(2.0, [&](std::int64_t now) {
    link.setCommand(std::nan(""), 1.0, now);  // never reaches the robot
  });
  EXPECT_EQ(robot.linearMps(), 0.0);
  EXPECT_EQ(robot.angularRadps(), 0.0);
  wire.run(3.0, [&](std::int64_t now) { link.setCommand(9.0, 0.0, now); });
  EXPECT_NEAR(robot.linearMps(), 0.5, 1e-9);  // clamped to the link's limit
}

TEST(BaseLink, ShutdownStopsDisablesTheMotorsAndCloses) {
  BaseLink link(BaseLinkParams{});
  EmulatedPioneer robot;
  Wire wire{link, robot};
  wire.connect();
  wire.run(1.0, [&](std::int64_t now) { link.setCommand(0.2, 0.0, now); });
  wire.toRobot(link.shutdown());
  EXPECT_FALSE(robot.sessionOpen());
  EXPECT_FALSE(robot.motorsEnabled());
  wire.run(1.0);
  EXPECT_EQ(robot.linearMps(), 0.0);
}

TEST(BaseLink, AnOldSessionIsClosedAndTheHandshakeRetried) {
  EmulatedPioneer robot;
  {
    BaseLink first(BaseLinkParams{});
    Wire wire{first, robot};
    wire.connect();
    wire.run(0.5);  // the client dies here without closing
  }
  ASSERT_TRUE(robot.sessionOpen());
  BaseLink second(BaseLinkParams{});
  Wire wire{second, robot};
  wire.now = 600'000;
  wire.connect();       // SYNC0 is taken as a PULSE: no echo, SIPs keep coming
  wire.run(0.5);        // the next SIP makes the link send CLOSE and start over
  EXPECT_EQ(second.state(), LinkState::kOpen);
  EXPECT_TRUE(robot.sessionOpen());
  EXPECT_TRUE(robot.motorsEnabled());
}

TEST(EmulatedPioneer, WatchdogHaltsTheRobotWhenCommandsStopFor2s) {
  EmulatedPioneer robot;
  BaseLink link(BaseLinkParams{});
  Wire wire{link, robot};
  wire.connect();
  wire.run(1.0, [&](std::int64_t now) { link.setCommand(0.3, 0.0, now); });
  ASSERT_GT(robot.linearMps(), 0.25);
  // The client goes silent (no ticks): the robot keeps going for 2 s, then halts.
  std::int64_t now = wire.now;
  for (int i = 0; i < 150; ++i) robot.advance(now += 10'000);
  EXPECT_FALSE(robot.watchdogExpired());
  EXPECT_GT(robot.linearMps(), 0.25);
  for (int i = 0; i < 100; ++i) robot.advance(now += 10'000);
  EXPECT_TRUE(robot.watchdogExpired());
  for (int i = 0; i < 100; ++i) robot.advance(now += 10'000);
  EXPECT_EQ(robot.linearMps(), 0.0);
}

TEST(EmulatedPioneer, AStallHoldsTheRobotAndIsReported) {
  EmulatedPioneer robot;
  BaseLink link(BaseLinkParams{});
  Wire wire{link, robot};
  wire.connect();
  robot.setStalled(true);
  wire.run(1.0, [&](std::int64_t now) { link.setCommand(0.2, 0.0, now); });
  EXPECT_EQ(robot.xMetres(), 0.0);
  EXPECT_TRUE(link.report().left_stalled);
  EXPECT_TRUE(link.report().right_stalled);
}


TEST(BaseLink, TheProtectiveStopGoesAfterEnableWhereTheRobotObeysIt) {
  // The emulator drops motion commands while the motors are off, as AMRISim and MobileSim do (and
  // the motors are off when a session opens): a stop sent before ENABLE would be lost.
  EmulatedPioneer robot;
  BaseLink link(BaseLinkParams{});
  Wire wire{link, robot};
  wire.connect();
  EXPECT_TRUE(robot.motorsEnabled());
  EXPECT_EQ(robot.motionCommandsDropped(), 0);  // VEL 0 and RVEL 0 came after ENABLE 1
  // A VEL while the motors are off is dropped and counted; enabled again, the robot does not move.
  robot.receive(command(Command::kEnable, 0), wire.now);
  robot.receive(command(Command::kVel, 300), wire.now);
  robot.receive(command(Command::kEnable, 1), wire.now);
  EXPECT_EQ(robot.motionCommandsDropped(), 1);
  for (int i = 0; i < 50; ++i) robot.advance(wire.now += 10'000);
  EXPECT_EQ(robot.linearMps(), 0.0);
}

TEST(BaseLink, ACommandActsForTheRestOfItsLifeOnly) {
  // A command whose frame was 150 ms old on arrival is acted on for 50 ms more, then stopped.
  BaseLink link(BaseLinkParams{});
  EmulatedPioneer robot;
  Wire wire{link, robot};
  wire.connect();
  wire.run(0.2);
  const std::int64_t at = wire.now;
  link.setCommand(0.2, 0.0, at, 50'000);
  link.tick(at);  // sends it
  ASSERT_TRUE(link.staleStopDueUs());
  EXPECT_EQ(*link.staleStopDueUs(), at + 50'001);
  // Aged out already: never acted on; the next tick stops.
  link.setCommand(0.2, 0.0, at, 0);
  wire.now = at + 10'000;
  const Bytes out = link.tick(wire.now);
  const Bytes stop = [] {
    Bytes b = command(Command::kVel, 0);
    const Bytes r = command(Command::kRotVel, 0);
    b.insert(b.end(), r.begin(), r.end());
    return b;
  }();
  EXPECT_EQ(out, stop);
}

TEST(BaseLink, TheTurnRateComesFromTheSipWhenItCarriesOne) {
  EmulatedPioneer robot;
  BaseLink link(BaseLinkParams{});
  Wire wire{link, robot};
  wire.connect();
  wire.run(2.0, [&](std::int64_t now) { link.setCommand(0.1, 0.5, now); });
  EXPECT_NEAR(robot.angularRadps(), 29 * M_PI / 180.0, 1e-9);  // RVEL is whole deg/s: 0.5 rad/s is 29
  // The SIP's rotational velocity is in 0.1 deg/s.
  EXPECT_NEAR(link.report().angular_radps, robot.angularRadps(), 0.051 * M_PI / 180.0);
  // From the wheels alone (DiffConv) the same motion reads differently: the SIP's own value wins.
  Sip sip;
  sip.left_vel_raw = 100;
  sip.right_vel_raw = 200;
  OdometryIntegrator odometry(*builtInRobotParams("p3at"));
  EXPECT_NEAR(odometry.angularRadps(sip), 50 * 0.0034, 1e-12);
  sip.rot_vel_decidegps = 100;  // 10 deg/s
  EXPECT_NEAR(odometry.angularRadps(sip), 10 * M_PI / 180.0, 1e-12);
  // And the tail round-trips through the packet.
  const auto decoded = decodeSip(encodeSip(sip));
  ASSERT_TRUE(decoded);
  ASSERT_TRUE(decoded->rot_vel_decidegps);
  EXPECT_EQ(*decoded->rot_vel_decidegps, 100);
  sip.rot_vel_decidegps.reset();
  EXPECT_FALSE(decodeSip(encodeSip(sip))->rot_vel_decidegps);
}

TEST(EmulatedPioneer, CapsAtTheModelsTopSpeeds) {
  EmulatorParams params;  // MobileSim's p3at: 0.6 m/s
  EmulatedPioneer robot(params);
  BaseLinkParams link_params;
  link_params.max_linear_mps = 1.2;
  BaseLink link(link_params);
  Wire wire{link, robot};
  wire.connect();
  wire.run(0.3);
  // Past the link's CONFIG clamp, straight to the robot: VEL 1000 mm/s.
  for (int i = 0; i < 40; ++i) {
    robot.receive(command(Command::kVel, 1000), wire.now);
    wire.run(0.1);
  }
  EXPECT_NEAR(robot.linearMps(), params.max_linear_mps, 1e-9);
}

}  // namespace
}  // namespace poleguard::p2os
