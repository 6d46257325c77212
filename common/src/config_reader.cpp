#include "poleguard/common/config_reader.hpp"

#include <cmath>
#include <sstream>

namespace poleguard {

ConfigReader::ConfigReader(YAML::Node node, std::string source, std::string prefix)
    : node_(std::move(node)), source_(std::move(source)), prefix_(std::move(prefix)) {
  if (node_ && !node_.IsNull() && !node_.IsMap())
    throw ConfigError(source_ + ": " + (prefix_.empty() ? std::string("the document") : "'" + prefix_ + "'") +
                      " must be a mapping of keys to values");
}

ConfigReader ConfigReader::fromFile(const std::string& path) {
  try {
    return ConfigReader(YAML::LoadFile(path), path);
  } catch (const YAML::BadFile&) {
    throw ConfigError(path + ": cannot open the configuration file");
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path + ": not valid YAML: " + e.what());
  }
}

ConfigReader ConfigReader::fromString(const std::string& yaml_text, const std::string& source) {
  try {
    return ConfigReader(YAML::Load(yaml_text), source);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(source + ": not valid YAML: " + e.what());
  }
}

void ConfigReader::fail(const std::string& key, const std::string& what) const {
  throw ConfigError(source_ + ": key '" + qualified(key) + "' " + what);
}

bool ConfigReader::has(const std::string& key) const { return node_ && node_[key]; }

std::vector<std::string> ConfigReader::keys() const {
  std::vector<std::string> out;
  if (node_ && node_.IsMap())
    for (const auto& entry : node_) out.push_back(entry.first.as<std::string>());
  return out;
}

double ConfigReader::getInRange(const std::string& key, double fallback, double lo, double hi) {
  const double value = get<double>(key, fallback);
  if (!std::isfinite(value) || value < lo || value > hi) {
    std::ostringstream what;
    what << "must be in [" << lo << ", " << hi << "], got " << value;
    fail(key, what.str());
  }
  return value;
}

int ConfigReader::getIntInRange(const std::string& key, int fallback, int lo, int hi) {
  const int value = get<int>(key, fallback);
  if (value < lo || value > hi)
    fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(value));
  return value;
}

ConfigReader ConfigReader::child(const std::string& key) {
  used_.insert(key);
  YAML::Node sub = node_ ? node_[key] : YAML::Node();
  return ConfigReader(sub ? sub : YAML::Node(YAML::NodeType::Map), source_, qualified(key));
}

void ConfigReader::finish() const {
  if (!node_ || !node_.IsMap()) return;
  std::vector<std::string> unknown;
  for (const auto& entry : node_) {
    const auto key = entry.first.as<std::string>();
    if (!used_.count(key)) unknown.push_back(qualified(key));
  }
  if (unknown.empty()) return;
  std::string list;
  for (const auto& k : unknown) list += (list.empty() ? "'" : ", '") + k + "'";
  throw ConfigError(source_ + ": unknown key" + (unknown.size() > 1 ? "s " : " ") + list);
}

}  // namespace poleguard
