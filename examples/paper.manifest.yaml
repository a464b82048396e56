# The paper's figures (Lee & Bakolas, Figures 1 and 2), for CI:
#   tptdg-figure build examples/paper.manifest.yaml -j 2          # render what changed
#   tptdg-figure build examples/paper.manifest.yaml --check       # fail if a committed one is stale
# The same figures as `tptdg-figure paper -o DIR` (a test checks they agree), then the team figure of
# examples/team-3v2.yaml (issue 8) and the 3-D game of examples/ellipsoid-3d.yaml (issue 9; PNG only:
# its OSMesa raster is compared within a tolerance, which a PDF or SVG embedding it byte for byte
# would not get).
output_dir: ../figures
style: paper
figures:
  - {name: fig1a, scenario: paper-capture.yaml, size: column, outputs: [fig1a.png, fig1a.svg, fig1a.pdf]}
  - {name: fig1b, scenario: paper-fig1b.yaml, size: column, outputs: [fig1b.png, fig1b.svg, fig1b.pdf]}
  - {name: fig2a, scenario: paper-attack.yaml, size: column, outputs: [fig2a.png, fig2a.svg, fig2a.pdf]}
  - name: fig2b
    scenario: paper-attack.yaml
    evader_strategy: "straight:0.75,0.44"   # a point on the target's boundary
    size: column
    outputs: [fig2b.png, fig2b.svg, fig2b.pdf]
  - name: fig1
    size: column
    panels:
      - {scenario: paper-capture.yaml, title: "(a) Optimal play"}
      - {scenario: paper-fig1b.yaml, title: "(b) Nonoptimal play by pursuer"}
    caption: >-
      Fig. 1. Two different outcomes of TPTDGs with <b><i>x</i></b><sub>0</sub> ∈ ℛ<sub>c</sub>:
      <i>x</i><sub>P</sub>(0) = (1, −0.5), <i>x</i><sub>E</sub>(0) = (3, 1), <i>v</i><sub>P</sub> = 1,
      <i>v</i><sub>E</sub> = 0.7 (γ = 0.7). (a) Both players optimal: capture at <i>x</i>*.
      (b) The pursuer plays pure pursuit: the state crosses the barrier and the evader reaches the target.
    outputs: [fig1.png, fig1.svg, fig1.pdf]
  - name: fig2
    size: column
    panels:
      - {scenario: paper-attack.yaml, title: "(a) Optimal play"}
      - {scenario: paper-attack.yaml, evader_strategy: "straight:0.75,0.44", title: "(b) Nonoptimal play by evader"}
    caption: >-
      Fig. 2. Two different outcomes of TPTDGs with <b><i>x</i></b><sub>0</sub> ∈ ℛ<sub>a</sub>:
      <i>x</i><sub>P</sub>(0) = (1, −0.5), <i>x</i><sub>E</sub>(0) = (2.5, 1), <i>v</i><sub>P</sub> = 1,
      <i>v</i><sub>E</sub> = 0.7 (γ = 0.7). (a) Both players optimal:
      the evader reaches <i>x</i><sup>†</sup>. (b) The evader runs straight to (0.75, 0.44) on the boundary:
      the state retreats into the capture set and the evader is captured.
    outputs: [fig2.png, fig2.svg, fig2.pdf]
  - {name: team-3v2, scenario: team-3v2.yaml, size: column, outputs: [team-3v2.png, team-3v2.svg, team-3v2.pdf]}
  - {name: ellipsoid-3d, scenario: ellipsoid-3d.yaml, size: column, outputs: [ellipsoid-3d.png]}
