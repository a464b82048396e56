#pragma once
// The barrier tube: the barrier curve for the pursuer's position at time t, as the pursuer moves
// along its simulated trajectory, stacked in time (z = t) into a translucent surface, with the
// evader's trajectory (x_E(t), y_E(t), t) as a line through it. Inside the tube is the attack
// set of that moment, outside the capture set, so the line pierces the surface where the evader
// crosses the barrier (t_switch). Computing the rings is the expensive part (once); rendering is
// per frame.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "game_play.hpp"
#include "tptdg/render/gl_mesh.hpp"
#include "view3d.hpp"

namespace tptdg::figures {

/// Defaults and limits of the tube's sampling.
inline constexpr int k_tube_default_rings = 96;
inline constexpr int k_tube_default_points = 160;
inline constexpr int k_tube_min_rings = 2;
inline constexpr int k_tube_max_rings = 4096;
inline constexpr int k_tube_min_points = 8;
inline constexpr int k_tube_max_points = 4096;

/// The rings and trajectories of a played scenario.
struct TubeData {
  std::shared_ptr<const Target> target;
  double gamma = 0.0;
  /// Ring times, ascending from 0 to t_final (t_switch, if any, is one of them).
  std::vector<double> times;
  /// rings[k]: the barrier curve (its outer loop) for the pursuer at times[k], all with the same
  /// number of points, counter-clockwise, point 0 where the ray from the target's interior point
  /// along +x leaves the curve, points at equal arc length: point i of one ring lies near point i
  /// of the next.
  std::vector<std::vector<Vec2>> rings;
  /// The trajectories as (x, y, t), every simulation step.
  std::vector<render::Vec3> pursuer, evader;
  Outcome outcome = Outcome::timeout;
  double t_final = 0.0;
  std::optional<double> t_switch;   ///< the simulation's first barrier crossing
  std::optional<std::size_t> switch_ring;  ///< index of the ring at t_switch
  Vec2 evader_at_switch = Vec2::Zero();    ///< the evader at t_switch (if any)
  std::string caption;  ///< the scenario line (scenario_caption)
  std::string title;    ///< the scenario's title, may be empty
};

/// The rings at `rings` equal time steps from 0 to t_final (plus t_switch), each resampled to
/// `points` points, computed on `threads` threads (0: hardware_concurrency; the result does not
/// depend on the count). Throws tptdg::Error for counts out of range or a game that ends at t = 0.
TubeData compute_tube(const GamePlay& play, int rings = k_tube_default_rings,
                      int points = k_tube_default_points, int threads = 0);

/// Signed distance from `p` to the closed polyline `ring`: negative inside, positive outside.
double signed_distance_to_ring(const std::vector<Vec2>& ring, const Vec2& p);

/// The times where the evader's line crosses the tube's surface: between consecutive rings whose
/// signed distances to the evader (at the rings' times) differ in sign, interpolated linearly;
/// a ring that passes through the evader (|distance| <= 1e-9) counts at its own time.
std::vector<double> tube_crossings(const TubeData& data);

/// The tube surface (make_tube of the rings at z = t), lit, in `color`.
render::GlMesh tube_mesh(const TubeData& data, const render::GlColor& color);

/// Camera defaults that show the tube well (azimuth -60, elevation 22).
View3dOptions tube_view_defaults();

/// The 3-D content: translucent tube (triangles sorted back to front for the camera), the rings
/// at t0 and t_switch, both trajectories (the parts inside the tube faded), the crossing marker,
/// starts and ends, the target outline at the base; axes x, y, t; legend; caption.
View3dContent tube_content(const TubeData& data, const render::Style& style);

/// tube_content laid out and rendered at width x height px (see compose_view3d).
Figure3d tube_figure(const TubeData& data, const render::Style& style,
                     const View3dOptions& options, int width, int height,
                     render::GlCanvas* canvas = nullptr);

/// The tube as an image (one frame): render_image of tube_figure.
render::Image render_tube(const TubeData& data, const render::Style& style,
                          const View3dOptions& options, int width, int height,
                          render::GlCanvas* canvas = nullptr);

}  // namespace tptdg::figures
