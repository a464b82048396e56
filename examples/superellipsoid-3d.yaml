# An expression target in space (a 3-D scenario): a z in h makes it 3-D, and every position then
# has three coordinates. A rounded box |x|^4 + |y/1.2|^4 + |z/0.8|^4 <= 1, turned about z by
# writing it in rotated coordinates (u, v) = (0.8 x + 0.6 y, -0.6 x + 0.8 y).
title: "Superellipsoid target"
target:
  expression: "(0.8*x + 0.6*y)^4 + ((-0.6*x + 0.8*y)/1.2)^4 + (z/0.8)^4 - 1"
pursuer:
  position: [0.5, -2.5, 1]
  speed: 1
evader:
  position: [3, 1.5, 1]
  speed: 0.7
