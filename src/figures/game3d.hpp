#pragma once
// The game in space as a 3-D view: the target surface (opaque, lit), the barrier surface B = 0
// for the pursuer held at its start and the Apollonius sphere (both translucent, so the target
// shows through), both players' starts, the capture or attack point and the simulated paths
// under the scenario's strategies. Solving, simulating and meshing is the expensive part (once
// per scenario); rendering is per frame.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tptdg/game.hpp"
#include "tptdg/scenario.hpp"
#include "tptdg/simulate.hpp"
#include "tptdg/surface_mesh.hpp"
#include "view3d.hpp"

namespace tptdg::figures {

/// About this many vertices in the meshes of the target, the barrier surface and the Apollonius
/// sphere (geodesic spheres of frequency 16, 20, 14).
inline constexpr int k_game3d_target_vertices = 2562;
inline constexpr int k_game3d_barrier_vertices = 4002;
inline constexpr int k_game3d_sphere_vertices = 1962;

/// A 3-D scenario solved at its start and played out, with the meshes drawn of it.
struct Game3dData {
  std::shared_ptr<const TargetSet<3>> target;
  GameState3 start;  ///< the state drawn (the players' markers)
  Speeds speeds;
  GameSolution3 solution;   ///< at t = 0 (Ipopt's attack point unless the scenario asks otherwise)
  TriangleMesh target_mesh;   ///< target_surface_mesh
  TriangleMesh barrier_mesh;  ///< barrier_surface for the pursuer at its start
  std::string pursuer_strategy, evader_strategy;  ///< the scenario's strategy names
  /// The play from the scenario's start under its strategies (simulate, the scenario's dt and
  /// t_max), the trajectory thinned as the 2-D figures' (k_trajectory_tolerance).
  SimulationResult3 simulation;
  /// The players' positions along simulation.trajectory, from the scenario's start to the end
  /// of the play; a single point each when the play ends at t = 0.
  std::vector<Vec3> pursuer_path, evader_path;
  /// The time of `start` along the paths: 0 for the scenario's start (game3d_at moves it).
  double time = 0.0;
  AttackSolver attack_solver = AttackSolver::ipopt;  ///< the scenario's, for solving again
  std::string caption;  ///< the scenario line (target, speeds, starts, B, winner), markup
  std::string title;    ///< the scenario's title, may be empty
};

/// Builds the target, solves the game at the start, simulates it under the scenario's strategies
/// (any of make_strategy's, `straight:X,Y,Z` in space) and meshes the surfaces. Throws
/// tptdg::Error for a 2-D scenario, a bad strategy name, and whatever the solver or the
/// simulation rejects (a capture radius: 2-D only).
Game3dData compute_game3d(const Scenario& scenario);

/// The play at time t in [0, simulation.t_final] from data's start (as a frame of `animate`
/// shows it): the players where the simulated trajectory has them (the paths themselves kept),
/// the game solved again there (under optimal play the same terminal point), the barrier
/// surface recomputed for the pursuer there. The end itself is drawn a hair before it (1e-6 of
/// the time), where the players have not yet met. Throws tptdg::Error for t outside the play or
/// a play that ends at t = 0.
Game3dData game3d_at(const Game3dData& data, double t);

/// The box a view of `data` frames: the target, the barrier surface, the paths, the players and
/// the terminal point, with a margin of 3% of its largest side.
render::GlBox game3d_box(const Game3dData& data);

/// The mesh of a closed surface as the canvas draws it: lit, in `color`, with the surface's
/// exact normals when it has them.
render::GlMesh game3d_mesh(const TriangleMesh& mesh, const render::GlColor& color);

/// Camera defaults for the game in space (azimuth -60, elevation 25).
View3dOptions game3d_view_defaults();

/// The 3-D content: meshes[0] is the target (opaque), meshes[1] the barrier surface and the
/// Apollonius sphere in one translucent mesh (its triangles sorted back to front by `prepare`);
/// the simulated paths (faded where a surface hides them), the players, the pursuer's end (when
/// the play ends in an attack) and the
/// terminal point as markers; the box `frame` (default game3d_box) at equal scales, the Apollonius
/// sphere cut at it; axes x, y, z; legend; caption.
/// Colours from the style's roles target_surface, barrier_surface, apollonius_surface,
/// pursuer_path, evader_path, pursuer_start, evader_start, pursuer_final, capture_point and
/// attack_point.
View3dContent game3d_content(const Game3dData& data, const render::Style& style,
                             const std::optional<render::GlBox>& frame = std::nullopt);

/// game3d_content laid out and rendered at width x height px (see compose_view3d).
Figure3d game3d_figure(const Game3dData& data, const render::Style& style,
                       const View3dOptions& options, int width, int height,
                       render::GlCanvas* canvas = nullptr);

/// The game in space as an image (one frame): render_image of game3d_figure.
render::Image render_game3d(const Game3dData& data, const render::Style& style,
                            const View3dOptions& options, int width, int height,
                            render::GlCanvas* canvas = nullptr);

}  // namespace tptdg::figures
