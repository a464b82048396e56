#pragma once
/// \file
/// Figure styles as data: a YAML file (templates/styles/<name>.yaml) holds the page settings
/// (fonts, sizes, axes, legend) and a map of named roles to looks. See templates/styles/README.md
/// for the keys.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tptdg/render/scene.hpp"

namespace tptdg::render {

/// A named figure size. The height 0 means automatic: fitted to the data at equal aspect.
struct FigureSize {
  double width_pt = 0.0;
  double height_pt = 0.0;
};

/// Where a panel's title ("(a) Optimal play") goes.
enum class TitlePosition { above, below };

/// Whether the figure caption is drawn (under the panels) or left out: a paper figure usually
/// gets its caption from the LaTeX document (`paper --latex` writes one).
enum class CaptionPosition { below, none };

/// The only font files a style's texts are set from (page.fonts), so that no other installed font
/// can change a glyph: fontconfig's system configuration would take a character the text font
/// lacks from whatever font the machine has. A character none of these files has is an error
/// when the text is laid out (tptdg::Error naming it as U+XXXX), not a fallback or a box.
struct FontSet {
  std::vector<std::string> families;  ///< the text family first, then the fallbacks, in order
  std::vector<std::string> files;     ///< every face of those families, as paths
};

/// Page-wide settings: fonts, colours, resolution, spacing. Lengths in points.
struct PageStyle {
  FontSet fonts;                              ///< the text family, its fallbacks, their files
  double font_size_pt = 8.0;                  ///< axis labels and scene text
  double tick_font_size_pt = 7.0;             ///< tick labels
  double legend_font_size_pt = 7.0;           ///< legend labels
  double title_font_size_pt = 8.0;            ///< panel titles
  double caption_font_size_pt = 8.0;          ///< the figure caption
  Color text_color{};                         ///< every text
  std::optional<Color> background = Color{1, 1, 1, 1};  ///< nullopt: transparent
  double dpi = 300.0;                         ///< raster resolution when no pixel size is given
  double margin_pt = 2.0;                     ///< blank border around the whole figure
  double panel_gap_pt = 8.0;                  ///< between panels of a grid
  double caption_gap_pt = 4.0;                ///< between the panels and the caption
  TitlePosition title_position = TitlePosition::below;  ///< panel titles above or below
  CaptionPosition caption = CaptionPosition::below;     ///< none: figures carry no caption
  double max_plot_aspect = 1.25;  ///< largest plot height / width when the height is automatic
};

/// The look of axes: frame, ticks, grid, labels. Lengths in points.
struct AxesStyle {
  Color color{};                    ///< frame and tick colour
  double width_pt = 0.5;            ///< frame and tick line width
  double tick_length_pt = 3.0;      ///< tick mark length
  bool ticks_inward = true;         ///< ticks point into the plot (else outward)
  double tick_label_gap_pt = 2.0;   ///< between a tick (or the frame) and its label
  double label_gap_pt = 2.0;        ///< between tick labels and the axis label
  bool grid = false;                ///< grid lines at the ticks
  Color grid_color{0.85, 0.85, 0.85, 1.0};  ///< grid line colour
  double grid_width_pt = 0.3;       ///< grid line width
  std::vector<double> grid_dash_pt; ///< grid dash pattern; empty is solid
  bool rotate_y_label = true;       ///< the y-axis label reads bottom-up (else horizontal)
  double data_margin = 0.04;        ///< automatic bounds: fraction of the data size added round it
};

/// The look of legends. Lengths in points.
struct LegendStyle {
  std::optional<Color> background = Color{1, 1, 1, 1};  ///< box fill; nullopt: none
  std::optional<Color> border = Color{};                ///< box outline; nullopt: none
  double border_width_pt = 0.4;     ///< box outline width
  double padding_pt = 2.5;          ///< inside the box, round the rows
  double sample_length_pt = 14.0;   ///< width of a line sample
  double sample_gap_pt = 3.0;       ///< between a sample and its label
  double row_gap_pt = 1.0;          ///< between rows
  double column_gap_pt = 8.0;       ///< between columns (legends below a plot)
  double inset_pt = 3.0;            ///< between the legend box and the plot frame
};

/// What PGF and TikZ output writes for the texts (see latex_text.hpp).
struct LatexStyle {
  /// LaTeX for particular labels, by their markup; every other text is converted by
  /// markup_to_latex(). Each value has balanced braces and '$' (checked when loading).
  std::map<std::string, std::string> labels;
  /// Lines a document needs for these labels beyond \usepackage{pgf} (printed by
  /// --latex-preamble), e.g. "\usepackage{amsmath}".
  std::vector<std::string> preamble;
};

/// A loaded style. Everything is plain data except the roles, looked up with role().
struct Style {
  std::string source;   ///< the file it came from, for messages
  std::string name;     ///< the file's `name:` key
  PageStyle page;
  AxesStyle axes;
  LegendStyle legend;
  std::map<std::string, FigureSize> sizes;  ///< named figure sizes ("column", "subfigure")
  std::string default_size;                 ///< a key of `sizes`
  std::map<std::string, Look> roles;        ///< named looks ("target", "barrier", ...)
  LatexStyle latex;                         ///< the texts' LaTeX for PGF and TikZ output

  /// The look of a role; throws tptdg::Error naming the style file if it has none.
  const Look& role(const std::string& role_name) const;
  /// The LaTeX for a text in Pango markup: the style's latex.labels entry, else
  /// markup_to_latex(); throws tptdg::Error for a character with no LaTeX form.
  std::string latex_of(const std::string& markup) const;
  /// A named size; "" gives the default size. Throws tptdg::Error listing the sizes.
  const FigureSize& size(const std::string& size_name = "") const;
};

/// Loads a style file. `roles` is the set of role names the caller draws with: the file must
/// define exactly those. Unknown keys, unknown or missing roles, bad colours, bad lengths and
/// font files that are not installed (naming the Debian package) throw tptdg::Error "FILE:LINE:COLUMN: ...".
Style load_style(const std::string& path, const std::vector<std::string>& roles);

/// Like load_style() but from YAML text; `source` names it in messages.
Style load_style_text(const std::string& text, const std::string& source,
                      const std::vector<std::string>& roles);

/// The templates directory: $TPTDG_TEMPLATES if set and non-empty; else, for an installed
/// library, PREFIX/share/tptdg/templates; else the source tree's templates/.
std::string templates_dir();

/// Resolves a style argument: a bare name ("paper", "slides", "web") becomes
/// templates_dir()/styles/<name>.yaml; anything with a '/' or a .yaml/.yml extension is a file
/// path. Throws tptdg::Error for an unknown name, listing the styles there are.
std::string style_path(const std::string& name_or_path);

/// style_path() then load_style().
Style find_style(const std::string& name_or_path, const std::vector<std::string>& roles);

/// Parses a length: a number in points, or a string with a unit: "8pt", "2px" (1/96 in),
/// "3.5in", "4.25cm", "3mm". Returns points; throws tptdg::Error naming the units.
double parse_length(const std::string& text);

}  // namespace tptdg::render
