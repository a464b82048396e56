#include <doctest/doctest.h>

#include <algorithm>
#include <functional>
#include <numbers>
#include <memory>
#include <cmath>
#include <limits>
#include <random>

#include "tptdg/error.hpp"
#include "tptdg/game.hpp"

using namespace tptdg;

namespace {

constexpr const char* k_paper = "x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4";

struct RandomState {
  GameState state;
  double barrier;
};

// States with |B| >= margin, the evader well outside the target and the players apart, so the
// value is smooth around them (the formulas switch at B = 0 and are singular at the target).
std::vector<RandomState> random_states(const Target& t, double gamma, bool capture_set, int count, unsigned seed) {
  std::mt19937 rng(seed);
  const auto [lo, hi] = t.bounding_box();
  const Vec2 centre = 0.5 * (lo + hi);
  const double r = t.size();
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<RandomState> out;
  while (static_cast<int>(out.size()) < count) {
    const GameState s{centre + 2.5 * r * Vec2(u(rng), u(rng)), centre + 2.5 * r * Vec2(u(rng), u(rng))};
    if ((s.pursuer - s.evader).norm() < 0.3 * r || t.project(s.evader).distance < 0.1 * r) continue;
    const double b = barrier(t, s, gamma);
    if (std::abs(b) < 0.05 * r || (b > 0) != capture_set) continue;
    out.push_back({s, b});
  }
  return out;
}

// Central differences of the value over the four state coordinates.
std::pair<Vec2, Vec2> value_gradients(const Target& t, const GameState& s, double gamma, double h) {
  Vec2 gp, ge;
  for (int k = 0; k < 2; ++k) {
    const Vec2 d = k == 0 ? Vec2(h, 0) : Vec2(0, h);
    gp[k] = (game_value(t, {s.pursuer + d, s.evader}, gamma) - game_value(t, {s.pursuer - d, s.evader}, gamma)) / (2 * h);
    ge[k] = (game_value(t, {s.pursuer, s.evader + d}, gamma) - game_value(t, {s.pursuer, s.evader - d}, gamma)) / (2 * h);
  }
  return {gp, ge};
}

// Brute force for x†: the best of a dense boundary sampling under the constraint f <= 0.
Vec2 brute_force_attack_point(const Target& t, const GameState& s, double gamma) {
  double best = std::numeric_limits<double>::infinity();
  Vec2 best_point;
  for (const auto& curve : t.boundary()) {
    for (const auto& b : curve->sample(100000)) {
      const double f = -(b.point - s.pursuer).norm() + (b.point - s.evader).norm() / gamma;
      if (f <= 0.0 && f < best) {
        best = f;
        best_point = b.point;
      }
    }
  }
  return best_point;
}


// Targets with a support function sigma(n) = max over Omega of n . z computed independently: the
// circle's closed form, the largest n . z over a polygon's vertices, over 200,000 points of an
// ellipse's parametrisation.
struct SupportCase {
  const char* name;
  std::shared_ptr<const Target> target;
  std::vector<Vec2> points;  // sigma(n) = max over these of n . z (to ~1e-10)
};

std::vector<Vec2> ellipse_points(const Vec2& c, const Vec2& axes, double degrees, int count) {
  const double a = degrees * std::numbers::pi / 180.0;
  std::vector<Vec2> out;
  for (int k = 0; k < count; ++k) {
    const double t = 2.0 * std::numbers::pi * k / count;
    const Vec2 local(axes.x() * std::cos(t), axes.y() * std::sin(t));
    out.push_back(c + Vec2(std::cos(a) * local.x() - std::sin(a) * local.y(), std::sin(a) * local.x() + std::cos(a) * local.y()));
  }
  return out;
}

double sigma(const SupportCase& c, const Vec2& n) {
  double best = -std::numeric_limits<double>::infinity();
  for (const Vec2& p : c.points) best = std::max(best, n.dot(p));
  return best;
}

const std::vector<Vec2> k_pentagon = {{-1, -1}, {2, -0.5}, {2.5, 1}, {0, 2}, {-1.5, 0.5}};

std::vector<SupportCase> support_cases() {
  return {
      {"circle", make_circle_target({0.5, -0.3}, 1.2), ellipse_points({0.5, -0.3}, {1.2, 1.2}, 0, 200000)},
      {"ellipse", make_ellipse_target({0.5, -1}, {3, 1}, 35), ellipse_points({0.5, -1}, {3, 1}, 35, 200000)},
      {"polygon", make_polygon_target(k_pentagon), k_pentagon},
      // The boundary search (no closed form): an ellipse and a diamond written as expressions.
      {"expression ellipse", make_expression_target("(x - 0.2)^2/4 + (y + 0.1)^2 - 1"),
       ellipse_points({0.2, -0.1}, {2, 1}, 0, 200000)},
      {"expression diamond", make_expression_target("abs(x - 0.3) + abs(y) - 1"), {{1.3, 0}, {0.3, 1}, {-0.7, 0}, {0.3, -1}}},
  };
}

// B by the textbook formula dist(C, Omega) - R in long double (64-bit mantissa, ~19 digits;
// C and R ~1e6 at gamma = 0.999999 leave ~13), with each target's nearest point found in long
// double too: the circle's closed form, the nearest edge point of a polygon, and for the ellipse
// Newton's method on the parameter t of (a cos t, b sin t) from the best of 4096 samples.
using LD = long double;
struct LdVec {
  LD x, y;
};
LD ld_norm(LD x, LD y) { return std::sqrt(x * x + y * y); }

struct LdApollonius {
  LdVec c;
  LD r;
};
LdApollonius ld_apollonius(const GameState& s, double gamma) {
  const LD g = gamma, g2 = g * g, e = 1.0L - g2;
  return {{(s.evader.x() - g2 * s.pursuer.x()) / e, (s.evader.y() - g2 * s.pursuer.y()) / e},
          g * ld_norm(LD(s.evader.x()) - s.pursuer.x(), LD(s.evader.y()) - s.pursuer.y()) / e};
}

LD ld_distance_circle(const LdVec& q, const Vec2& centre, double radius) {
  return ld_norm(q.x - centre.x(), q.y - centre.y()) - radius;
}

LD ld_distance_polygon(const LdVec& q, const std::vector<Vec2>& v) {
  LD best = std::numeric_limits<LD>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const LdVec a{v[i].x(), v[i].y()}, b{v[(i + 1) % v.size()].x(), v[(i + 1) % v.size()].y()};
    const LD dx = b.x - a.x, dy = b.y - a.y;
    LD t = ((q.x - a.x) * dx + (q.y - a.y) * dy) / (dx * dx + dy * dy);
    t = std::clamp(t, 0.0L, 1.0L);
    best = std::min(best, ld_norm(q.x - a.x - t * dx, q.y - a.y - t * dy));
  }
  return best;
}

LD ld_distance_ellipse(const LdVec& q, const Vec2& centre, const Vec2& axes, double degrees) {
  const LD angle = LD(degrees) * std::numbers::pi_v<LD> / 180.0L;
  const LD dx = q.x - centre.x(), dy = q.y - centre.y();
  const LD u = std::cos(angle) * dx + std::sin(angle) * dy, v = -std::sin(angle) * dx + std::cos(angle) * dy;
  const LD a = axes.x(), b = axes.y();
  const auto squared = [&](LD t) { return (u - a * std::cos(t)) * (u - a * std::cos(t)) + (v - b * std::sin(t)) * (v - b * std::sin(t)); };
  LD t = 0.0L;
  for (int k = 0; k < 4096; ++k) {
    const LD s = 2.0L * std::numbers::pi_v<LD> * k / 4096;
    if (squared(s) < squared(t)) t = s;
  }
  for (int i = 0; i < 60; ++i) {  // Newton on the derivative of the squared distance
    const LD c = std::cos(t), sn = std::sin(t);
    const LD d1 = 2.0L * (u - a * c) * a * sn - 2.0L * (v - b * sn) * b * c;
    const LD d2 = 2.0L * a * a * sn * sn + 2.0L * (u - a * c) * a * c + 2.0L * b * b * c * c + 2.0L * (v - b * sn) * b * sn;
    t -= d1 / d2;
  }
  return std::sqrt(squared(t));
}

}  // namespace

TEST_SUITE("game") {
  TEST_CASE("solve_game: the paper's reference values (docs/math.md)") {
    const auto t = make_expression_target(k_paper);
    const GameSolution s = solve_game(*t, {{1, -0.5}, {3, 1}}, {1.0, 0.7});
    CHECK(s.gamma == doctest::Approx(0.7));
    CHECK(s.apollonius.center.x() == doctest::Approx(4.921569).epsilon(1e-6));
    CHECK(s.apollonius.center.y() == doctest::Approx(2.441176).epsilon(1e-6));
    CHECK(s.apollonius.radius == doctest::Approx(3.431373).epsilon(1e-6));
    CHECK(s.projection.point.x() == doctest::Approx(1.394712).epsilon(1e-6));
    CHECK(s.projection.point.y() == doctest::Approx(1.878728).epsilon(1e-6));
    CHECK(s.barrier == doctest::Approx(0.140051).epsilon(1e-5));
    CHECK(s.winner == Winner::pursuer);
    CHECK(s.game == GameKind::capture);
    CHECK(s.value == doctest::Approx(0.140051).epsilon(1e-5));
    CHECK(s.point.x() == doctest::Approx(1.533015).epsilon(1e-6));
    CHECK(s.point.y() == doctest::Approx(1.900784).epsilon(1e-6));
    // Apollonius facts: |C - xE| = gamma R, |C - xP| = R / gamma; x* on the circle.
    CHECK((s.apollonius.center - Vec2(3, 1)).norm() == doctest::Approx(0.7 * s.apollonius.radius));
    CHECK((s.apollonius.center - Vec2(1, -0.5)).norm() == doctest::Approx(s.apollonius.radius / 0.7));
    CHECK((s.point - s.apollonius.center).norm() == doctest::Approx(s.apollonius.radius));
    // Vc = dist(x*, Omega).
    CHECK(t->project(s.point).distance == doctest::Approx(s.value).epsilon(1e-12));

    const GameSolution a = solve_game(*t, {{1, -0.5}, {2.5, 1}}, {1.0, 0.7});
    CHECK(a.barrier == doctest::Approx(-0.305).epsilon(2e-3));
    CHECK(a.winner == Winner::evader);
    CHECK(a.game == GameKind::attack);
    CHECK(a.attack.converged);
    CHECK(std::abs(t->h(a.point)) < 1e-12);
    CHECK(a.value == doctest::Approx((a.point - Vec2(1, -0.5)).norm() - (a.point - Vec2(2.5, 1)).norm() / 0.7));
  }

  TEST_CASE("barrier: matches the closed form for a circle (Garcia et al.)") {
    const Vec2 c(0.5, -0.3);
    const double rho = 1.2;
    const auto t = make_circle_target(c, rho);
    const auto e = make_expression_target("(x - 0.5)^2 + (y + 0.3)^2 - 1.44");
    for (const RandomState& r : random_states(*t, 0.6, true, 20, 1)) {
      const ApolloniusCircle a = apollonius_circle(r.state.pursuer, r.state.evader, 0.6);
      const double closed = (a.center - c).norm() - rho - a.radius;
      CHECK(r.barrier == doctest::Approx(closed).epsilon(1e-13));
      CHECK(barrier(*e, r.state, 0.6) == doctest::Approx(closed).epsilon(1e-12));
    }
    for (const RandomState& r : random_states(*t, 0.6, false, 20, 2)) {
      const ApolloniusCircle a = apollonius_circle(r.state.pursuer, r.state.evader, 0.6);
      const double closed = (a.center - c).norm() <= rho ? -a.radius : (a.center - c).norm() - rho - a.radius;
      CHECK(r.barrier == doctest::Approx(closed).epsilon(1e-13));
    }
  }

  TEST_CASE("game_value: HJI residual and strategy directions from central differences") {
    // vP |grad_P V| = vE |grad_E V|; capture set: uP = grad_P V/|.|, uE = -grad_E V/|.|;
    // attack set: both signs flip (docs/math.md, "Checks").
    const Speeds speeds{1.0, 0.7};
    const double gamma = speeds.gamma();
    const auto paper = make_expression_target(k_paper);
    const auto ellipse = make_ellipse_target({0, 0}, {2, 0.8}, 30);
    const auto quartic = make_expression_target("x^4 + 2*y^4 + x*y - 1");
    double worst = 0.0;
    for (const Target* t : {paper.get(), ellipse.get(), quartic.get()}) {
      for (const bool capture : {true, false}) {
        for (const RandomState& r : random_states(*t, gamma, capture, 8, capture ? 3 : 4)) {
          CAPTURE(t->description());
          CAPTURE(r.state.pursuer);
          CAPTURE(r.state.evader);
          const auto [gp, ge] = value_gradients(*t, r.state, gamma, 1e-5);
          const double residual = speeds.pursuer * gp.norm() - speeds.evader * ge.norm();
          worst = std::max(worst, std::abs(residual));
          CHECK(std::abs(residual) <= 1e-7);
          CHECK(hji_check(*t, r.state, speeds).residual == doctest::Approx(residual).epsilon(1e-12));
          const GameSolution s = solve_game(*t, r.state, speeds, {AttackSolver::newton});
          const double sign = capture ? 1.0 : -1.0;
          CHECK((s.u_pursuer - sign * gp.normalized()).norm() < 1e-6);
          CHECK((s.u_evader + sign * ge.normalized()).norm() < 1e-6);
        }
      }
    }
    MESSAGE("largest HJI residual: " << worst);
  }

  TEST_CASE("solve_attack_point: equals a dense brute-force boundary search") {
    const auto paper = make_expression_target(k_paper);
    const auto ellipse = make_ellipse_target({0, 0}, {2.5, 0.5}, 10);  // thin: f has two local minima
    const auto quartic = make_expression_target("x^4 + 2*y^4 + x*y - 1");
    for (const Target* t : {paper.get(), ellipse.get(), quartic.get()}) {
      for (const RandomState& r : random_states(*t, 0.7, false, 10, 5)) {
        CAPTURE(t->description());
        CAPTURE(r.state.pursuer);
        CAPTURE(r.state.evader);
        const AttackPoint a = solve_attack_point(*t, r.state.pursuer, r.state.evader, 0.7, AttackSolver::newton);
        REQUIRE(a.converged);
        const Vec2 brute = brute_force_attack_point(*t, r.state, 0.7);
        const auto f = [&](const Vec2& z) { return -(z - r.state.pursuer).norm() + (z - r.state.evader).norm() / 0.7; };
        CHECK(a.objective <= f(brute) + 1e-12);           // at least as good as every sample
        CHECK((a.point - brute).norm() < 2e-3);           // and in the same place
        CHECK(std::abs(t->h(a.point)) / t->jet(a.point).gradient.norm() < 1e-12);
        CHECK((a.point - r.state.evader).norm() <= 0.7 * (a.point - r.state.pursuer).norm());
      }
    }
  }

  TEST_CASE("solve_attack_point: at a kink of a non-smooth boundary Ipopt's failure is not returned") {
    // The diamond |x| + |y| <= 1: from this state the attack point is the corner (0, 1) (a dense
    // search of the four edges agrees), where Ipopt, with no gradient of h, does not converge.
    const auto diamond = make_expression_target("abs(x) + abs(y) - 1");
    const Vec2 xp(3, 0), xe(0, 2);
    const auto f = [&](const Vec2& z) { return -(z - xp).norm() + (z - xe).norm() / 0.5; };
    const Vec2 corners[] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}, {1, 0}};
    Vec2 brute(0, 0);
    double brute_f = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 400000; ++k) {
      const double s = 4.0 * k / 400000, u = s - std::floor(s);
      const int e = static_cast<int>(s);
      const Vec2 z = (1 - u) * corners[e] + u * corners[e + 1];
      if (f(z) <= 0 && f(z) < brute_f) {
        brute = z;
        brute_f = f(z);
      }
    }
    REQUIRE(std::isfinite(brute_f));
    const AttackPoint a = solve_attack_point(*diamond, xp, xe, 0.5, AttackSolver::ipopt);
    CAPTURE(a.status);
    CHECK((a.point - brute).norm() < 1e-4);
    CHECK(a.objective <= brute_f + 1e-12);
    if (!a.converged) CHECK(a.status.find("the best point of the boundary scan") != std::string::npos);
  }

  TEST_CASE("solve_attack_point: a target far from the origin is solved as well as one at it") {
    // The game is translation invariant: the answer is the one at the origin, moved.
    const auto at_origin = make_expression_target("x^2 + y^2 - 1");
    const Vec2 reference = solve_attack_point(*at_origin, {-10, 0}, {0, 5}, 0.5, AttackSolver::newton).point;
    for (const double offset : {1e3, 1e6}) {
      CAPTURE(offset);
      TargetOptions options;
      options.interior_point = Vec2(offset, 0);
      const auto t = make_expression_target("(x - " + std::to_string(offset) + ")^2 + y^2 - 1", options);
      const Vec2 xp(offset - 10, 0), xe(offset, 5);
      const AttackPoint ip = solve_attack_point(*t, xp, xe, 0.5, AttackSolver::ipopt);
      const AttackPoint nt = solve_attack_point(*t, xp, xe, 0.5, AttackSolver::newton);
      CHECK(ip.converged);  // Ipopt works in offsets from its start, not in absolute coordinates
      CHECK((ip.point - nt.point).norm() < 1e-9);
      CHECK((nt.point - (reference + Vec2(offset, 0))).norm() < 1e-9);
    }
  }

  TEST_CASE("solve_attack_point: Ipopt and the Newton fast path agree to 1e-9") {
    const auto paper = make_expression_target(k_paper);
    const auto ellipse = make_ellipse_target({1, 0}, {2, 1}, -20);
    for (const Target* t : {paper.get(), ellipse.get()}) {
      for (const RandomState& r : random_states(*t, 0.7, false, 10, 6)) {
        CAPTURE(r.state.pursuer);
        CAPTURE(r.state.evader);
        const AttackPoint ip = solve_attack_point(*t, r.state.pursuer, r.state.evader, 0.7, AttackSolver::ipopt);
        const AttackPoint nt = solve_attack_point(*t, r.state.pursuer, r.state.evader, 0.7, AttackSolver::newton);
        CHECK(ip.converged);
        CHECK(ip.status == "optimal");
        CHECK((ip.point - nt.point).norm() < 1e-9);
        CHECK(std::abs(ip.objective - nt.objective) < 1e-9);
      }
    }
  }

  TEST_CASE("solve_game: an evader inside the target has attacked at t = 0") {
    const auto t = make_circle_target({0, 0}, 1);
    const GameSolution s = solve_game(*t, {{0, 3}, {0.2, 0.1}}, {1.0, 0.5});
    CHECK(s.game == GameKind::attack);
    CHECK(s.winner == Winner::evader);
    CHECK(s.point == Vec2(0.2, 0.1));
    CHECK(s.terminal_time == 0.0);
    CHECK(s.value == doctest::Approx((Vec2(0.2, 0.1) - Vec2(0, 3)).norm()));
    CHECK(!s.warnings.empty());
  }

  TEST_CASE("solve_game: bad speeds and states are errors") {
    const auto t = make_circle_target({0, 0}, 1);
    const GameState ok{{0, 3}, {3, 0}};
    CHECK_NOTHROW(solve_game(*t, ok, {1.0, 1.0}));  // equal speeds: below
    CHECK_THROWS_WITH_AS(solve_game(*t, ok, {1.0, 1.5}), doctest::Contains("no faster than the pursuer"), Error);
    CHECK_THROWS_WITH_AS(solve_game(*t, ok, {1.0, 1.0 + 1e-15}), doctest::Contains("gamma = vE/vP <= 1"), Error);
    CHECK_THROWS_AS(solve_game(*t, ok, {0.0, 0.5}), Error);
    CHECK_THROWS_AS(solve_game(*t, ok, {1.0, -0.5}), Error);
    CHECK_THROWS_AS(solve_game(*t, ok, {std::nan(""), 0.5}), Error);
    CHECK_THROWS_WITH_AS(solve_game(*t, {{1, 2}, {1, 2}}, {1.0, 0.5}), doctest::Contains("same point"), Error);
    CHECK_THROWS_AS(solve_game(*t, {{std::numeric_limits<double>::infinity(), 2}, {1, 2}}, {1.0, 0.5}), Error);
  }

  TEST_CASE("barrier: at gamma = 1, B1 = c - sigma(n), the bisector half-plane against the target") {
    for (const SupportCase& c : support_cases()) {
      CAPTURE(std::string(c.name));
      std::mt19937 rng(7);
      std::uniform_real_distribution<double> u(-4.0, 4.0);
      for (int k = 0; k < 200; ++k) {
        const GameState s{{u(rng), u(rng)}, {u(rng), u(rng)}};
        if ((s.evader - s.pursuer).norm() < 0.1) continue;
        const Vec2 n = (s.evader - s.pursuer).normalized();
        const double offset = n.dot(0.5 * (s.evader + s.pursuer));
        CAPTURE(s.pursuer);
        CAPTURE(s.evader);
        CHECK(std::abs(barrier(*c.target, s, 1.0) - (offset - sigma(c, n))) <= 1e-8);
      }
    }
  }

  TEST_CASE("barrier: continuous as gamma -> 1 (0.999, 0.99999), converging linearly in 1 - gamma") {
    for (const SupportCase& c : support_cases()) {
      CAPTURE(std::string(c.name));
      std::mt19937 rng(11);
      std::uniform_real_distribution<double> u(-4.0, 4.0);
      for (int k = 0; k < 100; ++k) {
        const GameState s{{u(rng), u(rng)}, {u(rng), u(rng)}};
        if ((s.evader - s.pursuer).norm() < 0.5 || c.target->h(s.evader) <= 0.0) continue;
        CAPTURE(s.pursuer);
        CAPTURE(s.evader);
        const double b1 = barrier(*c.target, s, 1.0);
        const double far = std::abs(barrier(*c.target, s, 0.999) - b1);
        const double near = std::abs(barrier(*c.target, s, 0.99999) - b1);
        CHECK(far < 0.1);
        CHECK(near <= 0.02 * far + 1e-9);  // (1 - gamma) is 100 times smaller
      }
    }
  }

  TEST_CASE("barrier: at gamma = 0.999999 within 1e-9 relative of a long-double evaluation of dist(C, Omega) - R") {
    const double gamma = 0.999999;
    struct Case {
      const char* name;
      std::shared_ptr<const Target> target;
      std::function<LD(const LdVec&)> distance;
    };
    const std::vector<Case> cases = {
        {"circle", make_circle_target({0.5, -0.3}, 1.2), [](const LdVec& q) { return ld_distance_circle(q, {0.5, -0.3}, 1.2); }},
        {"ellipse", make_ellipse_target({0.5, -1}, {3, 1}, 35),
         [](const LdVec& q) { return ld_distance_ellipse(q, {0.5, -1}, {3, 1}, 35); }},
        {"polygon", make_polygon_target(k_pentagon), [](const LdVec& q) { return ld_distance_polygon(q, k_pentagon); }},
    };
    for (const Case& c : cases) {
      CAPTURE(std::string(c.name));
      std::mt19937 rng(5);
      std::uniform_real_distribution<double> u(-5.0, 5.0);
      int tested = 0;
      double naive_worst = 0.0;  // the same formula in double, for comparison
      while (tested < 100) {
        const GameState s{{u(rng), u(rng)}, {u(rng), u(rng)}};
        if ((s.evader - s.pursuer).norm() < 1.0 || c.target->h(s.evader) <= 0.0) continue;
        const LdApollonius a = ld_apollonius(s, gamma);
        const LD exact = c.distance(a.c) - a.r;
        if (!(std::abs(exact) >= 0.01L && std::abs(exact) <= 2.0L)) continue;
        ++tested;
        CAPTURE(s.pursuer);
        CAPTURE(s.evader);
        const double b = barrier(*c.target, s, gamma);
        CHECK(std::abs(b - exact) <= 1e-9L * std::abs(exact));
        const ApolloniusCircle d = apollonius_circle(s.pursuer, s.evader, gamma);
        const double naive = c.target->project(d.center).distance - d.radius;
        naive_worst = std::max(naive_worst, static_cast<double>(std::abs(naive - exact) / std::abs(exact)));
      }
      // dist(C, Omega) - R in double loses ~6 digits to the cancellation: the test can tell.
      CHECK(naive_worst > 1e-9);
    }
  }

  TEST_CASE("solve_game: at gamma = 1 the capture game has no value, and x* is the bisector's point nearest the target") {
    for (const SupportCase& c : support_cases()) {
      CAPTURE(std::string(c.name));
      for (const RandomState& r : random_states(*c.target, 1.0, true, 20, 3)) {
        const GameState& s = r.state;
        CAPTURE(s.pursuer);
        CAPTURE(s.evader);
        const GameSolution g = solve_game(*c.target, s, {1.0, 1.0});
        CHECK(g.winner == Winner::pursuer);
        CHECK(g.game == GameKind::capture);
        CHECK(std::isnan(g.value));
        CHECK(g.no_value.find("without a capture radius") != std::string::npos);
        const Vec2 n = (s.evader - s.pursuer).normalized();
        CHECK((g.bisector.normal - n).norm() < 1e-15);
        CHECK(std::abs(n.dot(g.point) - n.dot(0.5 * (s.evader + s.pursuer))) < 1e-12);  // on the bisector
        CHECK(std::abs(n.dot(g.projection.point) - sigma(c, n)) < 1e-8);                 // the support point
        CHECK(std::abs((g.point - s.pursuer).norm() - (g.point - s.evader).norm()) < 1e-12);
        CHECK((g.u_pursuer - (g.point - s.pursuer).normalized()).norm() < 1e-12);
        CHECK((g.u_evader - (g.point - s.evader).normalized()).norm() < 1e-12);
        // The limit of x* as gamma -> 1, where the value is B.
        const GameSolution far = solve_game(*c.target, s, {1.0, 0.999});
        const GameSolution near = solve_game(*c.target, s, {1.0, 0.99999});
        CHECK(near.value == doctest::Approx(g.barrier).epsilon(1e-3));
        CHECK((near.point - g.point).norm() <= 0.02 * (far.point - g.point).norm() + 1e-9);
      }
    }
  }

  TEST_CASE("solve_game: at gamma = 1 the attack game is solved as below 1: x+ against brute force, the limit as gamma -> 1") {
    for (const SupportCase& c : support_cases()) {
      CAPTURE(std::string(c.name));
      for (const RandomState& r : random_states(*c.target, 1.0, false, 10, 4)) {
        const GameState& s = r.state;
        CAPTURE(s.pursuer);
        CAPTURE(s.evader);
        const GameSolution g = solve_game(*c.target, s, {1.0, 1.0}, {AttackSolver::newton});
        CHECK(g.winner == Winner::evader);
        CHECK(g.no_value.empty());
        const Vec2 bf = brute_force_attack_point(*c.target, s, 1.0);
        const double bf_value = (bf - s.pursuer).norm() - (bf - s.evader).norm();
        CHECK(g.value >= bf_value - 1e-9);
        // The brute force's samples are length / 100000 apart and f is 2-Lipschitz: at a corner
        // (polygon, diamond) its best sample can be that far above the minimum.
        CHECK(g.value <= bf_value + 2.0 * c.target->boundary().front()->length() / 100000);
        const double far = solve_game(*c.target, s, {1.0, 0.999}, {AttackSolver::newton}).value;
        const double near = solve_game(*c.target, s, {1.0, 0.99999}, {AttackSolver::newton}).value;
        CHECK(std::abs(near - g.value) <= 0.02 * std::abs(far - g.value) + 1e-9);
      }
    }
  }

  TEST_CASE("solve_game: dispersal on two disjoint discs and a dumbbell, where C has two nearest points") {
    const double gamma = 0.5;
    {
      // Discs of radius 1 at (-1.5, 0) and (1.5, 0): C on the y axis is equally near both.
      const auto t = make_expression_target("min((x - 1.5)^2 + y^2 - 1, (x + 1.5)^2 + y^2 - 1)");
      const GameSolution s = solve_game(*t, {{0, -3}, {0, 4}}, {1.0, gamma});
      REQUIRE(s.dispersal.size() == 2);
      CHECK(s.winner == Winner::pursuer);
      const Vec2 c = s.apollonius.center;
      for (const Vec2& centre : {Vec2(-1.5, 0), Vec2(1.5, 0)}) {
        const Vec2 expected = centre + (c - centre).normalized();
        const bool found = std::any_of(s.dispersal.begin(), s.dispersal.end(), [&](const Vec2& p) { return (p - expected).norm() < 1e-9; });
        CHECK(found);
      }
      CHECK(s.barrier == doctest::Approx((c - Vec2(1.5, 0)).norm() - 1.0 - s.apollonius.radius).epsilon(1e-12));
      CHECK(std::any_of(s.warnings.begin(), s.warnings.end(), [](const std::string& w) { return w.find("dispersal") == 0; }));
      // Off the axis one disc is nearer: no dispersal.
      CHECK(solve_game(*t, {{0, -3}, {0.3, 4}}, {1.0, gamma}).dispersal.empty());
    }
    {
      // A dumbbell (Cassini oval, waist at x = 0): C above the waist is nearest to both lobes.
      const auto t = make_expression_target("((x - 1)^2 + y^2)*((x + 1)^2 + y^2) - 1.1");
      const GameSolution s = solve_game(*t, {{0, -3}, {0, 3}}, {1.0, gamma});
      REQUIRE(s.dispersal.size() == 2);
      const Vec2 c = s.apollonius.center;
      double brute = std::numeric_limits<double>::infinity();
      for (const auto& b : t->boundary().front()->sample(100000)) brute = std::min(brute, (b.point - c).norm());
      for (const Vec2& p : s.dispersal) {
        CHECK((p - c).norm() <= brute + 1e-12);
        CHECK((p - c).norm() >= brute - 1e-8);
        CHECK(std::abs(p.x()) > 0.5);  // on a lobe, not at the waist
      }
      CHECK(s.dispersal[0].x() == doctest::Approx(-s.dispersal[1].x()).epsilon(1e-9));
      CHECK(s.dispersal[0].y() == doctest::Approx(s.dispersal[1].y()).epsilon(1e-9));
      CHECK(solve_game(*t, {{0, -3}, {0.4, 3}}, {1.0, gamma}).dispersal.empty());
    }
    // A convex target's projection is unique.
    CHECK(solve_game(*make_circle_target({0, 0}, 1), {{0, -3}, {0, 4}}, {1.0, gamma}).dispersal.empty());
  }
}
