// logplayer's plan: what is sent when, by the log's clock.
#include <gtest/gtest.h>

#include "poleguard/logplayer/playback.hpp"

namespace poleguard {
namespace {

std::vector<LoggedEvent> someLog() {
  // 0.0 s DEPTH, 0.1 s GRID, 0.2 s DEPTH, 0.3 s GRID, ... up to 0.9 s, starting at 1000 s.
  std::vector<LoggedEvent> events;
  for (int i = 0; i < 10; ++i) events.push_back({1'000'000'000 + i * 100'000, i % 2 ? "OBSTACLE_GRID" : "DEPTH"});
  return events;
}

TEST(Playback, KeepsTheLogsPaceDividedByTheSpeed) {
  PlaybackOptions o;
  auto plan = planPass(someLog(), o);
  ASSERT_EQ(plan.size(), 10u);
  EXPECT_EQ(plan[0].due_us, 0);
  EXPECT_EQ(plan[9].due_us, 900'000);
  o.speed = 2.0;
  plan = planPass(someLog(), o);
  EXPECT_EQ(plan[9].due_us, 450'000);
  EXPECT_EQ(plan[3].due_us, 150'000);
  o.speed = 0.5;
  EXPECT_EQ(planPass(someLog(), o)[1].due_us, 200'000);
}

TEST(Playback, AWindowStartsTheClockAtItsFirstEvent) {
  PlaybackOptions o;
  o.start_s = 0.25;
  o.end_s = 0.65;
  const auto plan = planPass(someLog(), o);
  ASSERT_EQ(plan.size(), 4u);  // 0.3, 0.4, 0.5, 0.6 s
  EXPECT_EQ(plan[0].index, 3u);
  EXPECT_EQ(plan[0].due_us, 0);
  EXPECT_EQ(plan[3].due_us, 300'000);
}

TEST(Playback, FiltersWholeChannelNamesAndRenames) {
  PlaybackOptions o;
  o.channel_regex = "DEPTH";
  addRename(o.rename, "DEPTH=DEPTH_REPLAY");
  const auto plan = planPass(someLog(), o);
  ASSERT_EQ(plan.size(), 5u);
  for (const auto& p : plan) EXPECT_EQ(p.channel, "DEPTH_REPLAY");
  EXPECT_EQ(plan[1].due_us, 200'000);
  o.channel_regex = "DEP";  // a whole-name match, as lcm-logger's -c
  EXPECT_TRUE(planPass(someLog(), o).empty());
  o.channel_regex = "DEPTH|OBSTACLE_.*";
  EXPECT_EQ(planPass(someLog(), o).size(), 10u);
}

TEST(Playback, APassLastsTheWindowsSpanWhateverTheFilter) {
  PlaybackOptions o;
  EXPECT_EQ(passDurationUs(someLog(), o), 900'000);
  o.channel_regex = "DEPTH";
  o.speed = 3.0;
  EXPECT_EQ(passDurationUs(someLog(), o), 300'000);
  o.start_s = 0.5;
  EXPECT_EQ(passDurationUs(someLog(), o), 133'333);
  EXPECT_EQ(passDurationUs({{5, "ONE"}}, PlaybackOptions{}), 1'000'000);  // one event: a second
}

TEST(Playback, BadOptionsAreNamed) {
  auto message = [](PlaybackOptions o) {
    try {
      validate(o);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  PlaybackOptions o;
  EXPECT_EQ(message(o), "accepted");
  o.speed = 0;
  EXPECT_EQ(message(o), "--speed must be above 0");
  o = {};
  o.start_s = 2;
  o.end_s = 1;
  EXPECT_EQ(message(o), "--end must come after --start");
  o = {};
  o.channel_regex = "(";
  EXPECT_NE(message(o).find("--channels '(' is not a regular expression"), std::string::npos);
  std::map<std::string, std::string> rename;
  EXPECT_THROW(addRename(rename, "DEPTH"), std::invalid_argument);
  EXPECT_THROW(addRename(rename, "=X"), std::invalid_argument);
  addRename(rename, "A=B");
  EXPECT_EQ(rename.at("A"), "B");
}

}  // namespace
}  // namespace poleguard
