# IEEE two-column paper figures: a 4.25 cm subfigure, a 3.5 in column figure, a 7.16 in
# double-column figure. Times-like text at print sizes. Lengths are in pt unless they carry a
# unit (pt, px = 1/96 in, in, cm, mm). Colours: a name, "#rrggbb" or "#rrggbbaa" (quote them:
# '#' starts a YAML comment), or none. See README.md next to this file for every key.
name: paper
description: IEEE two-column paper (Times-like 8 pt text, 7 pt ticks)

page:
  # The only fonts the texts are set from (no other installed font can change a glyph): the text
  # family first, then the fallbacks for characters it lacks (∈, ℛ), in order.
  fonts:
    - family: TeX Gyre Termes
      package: fonts-texgyre
      dir: /usr/share/texmf/fonts/opentype/public/tex-gyre
      files: [texgyretermes-regular.otf, texgyretermes-italic.otf, texgyretermes-bold.otf, texgyretermes-bolditalic.otf]
    - family: STIXGeneral
      package: fonts-stix
      dir: /usr/share/fonts/opentype/stix
      files: [STIXGeneral-Regular.otf, STIXGeneral-Italic.otf, STIXGeneral-Bold.otf, STIXGeneral-BoldItalic.otf]
  font_size: 8
  tick_font_size: 7
  legend_font_size: 7
  title_font_size: 8
  caption_font_size: 8
  text_color: black
  background: white
  dpi: 600
  margin: 1.5
  panel_gap: 6
  caption_gap: 4
  title_position: below
  max_plot_aspect: 1.2

sizes:
  subfigure: {width: 4.25cm, height: auto}
  column: {width: 3.5in, height: auto}
  wide: {width: 7.16in, height: auto}
default_size: column

axes:
  color: black
  width: 0.5
  tick_length: 2.5
  tick_direction: in
  tick_label_gap: 2
  label_gap: 1.5
  grid: false
  grid_color: "#d9d9d9"
  grid_width: 0.3
  grid_dash: none
  rotate_y_label: false
  data_margin: 0.04

legend:
  background: white
  border: black
  border_width: 0.4
  padding: 2
  sample_length: 12
  sample_gap: 2.5
  row_gap: 0.5
  column_gap: 6
  inset: 2.5

roles:
  target:        {stroke: black, width: 1.0}
  barrier:       {stroke: "#d00000", width: 1.0}
  dispersal:     {stroke: "#7b3294", width: 0.8, dash: [0.8, 1.2]}
  apollonius:    {stroke: black, width: 0.6, dash: [2.5, 1.5]}
  dominance:     {stroke: none, fill: black, fill_alpha: 0.12}
  pursuer_path:  {stroke: "#1f4fbf", width: 0.8, arrow_size: 4.5}
  evader_path:   {stroke: "#138a36", width: 0.8, dash: [3, 1.5], arrow_size: 4.5}
  pursuer_start: {marker: circle, size: 3.5, stroke: "#1f4fbf", width: 0.7, fill: white}
  evader_start:  {marker: circle, size: 3.5, stroke: "#138a36", width: 0.7, fill: white}
  pursuer_final: {marker: circle, size: 3.5, stroke: "#1f4fbf", width: 0.7, fill: "#1f4fbf"}
  evader_final:  {marker: triangle, size: 3.5, stroke: "#138a36", width: 0.7, fill: "#138a36"}
  capture_point: {marker: square, size: 3.5, stroke: "#0000cc", width: 0.5, fill: "#0000ff"}
  projection:    {marker: square, size: 3.5, stroke: "#c05800", width: 0.5, fill: "#ff8c00"}
  attack_point:  {marker: square, size: 3.5, stroke: "#a00000", width: 0.5, fill: "#e00000"}
  crossing:      {marker: diamond, size: 4, stroke: black, width: 0.6, fill: "#ffd700"}
  # Team figures (issue 8): pursuers squares, evaders circles (their shapes differ in grey print),
  # each evader's lens, the assignment links, the team barrier B_all = 0, and the play's events.
  team_pursuer:  {marker: square, size: 3.5, stroke: "#1f4fbf", width: 0.6, fill: "#1f4fbf"}
  team_evader:   {marker: circle, size: 3.8, stroke: "#138a36", width: 0.8, fill: white}
  lens:          {stroke: "#1f4fbf", width: 0.4, fill: "#1f4fbf", fill_alpha: 0.14}
  free_lens:     {stroke: "#d00000", width: 0.4, dash: [1.5, 1], fill: "#d00000", fill_alpha: 0.14}
  assignment:    {stroke: "#444444", width: 0.6, dash: [0.8, 1.2]}
  team_barrier:  {stroke: "#7b3294", width: 1.0}
  capture_event: {marker: cross, size: 4.5, stroke: black, width: 0.9}
  attack_event:  {marker: diamond, size: 4.5, stroke: "#a00000", width: 0.5, fill: "#e00000"}
  # 3-D views: surfaces, lit (fill; fill_alpha < 1 makes them translucent)
  target_surface:     {stroke: none, fill: "#a8a8a8"}
  barrier_surface:    {stroke: none, fill: "#d00000", fill_alpha: 0.28}
  apollonius_surface: {stroke: none, fill: "#e69f00", fill_alpha: 0.22}

# PGF/TikZ output: each text is LaTeX typeset in the document's fonts, converted from its markup
# ("<i>x</i><sub>P</sub>(0)" gives $x_{\mathrm{P}}(0)$); a label listed here is written as given.
latex:
  labels:
    "Proj(<i>C</i>(<b><i>x</i></b><sub>0</sub>))": '$\mathrm{Proj}(C(\mbox{\boldmath$x$}_0))$'
    "<i>x</i>*(<i>t</i><sub>0</sub>)": '$x^*(t_0)$'
    "<i>x</i><sup>†</sup>(<i>t</i><sub>0</sub>)": '$x^\dagger(t_0)$'
  preamble: []
