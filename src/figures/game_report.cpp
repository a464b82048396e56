#include "game_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>
#include <utility>

#include "game3d_animation.hpp"
#include "game_animation.hpp"
#include "game_panel.hpp"
#include "landscape.hpp"
#include "team_animation.hpp"
#include "tptdg/format.hpp"
#include "tptdg/render/animation.hpp"
#include "tptdg/render/cairo_canvas.hpp"

namespace tptdg::figures {
namespace {

namespace fs = std::filesystem;

// Image pixels per CSS pixel of the landscape PNG: sharp in print; at most so many pixels wide
// (a slides-sized figure is 1280 CSS px wide already).
constexpr double k_landscape_pixel_ratio = 3.0;
constexpr int k_landscape_max_width_px = 1200;

std::vector<std::uint8_t> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

std::vector<std::uint8_t> read_bytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string png_bytes(const render::Image& image) {
  // Through a temporary file: the PNG encoder of the canvas writes files.
  static std::atomic<int> counter{0};
  const fs::path p = fs::temp_directory_path() /
                     ("tptdg-report-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".png");
  render::write_png(image, p.string());
  const auto b = read_bytes(p);
  fs::remove(p);
  return {b.begin(), b.end()};
}

// Pango markup as plain text, for the report's captions (HTML text): tags dropped, the
// entities Pango knows decoded.
std::string plain_text(const std::string& markup) {
  static const std::pair<std::string_view, std::string_view> k_entities[] = {
      {"&amp;", "&"}, {"&lt;", "<"}, {"&gt;", ">"}, {"&quot;", "\""}, {"&apos;", "'"}};
  std::string out;
  for (std::size_t i = 0; i < markup.size(); ++i) {
    if (markup[i] == '<') {
      const std::size_t end = markup.find('>', i);
      if (end == std::string::npos) break;
      i = end;
      continue;
    }
    if (markup[i] == '&') {
      bool decoded = false;
      for (const auto& [entity, text] : k_entities) {
        if (markup.compare(i, entity.size(), entity) == 0) {
          out += text;
          i += entity.size() - 1;
          decoded = true;
          break;
        }
      }
      if (decoded) continue;
    }
    out += markup[i];
  }
  return out;
}

// An animation small enough to embed: MP4 bytes and its first frame as poster.
constexpr int k_video_width = 640, k_video_height = 360;

template <class Animation>
render::ReportVideo video_of(Animation& animation, std::string caption, std::string alt) {
  static std::atomic<int> counter{0};
  const fs::path mp4 = fs::temp_directory_path() /
                       ("tptdg-report-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".mp4");
  render::AnimationSpec spec;
  spec.output = mp4.string();
  spec.width = k_video_width;
  spec.height = k_video_height;
  spec.frame_count = animation.frame_count();
  spec.hold_seconds = 1.0;
  render::AnimationOptions quiet;
  quiet.quiet = true;
  quiet.encoder.threads = 1;
  render::export_animation(spec, [&](int i, render::Image& f) { animation.draw(i, f); }, quiet);
  render::ReportVideo v;
  v.mp4 = read_bytes(mp4);
  fs::remove(mp4);
  render::Image poster;
  animation.draw(0, poster);
  v.poster_png = bytes_of(png_bytes(poster));
  v.caption = std::move(caption);
  v.alt = std::move(alt);
  return v;
}

// The animation of the scenario.
render::ReportVideo video_of(const GamePlay& play, const render::Style& style) {
  const auto shared = std::make_shared<const GamePlay>(play);
  const FrameClock clock = make_frame_clock(play.simulation, {});
  // No caption in the frames: the report's own caption is the video's only one.
  const GameAnimation animation(shared, style, clock, default_layers(), k_video_width, k_video_height, std::nullopt, false);
  return video_of(animation, "The game played out: the Apollonius circle and the barrier curve follow the players.",
                  "Animation of the simulated game");
}

// A raster figure (the landscape, the game in space) is shown at the style's physical size, like
// the SVG figure (text as large as in print), in pixels up to k_landscape_pixel_ratio times as fine.
struct RasterSize {
  int width;           ///< pixels
  double pixel_ratio;  ///< image pixels per CSS pixel
};
RasterSize raster_size(const render::Style& style) {
  const double css_px = style.size("").width_pt * 96.0 / 72.0;
  const int width = std::min(k_landscape_max_width_px, static_cast<int>(std::lround(css_px * k_landscape_pixel_ratio)));
  return {width, width / css_px};
}

// The rows a two-player game's section has in the plane and in space: the target and the start,
template <int D>
void add_start_rows(std::vector<render::ReportRow>& p, const TargetSet<D>& target, const GameStateOf<D>& start,
                    const Speeds& speeds, const GameSolutionOf<D>& s) {
  p.push_back({"Target", target.description(), ""});
  for (const auto& w : target.warnings()) p.push_back({"Target check", w, ""});
  p.push_back({"Pursuer start", report_point(start.pursuer), ""});
  p.push_back({"Evader start", report_point(start.evader), ""});
  p.push_back({"Pursuer speed", report_number(speeds.pursuer), "length/time"});
  p.push_back({"Evader speed", report_number(speeds.evader), "length/time"});
  p.push_back({"γ = vE/vP", report_number(s.gamma), ""});
}

// the solution at the start,
template <int D>
void add_solution_rows(std::vector<render::ReportRow>& r, const GameSolutionOf<D>& s) {
  const bool capture = s.game == GameKind::capture;
  r.push_back({"Barrier B", report_number(s.barrier), "length"});
  r.push_back({"Winner", to_string(s.winner), ""});
  r.push_back({"Game", std::string(to_string(s.game)) + " game", ""});
  r.push_back({capture ? "Value Vc" : "Value Va", report_number(s.value), "length"});
  r.push_back({capture ? "Capture point x*" : "Attack point x†", report_point(s.point), ""});
  r.push_back({"Projection of C", report_point(s.projection.point), ""});
  r.push_back({"Apollonius centre C", report_point(s.apollonius.center), ""});
  r.push_back({"Apollonius radius R", report_number(s.apollonius.radius), "length"});
  r.push_back({"Pursuer heading", report_point(s.u_pursuer), ""});
  r.push_back({"Evader heading", report_point(s.u_evader), ""});
  r.push_back({"Time to the terminal point (optimal play)", report_number(s.terminal_time), "time"});
  if (!capture) {
    r.push_back({"Attack solver", std::string(to_string(s.attack.solver)) + ": " + s.attack.status, ""});
  }
}

// and the HJI residual there.
template <class TargetType, int D>
void add_hji_row(std::vector<render::ReportRow>& r, const TargetType& target, const GameStateOf<D>& start,
                 const Speeds& speeds) {
  const HjiCheckOf<D> hji = hji_check(target, start, speeds);
  r.push_back({"HJI residual at the start", format_number(hji.residual, 3), "vP|∇P V| − vE|∇E V|"});
}

std::string group_names(const TeamGamePlay& g, const std::vector<int>& group) {
  std::string out;
  for (const int i : group) out += (out.empty() ? "" : ", ") + g.game.pursuers[i].name;
  return out;
}

}  // namespace

std::string report_number(double v) { return format_number(v, 6); }
std::string report_point(const Vec2& p) { return format_point(p, 6); }
std::string report_point(const Vec3& p) { return format_point<3>(p, 6); }

render::ReportSection report_section(const GamePlay& g, const ReportSettings& settings) {
  const render::Style style = render::find_style(settings.style, game_roles());
  const GameSolution& s = g.solution;
  const SimulationResult& sim = g.simulation;
  render::ReportSection sec;
  sec.heading = g.title.empty() ? g.target->description() : g.title;

  auto& p = sec.parameters.rows;
  add_start_rows(p, *g.target, g.start, g.speeds, s);
  p.push_back({"Pursuer strategy", describe_strategy(g.pursuer_strategy), ""});
  p.push_back({"Evader strategy", describe_strategy(g.evader_strategy), ""});
  p.push_back({"Time step", report_number(g.dt), "time"});
  p.push_back({"Capture radius", report_number(sim.capture_radius), "length"});

  auto& r = sec.solution.rows;
  add_solution_rows(r, s);
  r.push_back({"Simulated outcome", to_string(sim.outcome), ""});
  r.push_back({"End time", report_number(sim.t_final), "time"});
  r.push_back({"Barrier crossing t_s", sim.t_switch ? report_number(*sim.t_switch) : "none", sim.t_switch ? "time" : ""});
  add_hji_row(r, *g.target, g.start, g.speeds);

  // One caption per figure: the report's (HTML) caption; the images carry none.
  render::Figure fig;
  fig.panels.push_back(game_panel(g, style, default_layers()));
  sec.figures.push_back(render::svg_figure(render::render_bytes(fig, style, render::OutputFormat::svg),
                                           "The evader's plane with the pursuer fixed at its start. " +
                                               plain_text(scenario_caption(g)),
                                           "Target, barrier curve, Apollonius circle and trajectories"));
  if (settings.landscape) {
    const LandscapeData data = compute_landscape(g, settings.grid);
    View3dOptions view = landscape_view_defaults();
    view.caption = "";
    const RasterSize size = raster_size(style);
    const render::Image image = render_landscape(data, style, view, size.width, size.width * 3 / 4);
    sec.figures.push_back(render::png_figure(bytes_of(png_bytes(image)),
                                             "The value over the evader's plane (pursuer at its start): +Vc in the "
                                             "capture set, −Va in the attack set; the barrier curve is the zero level.",
                                             "Value landscape", size.pixel_ratio));
  }
  if (settings.video) sec.video = video_of(g, render::find_style("slides", game_roles()));
  return sec;
}

render::ReportSection report_section(const Game3dData& g, const ReportSettings& settings) {
  const render::Style style = render::find_style(settings.style, game_roles());
  const GameSolution3& s = g.solution;
  render::ReportSection sec;
  sec.heading = g.title.empty() ? g.target->description() : g.title;

  auto& p = sec.parameters.rows;
  add_start_rows(p, *g.target, g.start, g.speeds, s);
  p.push_back({"Play", "optimal, both players (the game in space)", ""});

  auto& r = sec.solution.rows;
  add_solution_rows(r, s);
  add_hji_row(r, *g.target, g.start, g.speeds);

  View3dOptions view = game3d_view_defaults();
  view.caption = "";  // the report's caption is the figure's only one
  const RasterSize size = raster_size(style);
  const render::Image image = render_game3d(g, style, view, size.width, size.width * 3 / 4);
  sec.figures.push_back(render::png_figure(bytes_of(png_bytes(image)),
                                           "The game in space with the pursuer fixed at its start: the target, the "
                                           "barrier surface B = 0, the Apollonius sphere and the optimal paths. " +
                                               plain_text(g.caption),
                                           "Target, barrier surface, Apollonius sphere and optimal paths in space",
                                           size.pixel_ratio));
  if (settings.video && !g.pursuer_path.empty()) {
    const FrameClock clock = game3d_frame_clock(g, {});
    Game3dData uncaptioned = g;  // the frames' caption is the data's: none, the report's is the video's only one
    uncaptioned.caption = "";
    Game3dAnimation animation(std::move(uncaptioned), render::find_style("slides", game_roles()), clock, k_video_width,
                              k_video_height, false);
    sec.video = video_of(animation, "Optimal play in space: the barrier surface and the Apollonius sphere follow the players.",
                         "Animation of the game in space");
  }
  return sec;
}

render::ReportSection team_report_section(const TeamGamePlay& g, const ReportSettings& settings) {
  const render::Style style = render::find_style(settings.style, game_roles());
  render::ReportSection sec;
  sec.heading = g.title.empty() ? g.target->description() : g.title;
  auto& p = sec.parameters.rows;
  p.push_back({"Target", g.target->description(), ""});
  for (const auto& w : g.target->warnings()) p.push_back({"Target check", w, ""});
  for (const team::Player& x : g.game.pursuers) {
    p.push_back({"Pursuer " + x.name, "start " + report_point(x.position) + ", speed " + report_number(x.speed), ""});
  }
  for (std::size_t j = 0; j < g.game.evaders.size(); ++j) {
    const team::Player& x = g.game.evaders[j];
    p.push_back({"Evader " + x.name, "start " + report_point(x.position) + ", speed " + report_number(x.speed) + ", " +
                                         describe_strategy(g.evader_strategies[j]), ""});
  }
  p.push_back({"Pursuer strategy", "parallel navigation in a group, pure pursuit when free", ""});
  p.push_back({"Largest group", std::to_string(g.max_group) + " pursuers", ""});
  p.push_back({"Time step", report_number(g.dt), "time"});
  p.push_back({"Capture radius", report_number(g.result.capture_radius), "length"});

  auto& r = sec.solution.rows;
  for (std::size_t j = 0; j < g.game.evaders.size(); ++j) {
    const std::string& name = g.game.evaders[j].name;
    r.push_back({"Team barrier B_all of " + name, report_number(g.solution.team_barrier[j]), "length"});
    const team::Group* group = nullptr;
    for (const team::Group& x : g.solution.assignment) group = x.evader == static_cast<int>(j) ? &x : group;
    r.push_back({"Group stopping " + name,
                 group ? "{" + group_names(g, group->pursuers) + "}, B = " + report_number(group->barrier) : "none (free)", ""});
    const team::TeamEvaderResult& e = g.result.evaders[j];
    r.push_back({"Simulated outcome of " + name,
                 std::string(to_string(e.outcome)) + (e.by.empty() ? "" : " by " + group_names(g, e.by)) + " at t = " +
                     report_number(e.t) + ", at " + report_point(e.final),
                 ""});
  }
  r.push_back({"Guaranteed captures", std::to_string(g.solution.guaranteed_captures()) + " of " +
                                          std::to_string(g.game.evaders.size()), ""});
  r.push_back({"End time", report_number(g.result.t_final), "time"});

  render::Figure fig;
  fig.panels.push_back(team_panel(g, style, default_layers()));
  sec.figures.push_back(render::svg_figure(render::render_bytes(fig, style, render::OutputFormat::svg),
                                           "The players at the start, each evader's lens, the assignment, the team "
                                           "barrier B_all = 0 and the team play. " + plain_text(team_caption(g)),
                                           "Team players, lenses, assignment, winning region and paths"));
  if (settings.video) {
    const auto shared = std::make_shared<const TeamGamePlay>(g);
    const FrameClock clock = make_frame_clock(g.result.t_final, {}, "nothing to animate: the team play ends at t = 0");
    const TeamAnimation animation(shared, render::find_style("slides", game_roles()), clock, default_layers(), k_video_width,
                                  k_video_height, std::nullopt, false);
    sec.video = video_of(animation, "The team game played out: each frame's lenses and assignment solved for the players then.",
                         "Animation of the team game");
  }
  return sec;
}

}  // namespace tptdg::figures
