#include "figure_options.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include "tptdg/error.hpp"
#include "tptdg/parse.hpp"
#include "tptdg/render/image.hpp"

namespace tptdg::cli {

int pixels(const cxxopts::ParseResult& args, const char* name) {
  return parse_whole_argument(args[name].as<std::string>(), std::string("--") + name, 1, render::k_max_image_side);
}

void add_figure_options(cxxopts::Options& options) {
  options.add_options("figure")
      ("style", "paper, slides, web, or a style file (YAML)", cxxopts::value<std::string>())
      ("size", "a size of the style (paper: subfigure, column, wide)", cxxopts::value<std::string>())
      ("preset", "a venue's width and type sizes over the style, its curves dashed for greyscale print, e.g. "
                 "ieee-column, ieee-double, beamer-16x9 (templates/presets.yaml lists them all)",
       cxxopts::value<std::string>())
      ("width", "width in pixels (PNG); with --height fixes the aspect", cxxopts::value<std::string>())
      ("height", "height in pixels (PNG)", cxxopts::value<std::string>())
      ("dpi", "raster resolution (default: the style's)", cxxopts::value<std::string>())
      ("what", "layers to draw: all, or a list of " + figures::layer_names() + " ('-x' removes x)",
       cxxopts::value<std::string>())
      ("title", "panel title (Pango markup)", cxxopts::value<std::string>())
      ("caption", "figure caption (Pango markup; default: a line stating the scenario; none: no caption)",
       cxxopts::value<std::string>())
      ("legend", "legend position: automatic, none, upper_right, ..., outside_below",
       cxxopts::value<std::string>());
  add_bounds_option(options, "figure");
}

void add_bounds_option(cxxopts::Options& options, const std::string& group) {
  options.add_options(group)("bounds", "world rectangle to show, XMIN,YMIN,XMAX,YMAX (default: fit everything)",
                             cxxopts::value<std::string>());
}

std::optional<render::Rect> bounds_from(const cxxopts::ParseResult& args) {
  if (!args.count("bounds")) return std::nullopt;
  const std::string text = args["bounds"].as<std::string>();
  std::vector<double> v;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) {
    try {
      v.push_back(parse_number_argument(item, "--bounds"));
    } catch (const Error&) {
      v.clear();
      break;
    }
  }
  if (v.size() != 4 || text.back() == ',') {
    throw Error("--bounds '" + text + "': expected XMIN,YMIN,XMAX,YMAX, four finite numbers, e.g. -1,-1.5,5,3");
  }
  if (!(v[0] < v[2] && v[1] < v[3])) {
    throw Error("--bounds '" + text + "': the rectangle is empty; give XMIN < XMAX and YMIN < YMAX");
  }
  return render::Rect::from_corners({v[0], v[1]}, {v[2], v[3]});
}

void apply_figure_flags(const cxxopts::ParseResult& args, figures::FigureSettings& s) {
  const auto given = [&](const char* name) { return args.count(name) > 0; };
  if (given("style")) s.style = args["style"].as<std::string>();
  if (given("size")) s.size = args["size"].as<std::string>();
  if (given("preset")) s.preset = args["preset"].as<std::string>();
  if (given("width")) s.output.width_px = pixels(args, "width");
  if (given("height")) s.output.height_px = pixels(args, "height");
  if (given("dpi")) {
    const double dpi = parse_number_argument(args["dpi"].as<std::string>(), "--dpi");
    if (!(dpi > 0 && dpi <= 9600)) throw Error("--dpi " + args["dpi"].as<std::string>() + ": use 1 to 9600");
    s.output.dpi = dpi;
  }
  if (given("what")) s.layers = figures::parse_layers(args["what"].as<std::string>());
  if (given("title")) s.title = args["title"].as<std::string>();
  if (given("caption")) s.caption = figures::caption_text(args["caption"].as<std::string>());
  if (given("legend")) s.legend = figures::parse_legend_position(args["legend"].as<std::string>());
  if (given("bounds")) s.bounds = bounds_from(args);
}

void add_team_figure_options(cxxopts::Options& options, const std::string& group, bool region_speed) {
  options.add_options(group)("max-group", "team scenarios: pursuers per group of the assignment drawn, at most (>= 1; default 2)",
                             cxxopts::value<std::string>());
  if (!region_speed) return;
  options.add_options(group)
      ("region-speed", "team scenarios: the evader speed whose winning region B_all = 0 is drawn (default: the "
                       "fastest evader's; below every pursuer's)",
       cxxopts::value<std::string>());
}

void apply_team_figure_flags(const cxxopts::ParseResult& args, const Scenario& scenario, figures::TeamFigureOptions& team) {
  for (const char* flag : {"max-group", "region-speed"}) {
    if (args.count(flag) && !scenario.is_team()) {
      throw Error(std::string("--") + flag + " applies to team scenarios (pursuers: and evaders: lists, or --pursuer and "
                  "--evader repeated); drop it for a two-player game");
    }
  }
  if (args.count("max-group")) team.max_group = parse_whole_argument(args["max-group"].as<std::string>(), "--max-group", 1, 64);
  if (args.count("region-speed")) {
    team.region_speed = parse_number_argument(args["region-speed"].as<std::string>(), "--region-speed");
  }
}

}  // namespace tptdg::cli
