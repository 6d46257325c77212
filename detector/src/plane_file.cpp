#include "poleguard/detector/plane_file.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "poleguard/common/config_reader.hpp"

namespace poleguard {

namespace fs = std::filesystem;

namespace {
constexpr int kFormatVersion = 1;
constexpr double kRadToDeg = 180.0 / M_PI;
}  // namespace

void writePlaneFile(const std::string& path, const Calibration& c) {
  const fs::path yaml_path(path);
  const std::string mask_name = yaml_path.stem().string() + "_mask.png";
  const fs::path mask_path = yaml_path.parent_path() / mask_name;

  cv::Mat mask(c.mask.height, c.mask.width, CV_8UC1);
  for (int v = 0; v < c.mask.height; ++v)
    for (int u = 0; u < c.mask.width; ++u)
      mask.at<std::uint8_t>(v, u) = c.mask.masked[static_cast<std::size_t>(v) * c.mask.width + u] ? 255 : 0;
  if (!cv::imwrite(mask_path.string(), mask)) throw std::runtime_error(mask_path.string() + ": cannot write the mask");

  YAML::Emitter out;
  out << YAML::Comment("poleguard ground plane, written by poleguard_calibrate. Camera frame: x right, y down, z forward.");
  out << YAML::BeginMap;
  out << YAML::Key << "format_version" << YAML::Value << kFormatVersion;
  out << YAML::Key << "normal" << YAML::Value << YAML::Flow << YAML::BeginSeq << c.plane.normal.x() << c.plane.normal.y()
      << c.plane.normal.z() << YAML::EndSeq << YAML::Comment("unit, pointing up");
  out << YAML::Key << "offset_m" << YAML::Value << c.plane.offset << YAML::Comment("height = normal . p + offset");
  out << YAML::Key << "camera_height_m" << YAML::Value << c.quality.camera_height_m;
  out << YAML::Key << "pitch_deg" << YAML::Value << c.quality.pitch_deg;
  out << YAML::Key << "roll_deg" << YAML::Value << c.quality.roll_deg;
  out << YAML::Key << "rms_residual_m" << YAML::Value << c.quality.rms_residual_m;
  out << YAML::Key << "inlier_ratio" << YAML::Value << c.quality.inlier_ratio;
  out << YAML::Key << "num_points" << YAML::Value << c.quality.num_inliers;
  out << YAML::Key << "num_frames" << YAML::Value << c.num_frames;
  out << YAML::Key << "utime" << YAML::Value << c.utime;
  out << YAML::Key << "image_width" << YAML::Value << c.mask.width;
  out << YAML::Key << "image_height" << YAML::Value << c.mask.height;
  out << YAML::Key << "mask_file" << YAML::Value << mask_name
      << YAML::Comment("pixels without depth at calibration: they raise no poles");
  out << YAML::EndMap;
  std::ofstream file(path);
  file << out.c_str() << "\n";
  if (!file) throw std::runtime_error(path + ": cannot write the plane file");
}

Calibration readPlaneFile(const std::string& path) {
  ConfigReader reader = ConfigReader::fromFile(path);
  if (const int version = reader.get<int>("format_version", 0); version != kFormatVersion)
    reader.fail("format_version", "must be " + std::to_string(kFormatVersion) + ", got " + std::to_string(version));
  Calibration c;
  const auto normal = reader.get<std::vector<double>>("normal", {});
  if (normal.size() != 3) reader.fail("normal", "must be a list of 3 numbers");
  c.plane.normal = {normal[0], normal[1], normal[2]};
  if (!c.plane.normal.allFinite() || std::abs(c.plane.normal.norm() - 1.0) > 1e-3)
    reader.fail("normal", "must be a finite unit vector");
  c.plane.normal.normalize();
  c.plane.offset = reader.getInRange("offset_m", -1.0, 0.01, 10.0);
  c.quality.camera_height_m = c.plane.offset;
  c.quality.pitch_deg = c.plane.pitch() * kRadToDeg;
  c.quality.roll_deg = c.plane.roll() * kRadToDeg;
  // Informational keys: read so that they are known, checked only for type.
  reader.get<double>("camera_height_m", 0.0);
  reader.get<double>("pitch_deg", 0.0);
  reader.get<double>("roll_deg", 0.0);
  c.quality.rms_residual_m = reader.get<double>("rms_residual_m", 0.0);
  c.quality.inlier_ratio = reader.get<double>("inlier_ratio", 0.0);
  c.quality.num_inliers = reader.get<int>("num_points", 0);
  c.num_frames = reader.get<int>("num_frames", 0);
  c.utime = reader.get<std::int64_t>("utime", 0);
  const int width = reader.getIntInRange("image_width", 0, 1, 4096);
  const int height = reader.getIntInRange("image_height", 0, 1, 4096);
  const auto mask_name = reader.get<std::string>("mask_file", "");
  reader.finish();

  c.mask = CalibrationMask::none(width, height);
  if (!mask_name.empty()) {
    const fs::path mask_path = fs::path(path).parent_path() / mask_name;
    const cv::Mat mask = cv::imread(mask_path.string(), cv::IMREAD_UNCHANGED);
    if (mask.empty()) reader.fail("mask_file", "names " + mask_path.string() + ", which cannot be read");
    if (mask.type() != CV_8UC1 || mask.cols != width || mask.rows != height)
      reader.fail("mask_file", "must be an 8-bit " + std::to_string(width) + "x" + std::to_string(height) + " image");
    for (int v = 0; v < height; ++v)
      for (int u = 0; u < width; ++u)
        c.mask.masked[static_cast<std::size_t>(v) * width + u] = mask.at<std::uint8_t>(v, u) != 0;
  }
  return c;
}

}  // namespace poleguard
