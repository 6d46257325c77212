name: glossy_hallway
description: >-
  A long hallway with a glossy floor: 1 % of floor pixels give no return, scattered, as on polished
  tiles; a few boxes along the walls.
room: {min: [0.0, -1.25], max: [20.0, 1.25]}
robot_start: [1.0, 0.0, 0.0]
floor_dropout: 0.01
boxes:
  - {min: [6.0, 0.75, 0.0], max: [6.6, 1.25, 0.8]}
  - {min: [11.0, -1.25, 0.0], max: [11.5, -0.7, 0.5]}
  - {min: [15.0, 0.6, 0.0], max: [15.3, 1.25, 1.0]}
