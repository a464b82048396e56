#include "latex_figures.hpp"

#include <array>
#include <filesystem>
#include <map>
#include <regex>

#include "game_panel.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/cairo_canvas.hpp"

namespace tptdg::figures {
namespace {

using render::OutputFormat;

// The formats a document can include, best first: PGF and TikZ typeset their texts in the
// document's fonts; the others are pictures.
constexpr std::array<OutputFormat, 5> k_includable{OutputFormat::pgf, OutputFormat::tikz, OutputFormat::pdf,
                                                   OutputFormat::eps, OutputFormat::png};

bool typeset(OutputFormat f) { return f == OutputFormat::pgf || f == OutputFormat::tikz; }

}  // namespace

std::string latex_figure_file(const FigureJob& job) {
  for (const OutputFormat wanted : k_includable) {
    for (const std::string& o : job.outputs) {
      if (render::format_from_path(o) == wanted) return o;
    }
  }
  throw Error("figure '" + job.name +
              "' has no output a LaTeX document can include; add a .pgf, .tikz, .pdf, .eps or .png output");
}

std::string latex_caption(const std::string& markup, const render::Style& style) {
  static const std::regex k_number("^Fig\\. [0-9]+\\. ");
  return style.latex_of(std::regex_replace(markup, k_number, "", std::regex_constants::format_first_only));
}

std::string latex_figures(const std::vector<FigureJob>& jobs, PlayCache& cache) {
  std::map<std::string, render::Style> styles;
  std::map<OutputFormat, bool> used;
  std::string body;
  for (const FigureJob& job : jobs) {
    const std::string file = latex_figure_file(job);
    const OutputFormat format = render::format_from_path(file);
    used[format] = true;
    auto style = styles.find(job.style);
    if (style == styles.end()) style = styles.emplace(job.style, render::find_style(job.style, game_roles())).first;
    const std::string name = std::filesystem::path(file).generic_string();
    body += "\\begin{figure}[tbp]\n  \\centering\n  ";
    body += typeset(format) ? "\\input{\\tptdgfigures " + name + "}\n" : "\\includegraphics{\\tptdgfigures " + name + "}\n";
    const std::string caption = job_caption(job, cache);
    if (!caption.empty()) body += "  \\caption{" + latex_caption(caption, style->second) + "}\n";
    body += "  \\label{fig:" + job.name + "}\n\\end{figure}\n";
  }
  std::string packages;
  if (used[OutputFormat::tikz]) packages += " \\usepackage{tikz}";
  else if (used[OutputFormat::pgf]) packages += " \\usepackage{pgf}";
  if (used[OutputFormat::pdf] || used[OutputFormat::eps] || used[OutputFormat::png]) packages += " \\usepackage{graphicx}";
  std::string preamble;
  for (const auto& [name, style] : styles) {
    for (const std::string& line : style.latex.preamble) preamble += " " + line;
  }
  return "% tptdg figures: \\input{figures.tex} in a document whose preamble has" + packages + preamble +
         ".\n% The figure files are read from \\tptdgfigures (default: the document's directory); for another,\n"
         "% \\newcommand{\\tptdgfigures}{figures/} before the \\input. Refer to a figure as \\ref{fig:NAME}.\n"
         "\\providecommand{\\tptdgfigures}{}\n" +
         body;
}

std::string move_captions_to_latex(std::vector<FigureJob>& jobs) {
  PlayCache cache;
  std::string tex = latex_figures(jobs, cache);
  for (FigureJob& job : jobs) job.caption = "";
  return tex;
}

}  // namespace tptdg::figures
