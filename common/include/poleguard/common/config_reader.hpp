#pragma once
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <type_traits>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace poleguard {

// A configuration problem: the message names the file and the key.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads one YAML mapping into typed values with defaults. Every key read is remembered so that
// finish() can reject keys nobody asked for (a misspelt key is an error, not a silent default).
class ConfigReader {
 public:
  // `source` names where the node came from (a file path) for error messages.
  ConfigReader(YAML::Node node, std::string source, std::string prefix = "");
  static ConfigReader fromFile(const std::string& path);
  static ConfigReader fromString(const std::string& yaml_text, const std::string& source = "<string>");

  // The value at `key`, or `fallback` when the key is absent. Throws ConfigError when the value has the
  // wrong type.
  template <typename T>
  T get(const std::string& key, const T& fallback);

  // Like get(), then checks lo <= value <= hi.
  double getInRange(const std::string& key, double fallback, double lo, double hi);
  int getIntInRange(const std::string& key, int fallback, int lo, int hi);
  // The value whose name is at `key` (`fallback` when absent); a name not among `choices` fails,
  // listing them ("must be raw_11bit or millimetres, got 'metres'").
  template <typename E>
  E getChoice(const std::string& key, E fallback, const std::vector<std::pair<std::string, E>>& choices);
  bool has(const std::string& key) const;
  // The keys of this mapping, in file order (for maps keyed by name, such as robots by subclass).
  std::vector<std::string> keys() const;

  // A nested mapping (an empty one when absent); its keys are checked by its own finish().
  ConfigReader child(const std::string& key);

  // Throws ConfigError naming every key of this mapping that was never read.
  void finish() const;

  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  std::string qualified(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  const std::string& source() const { return source_; }

 private:
  YAML::Node node_;
  std::string source_;
  std::string prefix_;
  std::set<std::string> used_;
};

template <typename T>
T ConfigReader::get(const std::string& key, const T& fallback) {
  used_.insert(key);
  if (!node_ || !node_[key]) return fallback;
  T value;
  try {
    value = node_[key].template as<T>();
  } catch (const YAML::Exception& e) {
    fail(key, "has the wrong type (" + std::string(e.what()) + ")");
  }
  // .nan and .inf are numbers to YAML, never a length, a position or a rate to us.
  if constexpr (std::is_floating_point_v<T>) {
    if (!std::isfinite(value)) fail(key, "must be a finite number, not " + std::to_string(value));
  } else if constexpr (std::is_same_v<T, std::vector<double>>) {
    for (std::size_t i = 0; i < value.size(); ++i)
      if (!std::isfinite(value[i])) fail(key, "must hold finite numbers; element " + std::to_string(i) + " is " + std::to_string(value[i]));
  }
  return value;
}

template <typename E>
E ConfigReader::getChoice(const std::string& key, E fallback, const std::vector<std::pair<std::string, E>>& choices) {
  if (!has(key)) {
    used_.insert(key);
    return fallback;
  }
  const auto name = get<std::string>(key, "");
  std::string names;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (choices[i].first == name) return choices[i].second;
    names += (i == 0 ? "" : i + 1 == choices.size() ? " or " : ", ") + choices[i].first;
  }
  fail(key, "must be " + names + ", got '" + name + "'");
}

}  // namespace poleguard
