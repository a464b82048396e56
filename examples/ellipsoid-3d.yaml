# A rotated ellipsoid in space (a 3-D scenario). rotation_deg: ZYX Euler angles in degrees,
# R = Rz(30) Ry(20) Rx(10); the ellipsoid's own axis k is column k of R.
# The evader starts in the attack set (B < 0) and wins: it reaches the attack point x+ first.
title: "Ellipsoidal target"
target:
  ellipsoid: {center: [0, 0, 0], semi_axes: [2, 1, 0.7], rotation_deg: [30, 20, 10]}
pursuer:
  position: [0.5, -2.5, 1]
  speed: 1
evader:
  position: [3, 1.5, 1]
  speed: 0.7
