name: guard_corridor
description: >-
  Guard mode: a corridor 1.2 m wide and 11 m long, the robot put down 4 degrees off its axis, and a
  request to drive straight on. Followed as asked, it would meet the left wall after about 4 m; the
  guard steers it along the corridor instead, and stops it short of the far end.
room: {min: [0.0, -0.6], max: [11.0, 0.6]}
robot_start: [0.6, -0.1, 4.0]
