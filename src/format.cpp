#include "tptdg/format.hpp"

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

}  // namespace tptdg
