name: specular_table
description: >-
  The paper's table with specular legs: polished 4 cm legs give no return, so only the infinite
  poles (invalid depth touching the floor) show them; the table top is high enough to pass under.
room: {min: [0.0, -3.0], max: [9.0, 3.0]}
robot_start: [1.0, 0.0, 0.0]
tables:
  # One leg straight ahead of the start.
  - {centre: [3.2, 0.34], size: [1.2, 0.8], height_m: 0.75, specular_legs: true}
  - {centre: [6.0, -1.6], size: [1.2, 0.8], height_m: 0.75, specular_legs: true}
  - {centre: [6.5, 1.5], size: [1.0, 1.0], height_m: 0.72, specular_legs: true}
cylinders:
  - {centre: [5.0, 0.0], radius_m: 0.03, z_m: [0.0, 1.0], specular: true}   # a polished post
