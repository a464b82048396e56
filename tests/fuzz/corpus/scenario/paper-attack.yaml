# The paper gives no initial state for its Figure 2 (attack set); its common state is in the
# capture set. This one moves the evader to (2.5, 1), where B = -0.305 (see MATH.md).
title: "Paper target, attack set (evader at (2.5, 1))"
target:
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
