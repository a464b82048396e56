#include "tptdg/limits.hpp"

#include <algorithm>
#include <cmath>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"

namespace tptdg::limits {

std::string format_value(const Limit& limit) { return format_number(limit.value, 9); }

std::string message(const Limit& limit, double value, std::string_view subject, std::string_view fix) {
  const std::string unit = limit.unit.empty() ? "" : " " + std::string(limit.unit);
  std::string m = std::string(subject) + ": " + format_number(value) + unit + " is " +
                  (limit.minimum ? "under" : "over") + " the limit " + std::string(limit.name) + " = " +
                  format_value(limit) + unit;
  if (!fix.empty()) m += "; " + std::string(fix);
  return m;
}

bool within(const Limit& limit, double value) {
  return limit.minimum ? value >= limit.value : value <= limit.value;  // false for NaN
}

void check(const Limit& limit, double value, std::string_view subject, std::string_view fix) {
  if (!within(limit, value)) throw Error(message(limit, value, subject, fix));
}

const std::string& check_text(const std::string& text, std::string_view subject) {
  // Bytes that do not continue a UTF-8 sequence: one per character.
  const auto characters = std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; });
  check(text_length, static_cast<double>(characters), std::string(subject) + " " + quote_input(text), "shorten it");
  return text;
}

void check_point(const Vec2& p, std::string_view subject) {
  check(coordinate, std::max(std::abs(p.x()), std::abs(p.y())), std::string(subject) + " " + format_point(p),
        "move it nearer the origin (or scale the whole scenario)");
}

template <int D>
  requires(D == 3)
void check_point(const Vec<D>& p, std::string_view subject) {
  check(coordinate, std::max({std::abs(p.x()), std::abs(p.y()), std::abs(p.z())}), std::string(subject) + " " + format_point(p),
        "move it nearer the origin (or scale the whole scenario)");
}

template void check_point<3>(const Vec<3>&, std::string_view);

}  // namespace tptdg::limits
