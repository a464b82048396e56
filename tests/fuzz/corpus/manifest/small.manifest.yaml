output_dir: out
style: slides
figures:
  - {name: a, scenario: circle.yaml, title: "A", caption: "<i>x</i>", layers: [target, trajectories], dpi: 150, outputs: [a.png, a.svg]}
  - name: b
    size: column
    width: 640
    height: 480
    panels:
      - {scenario: ellipse.yaml, title: "(a)"}
      - {scenario: circle.yaml, pursuer_strategy: pure-pursuit, evader_strategy: "straight:1,1"}
    outputs: [b.pdf]
