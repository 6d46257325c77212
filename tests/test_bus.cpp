// The bus a node runs on (bus.hpp): an lcm-logger file as the bus, with its own clock, and runProcess
// on it; the controller process in replay does what it does live in a gap of its inputs.
#include <gtest/gtest.h>

#include <unistd.h>


#include "poleguard/common/channels.hpp"
#include "poleguard/common/lcm_bus.hpp"
#include "poleguard/common/lcm_log.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/controller/controller_process.hpp"
#include "poleguard/process_status_t.hpp"
#include "poleguard/simulator/fixture_scene.hpp"
#include "scratch_dir.hpp"

namespace poleguard {
namespace {

void writeLog(const std::string& path, const std::vector<std::pair<std::int64_t, std::string>>& events) {
  lcm::LogFile log(path, "w");
  ASSERT_TRUE(log.good());
  for (const auto& [utime, channel] : events) {
    std::uint8_t byte = static_cast<std::uint8_t>(channel.size());
    lcm::LogEvent event{};
    event.timestamp = utime;
    event.channel = channel;
    event.datalen = 1;
    event.data = &byte;
    ASSERT_EQ(log.writeEvent(&event), 0);
  }
}

constexpr std::int64_t kT0 = 1'000'000'000;

TEST(LogBus, DeliversSubscribedEventsInOrderOnTheLogsClockPlusTheDelay) {
  ScratchDir dir("bus");
  writeLog(dir.file("in.lcmlog"), {{kT0, "A"}, {kT0 + 10, "B"}, {kT0 + 20, "A"}, {kT0 + 30, "C"}});
  LogBus bus(dir.file("in.lcmlog"), {"", {}, 5});
  std::vector<std::pair<std::string, std::int64_t>> seen;
  bus.subscribe("A", [&](const void*, int) { seen.emplace_back("A", bus.now()); });
  bus.subscribe("C", [&](const void*, int) { seen.emplace_back("C", bus.now()); });
  while (bus.deliver(100) == Bus::Delivery::delivered) {
  }
  // B, which nobody wants, is passed over as LCM never wakes a process for it.
  const std::vector<std::pair<std::string, std::int64_t>> want{{"A", kT0 + 5}, {"A", kT0 + 25}, {"C", kT0 + 35}};
  EXPECT_EQ(seen, want);
  EXPECT_EQ(bus.deliver(100), Bus::Delivery::ended);
}

TEST(LogBus, AGapInTheLogIsTimeoutsAsALiveWaitWouldBe) {
  ScratchDir dir("bus");
  writeLog(dir.file("in.lcmlog"), {{kT0, "A"}, {kT0 + 250'000, "A"}});
  LogBus bus(dir.file("in.lcmlog"), {"", {}, 0});
  bus.subscribe("A", [](const void*, int) {});
  EXPECT_EQ(bus.deliver(100), Bus::Delivery::delivered);
  EXPECT_EQ(bus.now(), kT0);
  EXPECT_EQ(bus.deliver(100), Bus::Delivery::timed_out);
  EXPECT_EQ(bus.now(), kT0 + 100'000);
  EXPECT_EQ(bus.deliver(100), Bus::Delivery::timed_out);
  EXPECT_EQ(bus.now(), kT0 + 200'000);
  EXPECT_EQ(bus.deliver(100), Bus::Delivery::delivered);
  EXPECT_EQ(bus.now(), kT0 + 250'000);
  EXPECT_EQ(bus.deliver(100), Bus::Delivery::ended);
}

TEST(LogBus, RecordsWhatIsPublishedStampedWithItsClockOnTheChosenChannels) {
  ScratchDir dir("bus");
  writeLog(dir.file("in.lcmlog"), {{kT0, "A"}, {kT0 + 40, "A"}});
  {
    LogBus bus(dir.file("in.lcmlog"), {dir.file("out.lcmlog"), {"KEPT"}, 7});
    bus.subscribe("A", [&](const void*, int) {
      const std::uint8_t byte = 1;
      bus.publishBytes("KEPT", &byte, 1);
      bus.publishBytes("LEFT_OUT", &byte, 1);
    });
    while (bus.deliver(100) != Bus::Delivery::ended) {
    }
    EXPECT_EQ(bus.recorded(), 2);
  }
  std::vector<std::pair<std::string, std::int64_t>> out;
  forEachLogEvent(dir.file("out.lcmlog"), [&](const lcm::LogEvent& e) { out.emplace_back(e.channel, e.timestamp); });
  const std::vector<std::pair<std::string, std::int64_t>> want{{"KEPT", kT0 + 7}, {"KEPT", kT0 + 47}};
  EXPECT_EQ(out, want);
}

TEST(LogBus, AMissingLogIsAnErrorNamingIt) {
  try {
    LogBus bus("/nonexistent/poleguard.lcmlog", {});
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/poleguard.lcmlog"), std::string::npos) << e.what();
  }
}

// LCM's in-process provider (memq://): no network.
TEST(LcmBus, OneMessageADeliveryUnlessItDrainsTheQueue) {
  for (const bool drain : {false, true}) {
    SCOPED_TRACE(drain);
    LcmBus bus("memq://", {}, drain);
    int seen = 0;
    bus.subscribe("A", [&](const void*, int size) { seen += size == 1; });
    const std::uint8_t byte = 7;
    for (int i = 0; i < 3; ++i) bus.publishBytes("A", &byte, 1);
    EXPECT_EQ(bus.deliver(100), Bus::Delivery::delivered);
    EXPECT_EQ(seen, drain ? 3 : 1);
  }
}

TEST(LcmBus, AWatchedDescriptorWakesTheDeliveryUntilUnwatched) {
  LcmBus bus("memq://");
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  int woken = 0;
  bus.watch(fds[0], [&] {
    char c;
    EXPECT_EQ(::read(fds[0], &c, 1), 1);
    ++woken;
  });
  EXPECT_EQ(bus.deliver(10), Bus::Delivery::timed_out);
  ASSERT_EQ(::write(fds[1], "x", 1), 1);
  EXPECT_EQ(bus.deliver(1000), Bus::Delivery::delivered);
  EXPECT_EQ(woken, 1);
  bus.unwatch(fds[0]);
  ASSERT_EQ(::write(fds[1], "x", 1), 1);
  EXPECT_EQ(bus.deliver(10), Bus::Delivery::timed_out);
  EXPECT_EQ(woken, 1);
  ::close(fds[0]);
  ::close(fds[1]);
}

TEST(LogBus, HasNoDevicesToWatch) {
  ScratchDir dir("bus");
  writeLog(dir.file("in.lcmlog"), {{kT0, "A"}});
  LogBus bus(dir.file("in.lcmlog"), {});
  EXPECT_THROW(bus.watch(0, [] {}), std::logic_error);
}

// A node that counts what runProcess hands it.
class CountingNode : public ProcessNode {
 public:
  void attach(Bus& bus) override {
    bus.subscribe("A", [this](const void*, int) { ++counters_.received; });
  }
  void tick(std::int64_t now_us) override { ticks.push_back(now_us); }
  std::string state(std::int64_t) const override { return "counting"; }
  ProcessCounters counters() const override { return counters_; }
  void finish(std::int64_t now_us) override { finished_at.push_back(now_us); }
  std::vector<std::int64_t> ticks, finished_at;

 private:
  ProcessCounters counters_;
};

TEST(RunProcess, OnALogTicksAfterEachDeliveryAndTimeoutThenFinishesAtItsEnd) {
  ScratchDir dir("bus");
  writeLog(dir.file("in.lcmlog"), {{kT0, "A"}, {kT0 + 50'000, "A"}, {kT0 + 1'250'000, "A"}});
  CountingNode node;
  {
    LogBus bus(dir.file("in.lcmlog"), {dir.file("out.lcmlog"), {}, 0});
    EXPECT_EQ(runProcess("counting", node, bus, 1.0), 0);
  }
  EXPECT_EQ(node.counters().received, 3);
  // 100 ms timeouts through the gap (at 0.15 s, 0.25 s, ... 1.15 s): 11 ticks in it, and one for each
  // of the three events.
  EXPECT_EQ(node.ticks.size(), 14u);
  EXPECT_EQ(node.ticks.front(), kT0);
  EXPECT_EQ(node.ticks.back(), kT0 + 1'250'000);
  ASSERT_EQ(node.finished_at.size(), 1u);
  EXPECT_EQ(node.finished_at.front(), kT0 + 1'250'000);
  // PROCESS_STATUS at the first tick a second or more after the last one, and "stopped" at the end.
  std::vector<process_status_t> status;
  forEachLogMessage<process_status_t>(dir.file("out.lcmlog"), channels::kProcessStatus,
                                      [&](const process_status_t& s, std::int64_t) { status.push_back(s); });
  ASSERT_EQ(status.size(), 3u);
  EXPECT_EQ(status[0].utime, kT0);
  EXPECT_EQ(status[0].state, "counting");
  EXPECT_EQ(status[1].utime, kT0 + 1'050'000);
  EXPECT_EQ(status[2].state, "stopped");
  EXPECT_EQ(status[2].received, 3);
  EXPECT_EQ(status[2].name, "counting");
}

// The detector's recorded outputs for the first ten frames, then a second with nothing: the
// controller on the log stops on stale input every stale_check_period_s of the gap, as it would live.
TEST(ControllerProcess, OnALogStopsOnStaleInputThroughAGapAsLive) {
  ScratchDir dir("bus");
  const std::string expected = std::string(POLEGUARD_FIXTURE_DIR) + "/" + kFixtureExpectedLog;
  std::int64_t last = 0;
  {
    lcm::LogFile cut(dir.file("cut.lcmlog"), "w");
    int events = 0;
    forEachLogEvent(expected, [&](const lcm::LogEvent& e) {
      if (events++ >= 20) return;
      lcm::LogEvent copy = e;
      cut.writeEvent(&copy);
      last = e.timestamp;
    });
    std::uint8_t byte = 0;
    lcm::LogEvent end{};
    end.timestamp = last + 1'000'000;
    end.channel = "END";
    end.datalen = 1;
    end.data = &byte;
    cut.writeEvent(&end);
  }
  ControllerConfig config = loadControllerConfig(ConfigReader::fromString("{stale_check_period_s: 0.1}"));
  ControllerProcess controller(config, auth::Signer(auth::Key{}, "controller", 1), [](const std::string&) {});
  {
    LogBus bus(dir.file("cut.lcmlog"), {dir.file("commands.lcmlog"), {channels::kVelocityCommand}, 0});
    runProcess("controller", controller, bus);
  }
  int frames = 0, stale_in_gap = 0;
  forEachLogMessage<velocity_command_t>(dir.file("commands.lcmlog"), channels::kVelocityCommand,
                                        [&](const velocity_command_t& c, std::int64_t at) {
                                          if (at <= last) frames += c.reason != velocity_command_t::REASON_STALE;
                                          else if (c.reason == velocity_command_t::REASON_STALE) {
                                            ++stale_in_gap;
                                            EXPECT_EQ(c.linear_mps, 0.0f);
                                          }
                                        });
  EXPECT_EQ(frames, 10);
  // Stale once the newest frame is stale_after_s old, then every 0.1 s to the gap's end.
  EXPECT_GE(stale_in_gap, 7);
  EXPECT_LE(stale_in_gap, 10);
}

}  // namespace
}  // namespace poleguard
