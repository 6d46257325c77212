// Issue 17's sources of intent: poleguard_teleop's core (keys, joystick, the verdict line) and the
// simulator's scripted operator.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "poleguard/common/config_reader.hpp"
#include "poleguard/simulator/operator_script.hpp"
#include "poleguard/teleop/teleop_core.hpp"
#include "scratch_dir.hpp"

namespace poleguard {
namespace {

std::vector<Key> keysOf(const std::string& bytes) {
  KeyDecoder decoder;
  std::vector<Key> out;
  for (unsigned char b : bytes)
    if (auto k = decoder.feed(b)) out.push_back(*k);
  return out;
}

TEST(TeleopKeys, LettersArrowsAndSpaceAreKeysAndTheRestIsIgnored) {
  EXPECT_EQ(keysOf("wasd W q"), (std::vector<Key>{Key::kForward, Key::kLeft, Key::kBack, Key::kRight, Key::kStop,
                                                  Key::kForward, Key::kStop, Key::kQuit}));
  // The arrows, as xterm sends them (ESC [ A) and in application mode (ESC O A); ESC x is nothing.
  EXPECT_EQ(keysOf("\x1b[A\x1b[B\x1b[C\x1b[D\x1bOA\x1bxw"),
            (std::vector<Key>{Key::kForward, Key::kBack, Key::kRight, Key::kLeft, Key::kForward, Key::kForward}));
  EXPECT_TRUE(keysOf("zx19\n").empty());
  EXPECT_EQ(keysOf("\x03"), std::vector<Key>{Key::kQuit});  // Ctrl-C in raw mode
}

TEST(TeleopKeys, EachPressStepsTheWishWithinTheLimitsAndCrossingZeroStopsThere) {
  const TeleopLimits limits;  // 0.2 m/s, 1.0 rad/s; steps 0.05 and 0.25
  Wish w;
  for (int i = 0; i < 6; ++i) w = afterKey(w, Key::kForward, limits);
  EXPECT_DOUBLE_EQ(w.linear_mps, 0.2);  // four presses reach the limit; more stay there
  w = afterKey(w, Key::kLeft, limits);
  EXPECT_DOUBLE_EQ(w.angular_radps, 0.25);
  for (int i = 0; i < 4; ++i) w = afterKey(w, Key::kBack, limits);
  EXPECT_EQ(w.linear_mps, 0.0);
  w = afterKey(w, Key::kBack, limits);
  EXPECT_DOUBLE_EQ(w.linear_mps, -0.05);  // from rest, backing
  // 0.25 left, then right twice: to zero first (not through to -0.0 or past it), then -0.25.
  w = afterKey(w, Key::kRight, limits);
  EXPECT_EQ(w.angular_radps, 0.0);
  w = afterKey(w, Key::kRight, limits);
  EXPECT_DOUBLE_EQ(w.angular_radps, -0.25);
  w = afterKey(w, Key::kStop, limits);
  EXPECT_EQ(w.linear_mps, 0.0);
  EXPECT_EQ(w.angular_radps, 0.0);
}

TEST(TeleopJoystick, TheStickMovesTheRobotOnlyWhileTheDeadmanIsHeld) {
  const TeleopLimits limits;
  JoystickState js(JoystickMapping{});  // axis 1 forward (up negative), axis 0 turn, button 4, dead zone 0.1
  js.apply({2, 1, -32767});             // full forward
  js.apply({2, 0, 16384});              // half right
  EXPECT_EQ(js.wish(limits).linear_mps, 0.0);  // not held: nothing
  js.apply({1 | 0x80, 4, 1});           // the driver's initial state: held
  EXPECT_TRUE(js.deadmanHeld());
  Wish w = js.wish(limits);
  EXPECT_DOUBLE_EQ(w.linear_mps, 0.2);
  // Half right, beyond the 0.1 dead zone: (0.5 - 0.1) / 0.9 of 1 rad/s, rightwards.
  EXPECT_NEAR(w.angular_radps, -(16384.0 / 32767 - 0.1) / 0.9, 1e-9);
  js.apply({2, 1, -3000});  // 9 % of full: inside the dead zone
  EXPECT_EQ(js.wish(limits).linear_mps, 0.0);
  js.apply({2, 1, -32767});
  js.apply({1, 4, 0});      // released: zero at once, the stick still pushed
  EXPECT_FALSE(js.deadmanHeld());
  EXPECT_EQ(js.wish(limits).linear_mps, 0.0);
  EXPECT_EQ(js.wish(limits).angular_radps, 0.0);
  js.apply({1, 3, 1});      // another button is not the dead-man
  EXPECT_FALSE(js.deadmanHeld());
}

TEST(TeleopVerdict, TheLineSaysWhatWasAskedWhatIsCommandedAndWhy) {
  EXPECT_EQ(verdictLine({0.2, 0.0}, 0.1, 0.0, "guard slows: slowdown zone", false),
            "asked +0.20 m/s +0.00 rad/s | command +0.10 m/s +0.00 rad/s | guard slows: slowdown zone");
  EXPECT_NE(verdictLine({}, 0.0, 0.0, "stop", true).find("dead-man released"), std::string::npos);
}

TEST(OperatorScript, StepsInOrderThenNothingAndMistakesNamed) {
  const ScratchDir dir("operator_script");
  auto write = [&](const std::string& text) {
    const std::string path = dir.file("script.yaml");
    std::ofstream(path) << text;
    return path;
  };
  const OperatorScript s = loadOperatorScript(write(
      "source: joe\npriority: 3\nhold_s: 0.3\nsteps:\n  - {until_s: 2, linear_mps: 0.2}\n  - {until_s: 5, angular_radps: -0.5}\n"));
  EXPECT_EQ(s.source, "joe");
  EXPECT_EQ(s.priority, 3);
  EXPECT_DOUBLE_EQ(s.hold_s, 0.3);
  EXPECT_DOUBLE_EQ(s.at(0.0)->linear_mps, 0.2);
  EXPECT_DOUBLE_EQ(s.at(1.99)->linear_mps, 0.2);
  EXPECT_DOUBLE_EQ(s.at(2.0)->angular_radps, -0.5);
  EXPECT_EQ(s.at(2.0)->linear_mps, 0.0);
  EXPECT_FALSE(s.at(5.0));
  auto failure = [&](const std::string& text) {
    try {
      loadOperatorScript(write(text));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(failure("source: x\n").find("steps"), std::string::npos);
  EXPECT_NE(failure("steps:\n  - {until_s: 2}\n  - {until_s: 1}\n").find("steps[1].until_s"), std::string::npos);
  EXPECT_NE(failure("steps:\n  - {linear_mps: 0.1}\n").find("steps[0].until_s"), std::string::npos);
  EXPECT_NE(failure("steps:\n  - {until_s: 2, linear: 0.1}\n").find("linear"), std::string::npos);
  EXPECT_NE(failure("steps:\n  - {until_s: 2, linear_mps: 5}\n").find("linear_mps"), std::string::npos);
  EXPECT_NE(failure("hold_s: 0\nsteps:\n  - {until_s: 2}\n").find("hold_s"), std::string::npos);
}

TEST(OperatorScript, EveryShippedScriptLoads) {
  int loaded = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(POLEGUARD_SOURCE_DIR) / "worlds/operator")) {
    SCOPED_TRACE(e.path().string());
    const OperatorScript s = loadOperatorScript(e.path().string());
    EXPECT_TRUE(s.goal || !s.steps.empty());
    ++loaded;
  }
  EXPECT_EQ(loaded, 6);  // two straight requests, four goals
}

}  // namespace
}  // namespace poleguard
