#pragma once
// poleguard_detector as a node on a bus (process_node.hpp): DEPTH (and, if asked, signed GROUND_PLANE)
// in; OBSTACLE_GRID and DEPTH_VALIDITY out, one of each per frame. Live on LCM or in replay on a log.
#include <functional>
#include <optional>
#include <string>

#include "poleguard/common/message_auth.hpp"
#include "poleguard/common/process_node.hpp"
#include "poleguard/detector/detector_node.hpp"

namespace poleguard {

class DetectorProcess : public ProcessNode {
 public:
  // What a refused input is reported to; by default a rate-limited warning.
  using ProblemReport = std::function<void(const std::string&)>;
  // Reads the config's plane file (relative to the config's folder) and, with plane_from_bus, the
  // bus key. Throws std::runtime_error saying what is wrong: a plane file missing or implausible, no
  // plane at all, a bad key file.
  explicit DetectorProcess(const DetectorConfig& config, ProblemReport report = {});

  void attach(Bus& bus) override;
  std::string state(std::int64_t) const override { return node_.state(); }
  // The node's, with the planes refused for their MAC (never handed to the node) and lost ones.
  ProcessCounters counters() const override;
  // Logs what it received, published, dropped and rejected.
  void finish(std::int64_t now_us) override;

 private:
  void onDepth(const void* data, int size);
  void onGroundPlane(const void* data, int size);

  DetectorNode node_;
  std::optional<auth::Verifier> plane_verifier_;
  ProblemReport report_;
  std::int64_t unauthenticated_ = 0, lost_ = 0;
  Bus* bus_ = nullptr;
};

}  // namespace poleguard
