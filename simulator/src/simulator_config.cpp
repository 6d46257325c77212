#include "poleguard/simulator/simulator_config.hpp"

#include <cmath>

namespace poleguard {

SimulatorConfig loadSimulatorConfig(ConfigReader r) {
  SimulatorConfig c;
  {
    ConfigReader robot = r.child("robot");
    auto& p = c.robot;
    p.length_m = robot.getInRange("length_m", p.length_m, 0.1, 3.0);
    p.width_m = robot.getInRange("width_m", p.width_m, 0.1, 3.0);
    p.height_m = robot.getInRange("height_m", p.height_m, 0.05, 3.0);
    p.sensor_forward_m = robot.getInRange("sensor_forward_m", p.sensor_forward_m, -2.0, 2.0);
    p.sensor_height_m = robot.getInRange("sensor_height_m", p.sensor_height_m, 0.05, 3.0);
    p.sensor_pitch_rad = robot.getInRange("sensor_pitch_deg", p.sensor_pitch_rad * 180.0 / M_PI, -45.0, 60.0) * M_PI / 180.0;
    p.max_linear_mps = robot.getInRange("max_linear_mps", p.max_linear_mps, 0.01, 5.0);
    p.max_angular_radps = robot.getInRange("max_angular_radps", p.max_angular_radps, 0.01, 20.0);
    p.linear_accel_mps2 = robot.getInRange("linear_accel_mps2", p.linear_accel_mps2, 0.01, 20.0);
    p.linear_decel_mps2 = robot.getInRange("linear_decel_mps2", p.linear_decel_mps2, 0.01, 20.0);
    p.angular_accel_radps2 = robot.getInRange("angular_accel_radps2", p.angular_accel_radps2, 0.01, 100.0);
    p.odometry_linear_noise = robot.getInRange("odometry_linear_noise", p.odometry_linear_noise, 0.0, 0.5);
    p.odometry_angular_noise = robot.getInRange("odometry_angular_noise", p.odometry_angular_noise, 0.0, 0.5);
    p.odometry_angular_drift_radps = robot.getInRange("odometry_angular_drift_radps", p.odometry_angular_drift_radps, -0.5, 0.5);
    robot.finish();
  }
  {
    ConfigReader sensor = r.child("sensor");
    auto& s = c.sensor;
    const auto k = sensor.get<std::vector<double>>("intrinsics", {s.intrinsics.fx, s.intrinsics.fy, s.intrinsics.cx, s.intrinsics.cy});
    if (k.size() != 4 || !(k[0] > 0 && k[1] > 0)) sensor.fail("intrinsics", "needs [fx, fy, cx, cy] with fx, fy > 0");
    s.intrinsics = {k[0], k[1], k[2], k[3]};
    const DepthFormat format = sensor.getChoice("format", DepthFormat::kRaw11Bit, depthFormatNames());
    s.encoding = format == DepthFormat::kRaw11Bit ? DepthEncoding::kinectRaw() : DepthEncoding::millimetres();
    s.min_range_m = sensor.getInRange("min_range_m", s.min_range_m, 0.0, 5.0);
    s.max_range_m = sensor.getInRange("max_range_m", s.max_range_m, 0.5, 30.0);
    if (s.max_range_m <= s.min_range_m) sensor.fail("max_range_m", "must exceed min_range_m");
    s.noise_per_metre_squared = sensor.getInRange("noise_per_metre_squared", s.noise_per_metre_squared, 0.0, 0.1);
    s.projector_offset_m = sensor.getInRange("projector_offset_m", s.projector_offset_m, -0.5, 0.5);
    s.grazing_min_cos = sensor.getInRange("grazing_min_cos", s.grazing_min_cos, 0.0, 1.0);
    s.thin_radius_m = sensor.getInRange("thin_radius_m", s.thin_radius_m, 0.0, 0.5);
    s.thin_dropout = sensor.getInRange("thin_dropout", s.thin_dropout, 0.0, 1.0);
    s.render_threads = sensor.getIntInRange("render_threads", s.render_threads, 1, 16);
    sensor.finish();
  }
  c.frame_rate_hz = r.getInRange("frame_rate_hz", c.frame_rate_hz, 1.0, 120.0);
  c.compress_depth = r.get<bool>("compress_depth", c.compress_depth);
  c.lockstep_republish_s = r.getInRange("lockstep_republish_s", c.lockstep_republish_s, 0.05, 60.0);
  c.lockstep_give_up_s = r.getInRange("lockstep_give_up_s", c.lockstep_give_up_s, 1.0, 3600.0);
  c.command_timeout_s = r.getInRange("command_timeout_s", c.command_timeout_s, 0.01, 10.0);
  c.lcm_url = r.get<std::string>("lcm_url", c.lcm_url);
  c.depth_lcm_url = r.get<std::string>("depth_lcm_url", c.depth_lcm_url);
  c.auth = auth::readSettings(r);
  c.status_period_s = r.getInRange("status_period_s", c.status_period_s, 0.05, 60.0);
  r.finish();
  return c;
}

}  // namespace poleguard
