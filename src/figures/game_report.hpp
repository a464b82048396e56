#pragma once
// A played scenario as a section of a report: its parameters, the solution table (B, winner,
// value, points, strategies, end time, barrier-crossing time, HJI residual at the start), the
// 2-D figure, the 3-D landscape and the animation; a 3-D scenario's section has the game in
// space (its figure and its animation) instead.

#include "game3d.hpp"
#include "game_play.hpp"
#include "team_play.hpp"
#include "tptdg/render/report.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::figures {

struct ReportSettings {
  std::string style = "paper";  ///< for the 2-D figure and the landscape
  bool landscape = true;        ///< the 3-D value landscape (PNG)
  bool video = true;            ///< the animation (MP4, 640x360)
  int grid = 120;               ///< landscape grid size
};

/// Numbers as the report prints them (6 significant digits, never "-0").
std::string report_number(double v);
/// Points as the report prints them: "(x, y)", "(x, y, z)".
std::string report_point(const Vec2& p);
std::string report_point(const Vec3& p);

/// The section for one scenario. Throws tptdg::Error for bad settings.
render::ReportSection report_section(const GamePlay& play, const ReportSettings& settings);

/// The section for a 3-D scenario, solved at its start: the parameters and the solution table with
/// 3-vectors, the figure in space (PNG) and the animation of optimal play (none when the game has
/// no terminal time); no landscape (that is the value over the plane).
render::ReportSection report_section(const Game3dData& game, const ReportSettings& settings);

/// The section for a team scenario: the players, per evader its team barrier, its group and its
/// play's outcome; the team figure and the team animation (no landscape: that is one pursuer's).
render::ReportSection team_report_section(const TeamGamePlay& play, const ReportSettings& settings);

}  // namespace tptdg::figures
