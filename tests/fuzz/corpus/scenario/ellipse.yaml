# A rotated ellipse, with its closed-form projection.
title: "Elliptic target"
target:
  ellipse: {center: [0, 0], semi_axes: [2, 0.8], rotation_deg: 30}
pursuer:
  position: [0.5, -2]
  speed: 1
evader:
  position: [3.5, 1.5]
  speed: 0.75
simulation:
  dt: 0.001
  t_max: 30
