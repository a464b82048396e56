target:
  expression: "x^2 + y^2 - 1"
  interior_point: [0, 0]
  strict: true
pursuer: {position: [0, -2], speed: 1, strategy: pure-pursuit}
evader: {position: [3, 2], speed: 0.5, strategy: "straight:1,1"}
simulation: {dt: 0.01, t_max: 5, capture_radius: 0.01}
attack_solver: scan
