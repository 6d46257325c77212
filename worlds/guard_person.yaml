name: guard_person
description: >-
  Guard mode: a request to drive straight down an open room, and someone who steps in front of the
  robot from beside its path (into the sensor's blind spot), stays 2.5 s and walks back. The robot
  must stop for them and then go on as asked.
room: {min: [0.0, -3.0], max: [10.0, 3.0]}
robot_start: [1.0, 0.0, 0.0]
people:
  - {start: [3.0, 0.75], step_in: {trigger_m: 0.85, gap_m: 0.12, speed_mps: 2.0, dwell_s: 2.5}}
