#include "paper_figures.hpp"

namespace tptdg::figures {
namespace {

Scenario paper_scenario(const Vec2& evader, const std::string& title) {
  Scenario s;
  s.source = "the paper";
  s.title = title;
  s.target = TargetSpec{};
  s.target->expression = "x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4";
  s.target->accept_non_convex = true;  // as the examples: the lobe at (0, 0) is known
  s.pursuer = {Vec2(1.0, -0.5), 1.0, "optimal"};
  s.evader = {evader, 0.7, "optimal"};
  s.simulation.dt = 1e-3;
  s.simulation.t_max = 20.0;
  return s;
}

Scenario with_strategies(Scenario s, const std::string& pursuer, const std::string& evader) {
  s.pursuer.strategy = pursuer;
  s.evader.strategy = evader;
  return s;
}

std::vector<std::string> outputs(const std::string& name, const std::vector<std::string>& formats) {
  std::vector<std::string> out;
  for (const auto& f : formats) out.push_back(name + "." + f);
  return out;
}

}  // namespace

Scenario paper_capture_scenario() { return paper_scenario({3.0, 1.0}, "Paper scenario, capture set"); }

Scenario paper_attack_scenario() {
  return paper_scenario({2.5, 1.0}, "Paper target, attack set (evader at (2.5, 1))");
}

std::vector<FigureJob> paper_figure_jobs(const std::string& style, const std::vector<std::string>& formats) {
  const PanelJob a1{paper_capture_scenario(), "(a) Optimal play"};
  const PanelJob b1{with_strategies(paper_capture_scenario(), "pure-pursuit", "optimal"), "(b) Nonoptimal play by pursuer"};
  const PanelJob a2{paper_attack_scenario(), "(a) Optimal play"};
  const PanelJob b2{with_strategies(paper_attack_scenario(), "optimal", k_figure_2b_evader), "(b) Nonoptimal play by evader"};

  std::vector<FigureJob> jobs;
  const auto single = [&](const std::string& name, const PanelJob& p) {
    FigureJob j;
    j.name = name;
    j.panels = {{p.scenario, ""}};
    j.style = style;
    j.size = "column";
    j.outputs = outputs(name, formats);
    jobs.push_back(std::move(j));
  };
  single("fig1a", a1);
  single("fig1b", b1);
  single("fig2a", a2);
  single("fig2b", b2);
  const auto composite = [&](const std::string& name, const PanelJob& a, const PanelJob& b, const std::string& caption) {
    FigureJob j;
    j.name = name;
    j.panels = {a, b};
    j.style = style;
    j.size = "column";
    j.caption = caption;
    j.outputs = outputs(name, formats);
    jobs.push_back(std::move(j));
  };
  composite("fig1", a1, b1,
            "Fig. 1. Two different outcomes of TPTDGs with <b><i>x</i></b><sub>0</sub> ∈ ℛ<sub>c</sub>: "
            "<i>x</i><sub>P</sub>(0) = (1, −0.5), <i>x</i><sub>E</sub>(0) = (3, 1), <i>v</i><sub>P</sub> = 1, "
            "<i>v</i><sub>E</sub> = 0.7 (γ = 0.7). (a) Both players optimal: capture at <i>x</i>*. "
            "(b) The pursuer plays pure pursuit: the state crosses the barrier and the evader reaches the target.");
  composite("fig2", a2, b2,
            "Fig. 2. Two different outcomes of TPTDGs with <b><i>x</i></b><sub>0</sub> ∈ ℛ<sub>a</sub>: "
            "<i>x</i><sub>P</sub>(0) = (1, −0.5), <i>x</i><sub>E</sub>(0) = (2.5, 1), "
            "<i>v</i><sub>P</sub> = 1, <i>v</i><sub>E</sub> = 0.7 (γ = 0.7). (a) Both players optimal: "
            "the evader reaches <i>x</i><sup>†</sup>. (b) The evader runs straight to (0.75, 0.44) on the boundary: "
            "the state retreats into the capture set and the evader is captured.");
  return jobs;
}

}  // namespace tptdg::figures
