# Figures for web pages: sizes in screen pixels (px = 1/96 in; at the default 96 dpi one px is
# one image pixel). Lengths without a unit are pt. See README.md next to this file.
name: web
description: web pages, 800x500 px, screen-sized sans text

page:
  # The only fonts the texts are set from (no other installed font can change a glyph): the text
  # family first, then the fallbacks for characters it lacks (math), in order.
  fonts:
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
  font_size: 14px
  tick_font_size: 12px
  legend_font_size: 13px
  title_font_size: 15px
  caption_font_size: 14px
  text_color: "#222222"
  background: white
  dpi: 96
  margin: 6px
  panel_gap: 16px
  caption_gap: 6px
  title_position: above
  max_plot_aspect: 1.0

sizes:
  wide: {width: 800px, height: 500px}
  square: {width: 500px, height: 500px}
  fluid: {width: 800px, height: auto}
default_size: wide

axes:
  color: "#444444"
  width: 1px
  tick_length: 5px
  tick_direction: out
  tick_label_gap: 3px
  label_gap: 4px
  grid: true
  grid_color: "#e6e6e6"
  grid_width: 1px
  grid_dash: none
  rotate_y_label: false
  data_margin: 0.04

legend:
  background: "#ffffffe6"
  border: "#bbbbbb"
  border_width: 1px
  padding: 5px
  sample_length: 26px
  sample_gap: 6px
  row_gap: 2px
  column_gap: 14px
  inset: 6px

roles:
  target:        {stroke: "#111111", width: 2px}
  barrier:       {stroke: "#d62728", width: 2px}
  dispersal:     {stroke: "#9467bd", width: 1.5px, dash: [2px, 3px]}
  apollonius:    {stroke: "#444444", width: 1.5px, dash: [6px, 4px]}
  dominance:     {stroke: none, fill: "#1f77b4", fill_alpha: 0.1}
  pursuer_path:  {stroke: "#1f77b4", width: 2px, arrow_size: 11px}
  evader_path:   {stroke: "#2ca02c", width: 2px, dash: [7px, 3px], arrow_size: 11px}
  pursuer_start: {marker: circle, size: 9px, stroke: "#1f77b4", width: 1.5px, fill: white}
  evader_start:  {marker: circle, size: 9px, stroke: "#2ca02c", width: 1.5px, fill: white}
  pursuer_final: {marker: circle, size: 9px, stroke: "#1f77b4", width: 1.5px, fill: "#1f77b4"}
  evader_final:  {marker: triangle, size: 9px, stroke: "#2ca02c", width: 1.5px, fill: "#2ca02c"}
  capture_point: {marker: square, size: 9px, stroke: "#0b3d91", width: 1px, fill: "#1f3fff"}
  projection:    {marker: square, size: 9px, stroke: "#b35900", width: 1px, fill: "#ff8c00"}
  attack_point:  {marker: square, size: 9px, stroke: "#8b0000", width: 1px, fill: "#e00000"}
  crossing:      {marker: diamond, size: 10px, stroke: "#111111", width: 1px, fill: "#ffd700"}
  # Team figures (issue 8): pursuers squares, evaders circles (their shapes differ in grey print),
  # each evader's lens, the assignment links, the team barrier B_all = 0, and the play's events.
  team_pursuer:  {marker: square, size: 9px, stroke: "#1f77b4", width: 1px, fill: "#1f77b4"}
  team_evader:   {marker: circle, size: 10px, stroke: "#2ca02c", width: 2px, fill: white}
  lens:          {stroke: "#1f77b4", width: 1px, fill: "#1f77b4", fill_alpha: 0.14}
  free_lens:     {stroke: "#d62728", width: 1px, dash: [4px, 2px], fill: "#d62728", fill_alpha: 0.14}
  assignment:    {stroke: "#444444", width: 1.5px, dash: [1.5px, 3px]}
  team_barrier:  {stroke: "#9467bd", width: 2px}
  capture_event: {marker: cross, size: 12px, stroke: "#111111", width: 2px}
  attack_event:  {marker: diamond, size: 12px, stroke: "#8b0000", width: 1px, fill: "#e00000"}
  # 3-D views: surfaces, lit (fill; fill_alpha < 1 makes them translucent)
  target_surface:     {stroke: none, fill: "#a8a8a8"}
  barrier_surface:    {stroke: none, fill: "#d62728", fill_alpha: 0.28}
  apollonius_surface: {stroke: none, fill: "#ff7f0e", fill_alpha: 0.22}
