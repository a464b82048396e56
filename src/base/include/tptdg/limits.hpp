#pragma once
/// \file
/// The limits on input, checked before any work starts: one table, used by the code and printed in
/// README.md ("Limits"; a test checks the two agree). Each keeps one kind of input from crashing,
/// hanging or exhausting memory; breaking one is a tptdg::Error naming the limit and the value.

#include <array>
#include <string>
#include <string_view>

#include "tptdg/vec2.hpp"

namespace tptdg::limits {

/// One limit: `value` is the largest allowed (or, if `minimum`, the smallest).
struct Limit {
  std::string_view name;  ///< as printed in messages and in the README table
  double value;
  std::string_view unit;
  std::string_view what;  ///< what is limited
  bool minimum = false;
};

// clang-format off
inline constexpr Limit expression_length{"expression_length", 10'000, "characters", "a target expression"};
inline constexpr Limit expression_depth{"expression_depth", 100, "levels", "nesting of parentheses, functions, signs and powers in an expression"};
inline constexpr Limit constant_magnitude{"constant_magnitude", 1e300, "", "a constant in an expression, as written or computed (9^9^9); non-zero ones also at least 1e-300"};
inline constexpr Limit file_size{"file_size", 1024 * 1024, "bytes", "a scenario, style, manifest or template file (regular files only)"};
inline constexpr Limit yaml_depth{"yaml_depth", 32, "levels", "nesting of YAML mappings and lists"};
inline constexpr Limit yaml_list_length{"yaml_list_length", 10'000, "items", "one YAML list or mapping"};
inline constexpr Limit yaml_nodes{"yaml_nodes", 1'000'000, "values", "values in one YAML file, aliases counted each time they are used"};
inline constexpr Limit coordinate{"coordinate", 1e9, "", "x and y of a position, centre, size or figure bound, in absolute value"};
inline constexpr Limit simulation_steps{"simulation_steps", 1'000'000, "steps", "t_max / dt of a simulation"};
inline constexpr Limit image_side{"image_side", 16'384, "px", "width or height of an image or frame"};
inline constexpr Limit image_pixels{"image_pixels", 8192.0 * 8192.0, "px", "width x height of a still image"};
inline constexpr Limit frame_pixels{"frame_pixels", 3840.0 * 2160.0, "px", "width x height of an animation frame"};
inline constexpr Limit animation_seconds{"animation_seconds", 3600, "s", "--duration, --hold, and an orbit's turn"};
inline constexpr Limit animation_frames{"animation_frames", 216'000, "frames", "frames of an animation with its hold"};
inline constexpr Limit fps_min{"fps_min", 0.1, "frames/s", "--fps", true};
inline constexpr Limit fps_max{"fps_max", 1000, "frames/s", "--fps (GIF: 50)"};
inline constexpr Limit grid_side{"grid_side", 2000, "nodes", "landscape value grid per side (--grid); at least 8"};
inline constexpr Limit barrier_points{"barrier_points", 1'000'000, "points", "barrier --points"};
inline constexpr Limit team_players{"team_players", 1000, "players", "pursuers, or evaders, of a team game"};
inline constexpr Limit text_length{"text_length", 500, "characters", "a title, caption or label"};
inline constexpr Limit font_size{"font_size", 1000, "pt", "a font size in a style"};
inline constexpr Limit style_length{"style_length", 20'000, "pt", "any other length in a style (widths, sizes, gaps)"};
// clang-format on

/// Every limit, in README order.
inline constexpr std::array k_all{&expression_length, &expression_depth, &constant_magnitude, &file_size,
                                  &yaml_depth,        &yaml_list_length, &yaml_nodes, &coordinate,         &simulation_steps,
                                  &image_side,        &image_pixels,     &frame_pixels,       &animation_seconds,
                                  &animation_frames,  &fps_min,          &fps_max,            &grid_side,
                                  &barrier_points,    &team_players,     &text_length,      &font_size,          &style_length};

/// The limit's value as printed: "10000", "1e+09", "4194304".
std::string format_value(const Limit& limit);

/// "SUBJECT: VALUE UNIT is over the limit NAME = MAX UNIT; FIX" (or "under"), a one-line message.
std::string message(const Limit& limit, double value, std::string_view subject, std::string_view fix);

/// True if `value` keeps the limit; NaN never does.
bool within(const Limit& limit, double value);

/// Throws tptdg::Error with message() unless within(limit, value).
void check(const Limit& limit, double value, std::string_view subject, std::string_view fix);

/// Checks the length in characters (UTF-8 code points) of a title, caption or label against
/// limits::text_length; returns `text`. `subject` names it.
const std::string& check_text(const std::string& text, std::string_view subject);

/// Checks |x| and |y| of `p` against limits::coordinate (its squares and products must not
/// overflow); `subject` names the point.
void check_point(const Vec2& p, std::string_view subject);
/// The same for a point in space (a template, so that a braced {x, y} still means a Vec2).
template <int D>
  requires(D == 3)
void check_point(const Vec<D>& p, std::string_view subject);

}  // namespace tptdg::limits
