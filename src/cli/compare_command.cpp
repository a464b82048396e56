// tptdg-figure compare: another tool's value array on a lattice (hj_reachability, OptimizedDP,
// helperOC exports), scored node by node against the exact winner, with the distance of its wrong
// nodes and of its zero level to the exact barrier; -o draws the wrong nodes over the barrier.

#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include "compare_figure.hpp"
#include "compare_json.hpp"
#include "figure_settings.hpp"
#include "game_panel.hpp"
#include "run.hpp"
#include "scenario_options.hpp"
#include "text_table.hpp"
#include "tptdg/barrier_curve.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/grid/compare.hpp"
#include "tptdg/parse.hpp"
#include "tptdg/render/cairo_canvas.hpp"

namespace tptdg::cli {
namespace {

// Wrong nodes listed by the text output (the JSON lists grid::k_listed_wrong_nodes).
constexpr std::size_t k_text_wrong_nodes = 10;

std::string index_text(const std::vector<std::uint64_t>& index) {
  std::string out = "[";
  for (std::size_t a = 0; a < index.size(); ++a) out += (a ? ", " : "") + std::to_string(index[a]);
  return out + "]";
}

std::string state_text(const std::vector<double>& state) {
  std::string out = "(";
  for (std::size_t a = 0; a < state.size(); ++a) out += (a ? ", " : "") + format_number(state[a], 6);
  return out + ")";
}

void print_text(std::ostream& out, const grid::Comparison& c, const grid::Lattice& l, grid::Sign sign) {
  TextTable t;
  std::string shape;
  for (const auto s : l.shape) shape += (shape.empty() ? "" : " x ") + std::to_string(s);
  t.row("lattice", std::string("--over ") + grid::to_string(l.over) + ", " + shape + " = " + std::to_string(c.nodes) + " nodes");
  t.row("sign", grid::to_string(sign));
  t.row("wrong winner", std::to_string(c.wrong) + " nodes, share " + format_number(c.wrong_share, 6));
  t.row("max cells from barrier", format_number(c.max_cells_from_barrier, 4));
  for (const auto& b : c.histogram) {
    t.row("  [" + format_shortest(b.from) + ", " + format_shortest(b.to) + ") cells", std::to_string(b.count));
  }
  if (c.zero_level) {
    const auto& z = *c.zero_level;
    t.row("zero level from barrier", "max " + format_number(z.max_distance, 4) + " (" + format_number(z.max_cells, 4) +
                                         " cells), mean " + format_number(z.mean_distance, 4) + " (" +
                                         format_number(z.mean_cells, 4) + " cells), " + std::to_string(z.samples) +
                                         " curve points");
  } else {
    t.row("zero level from barrier", "not measured");
  }
  if (!c.zero_level_note.empty()) t.row("  note", c.zero_level_note);
  for (std::size_t i = 0; i < std::min(k_text_wrong_nodes, c.first_wrong.size()); ++i) {
    const auto& w = c.first_wrong[i];
    t.row(i == 0 ? "first wrong nodes" : "", index_text(w.index) + " at " + state_text(w.coordinates) + ": value " +
                                                 format_number(w.value, 4) + ", B " + format_number(w.barrier, 4) + ", " +
                                                 format_number(w.cells_from_barrier, 3) + " cells");
  }
  t.print(out);
}

std::string figure_caption(const grid::Comparison& c, const grid::Lattice& l, const Vec2& pursuer) {
  std::string out = std::to_string(c.wrong) + " of " + std::to_string(c.nodes) + " nodes (" +
                    format_number(100.0 * c.wrong_share, 3) + "%) name the wrong winner, at most " +
                    format_number(c.max_cells_from_barrier, 3) + " cells from the exact barrier";
  if (c.zero_level) {
    out += "; the values' zero level lies at most " + format_number(c.zero_level->max_cells, 3) + " cells (mean " +
           format_number(c.zero_level->mean_cells, 3) + ") from it";
  }
  if (l.over == grid::Over::state) out += ". Counted over all states; shown: the slice at the pursuer " + format_shortest_point(pursuer);
  return figures::with_minus_signs(out + ".");
}

}  // namespace

int compare_command(int argc, char** argv, std::ostream& out) {
  cxxopts::Options options("tptdg-figure compare",
                           "Scores another tool's value array on a lattice (grid's lattice: nodes linspace(min, max, N) "
                           "per axis, C order [x, y] or [xP, yP, xE, yE]) against the exact winner at every node and "
                           "the exact barrier curve.");
  add_scenario_options(options);
  options.add_options("compare")
      ("values", "the other tool's array: .npy, .h5 (dataset \"values\" or the only one), .mat (v5 or v7.3)",
       cxxopts::value<std::string>())
      ("over", "evader (the pursuer fixed at its start) or state (both players over the box)",
       cxxopts::value<std::string>()->default_value("evader"))
      ("box", "XMIN,YMIN,XMAX,YMAX: the box the array's nodes span", cxxopts::value<std::string>())
      ("shape", "N1,N2 (evader) or N1,N2,N3,N4 (state): the array's nodes per axis", cxxopts::value<std::string>())
      ("sign", "pursuer-positive (value > 0: the pursuer wins) or evader-positive (value < 0: the pursuer wins)",
       cxxopts::value<std::string>()->default_value("pursuer-positive"))
      ("format", "text or json", cxxopts::value<std::string>()->default_value("text"))
      ("o,output", "also draw the wrong nodes over the exact barrier: .png, .svg or .pdf (--over state: the slice at "
                   "the scenario's pursuer, which must be a lattice node)", cxxopts::value<std::string>())
      ("threads", "threads (default: all cores)", cxxopts::value<std::string>());
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  const std::string format = format_from(args, {"text", "json"});
  if (!args.count("values")) throw Error("no --values: pass the other tool's array, FILE.npy, FILE.h5 or FILE.mat");
  if (!args.count("box")) throw Error("no --box: pass XMIN,YMIN,XMAX,YMAX, the box the array's nodes span");
  if (!args.count("shape")) throw Error("no --shape: pass N1,N2 (--over evader) or N1,N2,N3,N4 (--over state)");
  std::string figure_path;
  if (args.count("output")) {
    figure_path = args["output"].as<std::string>();
    const auto f = render::format_from_path(figure_path);
    if (f != render::OutputFormat::png && f != render::OutputFormat::svg && f != render::OutputFormat::pdf) {
      throw Error("-o " + quote_input(figure_path) + ": compare draws .png, .svg or .pdf");
    }
  }
  grid::Lattice lattice;
  lattice.over = grid::parse_over(args["over"].as<std::string>());
  lattice.box = grid::parse_box(args["box"].as<std::string>());
  lattice.shape = grid::parse_shape(args["shape"].as<std::string>());
  grid::validate(lattice);
  const grid::Sign sign = grid::parse_sign(args["sign"].as<std::string>());
  const int threads =
      args.count("threads") ? parse_whole_argument(args["threads"].as<std::string>(), "--threads", 1, 1024) : 0;
  const Scenario sc = scenario_from(args, Scenario::EvaderPosition::not_needed);
  validate_speeds(sc.speeds());
  const auto target = sc.target->build();
  print_warnings("compare", target->warnings());
  const Vec2 pursuer = *sc.pursuer.position;

  // The nodes the figure shows: the evader plane, or the slice at the pursuer.
  std::uint64_t plane_first = 0;
  std::uint64_t plane_end = lattice.node_count();
  if (!figure_path.empty() && lattice.over == grid::Over::state) {
    const auto slice = grid::pursuer_slice(lattice, pursuer);
    if (!slice) {
      throw Error("-o with --over state draws the slice at the scenario's pursuer " + format_shortest_point(pursuer) +
                  ", which is no lattice node; move the pursuer onto a node or drop -o");
    }
    plane_first = *slice;
    plane_end = *slice + lattice.shape[2] * lattice.shape[3];
  }
  const render::Style style = figure_path.empty() ? render::Style{} : figures::find_figure_style("paper", "", "");

  const auto reader = grid::open_grid_reader(args["values"].as<std::string>());
  std::vector<Vec2> wrongly_pursuer, wrongly_evader;
  std::function<void(std::uint64_t, double)> on_wrong;
  if (!figure_path.empty()) {
    on_wrong = [&](std::uint64_t flat, double b) {
      if (flat < plane_first || flat >= plane_end) return;
      (b > 0.0 ? wrongly_evader : wrongly_pursuer).push_back(lattice.state_at(flat, pursuer).evader);
    };
  }
  const grid::CompareProblem problem{*target, lattice, pursuer, sc.speeds().gamma(), sign,
                                     quote_input(args["values"].as<std::string>())};
  const grid::Comparison c =
      grid::compare_values(problem, *reader, threads, on_wrong);

  if (!figure_path.empty()) {
    const render::Rect box{{lattice.box[0], lattice.box[1]}, {lattice.box[2], lattice.box[3]}};
    const figures::CompareFigureData data{*target, pursuer, barrier_curve(*target, pursuer, sc.speeds().gamma(), 400),
                                          box, std::move(wrongly_pursuer), std::move(wrongly_evader), figure_caption(c, lattice, pursuer)};
    render::render_file(figures::compare_figure(data, style), style, figure_path);
  }
  if (format == "json") {
    Json j = json_document("compare", sc);
    j["values"] = args["values"].as<std::string>();
    j.update(compare_json(c, lattice, sign));
    j["warnings"] = target->warnings();
    write_json(out, j);
  } else {
    print_text(out, c, lattice, sign);
    if (!figure_path.empty()) out << "wrote: " << figure_path << "\n";
  }
  return k_exit_ok;
}

}  // namespace tptdg::cli
