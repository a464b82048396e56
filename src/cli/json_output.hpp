#pragma once
// The one layout of every command's --format json: an object whose first keys are "tptdg" (the
// version), "command" and "inputs" (target, positions, speeds, as a scenario file spells them),
// then the command's results, then "warnings"; two-space indentation, arrays of plain values on
// one line, numbers as the shortest text that reads back exactly.

#include <nlohmann/json.hpp>

#include <cstddef>
#include <iosfwd>
#include <span>

#include <string>
#include <vector>

#include "tptdg/game.hpp"
#include "tptdg/scenario.hpp"
#include "tptdg/team/team_game.hpp"
#include "tptdg/team/team_simulate.hpp"

namespace tptdg::cli {

using Json = nlohmann::ordered_json;  // keys in the order they are set

/// [x, y]
Json json_point(const Vec2& p);
/// [x, y, z]
Json json_point(const Vec3& p);

/// {"tptdg": version, "command": command, "inputs": {...}}; the evader's position is null when
/// the command does not need it and none was given. A team scenario's inputs have `pursuers` and
/// `evaders` lists (name, position, speed) instead of `pursuer` and `evader`.
Json json_document(const char* command, const Scenario& scenario);

/// The document of `solve --format json` (also the dict of the Python package's tptdg.solve):
/// the game's solution at the scenario's state, then `warnings` (the target's and the state's),
/// and the target's warnings the scenario accepted, if any.
/// In a 3-D scenario the same keys hold 3-vectors (the Apollonius sphere's centre, the points, the
/// headings). Instantiated for D = 2 and 3.
template <int D>
Json solve_json(const Scenario& scenario, const TargetSet<D>& target, const GameSolutionOf<D>& solution,
                const std::vector<std::string>& warnings);

/// The document of `solve --format json` on a team scenario: `max_group`, the players (`pursuers`,
/// `evaders`: name, position, speed), `pairwise_barrier` [i][j], `team_barrier` [j], `assignment`
/// ({evader, pursuers, barrier}, 0-based indices in file order), `guaranteed_captures`,
/// `free_evaders`, then `warnings`.
Json team_solve_json(const Scenario& scenario, const Target& target, const team::TeamGame& game, int max_group,
                     const team::TeamSolution& solution, const std::vector<std::string>& warnings);

/// The results of a team scenario's play (after `simulate --format json`'s trajectory, and in the
/// Python package's tptdg.simulate): `evaders` (name, outcome, t, by, final), `pursuers` (name,
/// final), `t_final`, `capture_radius`, `warnings`.
Json team_simulation_json(const team::TeamGame& game, const team::TeamPlay& play, const std::vector<std::string>& warnings);

/// Writes `document` in the layout above, then a newline.
void write_json(std::ostream& out, const Json& document);

/// A document in the same layout, written while it is computed: the keys of `head`, then `key`
/// holding an array of rows of numbers, each row written as it arrives, then the keys of the tail.
class JsonRowStream {
 public:
  JsonRowStream(std::ostream& out, const Json& head, const char* key);
  void row(std::span<const double> values);
  /// Closes the array, writes `tail`'s keys and ends the document.
  void finish(const Json& tail);

 private:
  std::ostream& out_;
  std::size_t rows_ = 0;
};

}  // namespace tptdg::cli
