#pragma once
// Team scenarios drawn (issue 8): every player with its name (pursuers squares, evaders circles),
// each evader's lens shaded, the assignment's links, the team barrier B_all = 0 for an evader of
// the region speed, and the play's paths with capture and attack events.

#include <optional>
#include <string>
#include <vector>

#include "layers.hpp"
#include "team_play.hpp"
#include "tptdg/render/figure.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::figures {

/// The players at one moment: positions (pursuers then evaders), the evaders still in the game,
/// and the groups in force.
struct TeamMoment {
  std::vector<Vec2> positions;
  std::vector<bool> active;
  std::vector<team::Group> assignment;
};

/// Draws a moment into `scene`: each active evader's lens (against its group; a free evader's
/// against all the pursuers), the assignment's links pursuer to evader, the players' markers and,
/// with Layer::labels, their names. Items carry legend labels when `legend` is set (an
/// animation's legend rows are fixed instead).
void add_team_moment(render::Scene& scene, const TeamGamePlay& play, const TeamMoment& moment,
                     const render::Style& style, const Layers& layers, bool legend);

/// The start: positions, every evader in the game, the assignment of the solution.
TeamMoment team_start(const TeamGamePlay& play);

/// The team's plane at t = 0 with the play drawn over it: target, the moment at t = 0, the
/// winning region's boundary (Layer::barrier), the paths with direction arrows
/// (Layer::trajectories), the free pursuers' final positions, and the capture and attack events
/// (Layer::capture_point, Layer::attack_point). It shows `bounds`, else the action (paths, target,
/// events) and the region's closed loops with a margin; lenses reaching beyond are clipped.
render::Panel team_panel(const TeamGamePlay& play, const render::Style& style, const Layers& layers,
                         const std::string& title = "", const std::optional<render::Rect>& bounds = std::nullopt);

/// One line stating the team scenario: players and speeds, the assignment, the play's outcome per
/// evader (markup); with more than k_caption_players players, their numbers, speed ranges and
/// counts instead.
std::string team_caption(const TeamGamePlay& play);
inline constexpr std::size_t k_caption_players = 8;

/// Legend labels shared by the figure and the animation.
std::string team_region_label(const TeamGamePlay& play);
inline constexpr const char* k_team_pursuers = "Pursuers";
inline constexpr const char* k_team_evaders = "Evaders";
inline constexpr const char* k_lens_group = "Lens against its group";
inline constexpr const char* k_lens_free = "Lens of a free evader (all pursuers)";
inline constexpr const char* k_assignment = "Assignment";
inline constexpr const char* k_capture_event = "Captured";
inline constexpr const char* k_attack_event = "Target reached";

/// `name` with Pango's markup characters escaped.
std::string markup_text(const std::string& name);

}  // namespace tptdg::figures
