# Venue presets: `render --preset NAME` (or `preset:` in a scenario's figure: section) draws the
# figure at the width a venue's column or frame has and with its type sizes, over any style (the
# style keeps its fonts, colours and line widths). Lengths are in pt unless they carry a unit.
# Widths: IEEE Author Center (3.5 in column, 7.16 in page), Elsevier artwork guidelines (90 mm
# single, 190 mm double column), the AIAA journal template (3.25 in column), beamer's frames
# (128 x 96 mm at 4:3, 160 x 90 mm at 16:9 with aspectratio=169; the height is the whole frame).
presets:
  ieee-column:
    description: IEEE, one column (3.5 in), 8 pt text
    width: 3.5in
    height: auto
    font_size: 8
    tick_font_size: 7
    legend_font_size: 7
    title_font_size: 8
    caption_font_size: 8
  ieee-double:
    description: IEEE, both columns (7.16 in), 8 pt text
    width: 7.16in
    height: auto
    font_size: 8
    tick_font_size: 7
    legend_font_size: 7
    title_font_size: 8
    caption_font_size: 8
  elsevier-single:
    description: Elsevier, single column (90 mm), 7 pt text at least
    width: 90mm
    height: auto
    font_size: 8
    tick_font_size: 7
    legend_font_size: 7
    title_font_size: 8
    caption_font_size: 8
  elsevier-double:
    description: Elsevier, double column (190 mm), 7 pt text at least
    width: 190mm
    height: auto
    font_size: 8
    tick_font_size: 7
    legend_font_size: 7
    title_font_size: 8
    caption_font_size: 8
  aiaa-column:
    description: AIAA journals, one column (3.25 in), 8 pt text
    width: 3.25in
    height: auto
    font_size: 8
    tick_font_size: 7
    legend_font_size: 7
    title_font_size: 8
    caption_font_size: 8
  beamer-16x9:
    description: beamer frame at 16:9 (160 x 90 mm), 11 pt text as beamer's default
    width: 160mm
    height: 90mm
    font_size: 11
    tick_font_size: 9
    legend_font_size: 9
    title_font_size: 11
    caption_font_size: 10
  beamer-4x3:
    description: beamer frame at 4:3 (128 x 96 mm), 11 pt text as beamer's default
    width: 128mm
    height: 96mm
    font_size: 11
    tick_font_size: 9
    legend_font_size: 9
    title_font_size: 11
    caption_font_size: 10

# Dash patterns every preset gives these roles, in multiples of the role's line width, so that
# each curve differs from the others in its dashes or in its grey (tests/test_preset.cpp checks
# it for every shipped style): the target and the barrier stay solid (black and red differ in
# grey), the Apollonius circle dashed, the pursuer dash-dotted, the evader dotted, the dispersal
# curve in long dashes; in team figures the team barrier in the longest dashes, the assignment links
# dash-dotted with short dashes.
dashes:
  apollonius: [4, 2.5]
  dispersal: [7, 2]
  pursuer_path: [8, 2.5, 2, 2.5]
  evader_path: [1.5, 1.5]
  team_barrier: [9, 3]
  assignment: [1, 2, 4, 2]
