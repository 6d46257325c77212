# Straight on at 0.5 m/s (the high_speed profile allows 0.8) for 28 s, then let go.
source: script
priority: 1
hold_s: 0.2
steps:
  - {until_s: 28, linear_mps: 0.5, angular_radps: 0.0}
