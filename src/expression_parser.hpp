#pragma once
// Text -> GiNaC expression in the symbols x, y and z, with column-accurate errors.

#include <ginac/ginac.h>

#include <string>

namespace tptdg::detail {

/// The coordinates as GiNaC real symbols, shared by the parser and the tape compiler.
struct Coordinates {
  GiNaC::realsymbol x{"x"};
  GiNaC::realsymbol y{"y"};
  GiNaC::realsymbol z{"z"};  ///< only in 3-D targets
};

/// The functions an expression may call, as the parser's and the tape's errors list them.
inline constexpr const char* k_function_names = "sqrt exp log sin cos tan abs atan2 hypot min max";

/// Parses `text` (numbers, x, y, z, pi, + - * / ^, parentheses, sqrt exp log sin cos tan abs, and
/// atan2 hypot with two arguments, min max with one or more).
/// Decimal literals become exact rationals. Throws tptdg::Error naming the column.
GiNaC::ex parse_expression(const std::string& text, const Coordinates& coordinates);

/// True when `text` has the name z (a token, as the parser reads names): a 3-D target.
bool names_z(const std::string& text);

}  // namespace tptdg::detail
