name: guard_wall
description: >-
  Guard mode: a wall across the room 3.5 m ahead of the start, and a request to drive straight at
  it. The robot must stop short of it (the grown footprint's front at most the stop zone away), and
  stand there while the request goes on.
room: {min: [0.0, -2.5], max: [8.0, 2.5]}
robot_start: [1.0, 0.0, 0.0]
boxes:
  - {min: [4.5, -2.5, 0.0], max: [4.7, 2.5, 1.2]}
