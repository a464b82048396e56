#include <filesystem>
#include <sstream>

#include "figure_build.hpp"
#include "latex_figures.hpp"
#include "game_animation.hpp"
#include "game_panel.hpp"
#include "paper_figures.hpp"
#include "run.hpp"
#include "scenario_options.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/animation.hpp"
#include "tptdg/render/atomic_output.hpp"
#include "tptdg/format.hpp"

namespace tptdg::cli {
namespace {

// The four single-panel figures of the paper as MP4 animations.
void animate_paper(const std::string& dir, const std::string& style_name, std::ostream& out) {
  const render::Style style = render::find_style(style_name, figures::game_roles());
  figures::PlayCache cache;
  for (const figures::FigureJob& job : figures::paper_figure_jobs(style_name, {"mp4"})) {
    if (job.panels.size() != 1) continue;
    const auto play = cache.get(job.panels.front().scenario);
    const figures::FrameClock clock = figures::make_frame_clock(play->simulation, {});
    const figures::GameAnimation animation(play, style, clock, figures::default_layers(), 1280, 720);
    render::AnimationSpec spec;
    spec.output = (std::filesystem::path(dir) / job.outputs.front()).string();
    spec.width = 1280;
    spec.height = 720;
    spec.frame_count = clock.frames;
    spec.hold_seconds = 1.0;
    render::export_animation(spec, [&](int i, render::Image& frame) { animation.draw(i, frame); });
    out << "wrote: " << spec.output << " (" << clock.frames << " frames)\n";
  }
}

}  // namespace

int paper_command(int argc, char** argv, std::ostream& out) {
  cxxopts::Options options("tptdg-figure paper",
                           "Regenerates the paper's Figures 1(a), 1(b), 2(a), 2(b) and the two-panel Figures 1 "
                           "and 2 (Lee & Bakolas), each as PNG, SVG and PDF (or EPS, PGF and TikZ for LaTeX).");
  options.add_options()
      ("o,output", "output directory (created if missing)", cxxopts::value<std::string>())
      ("style", "paper, slides, web, or a style file", cxxopts::value<std::string>()->default_value("paper"))
      ("preset", "a venue preset (ieee-double, beamer-16x9, ...: templates/presets.yaml) instead of the column size",
       cxxopts::value<std::string>())
      ("formats", "comma-separated: png, svg, pdf, eps, pgf, tikz", cxxopts::value<std::string>()->default_value("png,svg,pdf"))
      ("latex", "also write DIR/figures.tex, one LaTeX figure environment per figure (its caption, \\label{fig:NAME}) "
                "to \\input in a document; the figures are then drawn without their captions")
      ("j,jobs", "figures rendered in parallel", cxxopts::value<std::string>()->default_value("2"))
      ("force", "rebuild figures even when nothing they depend on changed")
      ("animate", "instead, animate the four scenarios: DIR/fig1a.mp4 ... fig2b.mp4 (1280x720, 30 fps)")
      ("h,help", "show this help");
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  if (!args.count("output")) throw Error("no output directory: pass -o DIR");
  std::vector<std::string> formats;
  std::stringstream list(args["formats"].as<std::string>());
  for (std::string f; std::getline(list, f, ',');) {
    if (f != "png" && f != "svg" && f != "pdf" && f != "eps" && f != "pgf" && f != "tikz") {
      throw Error("unknown format " + quote_input(f) + " in --formats; use png, svg, pdf, eps, pgf, tikz");
    }
    formats.push_back(f);
  }
  if (formats.empty()) throw Error("--formats is empty; use png, svg, pdf, eps, pgf, tikz");
  const bool latex = args.count("latex") > 0;
  if (latex && args.count("animate")) throw Error("--latex applies to the figures, not to --animate");
  std::vector<figures::FigureJob> jobs = figures::paper_figure_jobs(args["style"].as<std::string>(), formats);
  if (latex) figures::latex_figure_file(jobs.front());  // fails before any work if no format is includable
  if (args.count("preset")) {
    if (args.count("animate")) throw Error("--preset applies to the figures, not to --animate");
    for (figures::FigureJob& job : jobs) {
      job.preset = args["preset"].as<std::string>();
      job.size.clear();
    }
    figures::find_figure_style(jobs.front().style, "", jobs.front().preset);  // an unknown preset fails here
  }
  const std::string dir = args["output"].as<std::string>();
  figures::OutputDirectory output_dir(dir);
  if (args.count("animate")) {
    animate_paper(dir, args.count("style") ? args["style"].as<std::string>() : "slides", out);
    output_dir.keep();
    return k_exit_ok;
  }
  figures::BuildOptions build;
  build.jobs = figures::parse_jobs(args["jobs"].as<std::string>());
  build.output_dir = dir;
  build.force = args.count("force") > 0;
  const std::string tex = latex ? figures::move_captions_to_latex(jobs) : "";
  const figures::BuildReport report = figures::build_figures(jobs, build);
  const std::string tex_path = (std::filesystem::path(dir) / "figures.tex").string();
  if (latex) render::write_file_atomically(tex_path, tex);
  output_dir.keep();
  for (const auto& line : report.lines) out << line << "\n";
  if (latex) out << "wrote: " << tex_path << "\n";
  return k_exit_ok;
}

}  // namespace tptdg::cli
