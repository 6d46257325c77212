# random:2002: the goal at (6.80, -0.20) in the world, its way on the lattice 6.0 m, 5.80 m straight
source: planner
goal: {x_m: 5.80, y_m: -0.20}
