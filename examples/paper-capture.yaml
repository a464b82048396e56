# The paper's scenario (Lee & Bakolas, Section V): the state is in the capture set, B = 0.140.
title: "Paper scenario, capture set"
target:
  # Not convex: {h <= 0} also has a small lobe touching the main one at (0, 0), where grad h = 0
  # (docs/math.md). Acknowledged, so the scenario runs quietly; without the line the tool warns.
  accept: [non-convex]
  expression: "x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4"
pursuer:
  position: [1, -0.5]
  speed: 1
  strategy: optimal
evader:
  position: [3, 1]
  speed: 0.7
  strategy: optimal
simulation:
  dt: 0.001
  t_max: 20
