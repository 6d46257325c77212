name: bridges
description: >-
  The paper's bridges: slabs across the room at several heights. The robot (0.48 m with its sensor)
  passes under those higher than 0.5 m and must not drive into the lower ones.
room: {min: [0.0, -2.5], max: [12.0, 2.5]}
robot_start: [1.0, 0.0, 0.0]
boxes:
  - {min: [3.0, -2.5, 0.62], max: [3.4, 2.5, 0.72]}   # passable
  - {min: [5.5, -2.5, 0.85], max: [5.9, 2.5, 0.95]}   # passable
  - {min: [8.0, -2.5, 0.30], max: [8.4, 2.5, 0.40]}   # not passable
  - {min: [10.0, -2.5, 0.42], max: [10.3, 0.5, 0.52]} # not passable, half the width
