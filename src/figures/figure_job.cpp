#include "figure_job.hpp"

#include <filesystem>
#include <sstream>

#include "game3d.hpp"
#include "game_panel.hpp"
#include "team_panel.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/atomic_output.hpp"
#include "tptdg/render/cairo_canvas.hpp"

namespace tptdg::figures {
std::string scenario_key(const Scenario& s) {
  std::ostringstream k;
  k.precision(17);
  const TargetSpec& t = *s.target;
  k << static_cast<int>(t.kind) << '|' << t.expression << '|' << t.center.transpose() << '|' << t.radius << '|'
    << t.semi_axes.transpose() << '|' << t.rotation_deg << '|' << t.strict << '|'
    << (t.interior_point ? *t.interior_point : Vec2(NAN, NAN)).transpose();
  const std::string target = k.str();
  const auto player = [&](const PlayerSpec& p) {
    k << p.name << '|' << p.position->transpose() << '|' << *p.speed << '|' << p.strategy << '|';
  };
  k << '#';
  if (s.is_team()) {
    for (const auto* side : {&s.pursuers, &s.evaders}) {
      k << side->size() << ':';
      for (const PlayerSpec& p : *side) player(p);
    }
  } else {
    player(s.pursuer);
    player(s.evader);
  }
  k << s.simulation.dt << '|' << s.simulation.t_max << '|' << s.simulation.capture_radius.value_or(-1) << '|'
    << (s.attack_solver ? to_string(*s.attack_solver) : "default");
  if (s.dimension() == 3) {
    k << "#3d|" << t.center3.transpose() << '|' << t.semi_axes3.transpose() << '|' << t.rotation3_deg.transpose() << '|'
      << s.pursuer.z.value_or(0.0) << '|' << s.evader.z.value_or(0.0);
  }
  return k.str();
}

namespace {

void require_complete_game(const Scenario& scenario) {
  if (scenario.is_team()) scenario.require_complete_team();
  else scenario.require_complete();
}

// A figure of a 3-D scenario: its one panel drawn in space (game3d.hpp).
bool in_space(const FigureJob& job) { return !job.panels.empty() && job.panels.front().scenario.dimension() == 3; }

Figure3d space_figure(const FigureJob& job, const render::Style& style) {
  const Game3dData data = compute_game3d(job.panels.front().scenario);
  View3dOptions options = game3d_view_defaults();
  options.title = job.panels.front().title;
  options.caption = job.caption;
  options.size = job.size;
  const auto [width, height] = view3d_pixel_size(style, job.size, job.raster);
  return game3d_figure(data, style, options, width, height);
}

}  // namespace

std::shared_ptr<const Target> PlayCache::target(const Scenario& scenario) {
  require_complete_game(scenario);
  const std::string key = scenario_key(scenario);
  const std::string target_key = key.substr(0, key.find('#'));
  {
    std::lock_guard lock(mutex_);
    if (auto it = targets_.find(target_key); it != targets_.end()) return it->second;
  }
  // Built outside the lock so two figures can work at once; the first result wins.
  std::shared_ptr<const Target> built = scenario.target->build();
  std::lock_guard lock(mutex_);
  return targets_.emplace(target_key, std::move(built)).first->second;
}

std::shared_ptr<const GamePlay> PlayCache::get(const Scenario& scenario) {
  scenario.require_complete();
  const std::string key = scenario_key(scenario);
  {
    std::lock_guard lock(mutex_);
    if (auto it = plays_.find(key); it != plays_.end()) return it->second;
  }
  auto played = std::make_shared<const GamePlay>(play(scenario, target(scenario)));
  std::lock_guard lock(mutex_);
  return plays_.emplace(key, std::move(played)).first->second;
}

std::shared_ptr<const TeamGamePlay> PlayCache::get_team(const Scenario& scenario) {
  scenario.require_complete_team();
  const std::string key = scenario_key(scenario);
  {
    std::lock_guard lock(mutex_);
    if (auto it = team_plays_.find(key); it != team_plays_.end()) return it->second;
  }
  auto played = std::make_shared<const TeamGamePlay>(play_team(scenario, target(scenario), read_figure_settings(scenario).team));
  std::lock_guard lock(mutex_);
  return team_plays_.emplace(key, std::move(played)).first->second;
}

void check_job(const FigureJob& job, PlayCache& cache) {
  if (job.outputs.empty()) throw Error("figure '" + job.name + "' lists no outputs");
  for (const auto& o : job.outputs) render::format_from_path(o);
  find_figure_style(job.style, job.size, job.preset).size(job.size);
  if (job.panels.empty()) throw Error("figure '" + job.name + "' has no panels");
  for (const PanelJob& p : job.panels) {
    if (p.scenario.dimension() == 3) {
      if (job.panels.size() > 1) {
        throw Error("figure '" + job.name + "': a 3-D scenario is drawn in space, a figure of its own; give it one panel");
      }
      p.scenario.require_complete();
      p.scenario.target->build3();
    } else {
      cache.target(p.scenario);
    }
  }
}

std::string job_caption(const FigureJob& job, PlayCache& cache) {
  if (job.caption) return *job.caption;
  if (in_space(job)) return compute_game3d(job.panels.front().scenario).caption;
  if (job.panels.size() != 1) return "";
  const Scenario& only = job.panels.front().scenario;
  return only.is_team() ? team_caption(*cache.get_team(only)) : scenario_caption(*cache.get(only));
}

render::Figure make_figure(const FigureJob& job, const render::Style& style, PlayCache& cache) {
  if (job.panels.empty()) throw Error("figure '" + job.name + "' has no panels");
  render::Figure fig;
  for (const PanelJob& p : job.panels) {
    fig.panels.push_back(p.scenario.is_team() ? team_panel(*cache.get_team(p.scenario), style, job.layers, p.title)
                                              : game_panel(*cache.get(p.scenario), style, job.layers, p.title));
  }
  fig.size = job.size;
  if (job.panels.size() > 1) fig.shared_legend = true;
  fig.caption = job_caption(job, cache);
  return fig;
}

std::vector<std::string> render_job(const FigureJob& job, PlayCache& cache) {
  if (job.outputs.empty()) throw Error("figure '" + job.name + "' lists no outputs");
  std::vector<render::OutputFormat> formats;
  for (const auto& o : job.outputs) formats.push_back(render::format_from_path(o));  // fail before work
  const render::Style style = find_figure_style(job.style, job.size, job.preset);
  std::vector<std::string> bytes;
  if (in_space(job)) {
    check_job(job, cache);
    const Figure3d fig = space_figure(job, style);
    for (const auto f : formats) bytes.push_back(render::render_bytes(fig.figure, style, f, fig.output));
    return bytes;
  }
  const render::Figure fig = make_figure(job, style, cache);
  for (const auto f : formats) bytes.push_back(render::render_bytes(fig, style, f, job.raster));
  return bytes;
}

void write_job(const FigureJob& job, const std::string& directory, PlayCache& cache) {
  const std::vector<std::string> bytes = render_job(job, cache);
  for (std::size_t i = 0; i < job.outputs.size(); ++i) {
    render::write_file_atomically((std::filesystem::path(directory) / job.outputs[i]).string(), bytes[i]);
  }
}

}  // namespace tptdg::figures
