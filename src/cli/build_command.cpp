#include <filesystem>
#include <optional>

#include "figure_build.hpp"
#include "latex_figures.hpp"
#include "manifest.hpp"
#include "run.hpp"
#include "scenario_options.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/atomic_output.hpp"

namespace tptdg::cli {

int build_command(int argc, char** argv, std::ostream& out) {
  cxxopts::Options options("tptdg-figure build",
                           "Renders every figure a manifest lists, skipping those whose inputs and tool have not "
                           "changed; --check instead fails, naming each figure whose committed files differ from "
                           "what the current code renders.");
  options.positional_help("MANIFEST.yaml");
  options.add_options()
      ("manifest", "the figure manifest (YAML)", cxxopts::value<std::string>())
      ("j,jobs", "figures rendered in parallel", cxxopts::value<std::string>()->default_value("1"))
      ("shard", "build only shard K of N (K/N, 1-based), for CI jobs in parallel", cxxopts::value<std::string>())
      ("check", "render to a temporary place and compare with the committed files (PNG: pixel tolerance; SVG "
                "and PDF: exact); exit 1 if any is stale")
      ("force", "rebuild even figures whose fingerprint is unchanged")
      ("latex", "also write OUTPUT_DIR/figures.tex, one LaTeX figure environment per figure (its caption, "
                "\\label{fig:NAME}); the figures are then drawn without their captions")
      ("h,help", "show this help");
  options.parse_positional({"manifest"});
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  if (!args.count("manifest")) throw Error("no manifest: pass MANIFEST.yaml, e.g. examples/paper.manifest.yaml");
  figures::BuildOptions build;
  build.jobs = figures::parse_jobs(args["jobs"].as<std::string>());
  if (args.count("shard")) std::tie(build.shard_index, build.shard_count) = figures::parse_shard(args["shard"].as<std::string>());
  build.check = args.count("check") > 0;
  build.force = args.count("force") > 0;
  const bool latex = args.count("latex") > 0;
  if (latex && build.check) throw Error("--latex writes figures.tex; run it without --check");
  figures::Manifest manifest = figures::load_manifest(args["manifest"].as<std::string>());
  build.output_dir = manifest.output_dir;
  if (latex) {
    for (const figures::FigureJob& job : manifest.figures) figures::latex_figure_file(job);  // before any work
  }
  std::optional<figures::OutputDirectory> output_dir;
  if (!build.check) output_dir.emplace(build.output_dir);
  const std::string tex = latex ? figures::move_captions_to_latex(manifest.figures) : "";
  const figures::BuildReport report = figures::build_figures(manifest.figures, build);
  const std::string tex_path = (std::filesystem::path(build.output_dir) / "figures.tex").string();
  if (latex) render::write_file_atomically(tex_path, tex);
  if (output_dir) output_dir->keep();
  for (const auto& line : report.lines) out << line << "\n";
  if (latex) out << "wrote: " << tex_path << "\n";
  if (build.check && report.stale > 0) {
    out << report.stale << " stale figure(s): rebuild with tptdg-figure build " << args["manifest"].as<std::string>()
        << " and commit the result\n";
    return k_exit_failure;
  }
  return k_exit_ok;
}

}  // namespace tptdg::cli
