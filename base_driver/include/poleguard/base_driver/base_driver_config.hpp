#pragma once
#include <string>

#include "poleguard/base_driver/base_link.hpp"
#include "poleguard/common/config_reader.hpp"
#include "poleguard/common/message_auth.hpp"

namespace poleguard {

// base_driver.yaml
struct BaseDriverConfig {
  p2os::BaseLinkParams link;
  std::string serial_port;               // set: use the serial port; empty: TCP
  int baud = 9600;
  std::string tcp_host = "127.0.0.1";
  int tcp_port = 8101;
  std::string lcm_url;
  auth::Settings auth;           // key_file, auth_window_s, clock_skew_s
  double state_period_s = 0.1;   // BASE_STATE at least this often, also while the link is down
};

BaseDriverConfig loadBaseDriverConfig(ConfigReader reader);  // throws ConfigError naming the key
BaseDriverConfig loadBaseDriverConfigFile(const std::string& path);

}  // namespace poleguard
