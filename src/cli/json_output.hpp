#pragma once
// The one layout of every command's --format json: an object whose first keys are "tptdg" (the
// version), "command" and "inputs" (target, positions, speeds, as a scenario file spells them),
// then the command's results, then "warnings"; two-space indentation, arrays of plain values on
// one line, numbers as the shortest text that reads back exactly.

#include <nlohmann/json.hpp>

#include <iosfwd>

#include <string>
#include <vector>

#include "tptdg/game.hpp"
#include "tptdg/scenario.hpp"

namespace tptdg::cli {

using Json = nlohmann::ordered_json;  // keys in the order they are set

/// [x, y]
Json json_point(const Vec2& p);

/// {"tptdg": version, "command": command, "inputs": {...}}; the evader's position is null when
/// the command does not need it and none was given.
Json json_document(const char* command, const Scenario& scenario);

/// The document of `solve --format json` (also the dict of the Python package's tptdg.solve):
/// the game's solution at the scenario's state, then `warnings` (the target's and the state's).
Json solve_json(const Scenario& scenario, const GameSolution& solution, const std::vector<std::string>& warnings);

/// Writes `document` in the layout above, then a newline.
void write_json(std::ostream& out, const Json& document);

}  // namespace tptdg::cli
