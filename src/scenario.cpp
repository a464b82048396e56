#include "tptdg/scenario.hpp"

#include "tptdg/error.hpp"
#include "tptdg/expression.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/yaml_reader.hpp"

namespace tptdg {
namespace {

// [x, y, z]
Vec3 space_point(YamlMap& m, const std::string& key) {
  const std::vector<double> v = m.numbers(key);
  if (v.size() != 3) m.fail(key, "expected a point [x, y, z], found a list of " + std::to_string(v.size()) + " numbers");
  return {v[0], v[1], v[2]};
}

TargetSpec read_target(YamlMap m) {
  TargetSpec t;
  const int given = m.has("expression") + m.has("circle") + m.has("ellipse") + m.has("polygon") + m.has("sphere") +
                    m.has("ellipsoid");
  if (given != 1) {
    throw Error(m.where() + ": target: give exactly one of 'expression', 'circle', 'ellipse', 'polygon', 'sphere' or "
                "'ellipsoid'" +
                (given == 0 ? "" : " (found " + std::to_string(given) + ")"));
  }
  if (auto e = m.optional_string("expression")) {
    t.kind = TargetSpec::Kind::expression;
    t.expression = *e;
  }
  if (auto c = m.optional_map("circle")) {
    t.kind = TargetSpec::Kind::circle;
    t.center = c->point("center");
    t.radius = c->number("radius");
    c->finish();
  }
  if (auto e = m.optional_map("ellipse")) {
    t.kind = TargetSpec::Kind::ellipse;
    t.center = e->point("center");
    t.semi_axes = e->point("semi_axes");
    t.rotation_deg = e->optional_number("rotation_deg").value_or(0.0);
    e->finish();
  }
  if (auto c = m.optional_map("sphere")) {
    t.kind = TargetSpec::Kind::sphere;
    t.center3 = space_point(*c, "center");
    t.radius = c->number("radius");
    c->finish();
  }
  if (auto e = m.optional_map("ellipsoid")) {
    t.kind = TargetSpec::Kind::ellipsoid;
    t.center3 = space_point(*e, "center");
    t.semi_axes3 = space_point(*e, "semi_axes");
    if (e->has("rotation_deg")) t.rotation3_deg = space_point(*e, "rotation_deg");
    e->finish();
  }
  if (auto p = m.optional_map("polygon")) {
    t.kind = TargetSpec::Kind::polygon;
    t.vertices = p->points("vertices");
    p->finish();
  }
  if (t.dimension() == 3 && t.kind == TargetSpec::Kind::expression && m.has("interior_point")) {
    t.interior_point3 = space_point(m, "interior_point");
  } else {
    t.interior_point = m.optional_point("interior_point");
  }
  t.strict = m.optional_boolean("strict").value_or(false);
  if (m.has("accept")) {
    const YAML::Node list = m.node("accept");
    if (!list.IsSequence()) m.fail("accept", "expected a list such as [non-convex], found " + std::string(list.IsMap() ? "a mapping" : "a single value"));
    for (const auto& item : list) {
      const std::string name = item.IsScalar() ? item.Scalar() : "";
      if (name == "non-convex") t.accept_non_convex = true;
      else if (name == "non-smooth") t.accept_non_smooth = true;
      else m.fail("accept", "unknown warning " + quote_input(item.IsScalar() ? name : "a non-string") + "; accept non-convex or non-smooth");
    }
  }
  m.finish();
  return t;
}

// `dimension`: the target's (2, or 3 for a sphere or an ellipsoid); the position must match it.
PlayerSpec read_player(YamlMap m, int dimension) {
  PlayerSpec p;
  const std::vector<double> v = m.numbers("position");  // [x, y], or [x, y, z] in space
  if (static_cast<int>(v.size()) != dimension) {
    m.fail("position", (dimension == 3 ? "expected a point [x, y, z] (the target is 3-D), found a list of "
                                       : "expected a point [x, y], found a list of ") +
                           std::to_string(v.size()) + " numbers" +
                           (dimension == 2 && v.size() == 3 ? " ([x, y, z] needs a 3-D target: sphere, ellipsoid or h(x, y, z))" : ""));
  }
  p.position = Vec2(v[0], v[1]);
  if (v.size() == 3) p.z = v[2];
  p.speed = m.number("speed");
  p.strategy = m.optional_string("strategy").value_or("optimal");
  m.finish();
  return p;
}

// `single:` (one player) or `plural:` (a non-empty list of them, each with an optional name;
// unnamed ones are <prefix>1, <prefix>2, ... by place in the list).
std::vector<PlayerSpec> read_players(YamlMap& root, const std::string& source, const std::string& single,
                                     const std::string& plural, const char* prefix, int dimension) {
  if (root.has(single) && root.has(plural)) {
    root.fail(plural, "give either '" + single + "' or '" + plural + "', not both");
  }
  if (!root.has(plural)) return {read_player(root.map(single), dimension)};
  const YAML::Node list = root.node(plural);
  if (!list.IsSequence()) root.fail(plural, "expected a list of players such as [{position: [1, 0], speed: 1}]");
  if (list.size() == 0) root.fail(plural, "the list is empty: give at least one player");
  std::vector<PlayerSpec> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    YamlMap item(list[k], source, plural + "[" + std::to_string(k) + "]");
    const auto name = item.optional_string("name");
    PlayerSpec p = read_player(item, dimension);
    p.name = name ? limits::check_text(*name, item.where() + ": name") : prefix + std::to_string(k + 1);
    out.push_back(p);
  }
  return out;
}

}  // namespace

void set_players(Scenario& s, std::vector<PlayerSpec> pursuers, std::vector<PlayerSpec> evaders) {
  if (pursuers.size() == 1 && evaders.size() == 1) {
    s.pursuer = pursuers[0];
    s.evader = evaders[0];
    s.pursuer.name = s.evader.name = "";
    s.pursuers.clear();
    s.evaders.clear();
  } else {
    s.pursuer = s.evader = PlayerSpec{};
    s.pursuers = std::move(pursuers);
    s.evaders = std::move(evaders);
  }
}

int TargetSpec::dimension() const {
  if (kind == Kind::expression) return expression_dimension(expression);
  return kind == Kind::sphere || kind == Kind::ellipsoid ? 3 : 2;
}

std::shared_ptr<const Target> TargetSpec::build() const {
  if (dimension() == 3) {
    throw Error("the target is 3-D (" +
                std::string(kind == Kind::sphere ? "a sphere" : kind == Kind::ellipsoid ? "an ellipsoid" : "h(x, y, z)") +
                "): this command takes 2-D scenarios only; 3-D scenarios work with solve, barrier, render and animate");
  }
  switch (kind) {
    case Kind::circle: return make_circle_target(center, radius);
    case Kind::ellipse: return make_ellipse_target(center, semi_axes, rotation_deg);
    case Kind::polygon: return make_polygon_target(vertices);
    case Kind::sphere:
    case Kind::ellipsoid:
    case Kind::expression: break;
  }
  TargetOptions options;
  options.interior_point = interior_point;
  options.strict = strict;
  options.accept_non_convex = accept_non_convex;
  options.accept_non_smooth = accept_non_smooth;
  return make_expression_target(expression, options);
}

std::shared_ptr<const TargetSet<3>> TargetSpec::build3() const {
  if (kind == Kind::sphere) return make_sphere_target(center3, radius);
  if (kind == Kind::ellipsoid) return make_ellipsoid_target(center3, semi_axes3, rotation3_deg);
  if (dimension() == 3) {
    TargetOptionsOf<3> options;
    options.interior_point = interior_point3;
    options.strict = strict;
    options.accept_non_convex = accept_non_convex;
    options.accept_non_smooth = accept_non_smooth;
    return make_expression_target3(expression, options);
  }
  throw Error("the target is 2-D: give a sphere, an ellipsoid or h(x, y, z) for a 3-D scenario");
}

Scenario load_scenario(const std::string& path) {
  YamlMap root(load_yaml_file(path), path, "");
  Scenario s;
  s.source = path;
  s.title = limits::check_text(root.optional_string("title").value_or(""), root.where() + ": title");
  s.target = read_target(root.map("target"));
  std::vector<PlayerSpec> pursuers = read_players(root, path, "pursuer", "pursuers", "P", s.target->dimension());
  std::vector<PlayerSpec> evaders = read_players(root, path, "evader", "evaders", "E", s.target->dimension());
  set_players(s, std::move(pursuers), std::move(evaders));
  s.simulation.capture_radius = root.optional_number("capture_radius");
  if (auto a = root.optional_string("attack_solver")) {
    try {
      s.attack_solver = parse_attack_solver(*a);
    } catch (const Error& e) {
      root.fail("attack_solver", e.what());
    }
  }
  if (auto sim = root.optional_map("simulation")) {
    s.simulation.dt = sim->optional_number("dt").value_or(s.simulation.dt);
    s.simulation.t_max = sim->optional_number("t_max").value_or(s.simulation.t_max);
    sim->finish();
  }
  if (root.has("figure")) s.figure = root.node("figure");
  if (root.has("animation")) s.animation = root.node("animation");
  root.finish();
  return s;
}

void Scenario::require_complete(EvaderPosition evader_position) const {
  const std::string in = source == "command line" ? "" : " (scenario " + source + ")";
  if (is_team()) {
    throw Error("a team scenario (" + std::to_string(pursuers.size()) + " pursuers, " + std::to_string(evaders.size()) + " evaders)" +
                in + ": only `solve`, `simulate`, `render`, `animate`, `build` and `report` play team games so far; give one pursuer and one evader");
  }
  if (!target) throw Error("no target" + in + ": pass --target EXPR or a scenario file with a 'target' section");
  if (!pursuer.position) throw Error("no pursuer position" + in + ": pass --pursuer X,Y");
  if (!evader.position && evader_position == EvaderPosition::required) throw Error("no evader position" + in + ": pass --evader X,Y");
  if (!pursuer.speed) throw Error("no pursuer speed" + in + ": pass --vp V");
  if (!evader.speed) throw Error("no evader speed" + in + ": pass --ve V");
  const int d = dimension();
  for (const auto* p : {&pursuer, &evader}) {
    if (!p->position || p->z.has_value() == (d == 3)) continue;
    const char* who = p == &pursuer ? "pursuer" : "evader";
    throw Error(std::string(who) + " position has " + (d == 3 ? "2" : "3") + " coordinates but the target is " +
                std::to_string(d) + "-D" + in + ": give " + (d == 3 ? "X,Y,Z ([x, y, z])" : "X,Y ([x, y])") +
                " for every position, or a " + (d == 3 ? "3-D target (sphere, ellipsoid, h(x, y, z))" : "2-D target"));
  }
}

void Scenario::require_complete_team() const {
  const std::string in = source == "command line" ? "" : " (scenario " + source + ")";
  if (!target) throw Error("no target" + in + ": pass --target EXPR or a scenario file with a 'target' section");
  if (dimension() == 3) throw Error("a team scenario with a 3-D target" + in + ": team games are played in the plane only");
  for (const auto* side : {&pursuers, &evaders}) {
    const bool p = side == &pursuers;
    for (const PlayerSpec& player : *side) {
      const std::string who = std::string(p ? "pursuer " : "evader ") + player.name;
      if (!player.position) throw Error("no position for " + who + in + (p ? ": pass --pursuer X,Y for each pursuer" : ": pass --evader X,Y for each evader"));
      if (!player.speed) throw Error("no speed for " + who + in + (p ? ": pass --vp V (one value, or one per pursuer)" : ": pass --ve V (one value, or one per evader)"));
      if (player.z) throw Error(who + " position has 3 coordinates but the target is 2-D" + in + ": give X,Y ([x, y])");
    }
  }
}

GameState Scenario::state() const { return {*pursuer.position, *evader.position}; }

GameState3 Scenario::state3() const {
  return {Vec3(pursuer.position->x(), pursuer.position->y(), pursuer.z.value_or(0.0)),
          Vec3(evader.position->x(), evader.position->y(), evader.z.value_or(0.0))};
}

Speeds Scenario::speeds() const { return {*pursuer.speed, *evader.speed}; }

}  // namespace tptdg
