#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>

#include "poleguard/common/depth_image.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/common/status_board.hpp"
#include "poleguard/launch/launch_config.hpp"
#include "poleguard/simulator/simulator_config.hpp"

#include "poleguard/base_driver/base_driver_config.hpp"
#include "poleguard/controller/controller_config.hpp"
#include "poleguard/detector/detector_config.hpp"
#include "poleguard/sensor_driver/sensor_driver_core.hpp"
#include "scratch_dir.hpp"

namespace poleguard {
namespace {

std::string configErrorOf(const std::string& yaml) {
  try {
    loadDetectorConfig(ConfigReader::fromString(yaml, "detector.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// A named choice: the fallback when absent, the value named, and a name not among them an error that
// lists them; the key counts as read either way (finish() does not call it unknown).
TEST(ConfigReader, ChoicesByName) {
  const std::vector<std::pair<std::string, int>> sizes = {{"small", 1}, {"medium", 2}, {"large", 3}};
  ConfigReader absent = ConfigReader::fromString("{}");
  EXPECT_EQ(absent.getChoice("size", 2, sizes), 2);
  EXPECT_NO_THROW(absent.finish());
  ConfigReader named = ConfigReader::fromString("size: large\n");
  EXPECT_EQ(named.getChoice("size", 2, sizes), 3);
  EXPECT_NO_THROW(named.finish());
  ConfigReader wrong = ConfigReader::fromString("size: huge\n", "x.yaml");
  try {
    wrong.getChoice("size", 2, sizes);
    ADD_FAILURE() << "huge was taken";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("'size' must be small, medium or large, got 'huge'"), std::string::npos) << e.what();
  }
  EXPECT_EQ(ConfigReader::fromString("format: millimetres\n").getChoice("format", DepthFormat::kRaw11Bit, depthFormatNames()),
            DepthFormat::kMillimetres);
}

// The paper's parameters, but for the grid's cell (half its rho) and the pole rule (3 x 3 blocks).
TEST(DetectorConfig, EmptyConfigGivesThePaperDefaultsButForTheCellAndThePoleRule) {
  const DetectorConfig c = loadDetectorConfig(ConfigReader::fromString("{}"));
  EXPECT_EQ(c.detection.floor_tolerance_m, 0.05);
  EXPECT_EQ(c.detection.max_obstacle_height_m, 0.5);
  EXPECT_EQ(c.detection.min_obstacle_points, 1);
  EXPECT_EQ(c.detection.grid.cell_size_m, 0.0625);
  EXPECT_EQ(c.detection.grid.numX(), 80);
  EXPECT_EQ(c.detection.grid.numY(), 80);
  EXPECT_EQ(c.detection.pole_min_block_px, 3);
  EXPECT_TRUE(c.plane_file.empty());
}

TEST(DetectorConfig, ValuesAreRead) {
  const DetectorConfig c = loadDetectorConfig(
      ConfigReader::fromString("floor_tolerance_m: 0.03\ngrid:\n  cell_size_m: 0.25\n  x_max_m: 4.0\n"));
  EXPECT_EQ(c.detection.floor_tolerance_m, 0.03);
  EXPECT_EQ(c.detection.grid.numX(), 16);
  EXPECT_EQ(c.detection.grid.numY(), 20);
}

TEST(DetectorConfig, UnknownKeysAreErrorsThatNameTheKey) {
  EXPECT_EQ(configErrorOf("floor_tolerance: 0.05\n"), "detector.yaml: unknown key 'floor_tolerance'");
  EXPECT_EQ(configErrorOf("grid:\n  cell_size: 0.1\n"), "detector.yaml: unknown key 'grid.cell_size'");
}

TEST(DetectorConfig, OutOfRangeAndWrongTypesAreErrorsThatNameTheKey) {
  EXPECT_NE(configErrorOf("grid:\n  cell_size_m: -1\n").find("'grid.cell_size_m' must be in"), std::string::npos);
  EXPECT_NE(configErrorOf("floor_tolerance_m: 0.4\nmax_obstacle_height_m: 0.3\n").find("'max_obstacle_height_m'"),
            std::string::npos);
  EXPECT_NE(configErrorOf("floor_tolerance_m: five\n").find("'floor_tolerance_m' has the wrong type"), std::string::npos);
  EXPECT_NE(configErrorOf("grid: 3\n").find("'grid' must be a mapping"), std::string::npos);
  EXPECT_NE(configErrorOf("min_depth_m: 5\nmax_depth_m: 4\n").find("'max_depth_m' must exceed"), std::string::npos);
  EXPECT_NE(configErrorOf("[1, 2").find("not valid YAML"), std::string::npos);
  EXPECT_NE(configErrorOf("pole_min_block_px: 2\n").find("'pole_min_block_px' must be 1"), std::string::npos);
}

TEST(CalibrateConfig, UnknownAndBadKeysAreErrors) {
  EXPECT_THROW(loadCalibrateConfig(ConfigReader::fromString("fit:\n  seeds: 3\n")), ConfigError);
  EXPECT_THROW(loadCalibrateConfig(ConfigReader::fromString("fit:\n  expected_up: [0, 0]\n")), ConfigError);
  EXPECT_THROW(loadCalibrateConfig(ConfigReader::fromString("frames: 0\n")), ConfigError);
}

TEST(ControllerConfig, ProfilesGiveThePaperSpeedsAndKeysOverrideThem) {
  const ControllerConfig normal = loadControllerConfig(ConfigReader::fromString("{}"));
  EXPECT_EQ(normal.law.max_linear_mps, 0.2);
  EXPECT_EQ(normal.law.max_angular_radps, 2.8);
  const ControllerConfig fast = loadControllerConfig(ConfigReader::fromString("profile: high_speed\n"));
  EXPECT_EQ(fast.law.max_linear_mps, 0.8);
  EXPECT_EQ(fast.law.max_angular_radps, 5.6);
  EXPECT_EQ(normal.law.min_avoid_angular_radps, 0.5);
  EXPECT_EQ(fast.law.min_avoid_angular_radps, 1.5);
  EXPECT_EQ(normal.law.in_place_turn_discount, 0.0);
  EXPECT_EQ(fast.law.in_place_turn_discount, 0.0);
  const ControllerConfig tuned =
      loadControllerConfig(ConfigReader::fromString("profile: high_speed\nmax_linear_mps: 0.5\n"));
  EXPECT_EQ(tuned.law.max_linear_mps, 0.5);
  EXPECT_EQ(tuned.law.max_angular_radps, 5.6);
  // The command line's profile replaces the file's; the file's keys still apply.
  const ControllerConfig cli =
      loadControllerConfig(ConfigReader::fromString("profile: normal\nmax_linear_mps: 0.5\n"), "high_speed");
  EXPECT_EQ(cli.profile, "high_speed");
  EXPECT_EQ(cli.law.max_angular_radps, 5.6);
  EXPECT_EQ(cli.law.max_linear_mps, 0.5);
  auto errorOf = [](const std::string& yaml) -> std::string {
    try {
      loadControllerConfig(ConfigReader::fromString(yaml, "controller.yaml"));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(errorOf("profile: warp\n").find("'profile'"), std::string::npos);
  EXPECT_NE(errorOf("box:\n  x_max_m: -1\n").find("'box.x_max_m' must exceed"), std::string::npos);
  EXPECT_NE(errorOf("max_linear_mps: 3\n").find("'max_linear_mps' must be in"), std::string::npos);
  EXPECT_EQ(errorOf("speed: 1\n"), "controller.yaml: unknown key 'speed'");
  // At 0.8 m/s a sweep reaches 0.8 x 0.45 + 0.8^2 / 2 + hypot(0.3, 0.3) = 1.104 m: the movers'
  // window must reach as far (1.25 m by default), unless movers are off.
  EXPECT_EQ(fast.law.local_map.mover_window_m, 1.25);
  EXPECT_NE(errorOf("profile: high_speed\nlocal_map:\n  mover_window_m: 1.0\n").find("'local_map.mover_window_m' must be at least 1.10"),
            std::string::npos);
  EXPECT_EQ(errorOf("profile: high_speed\nlocal_map:\n  mover_window_m: 1.0\n  mover_speed_mps: 0\n"), "");
  EXPECT_EQ(errorOf("profile: normal\nlocal_map:\n  mover_window_m: 1.0\n"), "");  // 0.2 m/s: 0.57 m
  EXPECT_EQ(fast.law.local_map.mover_fresh_s, 0.3);
  EXPECT_NE(errorOf("local_map:\n  mover_fresh_s: 61\n").find("'local_map.mover_fresh_s' must be in"), std::string::npos);
}

TEST(BaseDriverConfig, BadValuesAreErrorsThatNameTheKey) {
  auto errorOf = [](const std::string& yaml) -> std::string {
    try {
      loadBaseDriverConfig(ConfigReader::fromString(yaml, "base_driver.yaml"));
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_NE(errorOf("baud: 4800\n").find("'baud' must be 9600"), std::string::npos);
  EXPECT_NE(errorOf("command_timeout_s: 1.0\n").find("'command_timeout_s' must be in"), std::string::npos);
  EXPECT_NE(errorOf("robots:\n  p3dx:\n    dist_conv_mm: 0.5\n").find("'robots.p3dx.angle_conv_rad'"),
            std::string::npos);
  EXPECT_NE(errorOf("robots:\n  p3dx:\n    angle_conv_rad: 0.0015\n    dist_conv_mm: 0.5\n    diff_conv: 0.005\n"
                    "    wheel: 3\n").find("unknown key 'robots.p3dx.wheel'"),
            std::string::npos);
  EXPECT_EQ(errorOf("{}"), "");
}

TEST(ShippedConfigs, EveryShippedConfigLoads) {
  const std::filesystem::path dir = std::filesystem::path(POLEGUARD_SOURCE_DIR) / "config";
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(name);
    if (name.rfind("detector", 0) == 0) {
      const DetectorConfig c = loadDetectorConfigFile(entry.path().string());
      EXPECT_EQ(c.detection.grid.numCells(), 6400);
      EXPECT_EQ(c.detection.pole_min_block_px, 3);
      ++loaded;
    } else if (name.rfind("calibrate", 0) == 0) {
      EXPECT_NO_THROW(loadCalibrateConfigFile(entry.path().string()));
      ++loaded;
    } else if (name.rfind("base_driver", 0) == 0) {
      const BaseDriverConfig c = loadBaseDriverConfigFile(entry.path().string());
      EXPECT_EQ(c.tcp_port, 8101);
      ASSERT_TRUE(p2os::robotParamsFor("p3dx", c.link.robots));
      EXPECT_EQ(p2os::robotParamsFor("p3dx", c.link.robots)->dist_conv_mm, 0.485);
      EXPECT_EQ(p2os::robotParamsFor("p3at", c.link.robots)->dist_conv_mm, 0.465);  // built in
      EXPECT_FALSE(p2os::robotParamsFor("seekur", c.link.robots));
      ++loaded;
    } else if (name.rfind("sensor_driver", 0) == 0) {
      const SensorDriverConfig c = loadSensorDriverConfig(ConfigReader::fromFile(entry.path().string()));
      EXPECT_EQ(c.intrinsics.fx, 594.2);
      ++loaded;
    } else if (name.rfind("controller", 0) == 0) {
      const ControllerConfig c = loadControllerConfigFile(entry.path().string());
      EXPECT_EQ(c.law.box_x_max_m, 1.0);
      // The shipped file leaves the profile's keys to the profile (--profile high_speed turns faster).
      EXPECT_EQ(loadControllerConfig(ConfigReader::fromFile(entry.path().string()), "high_speed")
                    .law.min_avoid_angular_radps,
                1.5);
      ++loaded;
    } else if (name.rfind("launch", 0) == 0) {
      const LaunchConfig c = loadLaunchConfig(ConfigReader::fromFile(entry.path().string()));
      EXPECT_GE(c.processes.size(), 4u);
      EXPECT_EQ(c.processes.back().name, "controller");
      ++loaded;
    } else if (name.rfind("simulator", 0) == 0) {
      const SimulatorConfig c = loadSimulatorConfig(ConfigReader::fromFile(entry.path().string()));
      EXPECT_EQ(c.robot.width_m, 0.5);
      EXPECT_EQ(c.sensor.projector_offset_m, 0.075);
      ++loaded;
    } else {
      ADD_FAILURE() << "no loader knows the shipped config " << name;
    }
  }
  EXPECT_GE(loaded, 8);
}

TEST(ShippedConfigs, ADetectorConfigWithAMissingFileFailsClearly) {
  try {
    loadDetectorConfigFile("/nonexistent/detector.yaml");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/detector.yaml: cannot open the configuration file");
  }
}

TEST(LaunchConfig, BadProcessListsAreNamed) {
  auto error = [](const std::string& yaml) {
    try {
      loadLaunchConfig(ConfigReader::fromString(yaml, "launch.yaml"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(error("log_dir: x\n").find("processes"), std::string::npos);
  EXPECT_NE(error("processes:\n  - {name: a, command: [x]}\n  - {name: a, command: [y]}\n").find("used twice"),
            std::string::npos);
  EXPECT_NE(error("processes:\n  - {name: a, command: []}\n").find("processes[0].command"), std::string::npos);
  EXPECT_NE(error("processes:\n  - {name: a, command: [x], respawn: true}\n").find("processes[0].respawn"),
            std::string::npos);
  EXPECT_EQ(error("processes:\n  - {name: a, command: [x], once: true}\n"), "accepted");
}

TEST(RestartPolicy, RestartsAfterTheDelayUntilItCrashesTooOften) {
  RestartPolicy p(1.0, 3, 60.0);
  EXPECT_EQ(p.onExit(0), 1'000'000);
  EXPECT_EQ(p.onExit(5'000'000), 6'000'000);
  EXPECT_EQ(p.onExit(10'000'000), 11'000'000);
  EXPECT_EQ(p.onExit(20'000'000), -1);  // a fourth crash within 60 s
  EXPECT_EQ(p.onExit(61'000'000), 62'000'000);  // the first has aged out of the window
}

TEST(LaunchConfig, PathsAreFromTheRootAndTheRootFromTheLaunchFile) {
  LaunchConfig c = loadLaunchConfig(ConfigReader::fromString(
      "root: ..\nlog_dir: out/launch\nrecord: {file: \"${log_dir}/bus.lcmlog\"}\n"
      "processes:\n  - {name: a, command: [build/a/prog, --plane, \"${log_dir}/plane.yaml\", -c, config/a.yaml]}\n"
      "  - {name: b, command: [lcm-logger, x]}\n"));
  resolveLaunchPaths(c, "/robot/poleguard/config");
  EXPECT_EQ(c.root, "/robot/poleguard");
  EXPECT_EQ(c.log_dir, "/robot/poleguard/out/launch");
  EXPECT_EQ(c.record_file, "/robot/poleguard/out/launch/bus.lcmlog");
  EXPECT_EQ(c.processes[0].command[0], "/robot/poleguard/build/a/prog");
  EXPECT_EQ(c.processes[0].command[2], "/robot/poleguard/out/launch/plane.yaml");
  EXPECT_EQ(c.processes[0].command[4], "config/a.yaml");  // an argument: the process runs in the root
  EXPECT_EQ(c.processes[1].command[0], "lcm-logger");      // from PATH
  LaunchConfig elsewhere = c;
  resolveLaunchPaths(elsewhere, "/robot/poleguard/config", "/var/log/poleguard");
  EXPECT_EQ(elsewhere.log_dir, "/var/log/poleguard");
  LaunchConfig at_home = loadLaunchConfig(ConfigReader::fromString(
      "log_dir: \"${HOME}/.local/state/poleguard\"\nprocesses: [{name: a, command: [x]}]\n"));
  const std::string home = std::getenv("HOME") ? std::getenv("HOME") : "";
  setenv("HOME", "/home/robot", 1);
  LaunchConfig resolved = at_home;
  resolveLaunchPaths(resolved, "/anywhere");
  EXPECT_EQ(resolved.log_dir, "/home/robot/.local/state/poleguard");
  unsetenv("HOME");
  EXPECT_THROW(resolveLaunchPaths(at_home, "/anywhere"), ConfigError);
  if (!home.empty()) setenv("HOME", home.c_str(), 1);
}

TEST(LaunchConfig, MissingProgramsAndConfigsAreFoundBeforeAnythingStarts) {
  ScratchDir dir("launch_problems");
  std::ofstream(dir.file("good.yaml")) << "a: 1\n";
  std::ofstream(dir.file("bad.yaml")) << "a: [1, 2\n";
  std::ofstream(dir.file("not_executable")) << "#!/bin/sh\n";
  LaunchConfig c = loadLaunchConfig(ConfigReader::fromString(
      "log_dir: logs\nprocesses:\n"
      "  - {name: first, once: true, command: [sh, -c, true, --write, out/plane.yaml]}\n"
      "  - {name: fine, command: [sh, -c, good.yaml, \"${log_dir}/written_later.yaml\", out/plane.yaml]}\n"
      "  - {name: missing, command: [build/nothing/here, -c, absent.yaml]}\n"
      "  - {name: plain, command: [./not_executable, bad.yaml]}\n"
      "  - {name: unknown, command: [no_such_program_anywhere]}\n"));
  resolveLaunchPaths(c, dir.path);
  const auto problems = launchProblems(c);
  ASSERT_EQ(problems.size(), 5u);
  EXPECT_NE(problems[0].find("missing: the program " + dir.file("build/nothing/here") + " does not exist"), std::string::npos);
  EXPECT_NE(problems[1].find("missing: " + dir.file("absent.yaml") + " does not exist"), std::string::npos);
  EXPECT_NE(problems[2].find("plain: the program " + dir.file("not_executable") + " is not executable"), std::string::npos);
  EXPECT_NE(problems[3].find("plain: " + dir.file("bad.yaml") + " is not YAML"), std::string::npos);
  EXPECT_EQ(problems[4], "unknown: the program no_such_program_anywhere is not in PATH");
}

TEST(LaunchConfig, ARefusalBeforeTheFirstReportIsNotACrash) {
  auto exited = [](int code) { return code << 8; };  // as waitpid gives an exit
  EXPECT_EQ(classifyEnd(exited(0), false), ProcessEnd::clean);
  EXPECT_EQ(classifyEnd(exited(2), false), ProcessEnd::refused);    // exitCodeOf: a bad config
  EXPECT_EQ(classifyEnd(exited(105), false), ProcessEnd::refused);  // CLI11: a bad flag value
  EXPECT_EQ(classifyEnd(exited(127), false), ProcessEnd::refused);  // cannot run
  EXPECT_EQ(classifyEnd(exited(2), true), ProcessEnd::crashed);     // it ran, then failed: a restart may help
  EXPECT_EQ(classifyEnd(exited(1), false), ProcessEnd::crashed);
  EXPECT_EQ(classifyEnd(SIGSEGV, false), ProcessEnd::crashed);      // killed by a signal
}

TEST(LaunchConfig, ARecordingNeverOverwritesOne) {
  std::set<std::string> there{"/r/bus.lcmlog", "/r/bus-1.lcmlog"};
  auto exists = [&](const std::string& p) { return there.count(p) > 0; };
  EXPECT_EQ(freshRecordingPath("/r/new.lcmlog", exists), "/r/new.lcmlog");
  EXPECT_EQ(freshRecordingPath("/r/bus.lcmlog", exists), "/r/bus-2.lcmlog");
}

TEST(LaunchConfig, TheLastLinesOfALog) {
  ScratchDir dir("log_end");
  std::ofstream(dir.file("a.log")) << "one\ntwo\nthree\nfour\n";
  EXPECT_EQ(lastLinesOf(dir.file("a.log"), 2), (std::vector<std::string>{"three", "four"}));
  EXPECT_EQ(lastLinesOf(dir.file("a.log"), 9).size(), 4u);
  EXPECT_TRUE(lastLinesOf(dir.file("none.log"), 3).empty());
}

TEST(StatusBoard, RatesFromTheSendersClockAndATableOfThem) {
  StatusBoard board;
  process_status_t s{};
  s.name = "detector";
  s.state = "running";
  s.utime = 10'000'000;
  s.received = 100;
  s.published = 50;
  board.update(s, 1'000'000);
  EXPECT_EQ(board.find("detector")->received_hz, 0.0);  // one report: no rate yet
  s.utime = 12'000'000;
  s.received = 160;
  s.published = 110;
  s.rejected = 3;
  board.update(s, 3'000'000);
  EXPECT_DOUBLE_EQ(board.find("detector")->received_hz, 30.0);
  EXPECT_DOUBLE_EQ(board.find("detector")->published_hz, 30.0);
  s.utime = 13'000'000;
  s.received = 5;  // restarted: counts from zero, no rate
  board.update(s, 4'000'000);
  EXPECT_EQ(board.find("detector")->received_hz, 0.0);
  EXPECT_EQ(board.cells("detector", 4'500'000),
            (std::vector<std::string>{"running", "0.5 s ago", "0.0", "0.0", "0", "3", "0"}));
  EXPECT_EQ(board.cells("controller", 0), std::vector<std::string>(statusColumns().size(), "-"));
  EXPECT_EQ(formatTable({"A", "BB"}, {{"long cell", "x"}, {"y", ""}}), "A          BB\nlong cell  x\ny\n");
}

}  // namespace
}  // namespace poleguard

// A flood of one kind of warning cannot hide another: each kind has its own limiter.
TEST(WarningLimiter, AFloodOfOneKindLeavesAnotherKindItsOwnBurst) {
  EXPECT_EQ(poleguard::warningKind("DEPTH frame 12 rejected: utime went backwards"), "DEPTH frame  rejected");
  EXPECT_EQ(poleguard::warningKind("DEPTH frame 13 rejected: frozen"), poleguard::warningKind("DEPTH frame 9 rejected: x"));
  EXPECT_NE(poleguard::warningKind("GROUND_PLANE rejected: bad MAC"),
            poleguard::warningKind("GROUND_PLANE from 'calibrate' rejected as implausible: it points down"));
  poleguard::WarningLimiter limiter;
  std::int64_t suppressed = 0;
  auto& forged = limiter.forKind("GROUND_PLANE rejected");
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(forged.allow(1000, &suppressed));
  EXPECT_FALSE(limiter.forKind("GROUND_PLANE rejected").allow(1000, &suppressed));
  EXPECT_TRUE(limiter.forKind("GROUND_PLANE from 'x' rejected as implausible").allow(1000, &suppressed));
  // Kinds beyond the cap share one limiter, so forged names cannot grow it without bound.
  for (std::size_t i = 0; i < 2 * poleguard::WarningLimiter::kMaxKinds; ++i) limiter.forKind("kind " + std::string(i + 1, 'x'));
  auto& a = limiter.forKind("yet another");
  auto& b = limiter.forKind("and one more");
  EXPECT_EQ(&a, &b);
}
