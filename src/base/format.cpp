#include "tptdg/format.hpp"

#include <charconv>
#include <cmath>
#include <algorithm>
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

template <int D>
  requires(D == 3)
std::string format_point(const Vec<D>& p, int digits, double zero_below) {
  auto snap = [&](double v) { return std::abs(v) < zero_below ? 0.0 : v; };
  return "(" + format_number(snap(p.x()), digits) + ", " + format_number(snap(p.y()), digits) + ", " +
         format_number(snap(p.z()), digits) + ")";
}

std::string format_shortest(double v) {
  if (v == 0.0) return "0";
  char buffer[32];  // ample: the longest shortest form, "-2.2250738585072014e-308", has 24 characters
  return std::string(buffer, std::to_chars(buffer, buffer + sizeof buffer, v).ptr);
}

std::string format_shortest_point(const Vec2& p) {
  return "(" + format_shortest(p.x()) + ", " + format_shortest(p.y()) + ")";
}

template <int D>
  requires(D == 3)
std::string format_shortest_point(const Vec<D>& p) {
  return "(" + format_shortest(p.x()) + ", " + format_shortest(p.y()) + ", " + format_shortest(p.z()) + ")";
}

template std::string format_point<3>(const Vec<3>&, int, double);
template std::string format_shortest_point<3>(const Vec<3>&);

namespace {

// Length of the UTF-8 sequence starting at s[i], or 0 if it is not a valid one.
std::size_t utf8_length(std::string_view s, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  const unsigned char c = byte(i);
  std::size_t n = 0;
  unsigned min = 0;
  if (c < 0x80) return 1;
  if ((c & 0xE0) == 0xC0) n = 2, min = 0x80;
  else if ((c & 0xF0) == 0xE0) n = 3, min = 0x800;
  else if ((c & 0xF8) == 0xF0) n = 4, min = 0x10000;
  else return 0;
  if (i + n > s.size()) return 0;
  unsigned code = c & (0x7F >> n);
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return 0;
    code = (code << 6) | (byte(i + k) & 0x3F);
  }
  // Overlong forms, UTF-16 surrogates and code points past U+10FFFF are not UTF-8.
  if (code < min || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF) return 0;
  return n;
}

// Appends s[i..] as one escaped character; returns the bytes consumed.
std::size_t append_escaped(std::string& out, std::string_view s, std::size_t i) {
  const unsigned char c = static_cast<unsigned char>(s[i]);
  const std::size_t n = utf8_length(s, i);
  char hex[8];
  if (n == 1 && c >= 0x20 && c != 0x7F) {
    out += static_cast<char>(c);
  } else if (c == '\n') {
    out += "\\n";
  } else if (c == '\t') {
    out += "\\t";
  } else if (c == '\r') {
    out += "\\r";
  } else if (n <= 1) {  // another control character, or a byte that is not UTF-8
    std::snprintf(hex, sizeof hex, "\\x%02x", c);
    out += hex;
    return 1;
  } else {
    out.append(s.substr(i, n));
    return n;
  }
  return 1;
}

}  // namespace

std::string escape_control(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) i += append_escaped(out, text, i);
  return out;
}

std::string quote_input(std::string_view text) {
  std::string out = "'";
  std::size_t i = 0, characters = 0;
  for (; i < text.size() && characters < k_echo_characters; ++characters) i += append_escaped(out, text, i);
  out += "'";
  if (i < text.size()) {
    std::size_t total = characters;
    for (std::size_t k = i; k < text.size(); ++total) k += std::max<std::size_t>(1, utf8_length(text, k));
    out.insert(out.size() - 1, "...");
    out += " (" + std::to_string(total) + " characters)";
  }
  return out;
}

}  // namespace tptdg
