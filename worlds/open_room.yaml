name: open_room
description: >-
  The paper's open room: people walking about, and people who step right in front of the robot,
  into the sensor's 0.45 m blind spot, where only the 40 % rule can see them.
room: {min: [0.0, -3.0], max: [10.0, 3.0]}
robot_start: [1.0, 0.0, 0.0]
people:
  # Step in front of the robot as it comes by.
  - {start: [3.2, 1.2], step_in: {trigger_m: 1.4, gap_m: 0.35, speed_mps: 1.5, dwell_s: 2.5}}
  - {start: [6.0, -1.0], step_in: {trigger_m: 1.4, gap_m: 0.35, speed_mps: 1.5, dwell_s: 2.5}}
  - {start: [8.3, 1.0], step_in: {trigger_m: 1.4, gap_m: 0.35, speed_mps: 1.5, dwell_s: 2.5}}
  # Walks up and down along the far wall.
  - {start: [9.2, -2.4], path: [[9.2, 2.4], [9.2, -2.4]], speed_mps: 0.6}
