#include "figure_options.hpp"
#include "game3d_animation.hpp"
#include "game_animation.hpp"
#include "game_panel.hpp"
#include "orbit_animation.hpp"
#include "team_animation.hpp"
#include "run.hpp"
#include "scenario_options.hpp"
#include "tptdg/error.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/parse.hpp"
#include "tptdg/render/animation.hpp"

namespace tptdg::cli {
namespace {

// A number flag given on the command line (count() ignores defaults).
std::optional<double> given_number(const cxxopts::ParseResult& args, const char* name) {
  if (!args.count(name)) return std::nullopt;
  return parse_number_argument(args[name].as<std::string>(), std::string("--") + name);
}

// A number flag with a default value.
double number(const cxxopts::ParseResult& args, const char* name) {
  return parse_number_argument(args[name].as<std::string>(), std::string("--") + name);
}

}  // namespace

int animate_command(int argc, char** argv, std::ostream& out) {
  cxxopts::Options options("tptdg-figure animate",
                           "Animates a simulated game headless: MP4 (H.264), GIF, or a directory of PNG frames "
                           "(by -o). Every frame recomputes the Apollonius circle, the barrier curve and the "
                           "capture or attack point for the current positions.");
  add_scenario_options(options);
  add_simulation_options(options);
  options.add_options("animation")
      ("o,output", "OUT.mp4, OUT.gif, or a directory (ending in /) for PNG frames", cxxopts::value<std::string>())
      ("fps", "frames per second", cxxopts::value<std::string>()->default_value("30"))
      ("duration", "seconds of video for the whole game (default: --speed 1)", cxxopts::value<std::string>())
      ("speed", "game time per second of video", cxxopts::value<std::string>())
      ("hold", "seconds to hold the last frame", cxxopts::value<std::string>()->default_value("1"))
      ("width", "frame width in pixels (even for MP4)", cxxopts::value<std::string>()->default_value("1280"))
      ("height", "frame height in pixels (even for MP4)", cxxopts::value<std::string>()->default_value("720"))
      ("style", "slides, web, paper, or a style file", cxxopts::value<std::string>()->default_value("slides"))
      ("what", "layers to draw (as for render)", cxxopts::value<std::string>()->default_value("all"))
      ("view", "plane (the game played out), or landscape or tube with --orbit",
       cxxopts::value<std::string>()->default_value("plane"))
      ("orbit", "3-D views: one full turn of the camera (default 8 s); a 3-D scenario: while the game plays")
      ("elevation", "3-D views: camera elevation in degrees", cxxopts::value<std::string>())
      ("grid", "landscape: value grid size", cxxopts::value<std::string>()->default_value("200"))
      ("quiet", "no progress bar")
      ("verbose", "details: codec, size, rate, timings");
  add_bounds_option(options, "animation");
  add_team_figure_options(options, "animation", false);
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  if (!args.count("output")) throw Error("no output: pass -o OUT.mp4, OUT.gif or a directory ending in /");

  render::AnimationSpec spec;
  spec.output = args["output"].as<std::string>();
  spec.width = pixels(args, "width");
  spec.height = pixels(args, "height");
  figures::AnimationTiming timing;
  timing.fps = number(args, "fps");
  timing.duration = given_number(args, "duration");
  timing.speed = given_number(args, "speed");
  spec.fps = timing.fps;
  spec.hold_seconds = number(args, "hold");
  spec.frame_count = 1;
  render::check_animation_spec(spec);  // extension, sizes, fps, hold, directory: before any work
  if (timing.duration) limits::check(limits::animation_seconds, *timing.duration, "--duration", "a shorter video");

  render::AnimationOptions run;
  run.quiet = args.count("quiet") > 0;
  run.verbose = args.count("verbose") > 0;
  // One x264 thread: drawing already keeps the other core busy, and a second encoder thread
  // costs ~20 MB more at 720p for little gain in wall time here.
  run.encoder.threads = 1;
  // Interrupted and EncodeError reach run(): 128 + signal, and 1.
  const auto encode = [&](const render::DrawFrame& draw) { render::export_animation(spec, draw, run); };

  const Scenario scenario = scenario_from(args, Scenario::EvaderPosition::required, Teams::allowed);
  if (scenario.dimension() == 3) {
    // The game in space: the simulated play, the barrier surface recomputed each frame (game3d_animation.hpp).
    for (const char* flag : {"view", "what", "grid", "bounds"}) {
      if (!args.count(flag)) continue;
      const std::string given = std::string("--") + flag + (std::string(flag) == "view" ? " " + args["view"].as<std::string>() : "");
      throw Error(given + " applies to 2-D scenarios; a 3-D scenario (a sphere, an ellipsoid or an h(x, y, z) target) is played in space: "
                          "leave it out");
    }
    const render::Style style = render::find_style(args["style"].as<std::string>(), figures::game_roles());
    figures::Game3dData data = figures::compute_game3d(scenario);
    print_warnings("animate", data.target->warnings());
    print_warnings("animate", data.solution.warnings);
    const figures::FrameClock clock = figures::game3d_frame_clock(data, timing);
    spec.frame_count = clock.frames;
    figures::Game3dAnimation animation(std::move(data), style, clock, spec.width, spec.height, args.count("orbit") > 0,
                                       given_number(args, "elevation"));
    encode([&](int i, render::Image& frame) { animation.draw(i, frame); });
    return k_exit_ok;
  }
  const std::string view = args["view"].as<std::string>();
  std::optional<figures::View3d> view3d;
  if (view != "plane") view3d = figures::parse_view3d(view);
  if (view3d && !args.count("orbit")) throw Error("--view " + view + " animates a turning camera: add --orbit");
  if (!view3d && args.count("orbit")) throw Error("--orbit turns the camera of a 3-D view: add --view landscape or tube");
  if (view3d && timing.speed) throw Error("--speed applies to --view plane; an orbit takes --duration (one turn)");
  const std::optional<render::Rect> bounds = bounds_from(args);
  if (view3d && bounds) throw Error("--bounds applies to --view plane; an orbit frames the whole view");

  figures::TeamFigureOptions team;
  apply_team_figure_flags(args, scenario, team);
  const render::Style style = render::find_style(args["style"].as<std::string>(), figures::game_roles());
  const figures::Layers layers = figures::parse_layers(args["what"].as<std::string>());
  if (scenario.is_team()) {
    if (view3d) throw Error("--view " + view + " animates a two-player game; a team scenario is animated in the plane");
    auto play = std::make_shared<const figures::TeamGamePlay>(figures::play_team(scenario, scenario.target->build(), team));
    print_warnings("animate", play->target->warnings());
    const figures::FrameClock clock = figures::make_frame_clock(
        play->result.t_final, timing, "nothing to animate: the team play ends at t = 0 (every evader starts inside the target)");
    spec.frame_count = clock.frames;
    const figures::TeamAnimation animation(play, style, clock, layers, spec.width, spec.height, bounds);
    encode([&](int i, render::Image& frame) { animation.draw(i, frame); });
    return k_exit_ok;
  }
  auto play = std::make_shared<const figures::GamePlay>(figures::play(scenario));
  print_warnings("animate", play->target->warnings());
  if (view3d) {
    const double frames = std::max(2.0, std::round(timing.duration.value_or(8.0) * timing.fps));
    limits::check(limits::animation_frames, frames, "orbit frames", "lower --fps or --duration");
    spec.frame_count = static_cast<int>(frames);
    figures::OrbitAnimation orbit(*view3d, *play, style, spec.frame_count, spec.width, spec.height,
                                  given_number(args, "elevation"),
                                  parse_whole_argument(args["grid"].as<std::string>(), "--grid", figures::k_landscape_min_grid,
                                                       figures::k_landscape_max_grid));
    encode([&](int i, render::Image& frame) { orbit.draw(i, frame); });
    return k_exit_ok;
  }
  const figures::FrameClock clock = figures::make_frame_clock(play->simulation, timing);
  spec.frame_count = clock.frames;
  const figures::GameAnimation animation(play, style, clock, layers, spec.width, spec.height, bounds);
  encode([&](int i, render::Image& frame) { animation.draw(i, frame); });
  return k_exit_ok;
}

}  // namespace tptdg::cli
