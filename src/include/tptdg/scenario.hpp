#pragma once
/// \file
/// Scenario files (YAML): target, players, capture radius, simulation settings, and sections
/// other modules read (figure, animation), all strictly validated with line and column.

#include <yaml-cpp/yaml.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tptdg/simulate.hpp"
#include "tptdg/target3.hpp"

namespace tptdg {

/// How the target is given: an expression h(x, y), or h(x, y, z), or a built-in shape (sphere,
/// ellipsoid and an expression naming z: a 3-D scenario).
struct TargetSpec {
  enum class Kind { expression, circle, ellipse, polygon, sphere, ellipsoid };
  Kind kind = Kind::expression;
  std::string expression;        ///< Kind::expression
  Vec2 center = Vec2::Zero();    ///< circle and ellipse
  double radius = 1.0;           ///< circle
  Vec2 semi_axes = Vec2(1, 1);   ///< ellipse, along its own axes
  double rotation_deg = 0.0;     ///< ellipse, counter-clockwise
  std::vector<Vec2> vertices;    ///< polygon, in order round it
  Vec3 center3 = Vec3::Zero();   ///< sphere and ellipsoid
  Vec3 semi_axes3 = Vec3(1, 1, 1);  ///< ellipsoid, along its own axes
  Vec3 rotation3_deg = Vec3::Zero();  ///< ellipsoid, ZYX Euler angles (rotation_from_euler_zyx_deg)
  std::optional<Vec2> interior_point;
  std::optional<Vec3> interior_point3;  ///< an expression h(x, y, z)
  bool strict = false;           ///< warnings about the target are errors
  /// `accept: [non-convex, non-smooth]`: acknowledged properties, whose warnings are kept quiet
  /// (TargetOptions::accept_non_convex, accept_non_smooth).
  bool accept_non_convex = false;
  bool accept_non_smooth = false;

  /// 3 for a sphere, an ellipsoid or an expression naming z (expression_dimension()), 2 otherwise.
  int dimension() const;
  /// Builds the target (parsing, checks); throws tptdg::Error, also for a 3-D target (the
  /// commands that take 3-D scenarios call build3()).
  std::shared_ptr<const Target> build() const;
  /// Builds a 3-D target; throws tptdg::Error.
  std::shared_ptr<const TargetSet<3>> build3() const;
};

/// One player's start, top speed and strategy name (see make_strategy()); a name in team games.
struct PlayerSpec {
  std::optional<Vec2> position;
  std::optional<double> speed;
  std::string strategy = "optimal";
  std::string name = "";  ///< team scenarios: from the file, else P1, P2, ... and E1, E2, ...
  std::optional<double> z = std::nullopt;  ///< the third coordinate of the position, in a 3-D scenario
};

/// A scenario, from a file or assembled from command-line flags.
struct Scenario {
  std::string source;  ///< the file it came from, or "command line"
  std::string title;   ///< optional, for captions and reports
  std::optional<TargetSpec> target;
  PlayerSpec pursuer, evader;
  /// A team scenario (`pursuers:` / `evaders:` lists, repeated --pursuer / --evader), with more
  /// than one player on some side: the players in file order, and `pursuer`, `evader` unused.
  /// Empty otherwise: a list of one on each side is the two-player game in `pursuer`, `evader`.
  std::vector<PlayerSpec> pursuers, evaders;
  SimulationOptions simulation;
  /// The attack-point solver asked for; each command has its own default when unset.
  std::optional<AttackSolver> attack_solver;
  /// Sections read by other modules (the renderer's `figure`, `animation`), kept as parsed
  /// YAML so they can be validated with line and column where they are used; null when absent.
  YAML::Node figure, animation;

  /// Whether a command needs the evader's start (the barrier curve does not: it is the set of
  /// all evader starts where B = 0).
  enum class EvaderPosition { required, not_needed };
  bool is_team() const { return !pursuers.empty(); }
  /// Throws tptdg::Error naming the first missing piece (target, positions, speeds) and where
  /// to give it (a file key or a flag). A team scenario is an error here (a command that plays
  /// two-player games only); require_complete_team() checks one.
  void require_complete(EvaderPosition evader_position = EvaderPosition::required) const;
  void require_complete_team() const;
  /// 3 when the target is 3-D (a sphere, an ellipsoid, h(x, y, z)), else 2. require_complete() checks
  /// that every position has the scenario's dimension.
  int dimension() const { return target ? target->dimension() : 2; }
  GameState state() const;    ///< after require_complete()
  GameState3 state3() const;  ///< after require_complete(), in a 3-D scenario
  Speeds speeds() const;      ///< after require_complete()
};

/// Makes a scenario with these players a two-player one when each list holds one player (their
/// names dropped), a team one otherwise.
void set_players(Scenario& scenario, std::vector<PlayerSpec> pursuers, std::vector<PlayerSpec> evaders);

/// Reads and validates a scenario file: a missing key, a wrong type or an unknown key throws
/// tptdg::Error with FILE:LINE:COLUMN. Values are not checked against each other here (a
/// command may override them first); require_complete() and the solvers do that.
Scenario load_scenario(const std::string& path);

}  // namespace tptdg
