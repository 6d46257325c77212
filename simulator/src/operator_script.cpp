#include "poleguard/simulator/operator_script.hpp"

#include "poleguard/common/config_reader.hpp"

namespace poleguard {

std::optional<RequestStep> OperatorScript::at(double t_s) const {
  for (const RequestStep& step : steps)
    if (t_s < step.until_s) return step;
  return std::nullopt;
}

OperatorScript loadOperatorScript(const std::string& path) {
  ConfigReader r = ConfigReader::fromFile(path);
  OperatorScript script;
  script.source = r.get<std::string>("source", script.source);
  if (script.source.empty()) r.fail("source", "must name the requests' source");
  script.priority = r.getIntInRange("priority", script.priority, -1000, 1000);
  script.hold_s = r.getInRange("hold_s", script.hold_s, 0.001, 2.0);
  const YAML::Node steps = r.get<YAML::Node>("steps", YAML::Node());
  if (!steps || !steps.IsSequence() || steps.size() == 0) r.fail("steps", "must be a list of {until_s, linear_mps, angular_radps}");
  for (std::size_t i = 0; i < steps.size(); ++i) {
    ConfigReader s(steps[i], path, "steps[" + std::to_string(i) + "]");
    RequestStep step;
    step.until_s = s.getInRange("until_s", -1.0, 0.0, 1e6);
    if (!s.has("until_s")) s.fail("until_s", "is required");
    if (!script.steps.empty() && step.until_s <= script.steps.back().until_s)
      s.fail("until_s", "must be later than the step before's");
    step.linear_mps = s.getInRange("linear_mps", 0.0, -2.0, 2.0);
    step.angular_radps = s.getInRange("angular_radps", 0.0, -10.0, 10.0);
    s.finish();
    script.steps.push_back(step);
  }
  r.finish();
  return script;
}

}  // namespace poleguard
