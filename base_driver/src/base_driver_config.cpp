#include "poleguard/base_driver/base_driver_config.hpp"

namespace poleguard {

BaseDriverConfig loadBaseDriverConfig(ConfigReader r) {
  BaseDriverConfig c;
  c.serial_port = r.get<std::string>("serial_port", "");
  c.baud = r.get<int>("baud", c.baud);
  if (c.baud != 9600 && c.baud != 19200 && c.baud != 38400 && c.baud != 57600 && c.baud != 115200)
    r.fail("baud", "must be 9600, 19200, 38400, 57600 or 115200, got " + std::to_string(c.baud));
  c.tcp_host = r.get<std::string>("tcp_host", c.tcp_host);
  c.tcp_port = r.getIntInRange("tcp_port", c.tcp_port, 1, 65535);
  c.lcm_url = r.get<std::string>("lcm_url", "");
  c.auth = auth::readSettings(r);
  c.state_period_s = r.getInRange("state_period_s", c.state_period_s, 0.01, 1.0);
  auto& l = c.link;
  l.max_linear_mps = r.getInRange("max_linear_mps", l.max_linear_mps, 0.01, 1.2);  // P3-AT absolute caps
  l.max_angular_radps = r.getInRange("max_angular_radps", l.max_angular_radps, 0.01, 300.0 * M_PI / 180.0);
  l.command_timeout_s = r.getInRange("command_timeout_s", l.command_timeout_s, 0.05, 0.25);
  l.keepalive_s = r.getInRange("keepalive_s", l.keepalive_s, 0.05, 0.5);
  l.handshake_retry_s = r.getInRange("handshake_retry_s", l.handshake_retry_s, 0.1, 10.0);
  l.sip_timeout_s = r.getInRange("sip_timeout_s", l.sip_timeout_s, 0.2, 10.0);
  ConfigReader robots = r.child("robots");
  for (const std::string& subclass : robots.keys()) {
    ConfigReader f = robots.child(subclass);
    p2os::RobotParams p;
    p.subclass = subclass;
    p.angle_conv_rad = f.getInRange("angle_conv_rad", -1, 1e-6, 1.0);
    p.dist_conv_mm = f.getInRange("dist_conv_mm", -1, 1e-4, 100.0);
    p.vel_conv = f.getInRange("vel_conv", 1.0, 1e-4, 100.0);
    p.range_conv = f.getInRange("range_conv", 1.0, 1e-4, 100.0);
    p.diff_conv = f.getInRange("diff_conv", -1, 1e-6, 1.0);
    p.vel2_divisor = f.getIntInRange("vel2_divisor", 20, 1, 1000);
    f.finish();
    l.robots[subclass] = p;
  }
  robots.finish();
  r.finish();
  return c;
}

BaseDriverConfig loadBaseDriverConfigFile(const std::string& path) {
  return loadBaseDriverConfig(ConfigReader::fromFile(path));
}

}  // namespace poleguard
