name: hanging_cables
description: >-
  The paper's cables: 0.5 cm thick, hanging from the ceiling (2.5 m) to a little above the floor, in
  a curtain across the room and scattered. Half their pixels drop out; what returns is an obstacle,
  and where a gap touches the floor, an infinite pole.
room: {min: [0.0, -2.5], max: [10.0, 2.5]}
robot_start: [1.0, 0.0, 0.0]
cables:
  - {at: [3.5, -0.9], bottom_m: 0.05}
  - {at: [3.5, -0.6], bottom_m: 0.15}
  - {at: [3.5, -0.3], bottom_m: 0.05}
  - {at: [3.5, 0.0], bottom_m: 0.10}
  - {at: [3.5, 0.3], bottom_m: 0.05}
  - {at: [3.5, 0.6], bottom_m: 0.20}
  - {at: [3.5, 0.9], bottom_m: 0.05}
  - {at: [6.0, 1.5], bottom_m: 0.05}
  - {at: [6.5, -1.2], bottom_m: 0.10}
  - {at: [7.2, 0.2], bottom_m: 0.05}
  - {at: [8.5, -0.5], bottom_m: 0.15}
  - {at: [5.0, -1.8], bottom_m: 0.05}
