# A scripted operator (simulator --operator-script; operator_script.hpp): straight on at the normal
# profile's top speed for 28 s, then let go.
source: script
priority: 1
hold_s: 0.2
steps:
  - {until_s: 28, linear_mps: 0.2, angular_radps: 0.0}
