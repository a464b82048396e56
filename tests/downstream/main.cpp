// Solves the paper's capture state through the installed library and checks B.
#include <cmath>
#include <cstdio>

#include "tptdg/game.hpp"
#include "tptdg/render/image.hpp"

int main() {
  const auto target = tptdg::make_circle_target({0, 0}, 1);
  const auto s = tptdg::solve_game(*target, {{0, -2}, {3, 2}}, {1.0, 0.5});
  const tptdg::render::Image image(4, 4);
  std::printf("B = %.6f\n", s.barrier);
  return std::isfinite(s.barrier) && s.game == tptdg::GameKind::capture && image.pixels.size() == 16 ? 0 : 1;
}
