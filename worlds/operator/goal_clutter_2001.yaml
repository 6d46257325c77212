# clutter:2001: the goal at (0.60, -2.78) in the world, its way on the lattice 3.2 m, 2.81 m straight
source: planner
goal: {x_m: -0.40, y_m: -2.78}
