# A ball in space (a 3-D scenario): B = |C - c| - rho - R, the closed form of the disk, holds in 3-D.
title: "Spherical target"
target:
  sphere: {center: [0, 0, 0], radius: 1}
pursuer:
  position: [0, -2, 0.5]
  speed: 1
evader:
  position: [3, 2, 1]
  speed: 0.6
