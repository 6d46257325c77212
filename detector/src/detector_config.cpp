#include "poleguard/detector/detector_config.hpp"

#include <filesystem>

namespace poleguard {

namespace {

void readPlaneLimits(ConfigReader& f, PlaneLimits& limits) {
  const auto up = f.get<std::vector<double>>("expected_up", {limits.expected_up.x(), limits.expected_up.y(), limits.expected_up.z()});
  if (up.size() != 3) f.fail("expected_up", "must be a list of 3 numbers");
  limits.expected_up = {up[0], up[1], up[2]};
  if (!limits.expected_up.allFinite() || limits.expected_up.norm() < 1e-6) f.fail("expected_up", "must be a nonzero vector");
  limits.max_tilt_deg = f.getInRange("max_tilt_deg", limits.max_tilt_deg, 0.0, 89.0);
  limits.min_camera_height_m = f.getInRange("min_camera_height_m", limits.min_camera_height_m, 0.0, 10.0);
  limits.max_camera_height_m = f.getInRange("max_camera_height_m", limits.max_camera_height_m, 0.0, 10.0);
  if (limits.max_camera_height_m <= limits.min_camera_height_m) f.fail("max_camera_height_m", "must exceed min_camera_height_m");
}

void readDepthRange(ConfigReader& r, double* min_depth, double* max_depth) {
  *min_depth = r.getInRange("min_depth_m", *min_depth, 0.0, 20.0);
  *max_depth = r.getInRange("max_depth_m", *max_depth, 0.1, 50.0);
  if (*max_depth <= *min_depth) r.fail("max_depth_m", "must exceed min_depth_m");
}

}  // namespace

DetectorConfig loadDetectorConfig(ConfigReader r) {
  DetectorConfig c;
  auto& d = c.detection;
  d.floor_tolerance_m = r.getInRange("floor_tolerance_m", d.floor_tolerance_m, 0.001, 0.5);
  d.max_obstacle_height_m = r.getInRange("max_obstacle_height_m", d.max_obstacle_height_m, 0.01, 5.0);
  if (d.max_obstacle_height_m <= d.floor_tolerance_m)
    r.fail("max_obstacle_height_m", "must exceed floor_tolerance_m");
  readDepthRange(r, &d.min_depth_m, &d.max_depth_m);
  d.min_obstacle_points = r.getIntInRange("min_obstacle_points", d.min_obstacle_points, 1, 100000);
  d.drop_depth_m = r.getInRange("drop_depth_m", d.drop_depth_m, 0.0, 5.0);
  if (d.drop_depth_m < d.floor_tolerance_m) r.fail("drop_depth_m", "must be at least floor_tolerance_m");
  d.drop_depth_per_m = r.getInRange("drop_depth_per_m", d.drop_depth_per_m, 0.0, 1.0);
  d.min_drop_points = r.getIntInRange("min_drop_points", d.min_drop_points, 1, 100000);
  d.min_suspect_points = r.getIntInRange("min_suspect_points", d.min_suspect_points, 1, 100000);
  d.infinite_poles = r.get<bool>("infinite_poles", d.infinite_poles);
  d.pole_min_block_px = r.getIntInRange("pole_min_block_px", d.pole_min_block_px, 1, 3);
  if (d.pole_min_block_px == 2) r.fail("pole_min_block_px", "must be 1 (every invalid pixel) or 3 (a 3 x 3 block)");
  {
    ConfigReader g = r.child("grid");
    auto& grid = d.grid;
    grid.cell_size_m = g.getInRange("cell_size_m", grid.cell_size_m, 0.01, 2.0);
    grid.x_min_m = g.getInRange("x_min_m", grid.x_min_m, -20.0, 20.0);
    grid.x_max_m = g.getInRange("x_max_m", grid.x_max_m, -20.0, 20.0);
    grid.y_min_m = g.getInRange("y_min_m", grid.y_min_m, -20.0, 20.0);
    grid.y_max_m = g.getInRange("y_max_m", grid.y_max_m, -20.0, 20.0);
    if (grid.numX() < 1) g.fail("x_max_m", "must exceed x_min_m by at least one cell");
    if (grid.numY() < 1) g.fail("y_max_m", "must exceed y_min_m by at least one cell");
    if (grid.numCells() >= 65535) g.fail("cell_size_m", "gives " + std::to_string(grid.numCells()) + " cells; the most is 65534");
    g.finish();
  }
  c.plane_file = r.get<std::string>("plane_file", "");
  if (!c.plane_file.empty() && std::filesystem::path(c.plane_file).is_relative() && r.source() != "<string>")
    c.plane_file = (std::filesystem::path(r.source()).parent_path() / c.plane_file).string();
  c.lcm_url = r.get<std::string>("lcm_url", "");
  c.status_period_s = r.getInRange("status_period_s", c.status_period_s, 0.05, 60.0);
  c.depth_lcm_url = r.get<std::string>("depth_lcm_url", "");
  c.plane_from_bus = r.get<bool>("plane_from_bus", c.plane_from_bus);
  c.auth = auth::readSettings(r);
  {
    ConfigReader limits = r.child("plane_limits");
    readPlaneLimits(limits, c.plane_limits);
    limits.finish();
  }
  r.finish();
  return c;
}

CalibrateConfig loadCalibrateConfig(ConfigReader r) {
  CalibrateConfig c;
  auto& p = c.calibration;
  c.frames = r.getIntInRange("frames", c.frames, 1, 1000);
  c.timeout_s = r.getInRange("timeout_s", c.timeout_s, 0.1, 600.0);
  c.lcm_url = r.get<std::string>("lcm_url", "");
  c.auth = auth::readSettings(r);
  p.region_top_fraction = r.getInRange("region_top_fraction", p.region_top_fraction, 0.0, 0.95);
  p.point_stride = r.getIntInRange("point_stride", p.point_stride, 1, 64);
  p.max_points = r.getIntInRange("max_points", p.max_points, 1000, 5000000);
  p.mask_dilation_px = r.getIntInRange("mask_dilation_px", p.mask_dilation_px, 0, 20);
  p.mask_min_invalid_share = r.getInRange("mask_min_invalid_share", p.mask_min_invalid_share, 0.0, 1.0);
  readDepthRange(r, &p.min_depth_m, &p.max_depth_m);
  {
    ConfigReader f = r.child("fit");
    auto& fit = p.fit;
    readPlaneLimits(f, fit.limits);
    fit.inlier_band_m = f.getInRange("inlier_band_m", fit.inlier_band_m, 0.001, 0.5);
    fit.below_floor_margin_m = f.getInRange("below_floor_margin_m", fit.below_floor_margin_m, 0.0, 2.0);
    fit.ransac_iterations = f.getIntInRange("ransac_iterations", fit.ransac_iterations, 1, 100000);
    fit.seed = static_cast<std::uint32_t>(f.getIntInRange("seed", static_cast<int>(fit.seed), 0, 1 << 30));
    fit.min_inlier_ratio = f.getInRange("min_inlier_ratio", fit.min_inlier_ratio, 0.0, 1.0);
    fit.max_rms_residual_m = f.getInRange("max_rms_residual_m", fit.max_rms_residual_m, 0.0001, 1.0);
    fit.min_inliers = f.getIntInRange("min_inliers", fit.min_inliers, 3, 10000000);
    f.finish();
  }
  r.finish();
  return c;
}

DetectorConfig loadDetectorConfigFile(const std::string& path) { return loadDetectorConfig(ConfigReader::fromFile(path)); }
CalibrateConfig loadCalibrateConfigFile(const std::string& path) { return loadCalibrateConfig(ConfigReader::fromFile(path)); }

}  // namespace poleguard
