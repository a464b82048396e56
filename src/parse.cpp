#include "tptdg/parse.hpp"

#include <cmath>
#include <cstdlib>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg {

double parse_number_argument(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(v)) {
    throw Error(what + " " + quote_input(text) + ": expected a finite number");
  }
  return v;
}

int parse_whole_argument(const std::string& text, const std::string& what, int lo, int hi) {
  const double v = parse_number_argument(text, what);
  if (v != std::floor(v) || v < lo || v > hi) {
    throw Error(what + " " + format_number(v, 12) + ": use a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
  }
  return static_cast<int>(v);
}

Vec2 parse_point_argument(const std::string& text, const std::string& what) {
  const auto comma = text.find(',');
  const std::string expected = what + " " + quote_input(text) + ": expected X,Y with two finite numbers, e.g. 1,-0.5";
  if (comma == std::string::npos) throw Error(expected);
  try {
    return {parse_number_argument(text.substr(0, comma), what),
            parse_number_argument(text.substr(comma + 1), what)};
  } catch (const Error&) {
    throw Error(expected);
  }
}

std::vector<double> parse_coordinates_argument(const std::string& text, const std::string& what) {
  const std::string expected =
      what + " " + quote_input(text) + ": expected X,Y with two finite numbers (X,Y,Z with three in 3-D), e.g. 1,-0.5";
  std::vector<double> out;
  try {
    for (std::size_t start = 0;;) {
      const std::size_t comma = text.find(',', start);
      out.push_back(parse_number_argument(text.substr(start, comma == std::string::npos ? comma : comma - start), what));
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  } catch (const Error&) {
    throw Error(expected);
  }
  if (out.size() != 2 && out.size() != 3) throw Error(expected);
  return out;
}

}  // namespace tptdg
