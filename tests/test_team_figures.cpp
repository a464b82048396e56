// Team figures and animations (issue 8, item 4): the winning region's boundary on the geometry,
// the lens outlines, what the team panel draws and where, deterministic renders and frames.
#include <doctest/doctest.h>

#include <cmath>
#include <numbers>

#include "figure_settings.hpp"
#include "game_panel.hpp"
#include "team_animation.hpp"
#include "team_panel.hpp"
#include "test_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/game.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/team/team_game.hpp"

using namespace tptdg;
using namespace tptdg::figures;

namespace {

const std::string k_team = std::string(TPTDG_SOURCE_DIR) + "/examples/team-3v2.yaml";

const TeamGamePlay& team_3v2() {
  static const TeamGamePlay g = [] {
    const Scenario s = load_scenario(k_team);
    return play_team(s, s.target->build(), {});
  }();
  return g;
}

const render::Style& paper() {
  static const render::Style s = render::find_style("paper", game_roles());
  return s;
}

// Winding number of a closed polygon about p.
int winding(const std::vector<Vec2>& loop, const Vec2& p) {
  double total = 0.0;
  for (std::size_t k = 0; k < loop.size(); ++k) {
    const Vec2 a = loop[k] - p, b = loop[(k + 1) % loop.size()] - p;
    total += std::atan2(cross(a, b), a.dot(b));
  }
  return static_cast<int>(std::lround(total / (2.0 * std::numbers::pi)));
}

double distance_to_polyline(const std::vector<Vec2>& points, const Vec2& p) {
  double best = INFINITY;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const Vec2 d = points[k + 1] - points[k];
    const double s = std::clamp((p - points[k]).dot(d) / d.squaredNorm(), 0.0, 1.0);
    best = std::min(best, (points[k] + s * d - p).norm());
  }
  return best;
}

int markers_with(const render::Scene& scene, const render::Look& look) {
  int n = 0;
  for (const auto& item : scene.items()) n += std::holds_alternative<render::MarkerShape>(item.shape) && item.look == look;
  return n;
}

bool marker_at(const render::Scene& scene, const render::Look& look, const Vec2& at) {
  for (const auto& item : scene.items()) {
    if (const auto* m = std::get_if<render::MarkerShape>(&item.shape); m && item.look == look && (m->at - at).norm() < 1e-12) return true;
  }
  return false;
}

}  // namespace

TEST_SUITE("team_figures") {
  TEST_CASE("team_barrier_at: one pursuer gives the paper's B, at a pursuer, the limit of the shrinking lens") {
    const Scenario s = load_scenario(k_team);
    const auto target = s.target->build();
    const std::vector<team::Player> one{{"P", {1.5, -2.0}, 1.0}};
    for (const Vec2& x : {Vec2(3, 0), Vec2(-2, 2.5), Vec2(0.5, 0.2), Vec2(4, -4)}) {
      CAPTURE(x.transpose());
      CHECK(team::team_barrier_at(*target, one, x, 0.7) == doctest::Approx(barrier(*target, {one[0].position, x}, 0.7)).epsilon(1e-12));
    }
    const auto& pursuers = team_3v2().game.pursuers;
    for (const team::Player& p : pursuers) {
      const double at = team::team_barrier_at(*target, pursuers, p.position, 0.85);
      CHECK(at == doctest::Approx(target->project(p.position).distance));
      CHECK(team::team_barrier_at(*target, pursuers, p.position + Vec2(1e-9, 0), 0.85) == doctest::Approx(at).epsilon(1e-6));
    }
  }

  TEST_CASE("team_winning_region: every vertex has |B_all| <= 1e-9, a loop round the target, on the brute-force zeros") {
    const TeamGamePlay& g = team_3v2();
    const double v = 0.85;
    const team::WinningRegion r =
        team::team_winning_region(*g.target, g.game.pursuers, v, Vec2(-6, -6), Vec2(7, 6), k_region_nodes);
    REQUIRE(!r.curves.empty());
    std::size_t vertices = 0;
    const team::RegionCurve* around = nullptr;
    for (const team::RegionCurve& c : r.curves) {
      for (const Vec2& p : c.points) {
        CHECK(std::abs(team::team_barrier_at(*g.target, g.game.pursuers, p, v)) <= team::k_region_tolerance);
      }
      vertices += c.points.size();
      if (c.closed && winding(c.points, Vec2(0, 0)) != 0) around = &c;
    }
    CHECK(vertices > 100);
    // The target's centre is the evader's (B <= 0) and the loop round it is the boundary there.
    REQUIRE(around != nullptr);
    CHECK(team::team_barrier_at(*g.target, g.game.pursuers, Vec2(0, 0), v) <= 0.0);
    // An independent search: along rays from the centre, the first sign change of B_all found by
    // dense sampling lies on the traced curve (within a grid cell: the curve's chords between
    // exact vertices cut corners by less than that).
    const double cell = 13.0 / (k_region_nodes - 1);
    for (int k = 0; k < 24; ++k) {
      const Vec2 u(std::cos(2 * std::numbers::pi * k / 24 + 0.1), std::sin(2 * std::numbers::pi * k / 24 + 0.1));
      double a = 0.0;
      for (double s = 0.01; s < 5.5; s += 0.01) {
        if (team::team_barrier_at(*g.target, g.game.pursuers, s * u, v) > 0.0) break;
        a = s;
      }
      if (a >= 5.49) continue;  // no zero inside the box along this ray
      double lo = a, hi = a + 0.01;
      for (int i = 0; i < 60; ++i) {
        const double m = 0.5 * (lo + hi);
        (team::team_barrier_at(*g.target, g.game.pursuers, m * u, v) > 0.0 ? hi : lo) = m;
      }
      CAPTURE(k);
      std::vector<Vec2> loop = around->points;
      loop.push_back(loop.front());
      CHECK(distance_to_polyline(loop, lo * u) < cell);
    }
  }

  TEST_CASE("team_winning_region: bad boxes, grids and speeds are one-line errors") {
    const TeamGamePlay& g = team_3v2();
    CHECK_THROWS_WITH_AS(team::team_winning_region(*g.target, g.game.pursuers, 1.0, Vec2(-1, -1), Vec2(1, 1), 20),
                         doctest::Contains("is not below pursuer P1's speed 1"), Error);
    CHECK_THROWS_WITH_AS(team::team_winning_region(*g.target, g.game.pursuers, 0.5, Vec2(1, -1), Vec2(1, 1), 20),
                         doctest::Contains("box is empty"), Error);
    CHECK_THROWS_WITH_AS(team::team_winning_region(*g.target, g.game.pursuers, 0.5, Vec2(-1, -1), Vec2(1, 1), 2),
                         doctest::Contains("at least 3 nodes"), Error);
  }

  TEST_CASE("lens_outline: counter-clockwise points on the lens boundary") {
    const TeamGamePlay& g = team_3v2();
    const TeamMoment m = team_start(g);
    for (int j = 0; j < 2; ++j) {
      for (const std::vector<int>& group : {std::vector<int>{}, std::vector<int>{0, 2}, std::vector<int>{1}}) {
        const team::Lens lens = evader_lens(g.game, m.positions, j, group);
        REQUIRE(!lens.empty());
        const std::vector<Vec2> outline = lens_outline(lens);
        REQUIRE(outline.size() > 50);
        double area = 0.0;
        for (std::size_t k = 0; k < outline.size(); ++k) {
          CHECK(std::abs(lens.signed_distance(outline[k])) < 1e-9);
          area += cross(outline[k], outline[(k + 1) % outline.size()]);
        }
        CHECK(area > 0.0);
        CHECK(winding(outline, m.positions[3 + j]) == 1);  // the evader is inside its lens
      }
    }
  }

  TEST_CASE("team roles: pursuers and evaders differ in marker shape in every style and preset (grey print)") {
    for (const char* name : {"paper", "slides", "web"}) {
      for (const char* preset : {"", "ieee-column", "beamer-16x9"}) {
        CAPTURE(name);
        CAPTURE(preset);
        const render::Style style = find_figure_style(name, "", preset);
        CHECK(style.role("team_pursuer").marker != style.role("team_evader").marker);
        CHECK(style.role("capture_event").marker != style.role("attack_event").marker);
        CHECK(style.role("lens").fill);
        CHECK(style.role("free_lens").fill);
        CHECK(style.role("lens").fill->a < 0.5);  // translucent: what lies under a lens shows
      }
    }
  }

  TEST_CASE("team_panel: every player marked and named, a lens per evader, the links of every group, the events") {
    const TeamGamePlay& g = team_3v2();
    const render::Panel p = team_panel(g, paper(), default_layers());
    for (const team::Player& x : g.game.pursuers) CHECK(marker_at(p.scene, paper().role("team_pursuer"), x.position));
    for (const team::Player& x : g.game.evaders) CHECK(marker_at(p.scene, paper().role("team_evader"), x.position));
    int names = 0, lenses = 0, links = 0, region = 0;
    for (const auto& item : p.scene.items()) {
      if (const auto* t = std::get_if<render::TextShape>(&item.shape)) names += t->avoid_data;
      if (std::holds_alternative<render::PathShape>(item.shape)) {
        lenses += item.look == paper().role("lens") || item.look == paper().role("free_lens");
        links += item.look == paper().role("assignment");
        region += item.look == paper().role("team_barrier");
      }
    }
    CHECK(names == 5);
    CHECK(lenses == 2);
    std::size_t members = 0;
    for (const team::Group& group : g.solution.assignment) members += group.pursuers.size();
    CHECK(links == static_cast<int>(members));
    CHECK(members > 0);
    CHECK(region >= 1);
    int captured = 0, attacked = 0;
    for (const team::TeamEvaderResult& e : g.result.evaders) {
      if (e.outcome == team::TeamOutcome::captured) {
        ++captured;
        CHECK(marker_at(p.scene, paper().role("capture_event"), e.final));
      }
      if (e.outcome == team::TeamOutcome::attack) {
        ++attacked;
        CHECK(marker_at(p.scene, paper().role("attack_event"), e.final));
      }
    }
    CHECK(markers_with(p.scene, paper().role("capture_event")) == captured);
    CHECK(markers_with(p.scene, paper().role("attack_event")) == attacked);
    // Every element has a legend row.
    std::vector<std::string> labels;
    for (const auto& e : p.scene.legend_entries()) labels.push_back(e.label);
    for (const std::string& want : {std::string("Target"), std::string(k_team_pursuers), std::string(k_team_evaders),
                                    std::string(k_assignment), team_region_label(g)}) {
      CAPTURE(want);
      CHECK(std::find(labels.begin(), labels.end(), want) != labels.end());
    }
  }

  TEST_CASE("render of team-3v2: byte-identical twice, a pursuer's fill at its pixel, lens shading inside and not outside") {
    const TeamGamePlay& g = team_3v2();
    FigureSettings settings;
    settings.layers = parse_layers("target,dominance");  // the lenses and the players alone
    settings.caption = "";
    const render::Figure fig = team_scenario_figure(g, paper(), settings);
    const render::RenderOptions o{800, std::nullopt, std::nullopt};
    const std::string a = render::render_bytes(fig, paper(), render::OutputFormat::png, o);
    CHECK(a == render::render_bytes(team_scenario_figure(g, paper(), settings), paper(), render::OutputFormat::png, o));
    CHECK(render::render_bytes(fig, paper(), render::OutputFormat::svg) ==
          render::render_bytes(team_scenario_figure(g, paper(), settings), paper(), render::OutputFormat::svg));
    // Plain locals, not a structured binding: clang 14 cannot capture one in a lambda.
    const auto resolved = render::resolve_render(fig, paper(), o);
    const render::FigureLayout& layout = resolved.first;
    const render::RenderSize& size = resolved.second;
    const render::Image image = render::render_image(fig, paper(), o);
    const auto pixel = [&](const Vec2& world) {
      const Vec2 pt = layout.panels.front().to_page(world) * size.px_per_pt;
      return image.at(static_cast<int>(pt.x()), static_cast<int>(pt.y()));
    };
    const render::Color fill = *paper().role("team_pursuer").fill;
    for (const team::Player& p : g.game.pursuers) {
      const std::uint32_t c = pixel(p.position);
      CAPTURE(p.name);
      CHECK(std::abs(static_cast<int>((c >> 16) & 0xFF) - static_cast<int>(std::lround(255 * fill.r))) <= 2);
      CHECK(std::abs(static_cast<int>((c >> 8) & 0xFF) - static_cast<int>(std::lround(255 * fill.g))) <= 2);
      CHECK(std::abs(static_cast<int>(c & 0xFF) - static_cast<int>(std::lround(255 * fill.b))) <= 2);
    }
    // Points well inside a lens (away from its outline and the markers) are tinted; points well
    // outside every lens and the target are the white page.
    const TeamMoment m = team_start(g);
    std::vector<team::Lens> lenses;
    for (int j = 0; j < 2; ++j) {
      const team::Group* group = nullptr;
      for (const team::Group& x : m.assignment) if (x.evader == j) group = &x;
      lenses.push_back(evader_lens(g.game, m.positions, j, group ? group->pursuers : std::vector<int>{}));
    }
    const render::Rect world = layout.panels.front().world;
    int inside = 0, outside = 0;
    for (int iy = 1; iy < 40; ++iy) {
      for (int ix = 1; ix < 40; ++ix) {
        const Vec2 x(world.min.x() + world.width() * ix / 40.0, world.min.y() + world.height() * iy / 40.0);
        double near_marker = INFINITY;
        for (const Vec2& q : m.positions) near_marker = std::min(near_marker, (q - x).norm());
        if (near_marker < 0.3 || std::abs(x.norm() - 1.0) < 0.1) continue;
        double depth = INFINITY;
        for (const team::Lens& l : lenses) depth = std::min(depth, l.signed_distance(x));
        const std::uint32_t c = pixel(x);
        const bool white = (c & 0xFFFFFF) == 0xFFFFFF;
        if (depth < -0.05) {
          ++inside;
          CHECK_FALSE(white);
        }
        if (depth > 0.05 && x.norm() > 1.1) {
          ++outside;
          CHECK(white);
        }
      }
    }
    CHECK(inside > 10);
    CHECK(outside > 100);
  }

  TEST_CASE("TeamAnimation: frames are byte-identical drawn twice, lenses and the assignment recomputed per frame") {
    auto g = std::make_shared<const TeamGamePlay>(team_3v2());
    const render::Style style = render::find_style("slides", game_roles());
    AnimationTiming timing;
    timing.fps = 4;
    timing.duration = 2.0;
    const FrameClock clock = make_frame_clock(g->result.t_final, timing, "nothing");
    const TeamAnimation a(g, style, clock, default_layers(), 640, 360);
    REQUIRE(a.frame_count() == 9);
    render::Image one, two;
    for (const int i : {0, 4, a.frame_count() - 1}) {
      a.draw(i, one);
      a.draw(i, two);
      CHECK(one.pixels == two.pixels);
    }
    // Drawn incrementally (the target, axes, legend and caption once), every frame is the one
    // render_image draws from scratch, byte for byte.
    for (int i = 0; i < a.frame_count(); ++i) {
      a.draw(i, one);
      CHECK(one.pixels == render::render_image(a.frame_figure(i), style, {640, 360, std::nullopt}).pixels);
    }
    // At t = 0 the frame's assignment is the solution's; later it is solved afresh for the
    // positions then (recomputed: it matches solve_team on the interpolated state).
    CHECK(team_moment_at(*g, 0.0).assignment.size() == g->solution.assignment.size());
    const double t = 0.5 * g->result.t_final;
    const TeamMoment m = team_moment_at(*g, t);
    team::TeamGame now;
    for (std::size_t i = 0; i < 3; ++i) now.pursuers.push_back({g->game.pursuers[i].name, m.positions[i], g->game.pursuers[i].speed});
    std::vector<int> index;
    for (std::size_t j = 0; j < 2; ++j) {
      if (!m.active[j]) continue;
      now.evaders.push_back({g->game.evaders[j].name, m.positions[3 + j], g->game.evaders[j].speed});
      index.push_back(static_cast<int>(j));
    }
    if (!now.evaders.empty()) {
      const auto solved = team::solve_team(*g->target, now, {g->max_group}).assignment;
      REQUIRE(solved.size() == m.assignment.size());
      for (std::size_t k = 0; k < solved.size(); ++k) {
        CHECK(index[solved[k].evader] == m.assignment[k].evader);
        CHECK(solved[k].pursuers == m.assignment[k].pursuers);
      }
    }
    // Each frame draws one lens per evader still in the game.
    for (const int i : {0, a.frame_count() - 1}) {
      const render::Figure f = a.frame_figure(i);
      const TeamMoment at = team_moment_at(*g, clock.time_of(i));
      int lenses = 0;
      for (const auto& item : f.panels.front().scene.items()) {
        lenses += item.look == style.role("lens") || item.look == style.role("free_lens");
      }
      CHECK(lenses == static_cast<int>(std::count(at.active.begin(), at.active.end(), true)));
    }
  }
}
