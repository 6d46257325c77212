name: open_room
description: >-
  The paper's open room: people walking about, and people who step right in front of the robot,
  into the sensor's 0.45 m blind spot, where only the 40 % rule can see them.
room: {min: [0.0, -3.0], max: [10.0, 3.0]}
robot_start: [1.0, 0.0, 0.0]
people:
  # Step in front of the robot from just beside its path as it comes by, out of the camera's view
  # until they are too close for it to measure.
  - {start: [3.0, 0.75], step_in: {trigger_m: 0.85, gap_m: 0.12, speed_mps: 2.0, dwell_s: 2.5}}
  - {start: [6.0, -0.75], step_in: {trigger_m: 0.85, gap_m: 0.12, speed_mps: 2.0, dwell_s: 2.5}}
  - {start: [7.5, 1.5], step_in: {trigger_m: 0.85, gap_m: 0.12, speed_mps: 2.0, dwell_s: 2.5}}
  - {start: [4.5, -2.0], step_in: {trigger_m: 0.85, gap_m: 0.12, speed_mps: 2.0, dwell_s: 2.5}}
  # Walks up and down along the far wall.
  - {start: [9.2, -2.4], path: [[9.2, 2.4], [9.2, -2.4]], speed_mps: 0.6}
movers:
  # A cart pushed up and down the room.
  - {start: [2.5, -2.2], path: [[8.0, -2.2], [2.5, -2.2]], speed_mps: 0.5, size_m: [0.6, 0.4, 0.9]}
