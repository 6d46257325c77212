name: guard_clear
description: >-
  Guard mode's clear run: a hall 40 m long with nothing in it, and a request to drive straight on.
  What the robot makes good here is what the other guard scenarios' requests are measured against.
room: {min: [0.0, -3.0], max: [40.0, 3.0]}
robot_start: [1.0, 0.0, 0.0]
