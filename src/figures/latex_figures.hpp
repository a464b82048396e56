#pragma once
// figures.tex: the LaTeX that places a list of figures in a document, one figure environment per
// figure with its caption (as LaTeX) and a label, so the caption is the document's own text.

#include <string>
#include <vector>

#include "figure_job.hpp"

namespace tptdg::figures {

/// The file of `job` a LaTeX document includes: its first .pgf, else .tikz, .pdf, .eps, .png
/// output. Throws tptdg::Error naming the figure if it has none of these (an SVG only).
std::string latex_figure_file(const FigureJob& job);

/// The caption as LaTeX for a figure environment: the style's LaTeX of `markup`, without a
/// leading "Fig. 1. " (LaTeX numbers its figures itself).
std::string latex_caption(const std::string& markup, const render::Style& style);

/// figures.tex for `jobs`: per job a figure environment that \input's its .pgf/.tikz output (or
/// \includegraphics its .pdf/.eps/.png) from \tptdgfigures (default: empty, the document's
/// directory), with \caption from job_caption() and \label{fig:NAME}; a header names the
/// packages it needs. Throws tptdg::Error for a job with no includable output.
std::string latex_figures(const std::vector<FigureJob>& jobs, PlayCache& cache);

/// For `--latex`: latex_figures() of `jobs`, whose captions are then emptied, so the figures
/// carry none of their own (figures.tex gives them to the document).
std::string move_captions_to_latex(std::vector<FigureJob>& jobs);

}  // namespace tptdg::figures
