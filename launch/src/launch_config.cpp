#include "poleguard/launch/launch_config.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>

namespace poleguard {

LaunchConfig loadLaunchConfig(ConfigReader r) {
  LaunchConfig c;
  c.root = r.get<std::string>("root", c.root);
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

namespace {
namespace fs = std::filesystem;

std::string replaceAll(std::string text, const std::string& from, const std::string& to) {
  for (auto at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) text.replace(at, from.size(), to);
  return text;
}

// `path` from `base` unless absolute, normalised, without a trailing '/' ("a/config/.." is "a").
fs::path from(const fs::path& base, const std::string& path) {
  fs::path p = fs::path(path).is_absolute() ? fs::path(path).lexically_normal() : (base / path).lexically_normal();
  if (!p.has_filename() && p != p.root_path()) p = p.parent_path();
  return p;
}

bool isYamlName(const std::string& arg) {
  const auto ext = fs::path(arg).extension();
  return ext == ".yaml" || ext == ".yml";
}

bool isInside(const fs::path& path, const fs::path& folder) {
  const auto rel = path.lexically_relative(folder);
  return !rel.empty() && *rel.begin() != "..";
}

// Where execvp would find `program` (a name without '/' looked up in PATH); empty if nowhere.
std::string findProgram(const std::string& program) {
  if (program.find('/') != std::string::npos) return access(program.c_str(), X_OK) == 0 ? program : "";
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    const auto candidate = (fs::path(dir.empty() ? "." : dir) / program).string();
    if (access(candidate.c_str(), X_OK) == 0 && fs::is_regular_file(candidate)) return candidate;
  }
  return "";
}
}  // namespace

std::string withHome(const std::string& text) {
  if (text.find("${HOME}") == std::string::npos) return text;
  const char* home = std::getenv("HOME");
  if (home == nullptr || *home == '\0') throw ConfigError("'" + text + "' names ${HOME}, and HOME is not set (give --log-dir)");
  return replaceAll(text, "${HOME}", home);
}

void resolveLaunchPaths(LaunchConfig& c, const fs::path& launch_file_dir, const std::string& log_dir_override) {
  const fs::path root = from(fs::absolute(launch_file_dir), withHome(c.root));
  c.root = root.string();
  c.log_dir = log_dir_override.empty() ? from(root, withHome(c.log_dir)).string()
                                       : from(fs::current_path(), log_dir_override).string();
  c.record_file = withHome(c.record_file);
  c.record_file = from(root, replaceAll(c.record_file, "${log_dir}", c.log_dir)).string();
  for (auto& p : c.processes) {
    for (auto& arg : p.command) arg = replaceAll(arg, "${log_dir}", c.log_dir);
    if (p.command[0].find('/') != std::string::npos) p.command[0] = from(root, p.command[0]).string();
  }
}

LaunchConfig loadLaunchFile(const std::string& path, const std::string& log_dir_override) {
  LaunchConfig c = loadLaunchConfig(ConfigReader::fromFile(path));
  resolveLaunchPaths(c, fs::absolute(path).parent_path(), log_dir_override);
  return c;
}

std::vector<std::string> launchProblems(const LaunchConfig& c) {
  std::vector<std::string> problems;
  // What a process run once before the rest (calibration) names, it may write: not checked.
  std::set<fs::path> written;
  for (const auto& p : c.processes)
    if (p.once)
      for (const auto& arg : p.command)
        if (isYamlName(arg)) written.insert(from(c.root, arg));
  for (const auto& p : c.processes) {
    const std::string& program = p.command[0];
    if (findProgram(program).empty())
      problems.push_back(p.name + ": the program " + program +
                         (program.find('/') != std::string::npos
                              ? (fs::exists(program) ? " is not executable" : " does not exist (built? root: " + c.root + ")")
                              : " is not in PATH"));
    for (std::size_t i = 1; i < p.command.size(); ++i) {
      const std::string& arg = p.command[i];
      if (!isYamlName(arg)) continue;
      const fs::path file = from(c.root, arg);
      if (isInside(file, c.log_dir) || written.count(file)) continue;  // written by a process before it is read
      if (!fs::is_regular_file(file)) {
        problems.push_back(p.name + ": " + file.string() + " does not exist");
        continue;
      }
      try {
        YAML::LoadFile(file.string());
      } catch (const YAML::Exception& e) {
        problems.push_back(p.name + ": " + file.string() + " is not YAML: " + e.what());
      }
    }
  }
  return problems;
}

ProcessEnd classifyEnd(int status, bool reported_since_start) {
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return ProcessEnd::clean;
  if (WIFEXITED(status) && !reported_since_start) {
    const int code = WEXITSTATUS(status);
    if (code == 2 || (code >= 100 && code <= 127)) return ProcessEnd::refused;
  }
  return ProcessEnd::crashed;
}

std::string freshRecordingPath(const std::string& path, const std::function<bool(const std::string&)>& exists) {
  if (!exists(path)) return path;
  const fs::path p(path);
  for (int n = 1;; ++n) {
    const auto candidate = (p.parent_path() / (p.stem().string() + "-" + std::to_string(n) + p.extension().string())).string();
    if (!exists(candidate)) return candidate;
  }
}

std::vector<std::string> lastLinesOf(const std::string& path, std::size_t lines, std::uintmax_t from) {
  std::ifstream in(path);
  in.seekg(static_cast<std::streamoff>(from));
  std::deque<std::string> last;
  for (std::string line; std::getline(in, line);) {
    last.push_back(line);
    if (last.size() > lines) last.pop_front();
  }
  return {last.begin(), last.end()};
}

std::int64_t RestartPolicy::onExit(std::int64_t now_us) {
  while (!recent_.empty() && now_us - recent_.front() > window_us_) recent_.pop_front();
  if (static_cast<int>(recent_.size()) >= max_) return -1;
  recent_.push_back(now_us);
  return now_us + delay_us_;
}

}  // namespace poleguard
