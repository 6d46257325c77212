name: platform_edge
description: >-
  A stage edge across the room 3 m ahead of the start: the floor beyond lies 0.6 m lower. A 2 cm
  door threshold before it is driven over. The grid's DROP cells keep the robot on the stage; without
  them (scenario.ablation.no_drop_cells_falls_off_the_edge) it drives off.
room: {min: [0.0, -2.5], max: [8.0, 2.5]}
robot_start: [1.0, 0.0, 0.0]
openings:
  - {min: [4.0, -2.5], max: [8.0, 2.5], depth_m: 0.6}
thresholds:
  - {min: [2.2, -2.5], max: [2.25, 2.5], height_m: 0.02}
