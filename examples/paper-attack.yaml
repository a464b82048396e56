# The paper gives no initial state for its Figure 2 (attack set); its common state is in the
# capture set. This one moves the evader to (2.5, 1), where B = -0.305 (see docs/math.md).
title: "Paper target, attack set (evader at (2.5, 1))"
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
  position: [2.5, 1]
  speed: 0.7
  strategy: optimal
simulation:
  dt: 0.001
  t_max: 20
