#pragma once
/// \file
/// Parsing of the small values given on command lines and in strategy names.

#include <string>
#include <vector>

#include "tptdg/vec2.hpp"

namespace tptdg {

/// Parses "X,Y" (as in --pursuer 1,-0.5); throws tptdg::Error naming `what` otherwise.
Vec2 parse_point_argument(const std::string& text, const std::string& what);

/// Parses "X,Y" or "X,Y,Z" (a position in a 3-D scenario): the 2 or 3 numbers in order; throws
/// tptdg::Error naming `what` otherwise.
std::vector<double> parse_coordinates_argument(const std::string& text, const std::string& what);

/// Parses one finite number; throws tptdg::Error naming `what` otherwise.
double parse_number_argument(const std::string& text, const std::string& what);

/// Parses a whole number from lo to hi; throws tptdg::Error naming `what` and the range otherwise.
int parse_whole_argument(const std::string& text, const std::string& what, int lo, int hi);

}  // namespace tptdg
