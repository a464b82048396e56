#pragma once
// The one place where games meet drawing: a played scenario becomes a panel of a figure, in the
// paper's conventions (target black, barrier red, Apollonius circle dashed, capture point blue,
// projection orange, attack point red).

#include <string>
#include <vector>

#include "game_play.hpp"
#include "layers.hpp"
#include "tptdg/render/figure.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::figures {

/// The points of one part of the target's boundary as figures draw it (its reference samples).
std::vector<Vec2> boundary_points(const BoundaryCurve& curve);

/// The style roles a game figure draws; every style must define them.
const std::vector<std::string>& game_roles();

/// The evader's plane with the pursuer's start fixed: target, barrier curve at t0, Apollonius
/// circle and dominance disk at t0, both trajectories with start markers and direction arrows,
/// x*(t0) or x+(t0), the projection of C(x0), final positions, and the barrier crossing.
render::Panel game_panel(const GamePlay& play, const render::Style& style, const Layers& layers,
                         const std::string& title = "");

/// One line stating the scenario: speeds, gamma, initial state, strategies, outcome (markup).
std::string scenario_caption(const GamePlay& play);

/// `s` with every '-' a typographic minus sign (U+2212): "(1, -0.5)" reads "(1, −0.5)". For
/// numbers in labels and captions; not for markup or names that contain hyphens.
std::string with_minus_signs(const std::string& s);

/// Human names of strategies ("pure pursuit", "straight to (1, −2)").
std::string describe_strategy(const std::string& name);

}  // namespace tptdg::figures
