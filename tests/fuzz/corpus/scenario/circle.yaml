# A disk, where the barrier has the closed form of Garcia et al.: B = |C - c| - rho - R.
title: "Circular target"
target:
  circle: {center: [0, 0], radius: 1}
pursuer:
  position: [0, -2]
  speed: 1
evader:
  position: [3, 2]
  speed: 0.6
simulation:
  dt: 0.001
  t_max: 30
