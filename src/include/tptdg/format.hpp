#pragma once
/// \file
/// Short number formatting for messages and text output.

#include <string>

#include "tptdg/vec2.hpp"

namespace tptdg {

/// v with `digits` significant digits, no trailing zeros, and never "-0" ("0.1", "-2.5e-07").
std::string format_number(double v, int digits = 6);
/// "(x, y)" with format_number(); coordinates smaller in magnitude than `zero_below` print as 0
/// (a point found by iteration at the origin reads "(0, 0)", not "(1.7e-16, 1.4e-40)").
std::string format_point(const Vec2& p, int digits = 6, double zero_below = 0.0);

}  // namespace tptdg
