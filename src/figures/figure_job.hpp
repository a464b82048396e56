#pragma once
// A figure to make: one or more panels (each a scenario with a title), a style, a caption and the
// files to write. Both the `paper` command and figure manifests are lists of these.

#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "figure_settings.hpp"
#include "game_play.hpp"
#include "team_play.hpp"

namespace tptdg::figures {

struct PanelJob {
  Scenario scenario;
  std::string title;  ///< e.g. "(a) Optimal play"
};

struct FigureJob {
  std::string name;               ///< names the figure in messages ("fig1a")
  /// One for a single figure; several side by side. A 3-D scenario is drawn in space
  /// (game3d.hpp), alone: one panel, its title the view's.
  std::vector<PanelJob> panels;
  std::string style = "paper";    ///< a style name or file
  std::string size;               ///< a size of the style; empty: its default
  std::string preset;             ///< a venue preset over the style (then no size); empty: none
  std::optional<std::string> caption;  ///< unset: one panel's scenario line, or none for several
  Layers layers = default_layers();
  render::RenderOptions raster;   ///< pixel size or dpi for PNG outputs
  std::vector<std::string> outputs;  ///< files to write, the format by extension
};

/// Everything about a complete scenario (two players or teams) that changes how it plays, as
/// text ("target#players"):
/// a cache key and part of a figure's fingerprint.
std::string scenario_key(const Scenario& scenario);

/// Plays scenarios once per process even when several figures show the same one (the paper's
/// composites reuse their panels' simulations). Thread-safe.
class PlayCache {
 public:
  std::shared_ptr<const GamePlay> get(const Scenario& scenario);
  /// A team scenario played (play_team, with the options of its `figure:` section).
  std::shared_ptr<const TeamGamePlay> get_team(const Scenario& scenario);
  /// The scenario's target, built once (its expression parsed, its boundary traced).
  std::shared_ptr<const Target> target(const Scenario& scenario);

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const GamePlay>> plays_;
  std::map<std::string, std::shared_ptr<const TeamGamePlay>> team_plays_;
  std::map<std::string, std::shared_ptr<const Target>> targets_;
};

/// Checks what would make `job` fail before any drawing: outputs with known formats, its style
/// and size, panels with complete scenarios and targets that build. Throws tptdg::Error.
void check_job(const FigureJob& job, PlayCache& cache);

/// The caption of a job (markup, "" for none): its own, else a single panel's scenario line.
std::string job_caption(const FigureJob& job, PlayCache& cache);

/// The figure of a job, ready to render.
render::Figure make_figure(const FigureJob& job, const render::Style& style, PlayCache& cache);

/// The encoded bytes of every output of `job`, in `job.outputs` order (nothing is written).
std::vector<std::string> render_job(const FigureJob& job, PlayCache& cache);

/// Renders `job` and writes its outputs atomically, each under `directory` unless absolute.
void write_job(const FigureJob& job, const std::string& directory, PlayCache& cache);

}  // namespace tptdg::figures
