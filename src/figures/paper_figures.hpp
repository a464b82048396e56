#pragma once
// The paper's Figures 1 and 2 (Lee & Bakolas, Section V) as figure jobs.

#include <string>
#include <vector>

#include "figure_job.hpp"

namespace tptdg::figures {

/// The paper's common state: target h = x^4 + x^2 y^2 - 2 x y^2 - 2 y^3 + y^4, xP0 = (1, -0.5),
/// xE0 = (3, 1), vP = 1, vE = 0.7: in the capture set (B = 0.140).
Scenario paper_capture_scenario();
/// The paper gives no attack-set state for Figure 2; this one moves the evader to (2.5, 1),
/// B = -0.305 (docs/math.md), and says so in the caption.
Scenario paper_attack_scenario();

/// Figure 2(b)'s evader runs straight to this point on the target's boundary.
inline constexpr const char* k_figure_2b_evader = "straight:0.75,0.44";

/// Jobs for Figures 1(a), 1(b), 2(a), 2(b) and the two-panel Figures 1 and 2, each written as
/// <name>.<format> for every format in `formats` (png, svg, pdf, pgf, tikz).
std::vector<FigureJob> paper_figure_jobs(const std::string& style, const std::vector<std::string>& formats);

}  // namespace tptdg::figures
