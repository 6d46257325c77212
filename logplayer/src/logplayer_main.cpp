// poleguard_logplayer: replays an lcm-logger file on LCM (logplayer_process.hpp says how).
#include <CLI/CLI.hpp>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/logplayer/logplayer_process.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"poleguard logplayer: replay an lcm-logger file"};
  poleguard::standardFlags(app);
  std::string log_path, lcm_url;
  PlaybackOptions options;
  Pacing pacing;
  double start_s = -1, end_s = -1;
  std::vector<std::string> renames;
  app.add_option("log", log_path, "lcm-logger file")->required()->check(CLI::ExistingFile);
  app.add_option("-s,--speed", options.speed, "speed factor (2: twice as fast as recorded)");
  app.add_option("--loop", options.loops, "times through the log (0: until stopped)")->expected(0, 1)->default_str("1");
  app.add_option("--start", start_s, "start this many seconds into the log")->default_str("its first event");
  app.add_option("--end", end_s, "end this many seconds into the log")->default_str("its last event");
  app.add_option("-c,--channels", options.channel_regex, "only channels matching this regular expression");
  app.add_option("--rename", renames, "FROM=TO: publish channel FROM as TO (repeatable)");
  app.add_flag("--step", pacing.step, "wait for Enter before each lockstep-channel message (DEPTH)");
  app.add_flag("--lockstep", pacing.lockstep, "send the next DEPTH only when the last one's DEPTH_VALIDITY came back");
  app.add_option("--lockstep-channel", pacing.paced_channel, "the channel paced by --lockstep and --step (its name in the log)");
  app.add_option("--answer-channel", pacing.answer_channel, "what --lockstep waits for, matched by utime");
  app.add_option("--lockstep-timeout-s", pacing.lockstep_timeout_s, "give up waiting for an answer after this long");
  app.add_flag("-q,--quiet", pacing.quiet, "no progress line");
  app.add_flag("--restamp", pacing.restamp,
               "map the log's clock onto now, each pass: every message's utime moves by the same amount, so that it "
               "is as old when it goes out as it was when logged (a live stack refuses stale input; signed messages "
               "then fail their MAC and are refused)");
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  CLI11_PARSE(app, argc, argv);
  return exitCodeOf([&] {
    if (start_s >= 0) options.start_s = start_s;
    if (end_s >= 0) options.end_s = end_s;
    for (const auto& r : renames) addRename(options.rename, r);
    LogplayerProcess player(log_path, options, pacing);
    LcmBus bus(lcm_url);
    return runProcess("logplayer", player, bus);
  });
}
