#pragma once
// The value landscape: the game's value over the evader's plane with the pursuer fixed at its
// start, as a lit 3-D surface. Height +Vc in the capture set (B > 0) and -Va in the attack set,
// so the surface crosses zero on the barrier curve; coloured per pixel by the sign (pursuer wins:
// blue, evader wins: red). Computing the value grid is the expensive part (once per scenario);
// rendering it is cheap (once per frame of a turning camera).

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "game_play.hpp"
#include "tptdg/render/gl_mesh.hpp"
#include "tptdg/limits.hpp"
#include "view3d.hpp"

namespace tptdg::figures {

/// Default and limits of the value grid's side (nodes per axis).
inline constexpr int k_landscape_default_grid = 200;
inline constexpr int k_landscape_min_grid = 8;
inline constexpr int k_landscape_max_grid = static_cast<int>(limits::grid_side.value);

/// The height of the surface: the game's signed value (tptdg/game.hpp).
using tptdg::signed_value;

/// The value over the evader's plane and what is drawn with it.
struct LandscapeData {
  std::shared_ptr<const Target> target;
  Vec2 pursuer = Vec2::Zero();  ///< held at the scenario's start
  Vec2 evader = Vec2::Zero();   ///< the evader's start, marked on the surface
  double gamma = 0.0;
  double start_value = 0.0;     ///< signed_value at the start state
  /// z[j * nx + i] = signed_value with the evader at (x_i, y_j); NaN inside the target and where
  /// the attack solver failed.
  render::GlGrid grid;
  /// h at every node (same layout): where the surface's edge at the target is cut.
  std::vector<double> h;
  int inside_cells = 0;   ///< nodes in the target
  int failed_cells = 0;   ///< nodes whose attack solve did not converge (NaN, not drawn)
  double min_value = 0.0;  ///< over the finite nodes (<= 0 when any attack node exists)
  double max_value = 0.0;  ///< over the finite nodes
  BarrierCurve barrier;    ///< closed form, pursuer at its start
  std::string caption;     ///< the scenario line (scenario_caption)
  std::string title;       ///< the scenario's title, may be empty
};

/// The evader-plane rectangle shown by default: the barrier curve, the target and both starts,
/// with a margin of 12% of the larger side all round.
render::Rect landscape_extent(const GamePlay& play);

/// Computes the value on a grid x grid lattice over `extent` (default landscape_extent), rows
/// split across `threads` threads (0: std::thread::hardware_concurrency()); every node is
/// computed on its own, so the result is the same for any thread count. Never calls Ipopt. Throws
/// tptdg::Error for a grid outside [k_landscape_min_grid, k_landscape_max_grid] (naming --grid),
/// a bad extent, or when no node lies outside the target.
LandscapeData compute_landscape(const GamePlay& play, int grid = k_landscape_default_grid,
                                const std::optional<render::Rect>& extent = std::nullopt,
                                int threads = 0);

/// The surface mesh: two triangles per grid cell, cut along the target's boundary (the cut
/// points found on h = 0, where the value is -|xE - xP|) and left out where a node failed;
/// per-vertex values are the heights, for the sign colour map.
render::GlMesh landscape_mesh(const LandscapeData& data);

/// The colour map of the surface and the colour bar: red shades below 0, blue shades above, with
/// a step at 0 (the barrier).
std::vector<render::GlColorStop> landscape_colormap(double min_value, double max_value);

/// Level lines of `mesh`'s per-vertex values at `levels`, by marching triangles (so they lie on
/// the surface exactly): one polyline whose pieces (two points each) are separated by NaN points.
render::GlPolyline landscape_contours(const render::GlMesh& mesh, const std::vector<double>& levels);

/// Camera defaults that show the landscape well (azimuth -125, elevation 40: the
/// attack set's bowl and the target's hole in it face the camera).
View3dOptions landscape_view_defaults();

/// The 3-D content: surface, barrier curve at height 0, target outline at the base, the players'
/// starts, axes titles x, y, ±V, the colour bar and the legend; caption = data.caption.
View3dContent landscape_content(const LandscapeData& data, const render::Style& style);

/// landscape_content laid out and rendered at width x height px (see compose_view3d).
Figure3d landscape_figure(const LandscapeData& data, const render::Style& style,
                          const View3dOptions& options, int width, int height,
                          render::GlCanvas* canvas = nullptr);

/// The landscape as an image (one frame): render_image of landscape_figure.
render::Image render_landscape(const LandscapeData& data, const render::Style& style,
                               const View3dOptions& options, int width, int height,
                               render::GlCanvas* canvas = nullptr);

}  // namespace tptdg::figures
