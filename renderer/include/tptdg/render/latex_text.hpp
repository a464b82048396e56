#pragma once
/// \file
/// Figure texts as LaTeX: the Pango markup every label is written in ("<i>x</i><sub>P</sub>(0)")
/// turned into LaTeX that any document typesets with its own fonts ("$x_{\mathrm{P}}(0)$"),
/// needing nothing beyond LaTeX itself (\mathrm, \mathcal, \boldmath, \textbf).

#include <string>
#include <string_view>

namespace tptdg::render {

/// LaTeX for Pango markup: italic letters, sub- and superscripts and mathematical symbols
/// (−, ∈, ℛ, γ, †, ×, ...) become math, an upright subscript \mathrm, bold italic \boldmath,
/// other text stays text with TeX's special characters escaped. Throws tptdg::Error naming a
/// character that has no LaTeX form here (U+XXXX) and the fix (a `latex:` label in the style).
std::string markup_to_latex(std::string_view markup);

/// Throws tptdg::Error naming `what` when `latex` has unbalanced braces (an unescaped '}' with no
/// '{' open, or a '{' never closed) or an odd number of unescaped '$'.
void check_latex_text(std::string_view latex, const std::string& what);

}  // namespace tptdg::render
