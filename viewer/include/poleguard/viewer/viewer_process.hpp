#pragma once
// poleguard_viewer as a node on a bus (process_node.hpp): watches DEPTH (classified with the plane),
// GROUND_PLANE, OBSTACLE_GRID with the control box, LOCAL_MAP, VELOCITY_COMMAND, VELOCITY_REQUEST
// (the newest, while it holds: who asked what; guard mode's zones) and DEPTH_VALIDITY,
// and shows them in a window, or writes PNG snapshots.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "poleguard/common/process_node.hpp"
#include "poleguard/detector/calibration.hpp"
#include "poleguard/detector/obstacle_detector.hpp"
#include "poleguard/viewer/viewer_picture.hpp"

namespace poleguard {

class WarningLimiter;

struct ViewerOptions {
  bool window = false;                             // a window (else snapshots only)
  std::string snapshot_dir;                        // empty: none
  double every_s = 1.0;                            // between snapshots
  double duration_s = 0.0;                         // 0: until stopped
  std::array<double, 4> box{0.0, 1.0, -0.35, 0.35};  // the controller's box: x_min x_max y_min y_max
};

class ViewerProcess : public ProcessNode {
 public:
  // `calibration` from a plane file; else the plane comes from GROUND_PLANE.
  ViewerProcess(const ViewerOptions& options, std::optional<Calibration> calibration);
  ~ViewerProcess() override;

  void attach(Bus& bus) override;
  // Shows what changed; writes a snapshot when one is due.
  void tick(std::int64_t now_us) override;
  int tickPeriodMs() const override { return 30; }
  std::string state(std::int64_t) const override { return "running"; }
  ProcessCounters counters() const override { return counters_; }
  // After duration_s, or 'q' in the window.
  bool done() const override { return done_; }
  void finish(std::int64_t now_us) override;

 private:
  void onDepth(const void* data, int size);
  void onPlane(const void* data, int size);
  void onGrid(const void* data, int size);
  void onValidity(const void* data, int size);
  void onCommand(const void* data, int size);
  void onLocalMap(const void* data, int size);
  void onRequest(const void* data, int size);
  void reject(const char* channel);

  ViewerOptions options_;
  ViewerInputs inputs_;
  std::optional<GroundPlane> plane_;
  bool plane_from_file_ = false;  // then GROUND_PLANE is not taken
  std::optional<CalibrationMask> mask_;
  std::optional<ObstacleDetector> detector_;
  bool changed_ = false, done_ = false;
  ProcessCounters counters_;
  std::unique_ptr<WarningLimiter> log_limit_;
  std::int64_t start_us_ = -1, next_snapshot_us_ = 0;
  std::int64_t request_until_us_ = 0;  // the shown request holds until then (the viewer's clock)
  Bus* bus_ = nullptr;
};

}  // namespace poleguard
