#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "test_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/game.hpp"
#include "tptdg/team/team_game.hpp"
#include "tptdg/team/team_simulate.hpp"

using namespace tptdg;
using namespace tptdg::team;

namespace {

constexpr const char* k_quartic = "x^4 + x^2*y^2 - 2*x*y^2 - 2*y^3 + y^4";

// The distance from x to the intersection of the disks, written independently of Lens: inside,
// the smallest depth; outside, the nearest of the radial projections onto each circle and the
// pairwise circle intersections that lie in every disk.
double brute_signed_distance(const std::vector<Disk>& disks, const Vec2& x) {
  const auto in_all = [&](const Vec2& p) {
    for (const Disk& d : disks) {
      if ((p - d.center).norm() > d.radius * (1 + 1e-12)) return false;
    }
    return true;
  };
  double depth = INFINITY;
  for (const Disk& d : disks) depth = std::min(depth, d.radius - (x - d.center).norm());
  if (depth >= 0.0) return -depth;
  double best = INFINITY;
  for (const Disk& d : disks) {
    const Vec2 p = d.center + d.radius * (x - d.center).normalized();
    if (in_all(p)) best = std::min(best, (p - x).norm());
  }
  for (std::size_t a = 0; a < disks.size(); ++a) {
    for (std::size_t b = a + 1; b < disks.size(); ++b) {
      const Vec2 c0 = disks[a].center, c1 = disks[b].center;
      const double r0 = disks[a].radius, r1 = disks[b].radius, d = (c1 - c0).norm();
      if (d >= r0 + r1 || d <= std::abs(r0 - r1)) continue;
      const double along = (d * d + r0 * r0 - r1 * r1) / (2 * d), h = std::sqrt(std::max(0.0, r0 * r0 - along * along));
      const Vec2 u = (c1 - c0) / d, m = c0 + along * u, n(-u.y(), u.x());
      for (const Vec2& p : {Vec2(m + h * n), Vec2(m - h * n)}) {
        if (in_all(p)) best = std::min(best, (p - x).norm());
      }
    }
  }
  return best;
}

std::vector<Disk> disks_of(const std::vector<Player>& group, const Player& evader) {
  std::vector<Disk> d;
  for (const Player& p : group) d.push_back(apollonius_disk(p, evader));
  return d;
}

// Points of Omega: a grid of the bounding box (spacing `step`) kept where h <= 0, and every
// boundary curve sampled at about `step` apart.
std::vector<Vec2> samples_of(const Target& t, double step) {
  std::vector<Vec2> out;
  const auto [lo, hi] = t.bounding_box();
  for (double x = lo.x(); x <= hi.x(); x += step) {
    for (double y = lo.y(); y <= hi.y(); y += step) {
      if (t.h({x, y}) <= 0.0) out.emplace_back(x, y);
    }
  }
  for (const auto& c : t.boundary()) {
    for (const auto& s : c->sample(static_cast<int>(c->length() / step) + 3)) out.push_back(s.point);
  }
  return out;
}

Player random_player(std::mt19937& rng, const char* prefix, int k, double lo_speed, double hi_speed, double box) {
  std::uniform_real_distribution<double> u(-box, box), v(lo_speed, hi_speed);
  return {prefix + std::to_string(k), {u(rng), u(rng)}, v(rng)};
}

TeamGame random_game(std::mt19937& rng, int np, int ne, double box) {
  TeamGame g;
  for (int i = 0; i < np; ++i) g.pursuers.push_back(random_player(rng, "P", i, 1.0, 1.4, box));
  for (int j = 0; j < ne; ++j) g.evaders.push_back(random_player(rng, "E", j, 0.5, 0.95, box));
  return g;
}

// The best assignment by enumeration: every evader gets a disjoint group of at most `g` pursuers
// or none; a group counts when it stops its evader (team barrier > 0). Lexicographic: most
// evaders stopped, then largest smallest barrier, then fewest pursuers.
struct Best {
  int count = 0;
  double bottleneck = INFINITY;
  int pursuers = 0;
};
bool better(const Best& a, const Best& b) {
  if (a.count != b.count) return a.count > b.count;
  if (a.bottleneck != b.bottleneck) return a.bottleneck > b.bottleneck;
  return a.pursuers < b.pursuers;
}
Best enumerate(const Target& t, const TeamGame& game, int g) {
  const int np = static_cast<int>(game.pursuers.size()), ne = static_cast<int>(game.evaders.size());
  std::map<std::pair<int, int>, double> barrier_of;  // (pursuer mask, evader) -> B_S,j
  for (int mask = 1; mask < (1 << np); ++mask) {
    if (__builtin_popcount(mask) > g) continue;
    std::vector<Player> members;
    for (int i = 0; i < np; ++i) {
      if (mask & (1 << i)) members.push_back(game.pursuers[i]);
    }
    for (int j = 0; j < ne; ++j) barrier_of[{mask, j}] = team_barrier(t, members, game.evaders[j]).value;
  }
  Best best;
  std::function<void(int, int, Best)> go = [&](int j, int used, Best now) {
    if (j == ne) {
      if (better(now, best)) best = now;
      return;
    }
    go(j + 1, used, now);
    for (int mask = 1; mask < (1 << np); ++mask) {
      if ((mask & used) || __builtin_popcount(mask) > g || barrier_of[{mask, j}] <= 0.0) continue;
      Best next{now.count + 1, std::min(now.bottleneck, barrier_of[{mask, j}]), now.pursuers + __builtin_popcount(mask)};
      go(j + 1, used | mask, next);
    }
  };
  go(0, 0, Best{});
  return best;
}

}  // namespace

TEST_SUITE("team") {
  TEST_CASE("lens: the signed distance matches an independent exact one, corners included") {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0), r(0.3, 2.0);
    int outside = 0, at_corner = 0;
    for (int trial = 0; trial < 300; ++trial) {
      // Disks through a common point (the origin lies in all), as an evader lies in its disks.
      std::vector<Disk> disks;
      const int n = 1 + trial % 6;
      for (int k = 0; k < n; ++k) {
        const double radius = r(rng);
        disks.push_back({0.9 * radius * Vec2(u(rng), u(rng)).normalized(), radius});
      }
      const Lens lens(disks);
      REQUIRE_FALSE(lens.empty());
      CHECK(lens.signed_distance(Vec2::Zero()) < 0.0);
      for (int q = 0; q < 40; ++q) {
        const Vec2 x = 3.0 * Vec2(u(rng), u(rng));
        const double expected = brute_signed_distance(disks, x);
        CAPTURE(trial);
        CHECK(lens.signed_distance(x) == doctest::Approx(expected).epsilon(1e-12).scale(1.0));
        if (expected > 0.0) {
          ++outside;
          at_corner += lens.signed_distance(x) > lens.disk_margin(x) + 1e-9;  // the max of the disks' is not it
        }
      }
    }
    CHECK(outside > 1000);
    CHECK(at_corner > 100);
  }

  TEST_CASE("team_barrier: one pursuer is the paper's B to 1e-12") {
    for (const auto& target : {make_circle_target({0, 0}, 1), make_ellipse_target({0, 0}, {2, 0.8}, 30),
                               make_expression_target(k_quartic)}) {
      std::mt19937 rng(3);
      for (int trial = 0; trial < 100; ++trial) {
        const TeamGame g = random_game(rng, 1, 1, 4.0);
        const double b = barrier(*target, {g.pursuers[0].position, g.evaders[0].position}, g.evaders[0].speed / g.pursuers[0].speed);
        CHECK(std::abs(team_barrier(*target, g.pursuers, g.evaders[0]).value - b) <= 1e-12);
      }
    }
  }

  TEST_CASE("team_barrier: agrees with brute force over dense samples of the target (circle, ellipse, quartic)") {
    std::map<TeamBarrierMethod, int> methods;
    int stopped = 0, free = 0;
    for (const auto& target : {make_circle_target({0, 0}, 1), make_ellipse_target({0, 0}, {2, 0.8}, 30),
                               make_expression_target(k_quartic)}) {
      const double step = target->size() / 300.0;
      const std::vector<Vec2> samples = samples_of(*target, step);
      std::mt19937 rng(11);
      // Every trial in every build (no k_sweep_stride): the counts checked below need them all.
      for (int trial = 0; trial < 60; ++trial) {
        const TeamGame g = random_game(rng, 2 + trial % 3, 1, 2.0 * target->size());
        const TeamBarrier b = team_barrier(*target, g.pursuers, g.evaders[0]);
        const std::vector<Disk> disks = disks_of(g.pursuers, g.evaders[0]);
        double brute = INFINITY;
        for (const Vec2& x : samples) brute = std::min(brute, brute_signed_distance(disks, x));
        CAPTURE(trial);
        CAPTURE(static_cast<int>(b.method));
        // B is the minimum over Omega, so no sample is below it; the nearest sample to the
        // minimiser is within a step, and sd_L is 1-Lipschitz.
        CHECK(b.value <= brute + 1e-9);
        CHECK(brute - b.value <= 2.0 * step);
        // The point it reports attains it.
        CHECK(target->h(b.point) <= 1e-9);
        CHECK(brute_signed_distance(disks, b.point) == doctest::Approx(b.value).scale(target->size()).epsilon(1e-9));
        ++methods[b.method];
        (b.value > 0 ? stopped : free) += 1;
      }
    }
    CHECK(methods[TeamBarrierMethod::pairwise] > 0);
    CHECK(methods[TeamBarrierMethod::separation] > 0);
    CHECK(methods[TeamBarrierMethod::bisection] > 0);
    CHECK(stopped > 10);
    CHECK(free > 10);
  }

  TEST_CASE("team_barrier: a group stops no less than its best member, and adding pursuers never lowers it") {
    const auto target = make_circle_target({0, 0}, 1);
    std::mt19937 rng(5);
    for (int trial = 0; trial < 200; ++trial) {
      TeamGame g = random_game(rng, 4, 1, 4.0);
      double best = -INFINITY, previous = -INFINITY;
      for (std::size_t n = 1; n <= g.pursuers.size(); ++n) {
        const std::span<const Player> group(g.pursuers.data(), n);
        const double b = team_barrier(*target, group, g.evaders[0]).value;
        best = std::max(best, barrier(*target, {g.pursuers[n - 1].position, g.evaders[0].position},
                                      g.evaders[0].speed / g.pursuers[n - 1].speed));
        CHECK(b >= best - 1e-12);
        CHECK(b >= previous - 1e-12);
        previous = b;
      }
    }
  }

  TEST_CASE("solve_team: the assignment is the best one by exhaustive enumeration (4 vs 3, G = 1 and 2)") {
    const auto target = make_circle_target({0, 0}, 1);
    std::mt19937 rng(2026);
    int pairs_used = 0, partial = 0;
    for (int trial = 0; trial < 60; ++trial) {
      const TeamGame game = random_game(rng, 4, 3, 3.5);
      for (const int g : {1, 2}) {
        const TeamSolution s = solve_team(*target, game, {g});
        const Best best = enumerate(*target, game, g);
        CAPTURE(trial);
        CAPTURE(g);
        REQUIRE(s.guaranteed_captures() == best.count);
        Best got{s.guaranteed_captures(), INFINITY, 0};
        std::vector<bool> used(4, false);
        int last_evader = -1;
        for (const Group& group : s.assignment) {
          CHECK(group.evader > last_evader);  // by evader, one group each
          last_evader = group.evader;
          CHECK(static_cast<int>(group.pursuers.size()) <= g);
          std::vector<Player> members;
          for (const int i : group.pursuers) {
            CHECK_FALSE(used[i]);
            used[i] = true;
            members.push_back(game.pursuers[i]);
          }
          CHECK(group.barrier == team_barrier(*target, members, game.evaders[group.evader]).value);
          CHECK(group.barrier > 0.0);
          got.bottleneck = std::min(got.bottleneck, group.barrier);
          got.pursuers += static_cast<int>(group.pursuers.size());
          pairs_used += group.pursuers.size() == 2;
        }
        CHECK(got.bottleneck == best.bottleneck);
        CHECK(got.pursuers == best.pursuers);
        CHECK(static_cast<int>(s.free_evaders.size()) == 3 - got.count);
        partial += got.count > 0 && got.count < 3;
      }
    }
    CHECK(pairs_used > 5);  // the G = 2 instances do use pairs
    CHECK(partial > 5);
  }

  TEST_CASE("solve_team: the same input gives the same groups") {
    const auto target = make_ellipse_target({0, 0}, {2, 0.8}, 30);
    std::mt19937 rng(99);
    for (int trial = 0; trial < 10; ++trial) {
      const TeamGame game = random_game(rng, 6, 5, 5.0);
      const TeamSolution a = solve_team(*target, game, {2}), b = solve_team(*target, game, {2});
      REQUIRE(a.assignment.size() == b.assignment.size());
      for (std::size_t k = 0; k < a.assignment.size(); ++k) {
        CHECK(a.assignment[k].evader == b.assignment[k].evader);
        CHECK(a.assignment[k].pursuers == b.assignment[k].pursuers);
        CHECK(a.assignment[k].barrier == b.assignment[k].barrier);
      }
      CHECK(a.team_barrier == b.team_barrier);
    }
  }

  TEST_CASE("solve_team: bad games are one-line errors naming the problem") {
    const auto target = make_circle_target({0, 0}, 1);
    const Player p1{"P1", {0, -2}, 1.0}, p2{"P2", {2, 0}, 1.0}, e1{"E1", {3, 3}, 0.5};
    const auto message = [&](const TeamGame& g, int max_group = 2) {
      try {
        solve_team(*target, g, {max_group});
      } catch (const Error& e) {
        return std::string(e.what());
      }
      return std::string("no error");
    };
    CHECK(message({{}, {e1}}).find("no pursuers") != std::string::npos);
    CHECK(message({{p1}, {}}).find("no evaders") != std::string::npos);
    CHECK(message({{p1, {"P2", p1.position, 1.0}}, {e1}}).find("P1 and P2 start at the same point") != std::string::npos);
    CHECK(message({{p1, {"P2", {1, 1}, 0.5}}, {e1}}).find("evader E1 (speed 0.5) is not slower than pursuer P2") != std::string::npos);
    CHECK(message({{p1, p2}, {e1}}, 0).find("--max-group 0") != std::string::npos);
    CHECK(message({{p1, {"P1", {1, 1}, 1.0}}, {e1}}).find("two players are named") != std::string::npos);
    TeamGame crowd{{}, {e1}};
    for (int i = 0; i < 1001; ++i) crowd.pursuers.push_back({"P" + std::to_string(i), {10.0 + i, -5.0}, 1.0});
    CHECK(message(crowd).find("over the limit team_players") != std::string::npos);
    CHECK(message({{p1, p2}, {e1}}) == "no error");
  }

  TEST_CASE("simulate_team: stopped evaders never reach the target, evaders with team barrier < 0 playing optimal do (20+ random games)") {
    const auto target = make_circle_target({0, 0}, 1);
    std::mt19937 rng(314);
    int stopped = 0, attackers = 0;
    for (int trial = 0; trial < 22; ++trial) {
      TeamGame game;
      for (int i = 0; i < 4; ++i) game.pursuers.push_back(random_player(rng, "P", i, 1.0, 1.3, 3.5));
      for (int j = 0; j < 3; ++j) game.evaders.push_back(random_player(rng, "E", j, 0.45, 0.7, 3.5));
      if (std::any_of(game.evaders.begin(), game.evaders.end(), [&](const Player& e) { return target->h(e.position) <= 0; })) continue;
      const TeamSolution start = solve_team(*target, game, {2});
      for (const std::string& strategy : {std::string("optimal"), std::string("straight:0,0")}) {
        TeamSimulationOptions o;
        o.simulation.dt = 1e-2;
        o.simulation.t_max = 60.0;  // > every range / (vP - vE) of these games (10 / 0.3)
        o.evader_strategies.assign(3, strategy);
        const TeamPlay play = simulate_team(*target, game, o);
        CAPTURE(trial);
        CAPTURE(strategy);
        REQUIRE(play.initial_assignment.size() == start.assignment.size());
        for (const Group& g : play.initial_assignment) {
          CHECK(play.evaders[g.evader].outcome == TeamOutcome::captured);
          ++stopped;
        }
        for (int j = 0; j < 3; ++j) {
          if (strategy == "optimal" && start.team_barrier[j] < -0.02) {
            CHECK(play.evaders[j].outcome == TeamOutcome::attack);
            ++attackers;
          }
          if (play.evaders[j].outcome == TeamOutcome::attack) CHECK(target->h(play.evaders[j].final) <= 1e-9);
        }
      }
    }
    CHECK(stopped > 20);
    CHECK(attackers > 5);
  }

  TEST_CASE("simulate_team: under parallel navigation a group's team barrier never decreases") {
    const auto target = make_ellipse_target({0, 0}, {2, 0.8}, 30);
    std::mt19937 rng(27);
    int checked = 0;
    for (int trial = 0; trial < 8; ++trial) {
      TeamGame game;
      for (int i = 0; i < 4; ++i) game.pursuers.push_back(random_player(rng, "P", i, 1.0, 1.3, 5.0));
      for (int j = 0; j < 3; ++j) game.evaders.push_back(random_player(rng, "E", j, 0.45, 0.7, 5.0));
      TeamSimulationOptions o;
      o.simulation.dt = 1e-2;
      o.simulation.t_max = 40.0;
      o.reassign = Reassign::never;
      std::map<int, double> last;  // evader -> its group's barrier at the last sampled step
      long step = 0;
      simulate_team(*target, game, o, [&](const TeamStep& s) {
        if (step++ % 10 != 0) return;
        for (const Group& g : s.assignment) {
          if (!s.active[g.evader]) continue;
          std::vector<Player> members;
          for (const int i : g.pursuers) members.push_back({"", s.pursuers[i], game.pursuers[i].speed});
          const double b = team_barrier(*target, members, {"", s.evaders[g.evader], game.evaders[g.evader].speed}).value;
          if (last.count(g.evader)) {
            CHECK(b >= last[g.evader] - 1e-9);
            ++checked;
          }
          last[g.evader] = b;
        }
      });
    }
    CHECK(checked > 100);
  }
}

