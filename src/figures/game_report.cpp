#include "game_report.hpp"

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "game_animation.hpp"
#include "game_panel.hpp"
#include "landscape.hpp"
#include "tptdg/format.hpp"
#include "tptdg/render/animation.hpp"
#include "tptdg/render/cairo_canvas.hpp"

namespace tptdg::figures {
namespace {

namespace fs = std::filesystem;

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

// The animation of the scenario, small enough to embed: MP4 bytes and its first frame as poster.
render::ReportVideo video_of(const GamePlay& play, const render::Style& style) {
  constexpr int k_width = 640, k_height = 360;
  const auto shared = std::make_shared<const GamePlay>(play);
  const FrameClock clock = make_frame_clock(play.simulation, {});
  const GameAnimation animation(shared, style, clock, all_layers(), k_width, k_height);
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
  p.push_back({"Time step", report_number(sim.trajectory.size() > 1 ? sim.trajectory[1].t - sim.trajectory[0].t : 0.0), "time"});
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

  render::Figure fig;
  fig.panels.push_back(game_panel(g, style, all_layers()));
  fig.caption = scenario_caption(g);
  sec.figures.push_back(render::svg_figure(render::render_bytes(fig, style, render::OutputFormat::svg),
                                           "The evader's plane with the pursuer fixed at its start.",
                                           "Target, barrier curve, Apollonius circle and trajectories"));
  if (settings.landscape) {
    const LandscapeData data = compute_landscape(g, settings.grid);
    const render::Image image = render_landscape(data, style, landscape_view_defaults(), 1200, 900);
    sec.figures.push_back(render::png_figure(bytes_of(png_bytes(image)),
                                             "The value over the evader's plane (pursuer at its start): +Vc in the "
                                             "capture set, −Va in the attack set; the barrier curve is the zero level.",
                                             "Value landscape"));
  }
  if (settings.video) sec.video = video_of(g, render::find_style("slides", game_roles()));
  return sec;
}

}  // namespace tptdg::figures
