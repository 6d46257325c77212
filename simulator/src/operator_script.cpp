#include "poleguard/simulator/operator_script.hpp"

#include <cmath>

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
  if (r.has("goal")) {
    ConfigReader g = r.child("goal");
    ScriptedGoal goal;
    if (!g.has("x_m") || !g.has("y_m")) g.fail("x_m", "and y_m are required");
    goal.x_m = g.getInRange("x_m", 0.0, -100.0, 100.0);
    goal.y_m = g.getInRange("y_m", 0.0, -100.0, 100.0);
    if (g.has("heading_deg")) goal.heading_rad = g.getInRange("heading_deg", 0.0, -360.0, 360.0) * M_PI / 180.0;
    goal.tolerance_m = g.getInRange("tolerance_m", 0.0, 0.0, 2.0);
    g.finish();
    script.goal = goal;
  }
  const YAML::Node steps = r.get<YAML::Node>("steps", YAML::Node());
  if (script.goal && !r.has("steps")) {
    r.finish();
    return script;
  }
  if (!steps || !steps.IsSequence() || steps.size() == 0)
    r.fail("steps", "must be a list of {until_s, linear_mps, angular_radps} (or give a goal)");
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
