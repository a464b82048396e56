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

#include "game_animation.hpp"
#include "game_panel.hpp"
#include "landscape.hpp"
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

// The animation of the scenario, small enough to embed: MP4 bytes and its first frame as poster.
render::ReportVideo video_of(const GamePlay& play, const render::Style& style) {
  constexpr int k_width = 640, k_height = 360;
  const auto shared = std::make_shared<const GamePlay>(play);
  const FrameClock clock = make_frame_clock(play.simulation, {});
  // No caption in the frames: the report's own caption is the video's only one.
  const GameAnimation animation(shared, style, clock, default_layers(), k_width, k_height, std::nullopt, false);
  static std::atomic<int> counter{0};
  const fs::path mp4 = fs::temp_directory_path() /
                       ("tptdg-report-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + ".mp4");
  render::AnimationSpec spec;
  spec.output = mp4.string();
  spec.width = k_width;
  spec.height = k_height;
  spec.frame_count = clock.frames;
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
  v.caption = "The game played out: the Apollonius circle and the barrier curve follow the players.";
  v.alt = "Animation of the simulated game";
  return v;
}

}  // namespace

std::string report_number(double v) { return format_number(v, 6); }
std::string report_point(const Vec2& p) { return format_point(p, 6); }

render::ReportSection report_section(const GamePlay& g, const ReportSettings& settings) {
  const render::Style style = render::find_style(settings.style, game_roles());
  const GameSolution& s = g.solution;
  const SimulationResult& sim = g.simulation;
  render::ReportSection sec;
  sec.heading = g.title.empty() ? g.target->description() : g.title;

  auto& p = sec.parameters.rows;
  p.push_back({"Target", g.target->description(), ""});
  for (const auto& w : g.target->warnings()) p.push_back({"Target check", w, ""});
  p.push_back({"Pursuer start", report_point(g.start.pursuer), ""});
  p.push_back({"Evader start", report_point(g.start.evader), ""});
  p.push_back({"Pursuer speed", report_number(g.speeds.pursuer), "length/time"});
  p.push_back({"Evader speed", report_number(g.speeds.evader), "length/time"});
  p.push_back({"γ = vE/vP", report_number(s.gamma), ""});
  p.push_back({"Pursuer strategy", describe_strategy(g.pursuer_strategy), ""});
  p.push_back({"Evader strategy", describe_strategy(g.evader_strategy), ""});
  p.push_back({"Time step", report_number(g.dt), "time"});
  p.push_back({"Capture radius", report_number(sim.capture_radius), "length"});

  auto& r = sec.solution.rows;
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
  r.push_back({"Simulated outcome", to_string(sim.outcome), ""});
  r.push_back({"End time", report_number(sim.t_final), "time"});
  r.push_back({"Barrier crossing t_s", sim.t_switch ? report_number(*sim.t_switch) : "none", sim.t_switch ? "time" : ""});
  const HjiCheck hji = hji_check(*g.target, g.start, g.speeds);
  r.push_back({"HJI residual at the start", format_number(hji.residual, 3), "vP|∇P V| − vE|∇E V|"});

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
    // Shown at the style's physical size, like the SVG figure (text as large as in print), in
    // pixels up to k_landscape_pixel_ratio times as fine.
    const double css_px = style.size("").width_pt * 96.0 / 72.0;
    const int width = std::min(k_landscape_max_width_px, static_cast<int>(std::lround(css_px * k_landscape_pixel_ratio)));
    const render::Image image = render_landscape(data, style, view, width, width * 3 / 4);
    sec.figures.push_back(render::png_figure(bytes_of(png_bytes(image)),
                                             "The value over the evader's plane (pursuer at its start): +Vc in the "
                                             "capture set, −Va in the attack set; the barrier curve is the zero level.",
                                             "Value landscape", width / css_px));
  }
  if (settings.video) sec.video = video_of(g, render::find_style("slides", game_roles()));
  return sec;
}

}  // namespace tptdg::figures
