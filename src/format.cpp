#include "tptdg/format.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace tptdg {

std::string format_number(double v, int digits) {
  if (v == 0.0) return "0";  // also turns -0 into 0
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  std::string s = buffer;
  if (s == "-0") return "0";
  return s;
}

std::string format_point(const Vec2& p, int digits, double zero_below) {
  auto snap = [&](double v) { return std::abs(v) < zero_below ? 0.0 : v; };
  return "(" + format_number(snap(p.x()), digits) + ", " + format_number(snap(p.y()), digits) + ")";
}

std::string format_shortest(double v) {
  if (v == 0.0) return "0";
  char buffer[32];  // ample: the longest shortest form, "-2.2250738585072014e-308", has 24 characters
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

std::string format_shortest_point(const Vec2& p) {
  return "(" + format_shortest(p.x()) + ", " + format_shortest(p.y()) + ")";
}

}  // namespace tptdg
