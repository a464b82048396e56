#pragma once
/// \file
/// Number formatting for messages and text output: short (rounded) or exact.

#include <string>
#include <string_view>

#include "tptdg/vec2.hpp"

namespace tptdg {

/// v with `digits` significant digits, no trailing zeros, and never "-0" ("0.1", "-2.5e-07").
std::string format_number(double v, int digits = 6);
/// "(x, y)" with format_number(); coordinates smaller in magnitude than `zero_below` print as 0
/// (a point found by iteration at the origin reads "(0, 0)", not "(1.7e-16, 1.4e-40)").
std::string format_point(const Vec2& p, int digits = 6, double zero_below = 0.0);
/// "(x, y, z)", the same for a point in space (a template, so that a braced {x, y} still means
/// a Vec2).
template <int D>
  requires(D == 3)
std::string format_point(const Vec<D>& p, int digits = 6, double zero_below = 0.0);

/// The shortest text that reads back as exactly v (std::to_chars): "3.204", not
/// "3.2039999999999997"; "0" for -0; "nan", "inf", "-inf" for the non-finite.
std::string format_shortest(double v);
/// "(x, y)" with format_shortest().
std::string format_shortest_point(const Vec2& p);
template <int D>
  requires(D == 3)
std::string format_shortest_point(const Vec<D>& p);

/// Most characters of an input that a message echoes.
inline constexpr std::size_t k_echo_characters = 80;

/// `text` as a message may echo it: in single quotes, at most k_echo_characters characters (a
/// longer text is cut and says its length), control characters escaped (\n, \t, \x1b) and bytes
/// that are not UTF-8 as \xNN, so an input can neither flood nor drive the terminal.
std::string quote_input(std::string_view text);

/// `text` with control characters and invalid UTF-8 escaped as in quote_input(), not cut.
std::string escape_control(std::string_view text);

}  // namespace tptdg
