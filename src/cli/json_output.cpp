#include "json_output.hpp"

#include <cmath>
#include <ostream>
#include <string>

#include "tptdg/format.hpp"
#include "tptdg/game.hpp"
#include "tptdg/version.hpp"

namespace tptdg::cli {
namespace {

Json target_inputs(const TargetSpec& t) {
  Json j = Json::object();
  switch (t.kind) {
    case TargetSpec::Kind::expression: j["expression"] = t.expression; break;
    case TargetSpec::Kind::circle: j["circle"] = {{"center", json_point(t.center)}, {"radius", t.radius}}; break;
    case TargetSpec::Kind::ellipse:
      j["ellipse"] = {{"center", json_point(t.center)}, {"semi_axes", json_point(t.semi_axes)},
                      {"rotation_deg", t.rotation_deg}};
      break;
    case TargetSpec::Kind::sphere: j["sphere"] = {{"center", json_point(t.center3)}, {"radius", t.radius}}; break;
    case TargetSpec::Kind::ellipsoid:
      j["ellipsoid"] = {{"center", json_point(t.center3)}, {"semi_axes", json_point(t.semi_axes3)},
                        {"rotation_deg", json_point(t.rotation3_deg)}};
      break;
    case TargetSpec::Kind::polygon: {
      Json vertices = Json::array();
      for (const Vec2& v : t.vertices) vertices.push_back(json_point(v));
      j["polygon"] = {{"vertices", vertices}};
      break;
    }
  }
  if (t.interior_point) j["interior_point"] = json_point(*t.interior_point);
  if (t.interior_point3) j["interior_point"] = json_point(*t.interior_point3);
  if (t.strict) j["strict"] = true;
  return j;
}

Json player_inputs(const PlayerSpec& p) {
  Json position = nullptr;
  if (p.position) position = p.z ? json_point(Vec3(p.position->x(), p.position->y(), *p.z)) : json_point(*p.position);
  return {{"position", position},
          {"speed", p.speed ? Json(*p.speed) : Json(nullptr)}};
}

Json team_inputs(const std::vector<PlayerSpec>& side) {
  Json list = Json::array();
  for (const PlayerSpec& p : side) {
    Json j = {{"name", p.name}};
    j.update(player_inputs(p));
    list.push_back(j);
  }
  return list;
}

Json team_players(const std::vector<team::Player>& side) {
  Json list = Json::array();
  for (const team::Player& p : side) list.push_back({{"name", p.name}, {"position", json_point(p.position)}, {"speed", p.speed}});
  return list;
}

bool is_container(const Json& v) { return v.is_object() || v.is_array(); }

void write_value(std::ostream& out, const Json& v, int indent);

void write_key(std::ostream& out, const std::string& key, int indent) {
  out << std::string(indent, ' ') << Json(key).dump() << ": ";
}

void write_number(std::ostream& out, double d) {
  out << (std::isfinite(d) ? format_shortest(d) : "null");  // JSON has no inf or nan
}

// The members of an object, one a line, at `indent`; each but the last followed by a comma.
void write_members(std::ostream& out, const Json& object, int indent) {
  std::size_t i = 0;
  for (const auto& [key, value] : object.items()) {
    write_key(out, key, indent);
    write_value(out, value, indent);
    out << (++i < object.size() ? ",\n" : "\n");
  }
}

void write_value(std::ostream& out, const Json& v, int indent) {
  const std::string inner(indent + 2, ' ');
  if (v.is_object() && !v.empty()) {
    out << "{\n";
    write_members(out, v, indent + 2);
    out << std::string(indent, ' ') << "}";
  } else if (v.is_array() && !v.empty()) {
    // Points and trajectory rows stay on one line; arrays of arrays or objects get a line each.
    bool flat = true;
    for (const auto& e : v) flat = flat && !is_container(e);
    out << (flat ? "[" : "[\n");
    for (std::size_t i = 0; i < v.size(); ++i) {
      if (!flat) out << inner;
      write_value(out, v[i], indent + 2);
      if (i + 1 < v.size()) out << (flat ? ", " : ",\n");
    }
    out << (flat ? "]" : "\n" + std::string(indent, ' ') + "]");
  } else if (v.is_number_float()) {
    write_number(out, v.get<double>());
  } else {
    out << v.dump(-1, ' ', false, Json::error_handler_t::replace);  // strings, integers, bools, null, {}, []
  }
}

}  // namespace

Json json_point(const Vec2& p) { return Json::array({p.x(), p.y()}); }

Json json_point(const Vec3& p) { return Json::array({p.x(), p.y(), p.z()}); }

Json json_document(const char* command, const Scenario& scenario) {
  Json j;
  j["tptdg"] = std::string(version());
  j["command"] = command;
  Json& inputs = j["inputs"];
  inputs["source"] = scenario.source;
  inputs["target"] = scenario.target ? target_inputs(*scenario.target) : Json(nullptr);
  if (scenario.is_team()) {
    inputs["pursuers"] = team_inputs(scenario.pursuers);
    inputs["evaders"] = team_inputs(scenario.evaders);
  } else {
    inputs["pursuer"] = player_inputs(scenario.pursuer);
    inputs["evader"] = player_inputs(scenario.evader);
  }
  return j;
}

template <int D>
Json solve_json(const Scenario& sc, const TargetSet<D>& target, const GameSolutionOf<D>& s,
                const std::vector<std::string>& warnings) {
  Json j = json_document("solve", sc);
  j["gamma"] = s.gamma;
  if (s.gamma == 1.0) {  // the Apollonius circle is the bisector, its centre at infinity
    j["bisector"] = {{"normal", json_point(s.bisector.normal)}, {"offset", s.bisector.offset}};
    j["support_point"] = json_point(s.projection.point);
  } else {
    j["apollonius"] = {{"center", json_point(s.apollonius.center)}, {"radius", s.apollonius.radius}};
    j["projection"] = json_point(s.projection.point);
  }
  if (s.capture_radius > 0.0) {  // point capture (l = 0) writes neither: its output is unchanged
    j["capture_radius"] = s.capture_radius;
    j["capture_pursuer_point"] = json_point(s.capture_pursuer_point);
  }
  j["barrier"] = s.barrier;
  if (!s.dispersal.empty()) {
    j["dispersal"] = true;
    j["dispersal_points"] = Json::array();
    for (const Vec<D>& p : s.dispersal) j["dispersal_points"].push_back(json_point(p));
  }
  j["winner"] = to_string(s.winner);
  j["game"] = to_string(s.game);
  if (s.no_value.empty()) {
    j["value"] = s.value;
  } else {
    j["value"] = nullptr;
    j["no_value"] = s.no_value;
  }
  j[s.game == GameKind::capture ? "capture_point" : "attack_point"] = json_point(s.point);
  j["u_pursuer"] = json_point(s.u_pursuer);
  j["u_evader"] = json_point(s.u_evader);
  j["terminal_time"] = s.terminal_time;
  if (s.game == GameKind::attack) {
    j["attack_solver"] = {{"solver", to_string(s.attack.solver)}, {"converged", s.attack.converged},
                          {"status", s.attack.status}, {"iterations", s.attack.iterations},
                          {"local_minima", s.attack.local_minima}};
  }
  j["warnings"] = warnings;
  if (!target.accepted_warnings().empty()) j["accepted_warnings"] = target.accepted_warnings();
  return j;
}

template Json solve_json(const Scenario&, const TargetSet<2>&, const GameSolutionOf<2>&,
                         const std::vector<std::string>&);
template Json solve_json(const Scenario&, const TargetSet<3>&, const GameSolutionOf<3>&,
                         const std::vector<std::string>&);

Json team_solve_json(const Scenario& sc, const Target& target, const team::TeamGame& game, int max_group,
                     const team::TeamSolution& s, const std::vector<std::string>& warnings) {
  Json j = json_document("solve", sc);
  j["max_group"] = max_group;
  j["pursuers"] = team_players(game.pursuers);
  j["evaders"] = team_players(game.evaders);
  j["pairwise_barrier"] = Json::array();
  for (const auto& row : s.pairwise_barrier) j["pairwise_barrier"].push_back(row);
  j["team_barrier"] = s.team_barrier;
  j["assignment"] = Json::array();
  for (const team::Group& g : s.assignment) j["assignment"].push_back({{"evader", g.evader}, {"pursuers", g.pursuers}, {"barrier", g.barrier}});
  j["guaranteed_captures"] = s.guaranteed_captures();
  j["free_evaders"] = s.free_evaders;
  j["warnings"] = warnings;
  if (!target.accepted_warnings().empty()) j["accepted_warnings"] = target.accepted_warnings();
  return j;
}

Json team_simulation_json(const team::TeamGame& game, const team::TeamPlay& play, const std::vector<std::string>& warnings) {
  Json evaders = Json::array();
  for (std::size_t j = 0; j < game.evaders.size(); ++j) {
    const team::TeamEvaderResult& e = play.evaders[j];
    evaders.push_back({{"name", game.evaders[j].name}, {"outcome", to_string(e.outcome)}, {"t", e.t},
                       {"by", e.by.empty() ? Json(nullptr) : Json(e.by)}, {"final", json_point(e.final)}});
  }
  Json pursuers = Json::array();
  for (std::size_t i = 0; i < game.pursuers.size(); ++i) {
    pursuers.push_back({{"name", game.pursuers[i].name}, {"final", json_point(play.pursuers_final[i])}});
  }
  Json j;
  j["evaders"] = std::move(evaders);
  j["pursuers"] = std::move(pursuers);
  j["t_final"] = play.t_final;
  j["capture_radius"] = play.capture_radius;
  j["warnings"] = warnings;
  return j;
}

void write_json(std::ostream& out, const Json& document) {
  write_value(out, document, 0);
  out << "\n";
}

JsonRowStream::JsonRowStream(std::ostream& out, const Json& head, const char* key) : out_(out) {
  out_ << "{\n";
  for (const auto& [name, value] : head.items()) {
    write_key(out_, name, 2);
    write_value(out_, value, 2);
    out_ << ",\n";
  }
  write_key(out_, key, 2);
  out_ << "[";
}

void JsonRowStream::row(std::span<const double> values) {
  out_ << (rows_++ == 0 ? "\n    [" : ",\n    [");
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) out_ << ", ";
    write_number(out_, values[i]);
  }
  out_ << "]";
}

void JsonRowStream::finish(const Json& tail) {
  out_ << (rows_ == 0 ? "]" : "\n  ]") << (tail.empty() ? "\n" : ",\n");
  write_members(out_, tail, 2);
  out_ << "}\n";
}

}  // namespace tptdg::cli
