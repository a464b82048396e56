// Team games (issue 8): 100 pursuers against 100 evaders around a circle, the 10^4 pairwise
// barriers, the 100 team barriers and the G = 1 assignment under 20 ms on one core; 20 against 20
// with groups of two under 1 s.
#include <benchmark/benchmark.h>

#include <random>

#include "tptdg/team/team_game.hpp"

namespace {

using namespace tptdg;
using namespace tptdg::team;

// Players spread over the ring 1.5 to 6 radii from the target (fixed seed: every run the same work).
TeamGame ring_game(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> radius(1.5, 6.0), angle(0.0, 6.283185307179586), pursuer(1.0, 1.3),
      evader(0.5, 0.9);
  const auto at = [&] {
    const double r = radius(rng), a = angle(rng);
    return Vec2(r * std::cos(a), r * std::sin(a));
  };
  TeamGame g;
  for (int i = 0; i < n; ++i) g.pursuers.push_back({"P" + std::to_string(i + 1), at(), pursuer(rng)});
  for (int j = 0; j < n; ++j) g.evaders.push_back({"E" + std::to_string(j + 1), at(), evader(rng)});
  return g;
}

void solve_team_game(benchmark::State& state) {
  const auto target = make_circle_target({0, 0}, 1);
  const TeamGame game = ring_game(static_cast<int>(state.range(0)), 8);
  const TeamOptions options{static_cast<int>(state.range(1))};
  int captures = 0;
  for (auto _ : state) captures = solve_team(*target, game, options).guaranteed_captures();
  state.counters["captures"] = captures;
}
BENCHMARK(solve_team_game)->Args({100, 1})->Args({20, 2})->Unit(benchmark::kMillisecond);

}  // namespace
