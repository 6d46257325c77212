#include "poleguard/launch/launch_config.hpp"

#include <set>

namespace poleguard {

LaunchConfig loadLaunchConfig(ConfigReader r) {
  LaunchConfig c;
  c.log_dir = r.get<std::string>("log_dir", c.log_dir);
  c.restart_delay_s = r.getInRange("restart_delay_s", c.restart_delay_s, 0.0, 60.0);
  c.max_restarts = r.getIntInRange("max_restarts", c.max_restarts, 0, 1000);
  c.restart_window_s = r.getInRange("restart_window_s", c.restart_window_s, 1.0, 86400.0);
  c.stop_timeout_s = r.getInRange("stop_timeout_s", c.stop_timeout_s, 0.1, 60.0);
  c.hang_timeout_s = r.getInRange("hang_timeout_s", c.hang_timeout_s, 0.0, 600.0);
  if (c.hang_timeout_s > 0 && c.hang_timeout_s < 1.5)
    r.fail("hang_timeout_s", "must be 0 (off) or at least 1.5 s: processes report once a second");
  {
    ConfigReader rec = r.child("record");
    c.record = rec.get<bool>("enabled", c.record);
    c.record_file = rec.get<std::string>("file", c.record_file);
    c.record_channels = rec.get<std::string>("channels", c.record_channels);
    rec.finish();
  }
  const YAML::Node list = r.get<YAML::Node>("processes", YAML::Node());
  if (!list || list.IsNull() || !list.IsSequence() || list.size() == 0) r.fail("processes", "must be a non-empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < list.size(); ++i) {
    ConfigReader p(list[i], r.source(), r.qualified("processes") + "[" + std::to_string(i) + "]");
    LaunchedProcess lp;
    lp.name = p.get<std::string>("name", "");
    if (lp.name.empty() || lp.name.find('/') != std::string::npos) p.fail("name", "must be a non-empty name without '/'");
    if (!names.insert(lp.name).second) p.fail("name", "'" + lp.name + "' is used twice");
    lp.command = p.get<std::vector<std::string>>("command", {});
    if (lp.command.empty()) p.fail("command", "must be a non-empty list: the program and its arguments");
    lp.once = p.get<bool>("once", lp.once);
    lp.restart = p.get<bool>("restart", !lp.once);
    lp.status_name = p.get<std::string>("status_name", lp.name);
    if (lp.once && lp.restart) p.fail("restart", "a process run once is not restarted");
    p.finish();
    c.processes.push_back(lp);
  }
  r.finish();
  return c;
}

std::int64_t RestartPolicy::onExit(std::int64_t now_us) {
  while (!recent_.empty() && now_us - recent_.front() > window_us_) recent_.pop_front();
  if (static_cast<int>(recent_.size()) >= max_) return -1;
  recent_.push_back(now_us);
  return now_us + delay_us_;
}

}  // namespace poleguard
