// poleguard_status: what every process on the bus says of itself (PROCESS_STATUS), from any host on
// it: listens --listen-s, prints a table (state, when heard, rates, dropped, rejected, lost) and exits
// 0, or 1 if nobody reported; --watch prints it again every --listen-s until Ctrl-C.
//   poleguard_status [--listen-s 2.5] [--watch] [--lcm-url URL]
#include <CLI/CLI.hpp>

#include <cstdio>

#include "poleguard/common/cli_app.hpp"
#include "poleguard/common/channels.hpp"
#include "poleguard/common/lcm_bus.hpp"
#include "poleguard/common/message_checks.hpp"
#include "poleguard/common/process_shell.hpp"
#include "poleguard/common/status_board.hpp"

int main(int argc, char** argv) {
  using namespace poleguard;
  CLI::App app{"poleguard status: the processes on the bus, as their PROCESS_STATUS says"};
  poleguard::standardFlags(app);
  double listen_s = 2.5;
  bool watch = false;
  std::string lcm_url;
  app.add_option("--listen-s", listen_s, "listen this long before printing (processes report once a second)")
      ->check(CLI::Range(0.5, 600.0))
      ->capture_default_str();
  app.add_flag("--watch", watch, "print the table again every --listen-s, until Ctrl-C");
  app.add_option("--lcm-url", lcm_url, "LCM URL (default LCM_DEFAULT_URL)");
  CLI11_PARSE(app, argc, argv);
  return exitCodeOf([&] {
    LcmBus bus(lcm_url);
    installStopSignalHandlers();
    StatusBoard board;
    std::int64_t malformed = 0;
    bus.subscribe(channels::kProcessStatus, [&](const void* data, int size) {
      process_status_t status;
      if (decodeMessage(status, data, size)) board.update(status, steadyClockMicros());
      else ++malformed;
    });
    do {
      const std::int64_t until = steadyClockMicros() + static_cast<std::int64_t>(listen_s * 1e6);
      while (!stopRequested() && steadyClockMicros() < until) bus.deliver(50);
      if (stopRequested()) break;
      const std::int64_t now = steadyClockMicros();
      std::vector<std::string> headers{"PROCESS"};
      for (const auto& c : statusColumns()) headers.push_back(c);
      std::vector<std::vector<std::string>> rows;
      for (const auto& s : board.all()) {
        std::vector<std::string> row{s.last.name};
        for (auto& cell : board.cells(s.last.name, now)) row.push_back(std::move(cell));
        rows.push_back(std::move(row));
      }
      if (rows.empty()) std::printf("no PROCESS_STATUS heard in %.1f s\n", listen_s);
      else std::fputs(formatTable(headers, rows).c_str(), stdout);
      if (malformed > 0) std::printf("(%lld malformed PROCESS_STATUS dropped)\n", static_cast<long long>(malformed));
      if (watch) std::printf("\n");
      std::fflush(stdout);
    } while (watch);
    return board.all().empty() ? 1 : 0;
  });
}
