// Who may steer the robot or move its floor, and what counts as stale: the MAC, the key file, the
// command intake, plane plausibility, the frozen sensor, input order, hung processes, NaN in files.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>

#include "poleguard/base_driver/command_intake.hpp"
#include "poleguard/common/depth_message.hpp"
#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/sonar_message.hpp"
#include "poleguard/controller/controller_node.hpp"
#include "poleguard/detector/detector_messages.hpp"
#include "poleguard/detector/detector_node.hpp"
#include "poleguard/launch/launch_config.hpp"
#include "poleguard/simulator/depth_renderer.hpp"
#include "poleguard/simulator/fixture_scene.hpp"
#include "scratch_dir.hpp"
#include "poleguard/simulator/world_file.hpp"

namespace poleguard {
namespace {

namespace fs = std::filesystem;

constexpr std::int64_t kNow = 1'800'000'000'000'000;  // a wall-clock time, microseconds

auth::Key keyOf(std::uint8_t fill) {
  auth::Key key;
  key.bytes.fill(fill);
  return key;
}

velocity_command_t command(double linear, double angular, std::int64_t utime) {
  velocity_command_t c{};
  c.utime = utime;
  c.linear_mps = static_cast<float>(linear);
  c.angular_radps = static_cast<float>(angular);
  c.reason_text = "test";
  return c;
}

TEST(KeyFile, WrittenOwnerOnlyAndRefusedWhenOthersCanReadIt) {
  ScratchDir dir("safety");
  const std::string path = (dir.path / "bus.key").string();
  const auth::Key key = auth::generateKey();
  auth::writeKeyFile(path, key, false);
  struct stat st {};
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  EXPECT_EQ(auth::readKeyFile(path).bytes, key.bytes);
  // Never overwritten by accident.
  EXPECT_THROW(auth::writeKeyFile(path, auth::generateKey(), false), std::runtime_error);
  auth::writeKeyFile(path, keyOf(7), true);
  EXPECT_EQ(auth::readKeyFile(path).bytes, keyOf(7).bytes);
  auto errorOf = [&](const std::string& p) {
    try {
      auth::readKeyFile(p);
    } catch (const std::runtime_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  chmod(path.c_str(), 0644);
  EXPECT_NE(errorOf(path).find("mode 644 lets others read"), std::string::npos) << errorOf(path);
  chmod(path.c_str(), 0640);
  EXPECT_NE(errorOf(path).find("mode 640"), std::string::npos);
  chmod(path.c_str(), 0400);
  EXPECT_EQ(errorOf(path), "");
  EXPECT_NE(errorOf((dir.path / "none.key").string()).find("poleguard_keygen"), std::string::npos);
  const std::string short_key = (dir.path / "short.key").string();
  std::ofstream(short_key) << "abcd\n";
  chmod(short_key.c_str(), 0600);
  EXPECT_NE(errorOf(short_key).find("64 hex digits"), std::string::npos);
}

TEST(KeyFile, ThePathComesFromTheConfigThenTheEnvironment) {
  EXPECT_EQ(auth::keyPath("/etc/robot.key"), "/etc/robot.key");
  setenv("POLEGUARD_KEY_FILE", "/tmp/env.key", 1);
  EXPECT_EQ(auth::keyPath(""), "/tmp/env.key");
  unsetenv("POLEGUARD_KEY_FILE");
  setenv("XDG_CONFIG_HOME", "/home/x/.cfg", 1);
  EXPECT_EQ(auth::keyPath(""), "/home/x/.cfg/poleguard/bus.key");
  unsetenv("XDG_CONFIG_HOME");
}

TEST(MessageAuth, OnlyTheKeysHolderSignsAndNothingIsTakenTwice) {
  auth::Signer signer(keyOf(1), "controller", 100);
  auth::Verifier verifier(keyOf(1), auth::Window{});
  velocity_command_t c = command(0.2, 0.0, kNow);
  signer.sign(c, kNow);
  EXPECT_EQ(c.auth.sender, "controller");
  EXPECT_EQ(c.auth.session, 100);
  EXPECT_EQ(c.auth.seq, 1);
  auto bytes = encodeMessage(c);
  auto verify = [&](const std::vector<std::uint8_t>& b, std::int64_t now = kNow) {
    velocity_command_t decoded;
    if (!decodeMessage(decoded, b.data(), static_cast<int>(b.size()))) return auth::Check{};
    return verifier.verify(decoded, b.data(), static_cast<int>(b.size()), now);
  };
  EXPECT_EQ(verify(bytes).verdict, auth::Verdict::kAuthentic);
  // The very same bytes again: replayed.
  EXPECT_EQ(verify(bytes).verdict, auth::Verdict::kReplayed);
  // A changed speed (the float's top byte) breaks the MAC.
  velocity_command_t next = command(0.2, 0.0, kNow + 1);
  signer.sign(next, kNow + 1);
  auto altered = encodeMessage(next);
  altered[8 + 8 + 8] ^= 0x40;
  EXPECT_EQ(verify(altered).verdict, auth::Verdict::kBadMac);
  // Unsigned, and signed with another key.
  EXPECT_EQ(verify(encodeMessage(command(0.8, 0.0, kNow))).verdict, auth::Verdict::kBadMac);
  auth::Signer forger(keyOf(2), "controller", 200);
  velocity_command_t forged = command(0.8, 0.0, kNow);
  forger.sign(forged, kNow);
  EXPECT_EQ(verify(encodeMessage(forged)).verdict, auth::Verdict::kBadMac);
  // The intact next one passes; one more after a gap of two counts two lost.
  EXPECT_EQ(verify(encodeMessage(next)).verdict, auth::Verdict::kAuthentic);
  velocity_command_t skipped = command(0.2, 0.0, kNow + 2);
  signer.sign(skipped, kNow + 2);
  signer.sign(skipped, kNow + 2);
  signer.sign(skipped, kNow + 2);
  const auth::Check after_gap = verify(encodeMessage(skipped));
  EXPECT_EQ(after_gap.verdict, auth::Verdict::kAuthentic);
  EXPECT_EQ(after_gap.lost, 2);
  EXPECT_EQ(verifier.lost(), 2);
  // Signed too long ago (a capture replayed later), or in the future beyond the skew.
  velocity_command_t old = command(0.2, 0.0, kNow);
  signer.sign(old, kNow - 1'500'000);
  EXPECT_EQ(verify(encodeMessage(old)).verdict, auth::Verdict::kOutsideWindow);
  velocity_command_t future = command(0.2, 0.0, kNow);
  signer.sign(future, kNow + 500'000);
  EXPECT_EQ(verify(encodeMessage(future)).verdict, auth::Verdict::kOutsideWindow);
  // A restarted sender (a newer session) is accepted from seq 1; the old session is then over.
  auth::Signer restarted(keyOf(1), "controller", 300);
  velocity_command_t fresh = command(0.2, 0.0, kNow);
  restarted.sign(fresh, kNow);
  EXPECT_EQ(verify(encodeMessage(fresh)).verdict, auth::Verdict::kAuthentic);
  velocity_command_t from_old_session = command(0.2, 0.0, kNow);
  signer.sign(from_old_session, kNow);
  EXPECT_EQ(verify(encodeMessage(from_old_session)).verdict, auth::Verdict::kReplayed);
  // Trailing bytes: not exactly one message.
  auto longer = encodeMessage(fresh);
  longer.push_back(0);
  EXPECT_EQ(verify(longer).verdict, auth::Verdict::kMalformed);
}

TEST(MessageAuth, APlaneIsSignedTheSameWay) {
  auth::Signer signer(keyOf(3), "calibrate", 1);
  auth::Verifier verifier(keyOf(3), auth::Window{});
  Calibration c;
  c.plane = floorInCameraFrame(fixturePose(0));
  ground_plane_t plane = planeToMessage(c);
  signer.sign(plane, kNow);
  const auto bytes = encodeMessage(plane);
  ground_plane_t decoded;
  ASSERT_TRUE(decodeMessage(decoded, bytes.data(), static_cast<int>(bytes.size())));
  EXPECT_TRUE(verifier.verify(decoded, bytes.data(), static_cast<int>(bytes.size()), kNow).authentic());
  // The tag's sender length claiming more than is there does not decode.
  auto bad = bytes;
  const std::size_t sender_length_at = bytes.size() - 32 - 24 - 4 - plane.auth.sender.size() - 1;
  bad[sender_length_at] = 0x7f;
  EXPECT_FALSE(decodeMessage(decoded, bad.data(), static_cast<int>(bad.size())));
}

struct Intake {
  auth::Signer controller{keyOf(1), "controller", 10};
  CommandIntake intake{keyOf(1), CommandIntakeParams{}};
  IntakeResult send(velocity_command_t c, std::int64_t now, bool sign = true) {
    if (sign) controller.sign(c, now);
    const auto bytes = encodeMessage(c);
    return intake.onMessage(bytes.data(), static_cast<int>(bytes.size()), now);
  }
};

TEST(CommandIntake, AForgedNewestCommandLocksNobodyOut) {
  // The finding: a command with utime INT64_MAX became "the newest" and the controller's were
  // refused. Unsigned it is rejected; signed (a key holder's bug), it comes from the future.
  Intake in;
  const auto forged = in.send(command(0.8, 0.0, std::numeric_limits<std::int64_t>::max()), kNow, false);
  EXPECT_EQ(forged.outcome, IntakeOutcome::kRejected);
  EXPECT_NE(forged.why.find("no valid MAC"), std::string::npos) << forged.why;
  const auto future = in.send(command(0.8, 0.0, std::numeric_limits<std::int64_t>::max()), kNow);
  EXPECT_EQ(future.outcome, IntakeOutcome::kRejected);
  EXPECT_NE(future.why.find("future"), std::string::npos) << future.why;
  const auto genuine = in.send(command(0.2, 0.1, kNow - 3'000), kNow);
  ASSERT_EQ(genuine.outcome, IntakeOutcome::kAccepted) << genuine.why;
  EXPECT_EQ(genuine.command->age_us, 3'000);
  EXPECT_FLOAT_EQ(static_cast<float>(genuine.command->linear_mps), 0.2f);
}

TEST(CommandIntake, AgeIsTakenFromTheCommandsFrameNotItsArrival) {
  Intake in;
  // Queued while the base was stalled: 2.7 s old on arrival, never acted on.
  const auto queued = in.send(command(0.6, 0.0, kNow - 2'700'000), kNow);
  EXPECT_EQ(queued.outcome, IntakeOutcome::kDropped);
  EXPECT_NE(queued.why.find("2700 ms old"), std::string::npos) << queued.why;
  // Just within 200 ms: acted on.
  EXPECT_EQ(in.send(command(0.6, 0.0, kNow - 190'000), kNow).outcome, IntakeOutcome::kAccepted);
  // Older than the newest accepted: dropped.
  const auto older = in.send(command(0.6, 0.0, kNow - 195'000), kNow);
  EXPECT_EQ(older.outcome, IntakeOutcome::kDropped);
  EXPECT_NE(older.why.find("older than the newest"), std::string::npos);
  // A stop is obeyed however old, and does not become the newest.
  const auto stop = in.send(command(0.0, 0.0, 0), kNow);
  ASSERT_EQ(stop.outcome, IntakeOutcome::kAccepted);
  EXPECT_TRUE(stop.command->stop);
  EXPECT_EQ(in.send(command(0.1, 0.0, kNow - 1'000), kNow).outcome, IntakeOutcome::kAccepted);
}

TEST(CommandIntake, CorruptAndAbsurdCommandsAreRejected) {
  Intake in;
  EXPECT_NE(in.send(command(1e6, 0.0, kNow), kNow).why.find("no base could mean"), std::string::npos);
  EXPECT_NE(in.send(command(0.1, -60.0, kNow), kNow).why.find("no base could mean"), std::string::npos);
  EXPECT_NE(in.send(command(std::nan(""), 0.0, kNow), kNow).why.find("NaN"), std::string::npos);
  EXPECT_EQ(in.send(command(1.5, 6.0, kNow), kNow).outcome, IntakeOutcome::kAccepted);  // BaseLink clamps it
  std::vector<std::uint8_t> garbage(120, 0x5a);
  const auto result = in.intake.onMessage(garbage.data(), static_cast<int>(garbage.size()), kNow);
  EXPECT_EQ(result.outcome, IntakeOutcome::kRejected);
  EXPECT_NE(result.why.find("does not decode"), std::string::npos);
}

TEST(PlaneLimits, ImplausibleFloorsAreRefusedWithTheReason) {
  const PlaneLimits limits;
  const GroundPlane floor = floorInCameraFrame(fixturePose(0));  // 0.55 m up, 12 deg down
  EXPECT_TRUE(planeProblems(floor, limits).empty());
  GroundPlane flipped{-floor.normal, floor.offset};
  ASSERT_FALSE(planeProblems(flipped, limits).empty());
  EXPECT_NE(planeProblems(flipped, limits).front().find("points down"), std::string::npos);
  // Tilted 60 degrees about the optical axis.
  GroundPlane tilted{Eigen::AngleAxisd(60.0 * M_PI / 180.0, Eigen::Vector3d::UnitZ()) * floor.normal, floor.offset};
  ASSERT_FALSE(planeProblems(tilted, limits).empty());
  EXPECT_NE(planeProblems(tilted, limits).front().find("deg from the expected up"), std::string::npos);
  GroundPlane raised{floor.normal, floor.offset + 3.0};
  ASSERT_FALSE(planeProblems(raised, limits).empty());
  EXPECT_NE(planeProblems(raised, limits).front().find("camera height 3.550"), std::string::npos);
  GroundPlane nan_plane{floor.normal, std::nan("")};
  EXPECT_FALSE(planeProblems(nan_plane, limits).empty());
}

TEST(DetectorNode, ImplausiblePlanesFromTheBusAreRejected) {
  DetectorNode node(loadDetectorConfig(ConfigReader::fromString("{}")), std::nullopt);
  Calibration c;
  c.plane = floorInCameraFrame(fixturePose(0));
  std::string problem;
  const auto good = encodeMessage(planeToMessage(c));
  EXPECT_TRUE(node.onGroundPlane(good.data(), static_cast<int>(good.size()), &problem)) << problem;
  c.plane.normal = -c.plane.normal;
  const auto flipped = encodeMessage(planeToMessage(c));
  EXPECT_FALSE(node.onGroundPlane(flipped.data(), static_cast<int>(flipped.size()), &problem));
  EXPECT_NE(problem.find("implausible"), std::string::npos) << problem;
  EXPECT_EQ(node.counters().rejected, 1);
}

TEST(DetectorNode, AStuckCameraAndUtimeGoingBackAreDroppedNotDetected) {
  Calibration c;
  c.plane = floorInCameraFrame(fixturePose(0));
  c.mask = CalibrationMask::none(640, 480);
  DetectorNode node(loadDetectorConfig(ConfigReader::fromString("{}")), c);
  const DepthRenderer renderer{SensorModel{}};
  std::string problem;
  auto frame = [&](std::uint64_t seed, std::int64_t utime, std::int64_t seq) {
    return encodeMessage(depthToMessage(renderer.render(fixtureScene(), fixturePose(0), seed, utime, seq)));
  };
  auto feed = [&](const std::vector<std::uint8_t>& b, std::int64_t now) {
    return node.onDepth(b.data(), static_cast<int>(b.size()), now, &problem).has_value();
  };
  EXPECT_TRUE(feed(frame(1, kNow, 0), kNow));
  DepthImage stuck = renderer.render(fixtureScene(), fixturePose(0), 2, kNow + 33'333, 1);
  EXPECT_TRUE(feed(encodeMessage(depthToMessage(stuck)), kNow + 33'333));  // new noise: a live sensor
  // The same pixels again with a new seq and utime: the camera is stuck.
  stuck.utime = kNow + 66'666;
  stuck.seq = 2;
  EXPECT_FALSE(feed(encodeMessage(depthToMessage(stuck)), kNow + 66'666));
  EXPECT_NE(problem.find("repeat the previous frame"), std::string::npos) << problem;
  EXPECT_EQ(node.state(), "sensor_frozen");
  DepthImage stuck_again = stuck;
  stuck_again.utime += 33'333;
  stuck_again.seq = 3;
  EXPECT_FALSE(feed(encodeMessage(depthToMessage(stuck_again, depth_image_t::COMPRESSION_ZSTD)), kNow + 99'999));
  EXPECT_EQ(node.counters().frozen, 2);
  // A frame with no reading anywhere (the view filled closer than the minimum range) repeats on a
  // working sensor too: it is detected, whatever came before.
  DepthImage blind = stuck;
  std::fill(blind.pixels.begin(), blind.pixels.end(), DepthEncoding::kRawNoReading);
  for (int i = 0; i < 2; ++i) {
    blind.utime = kNow + 100'000 + i;
    blind.seq = 10 + i;
    EXPECT_TRUE(feed(encodeMessage(depthToMessage(blind)), kNow + 100'000 + i)) << problem;
  }
  // It moves again.
  EXPECT_TRUE(feed(frame(3, kNow + 133'332, 4), kNow + 133'332));
  EXPECT_EQ(node.state(), "running");
  // A frame from before the newest: dropped; once the newest is over a second old, a new timeline
  // (a restarted sensor, a log replayed from its start) is taken.
  EXPECT_FALSE(feed(frame(4, kNow - 5'000'000, 5), kNow + 150'000));
  EXPECT_NE(problem.find("not after the newest"), std::string::npos) << problem;
  EXPECT_TRUE(feed(frame(5, kNow - 4'000'000, 6), kNow + 1'200'000));
  EXPECT_EQ(node.counters().dropped, 3);
}

TEST(ControllerNode, InputsWhoseUtimeGoesBackAreDroppedAndOldFramesStopTheRobot) {
  ControllerNode node(loadControllerConfig(ConfigReader::fromString("{}")));
  auto grid = [](std::int64_t utime, std::int64_t seq) {
    obstacle_grid_t g{};
    g.utime = utime;
    g.seq = seq;
    g.cell_size_m = 0.125f;
    g.x_min_m = 0.0f;
    g.y_min_m = -2.5f;
    g.num_x = 40;
    g.num_y = 40;
    g.num_cells = 1600;
    g.cells.assign(1600, 4);  // floor seen everywhere
    return encodeMessage(g);
  };
  auto validity = [](std::int64_t utime, std::int64_t seq) {
    depth_validity_t v{};
    v.utime = utime;
    v.seq = seq;
    v.num_pixels = 100;
    return encodeMessage(v);
  };
  std::string problem;
  auto frame = [&](std::int64_t utime, std::int64_t seq, std::int64_t now) {
    const auto g = grid(utime, seq), v = validity(utime, seq);
    node.onGrid(g.data(), static_cast<int>(g.size()), now, &problem);
    node.onValidity(v.data(), static_cast<int>(v.size()), now, &problem);
    return node.poll(now);
  };
  auto first = frame(kNow, 1, kNow + 2'000);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->reason, velocity_command_t::REASON_CRUISE);
  // A frame from before: both its messages dropped, no command from it.
  EXPECT_FALSE(frame(kNow - 100'000, 2, kNow + 3'000));
  EXPECT_NE(problem.find("older than the newest"), std::string::npos);
  EXPECT_EQ(node.counters().dropped, 2);
  // A frame that arrives 300 ms after its capture (a stalled path delivering its backlog) is stale.
  auto late = frame(kNow + 33'000, 3, kNow + 333'000);
  ASSERT_TRUE(late);
  EXPECT_EQ(late->reason, velocity_command_t::REASON_STALE);
  EXPECT_EQ(late->linear_mps, 0.0f);
  EXPECT_NE(late->reason_text.find("captured 300 ms ago"), std::string::npos) << late->reason_text;
}

// BASE_STATE's sonar through the node: a reading that is not a distance drops the whole message
// (counted, said why); a good one is heard into the local map, placed by the odometry it came with,
// and LOCAL_MAP shows it.
TEST(ControllerNode, SonarInBaseStateIsCheckedThenHeardIntoTheLocalMap) {
  ControllerNode node(loadControllerConfig(ConfigReader::fromString("{}")));
  std::string problem;
  auto base = [&](float range_m, std::int64_t utime) {
    base_state_t b{};
    b.utime = utime;
    b.link_state = base_state_t::LINK_CONNECTED;
    b.sonar = sonarMessages({{7, p3atSonarRing()[7], range_m}});
    b.sonar_count = 1;
    b.sonar_half_angle_rad = static_cast<float>(SonarBeam{}.half_angle_rad);
    b.sonar_min_range_m = 0.15f;
    b.sonar_max_range_m = 5.0f;
    const auto bytes = encodeMessage(b);
    node.onBaseState(bytes.data(), static_cast<int>(bytes.size()), utime + 1'000, &problem);
  };
  base(std::nanf(""), kNow);
  EXPECT_EQ(node.counters().rejected, 1);
  EXPECT_NE(problem.find("sonar 7 range"), std::string::npos) << problem;
  problem.clear();
  base(0.40f, kNow + 1'000);
  EXPECT_EQ(node.counters().rejected, 1);
  EXPECT_EQ(problem, "");
  obstacle_grid_t g{};
  g.utime = kNow + 2'000;
  g.seq = 1;
  g.cell_size_m = 0.125f;
  g.y_min_m = -2.5f;
  g.num_x = g.num_y = 40;
  g.num_cells = 1600;
  g.cells.assign(1600, 4);  // floor seen everywhere ahead of the sensor
  depth_validity_t v{};
  v.utime = g.utime;
  v.seq = 1;
  v.num_pixels = 100;
  const auto gb = encodeMessage(g), vb = encodeMessage(v);
  node.onGrid(gb.data(), static_cast<int>(gb.size()), g.utime + 3'000, &problem);
  node.onValidity(vb.data(), static_cast<int>(vb.size()), g.utime + 3'000, &problem);
  ASSERT_TRUE(node.poll(g.utime + 3'000));
  const auto map = node.localMapDue(g.utime + 3'000);
  ASSERT_TRUE(map);
  // The echo 0.40 m right of the front right transducer: (0.147, -0.536) from the centre, at rest at
  // the odometry origin.
  auto cellAt = [&](double x, double y) {
    const int i = static_cast<int>(std::floor((x - map->origin_x_m) / map->resolution_m));
    const int j = static_cast<int>(std::floor((y - map->origin_y_m) / map->resolution_m));
    return map->cells[static_cast<std::size_t>(i * map->num_y + j)];
  };
  EXPECT_EQ(cellAt(0.147, -0.536), local_map_t::CELL_HEARD);
  EXPECT_NE(cellAt(0.147, 0.536), local_map_t::CELL_HEARD);
}

TEST(ControllerNode, GridGeometryNoDetectorCouldMeanIsRejected) {
  // Found by the instrumented fuzzer: a cell 1e-30 m wide overflowed the near memory's cell index.
  ControllerNode node(loadControllerConfig(ConfigReader::fromString("{}")));
  obstacle_grid_t g{};
  g.utime = kNow;
  g.num_x = g.num_y = 2;
  g.num_cells = 4;
  g.cells.assign(4, 1);
  std::string problem;
  auto offer = [&](float cell, float x_min) {
    g.cell_size_m = cell;
    g.x_min_m = x_min;
    const auto bytes = encodeMessage(g);
    const auto before = node.counters().rejected;
    node.onGrid(bytes.data(), static_cast<int>(bytes.size()), kNow, &problem);
    return node.counters().rejected > before;
  };
  EXPECT_TRUE(offer(1e-30f, 0.0f));
  EXPECT_NE(problem.find("cell size"), std::string::npos) << problem;
  EXPECT_TRUE(offer(0.125f, 1e30f));
  EXPECT_NE(problem.find("over 100 m away"), std::string::npos) << problem;
  EXPECT_TRUE(offer(std::nanf(""), 0.0f));
  EXPECT_FALSE(offer(0.125f, 0.0f)) << problem;
}

TEST(HangWatch, AProcessThatStopsReportingIsHungOnceItHasReported) {
  HangWatch watch(3.0);
  watch.started("detector");
  EXPECT_FALSE(watch.hung("detector", 10'000'000));  // never reported: not watched (lcm-logger never does)
  watch.reported("detector", 1'000'000);
  EXPECT_FALSE(watch.hung("detector", 3'900'000));
  EXPECT_TRUE(watch.hung("detector", 4'100'000));
  EXPECT_NEAR(watch.silentS("detector", 4'100'000), 3.1, 1e-9);
  watch.started("detector");  // restarted: watched again after its first report
  EXPECT_FALSE(watch.hung("detector", 9'000'000));
  HangWatch off(0.0);
  off.reported("x", 0);
  EXPECT_FALSE(off.hung("x", 1'000'000'000));
}

TEST(LaunchConfig, HangTimeoutAndStatusNamesAreRead) {
  const LaunchConfig c = loadLaunchConfig(ConfigReader::fromString(
      "hang_timeout_s: 4.0\nprocesses:\n  - {name: a, command: [x]}\n  - {name: b, command: [y], status_name: base_driver}\n"));
  EXPECT_EQ(c.hang_timeout_s, 4.0);
  EXPECT_EQ(c.processes[0].status_name, "a");
  EXPECT_EQ(c.processes[1].status_name, "base_driver");
  EXPECT_THROW(loadLaunchConfig(ConfigReader::fromString("hang_timeout_s: 0.5\nprocesses: [{name: a, command: [x]}]\n")),
               ConfigError);
}

TEST(Worlds, NanOrInfinityAnywhereIsAnErrorNamingTheKey) {
  auto errorOf = [](const std::string& yaml) {
    try {
      worldFromYaml(yaml, "world.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string room = "name: w\nroom: {min: [0, 0], max: [5, 5]}\n";
  EXPECT_EQ(errorOf(room), "");
  EXPECT_NE(errorOf("name: w\nrobot_start: [.nan, 1, 0]\n").find("'robot_start'"), std::string::npos)
      << errorOf("name: w\nrobot_start: [.nan, 1, 0]\n");
  EXPECT_NE(errorOf("name: w\nroom: {min: [0, 0], max: [.inf, 5]}\n").find("room.max"), std::string::npos);
  EXPECT_NE(errorOf(room + "boxes:\n  - {min: [1, 1, 0], max: [2, .nan, 1]}\n").find("boxes[0].max"), std::string::npos)
      << errorOf(room + "boxes:\n  - {min: [1, 1, 0], max: [2, .nan, 1]}\n");
  EXPECT_NE(errorOf(room + "people:\n  - {start: [1, 1], path: [[2, .nan]]}\n").find("path"), std::string::npos);
  // Every config: a scalar NaN names its key too.
  EXPECT_THROW(loadControllerConfig(ConfigReader::fromString("stop_distance_m: .nan\n")), ConfigError);
}

}  // namespace
}  // namespace poleguard
