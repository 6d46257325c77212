# office:2001: the goal at (6.60, 0.42) in the world, its way on the lattice 6.0 m, 5.62 m straight
source: planner
goal: {x_m: 5.60, y_m: 0.42}
