// The include rules of docs/ARCHITECTURE.md, checked on the sources: the cores (the libraries that
// take bytes, frames and time as arguments) include no LCM and no generated message type, directly
// or through any project header; the simulator's core nothing of the detector; the controller's core
// nothing of the detector or the simulator; common/ nothing outside common/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace poleguard {
namespace {

namespace fs = std::filesystem;
const fs::path kRoot = POLEGUARD_SOURCE_DIR;

std::string readText(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Each add_library(NAME sources...) of every CMakeLists.txt: its source files, relative to the root.
std::map<std::string, std::vector<fs::path>> librarySources() {
  std::map<std::string, std::vector<fs::path>> out;
  const std::regex library(R"(add_library\((\w+)([^)]*)\))");
  const std::regex source(R"(\b(src/[\w/]+\.(cpp|inl)))");
  for (const auto& entry : fs::directory_iterator(kRoot)) {
    const fs::path cmake = entry.path() / "CMakeLists.txt";
    if (!entry.is_directory() || !fs::exists(cmake)) continue;
    const std::string text = readText(cmake);
    for (std::sregex_iterator it(text.begin(), text.end(), library), end; it != end; ++it) {
      const std::string sources = (*it)[2];
      for (std::sregex_iterator s(sources.begin(), sources.end(), source); s != end; ++s)
        out[(*it)[1]].push_back(fs::relative(entry.path(), kRoot) / std::string((*s)[1]));
    }
  }
  return out;
}

struct Include {
  std::string name;  // as written, without the quotes or brackets
  bool angled = false;
};

std::vector<Include> includesOf(const fs::path& file) {
  std::vector<Include> out;
  const std::regex directive(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  std::istringstream lines(readText(kRoot / file));
  for (std::string line; std::getline(lines, line);) {
    std::smatch m;
    if (std::regex_search(line, m, directive)) out.push_back({m[2], m[1] == "<"});
  }
  return out;
}

// A project header named "poleguard/MODULE/FILE" lives in MODULE/include/poleguard/MODULE/FILE; a
// quoted name found beside the including file (detector_kernels.inl) is that file.
std::optional<fs::path> projectFile(const Include& include, const fs::path& from) {
  if (include.angled) return std::nullopt;
  const fs::path beside = from.parent_path() / include.name;
  if (fs::exists(kRoot / beside)) return beside;
  const std::regex project(R"(poleguard/(\w+)/(.+))");
  std::smatch m;
  if (!std::regex_match(include.name, m, project)) return std::nullopt;
  const fs::path header = fs::path(m[1].str()) / "include" / "poleguard" / m[1].str() / m[2].str();
  return fs::exists(kRoot / header) ? std::optional<fs::path>(header) : std::nullopt;
}

using Rule = std::function<std::string(const Include&)>;  // why the include is not allowed, or ""

// Every include reached from `sources` through project files, each against `rule`; one line per break.
std::vector<std::string> breaches(const std::vector<fs::path>& sources, const Rule& rule) {
  std::vector<std::string> out;
  std::set<fs::path> seen;
  std::vector<fs::path> todo = sources;
  while (!todo.empty()) {
    const fs::path file = todo.back();
    todo.pop_back();
    if (!seen.insert(file).second) continue;
    for (const Include& include : includesOf(file)) {
      if (const std::string why = rule(include); !why.empty())
        out.push_back(file.string() + " includes " + include.name + ": " + why);
      if (const auto next = projectFile(include, file)) todo.push_back(*next);
    }
  }
  return out;
}

std::string noLcm(const Include& include) {
  static const std::regex message_type(R"(poleguard/\w+_t\.hpp)");
  if (include.angled && include.name.rfind("lcm/", 0) == 0) return "LCM in a core";
  if (!include.angled && std::regex_match(include.name, message_type)) return "an LCM message type in a core";
  return "";
}

Rule noLcmNor(std::vector<std::string> modules) {
  return [modules](const Include& include) {
    if (std::string why = noLcm(include); !why.empty()) return why;
    for (const std::string& module : modules)
      if (include.name.rfind("poleguard/" + module + "/", 0) == 0) return module + "/ is not this core's to include";
    return std::string();
  };
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& line : lines) out += line + "\n";
  return out;
}

const std::vector<std::string> kAllButCommon = {"detector", "simulator", "controller", "base_driver", "sensor_driver",
                                                "logplayer", "viewer",   "launch"};

TEST(Architecture, TheCoresIncludeNoLcmAndOnlyWhatTheyMay) {
  const auto libraries = librarySources();
  const std::map<std::string, Rule> cores = {
      {"poleguard_common", noLcmNor(kAllButCommon)},
      {"poleguard_floor_geometry", noLcmNor(kAllButCommon)},
      {"poleguard_detector_core", noLcmNor({"simulator", "controller", "base_driver", "viewer", "launch"})},
      {"poleguard_simulator_core", noLcmNor({"detector", "controller", "base_driver", "viewer", "launch"})},
      {"poleguard_controller_core", noLcmNor({"detector", "simulator", "base_driver", "viewer", "launch"})},
      {"poleguard_p2os", noLcmNor({"detector", "simulator", "controller", "viewer", "launch"})},
      {"poleguard_sensor_driver_core", noLcmNor({"detector", "simulator", "controller", "viewer", "launch"})},
      {"poleguard_logplayer_core", noLcmNor({"detector", "simulator", "controller", "viewer", "launch"})},
      {"poleguard_teleop_core", noLcmNor({"detector", "simulator", "controller", "base_driver", "viewer", "launch"})},
  };
  for (const auto& [core, rule] : cores) {
    const auto found = libraries.find(core);
    ASSERT_NE(found, libraries.end()) << core << " is in no CMakeLists.txt";
    ASSERT_FALSE(found->second.empty()) << core << " has no sources";
    const auto broken = breaches(found->second, rule);
    EXPECT_TRUE(broken.empty()) << core << ":\n" << joined(broken);
  }
}

// The check sees what it claims: the process shell's helpers open LCM, and the simulator's node
// (simulator_process.cpp) includes the detector's calibration; taken as cores, both break the rules.
TEST(Architecture, TheCheckFindsAnLcmIncludeAndAForbiddenModule) {
  const auto libraries = librarySources();
  ASSERT_EQ(libraries.count("poleguard_process_shell"), 1u);
  const auto lcm = breaches(libraries.at("poleguard_process_shell"), noLcm);
  ASSERT_FALSE(lcm.empty());
  EXPECT_NE(joined(lcm).find("lcm/lcm-cpp.hpp: LCM in a core"), std::string::npos) << joined(lcm);
  const auto detector = breaches({"simulator/src/simulator_process.cpp"}, noLcmNor({"detector"}));
  EXPECT_NE(joined(detector).find("poleguard/detector/calibration.hpp: detector/ is not this core's"), std::string::npos)
      << joined(detector);
}

}  // namespace
}  // namespace poleguard
