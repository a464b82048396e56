# 16:9 presentation slides: 1280 x 720 px at 96 dpi, large sans-serif text, thick lines.
# Lengths are in pt unless they carry a unit (pt, px = 1/96 in, in, cm, mm). See README.md.
name: slides
description: 16:9 slides (1280x720 px at 96 dpi), large sans text, thick lines

page:
  # The only fonts the texts are set from (no other installed font can change a glyph): the text
  # family first, then the fallbacks for characters it lacks (∈, ℛ), in order.
  fonts:
    - family: TeX Gyre Heros
      package: fonts-texgyre
      dir: /usr/share/texmf/fonts/opentype/public/tex-gyre
      files: [texgyreheros-regular.otf, texgyreheros-italic.otf, texgyreheros-bold.otf, texgyreheros-bolditalic.otf]
    - family: DejaVu Sans
      package: fonts-dejavu-core
      dir: /usr/share/fonts/truetype/dejavu
      files: [DejaVuSans.ttf, DejaVuSans-Bold.ttf]
    - family: DejaVu Sans
      package: fonts-dejavu-extra
      dir: /usr/share/fonts/truetype/dejavu
      files: [DejaVuSans-Oblique.ttf, DejaVuSans-BoldOblique.ttf]
    - family: STIXGeneral
      package: fonts-stix
      dir: /usr/share/fonts/opentype/stix
      files: [STIXGeneral-Regular.otf, STIXGeneral-Italic.otf, STIXGeneral-Bold.otf, STIXGeneral-BoldItalic.otf]
  font_size: 20
  tick_font_size: 16
  legend_font_size: 16
  title_font_size: 22
  caption_font_size: 18
  text_color: black
  background: white
  dpi: 96
  margin: 10
  panel_gap: 24
  caption_gap: 10
  title_position: above
  max_plot_aspect: 1.0

sizes:
  frame: {width: 13.333333in, height: 7.5in}
  square: {width: 7.5in, height: 7.5in}
default_size: frame

axes:
  color: black
  width: 1.5
  tick_length: 7
  tick_direction: out
  tick_label_gap: 4
  label_gap: 5
  grid: true
  grid_color: "#e3e3e3"
  grid_width: 1
  grid_dash: none
  rotate_y_label: false
  data_margin: 0.04

legend:
  background: "#ffffffe6"
  border: "#808080"
  border_width: 1
  padding: 6
  sample_length: 36
  sample_gap: 8
  row_gap: 3
  column_gap: 18
  inset: 8

roles:
  target:        {stroke: black, width: 3}
  barrier:       {stroke: "#d00000", width: 3}
  dispersal:     {stroke: "#7b3294", width: 2.5, dash: [2, 3]}
  apollonius:    {stroke: black, width: 2, dash: [8, 5]}
  dominance:     {stroke: none, fill: black, fill_alpha: 0.1}
  pursuer_path:  {stroke: "#1f4fbf", width: 2.5, arrow_size: 14}
  evader_path:   {stroke: "#138a36", width: 2.5, dash: [9, 4], arrow_size: 14}
  pursuer_start: {marker: circle, size: 11, stroke: "#1f4fbf", width: 2, fill: white}
  evader_start:  {marker: circle, size: 11, stroke: "#138a36", width: 2, fill: white}
  pursuer_final: {marker: circle, size: 11, stroke: "#1f4fbf", width: 2, fill: "#1f4fbf"}
  evader_final:  {marker: triangle, size: 11, stroke: "#138a36", width: 2, fill: "#138a36"}
  capture_point: {marker: square, size: 11, stroke: "#0000cc", width: 1.5, fill: "#0000ff"}
  projection:    {marker: square, size: 11, stroke: "#c05800", width: 1.5, fill: "#ff8c00"}
  attack_point:  {marker: square, size: 11, stroke: "#a00000", width: 1.5, fill: "#e00000"}
  crossing:      {marker: diamond, size: 12, stroke: black, width: 1.5, fill: "#ffd700"}
  # Team figures (issue 8): pursuers squares, evaders circles (their shapes differ in grey print),
  # each evader's lens, the assignment links, the team barrier B_all = 0, and the play's events.
  team_pursuer:  {marker: square, size: 11, stroke: "#1f4fbf", width: 1.5, fill: "#1f4fbf"}
  team_evader:   {marker: circle, size: 12, stroke: "#138a36", width: 2.5, fill: white}
  lens:          {stroke: "#1f4fbf", width: 1.2, fill: "#1f4fbf", fill_alpha: 0.14}
  free_lens:     {stroke: "#d00000", width: 1.2, dash: [5, 3], fill: "#d00000", fill_alpha: 0.14}
  assignment:    {stroke: "#444444", width: 2, dash: [2, 4]}
  team_barrier:  {stroke: "#7b3294", width: 3}
  capture_event: {marker: cross, size: 14, stroke: black, width: 3}
  attack_event:  {marker: diamond, size: 14, stroke: "#a00000", width: 1.5, fill: "#e00000"}
  # 3-D views: surfaces, lit (fill; fill_alpha < 1 makes them translucent)
  target_surface:     {stroke: none, fill: "#a8a8a8"}
  barrier_surface:    {stroke: none, fill: "#d00000", fill_alpha: 0.28}
  apollonius_surface: {stroke: none, fill: "#e69f00", fill_alpha: 0.22}
