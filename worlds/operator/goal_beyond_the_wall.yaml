# Goal mode: a goal 5 m straight ahead, beyond the wall across guard_wall's room (3.5 m ahead): no
# way there; the controller must stop short and say it is blocked, and why.
source: planner
goal: {x_m: 5.0, y_m: 0.0}
