# Three pursuers against two evaders around a disk (issue 8): no pursuer alone stops E1, the pair
# P1 and P3 does (team barrier > 0); P2 alone stops E2. `tptdg-figure solve examples/team-3v2.yaml`.
title: "Three pursuers, two evaders"
target:
  circle: {center: [0, 0], radius: 1}
pursuers:
  - {name: P1, position: [1.5, -2], speed: 1}
  - {name: P2, position: [-2.5, -1], speed: 1.2}
  - {name: P3, position: [2, 2.5], speed: 1}
evaders:
  - {name: E1, position: [3, 0], speed: 0.85}
  - {name: E2, position: [-1.5, 2.5], speed: 0.6}
