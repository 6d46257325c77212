#pragma once
// A folder of the tests' own under the system's temporary one, removed with everything in it when
// the test ends; named by `prefix` and the process, so that tests run side by side do not meet.
#include <unistd.h>

#include <filesystem>
#include <string>

namespace poleguard {

struct ScratchDir {
  explicit ScratchDir(const std::string& prefix)
      : path(std::filesystem::temp_directory_path() / ("poleguard_" + prefix + "_" + std::to_string(::getpid()))) {
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() { std::filesystem::remove_all(path); }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::filesystem::path path;
};

}  // namespace poleguard
