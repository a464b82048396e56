# A convex pentagon, with its exact projection (nearest point of the nearest edge) and a corner's
# normal cone at each vertex.
title: "Polygonal target"
target:
  polygon: {vertices: [[1.5, 0], [0.6, 1.2], [-1.2, 0.9], [-1.4, -0.6], [0.4, -1.3]]}
pursuer:
  position: [0.5, -2.2]
  speed: 1
evader:
  position: [3.5, 1.5]
  speed: 0.7
simulation:
  dt: 0.001
  t_max: 30
