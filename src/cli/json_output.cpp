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
    case TargetSpec::Kind::polygon: {
      Json vertices = Json::array();
      for (const Vec2& v : t.vertices) vertices.push_back(json_point(v));
      j["polygon"] = {{"vertices", vertices}};
      break;
    }
  }
  if (t.interior_point) j["interior_point"] = json_point(*t.interior_point);
  if (t.strict) j["strict"] = true;
  return j;
}

Json player_inputs(const PlayerSpec& p) {
  return {{"position", p.position ? json_point(*p.position) : Json(nullptr)},
          {"speed", p.speed ? Json(*p.speed) : Json(nullptr)}};
}

bool is_container(const Json& v) { return v.is_object() || v.is_array(); }

void write_value(std::ostream& out, const Json& v, int indent) {
  const std::string inner(indent + 2, ' ');
  if (v.is_object() && !v.empty()) {
    out << "{\n";
    std::size_t i = 0;
    for (const auto& [key, value] : v.items()) {
      out << inner << Json(key).dump() << ": ";
      write_value(out, value, indent + 2);
      out << (++i < v.size() ? ",\n" : "\n");
    }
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
    const double d = v.get<double>();
    out << (std::isfinite(d) ? format_shortest(d) : "null");  // JSON has no inf or nan
  } else {
    out << v.dump(-1, ' ', false, Json::error_handler_t::replace);  // strings, integers, bools, null, {}, []
  }
}

}  // namespace

Json json_point(const Vec2& p) { return Json::array({p.x(), p.y()}); }

Json json_document(const char* command, const Scenario& scenario) {
  Json j;
  j["tptdg"] = std::string(version());
  j["command"] = command;
  Json& inputs = j["inputs"];
  inputs["source"] = scenario.source;
  inputs["target"] = scenario.target ? target_inputs(*scenario.target) : Json(nullptr);
  inputs["pursuer"] = player_inputs(scenario.pursuer);
  inputs["evader"] = player_inputs(scenario.evader);
  return j;
}

Json solve_json(const Scenario& sc, const GameSolution& s, const std::vector<std::string>& warnings) {
  Json j = json_document("solve", sc);
  j["gamma"] = s.gamma;
  j["apollonius"] = {{"center", json_point(s.apollonius.center)}, {"radius", s.apollonius.radius}};
  j["projection"] = json_point(s.projection.point);
  j["barrier"] = s.barrier;
  j["winner"] = to_string(s.winner);
  j["game"] = to_string(s.game);
  j["value"] = s.value;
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
  return j;
}

void write_json(std::ostream& out, const Json& document) {
  write_value(out, document, 0);
  out << "\n";
}

}  // namespace tptdg::cli
