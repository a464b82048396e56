#pragma once
// Small helpers the test suites share: scratch directories under the build tree, whole files,
// the digits of printed numbers, the message of a tptdg::Error.

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <fstream>
#include <sstream>
#include <string>

#include "tptdg/error.hpp"

#if defined(TPTDG_SANITIZED_BUILD)
inline constexpr bool k_sanitized_build = true;
#else
inline constexpr bool k_sanitized_build = false;
#endif

/// The statistical and brute-force sweeps check their statistics in the Release run. Under the
/// sanitizers, tens of times slower, they take every k_sweep_stride-th sample: the same code paths
/// for the sanitizers to watch, in a quarter of the time.
inline constexpr int k_sweep_stride = k_sanitized_build ? 4 : 1;

/// The message of the tptdg::Error that `f` throws; `if_none` when it throws none.
inline std::string error_of(const std::function<void()>& f, const std::string& if_none = "") {
  try {
    f();
  } catch (const tptdg::Error& e) {
    return e.what();
  }
  return if_none;
}

/// An empty directory build/tests/<suite>/<name>, made afresh.
inline std::filesystem::path scratch_dir(const std::string& suite, const std::string& name) {
  const std::filesystem::path p = std::filesystem::path(TPTDG_BINARY_DIR) / "tests" / suite / name;
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

/// The bytes of a file ("" if it cannot be read).
inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The fewest significant digits (1 to 17) with which printf's "%.*e" writes `v` so that it reads
/// back exactly: an independent bound on what the shortest round-trip text of `v` may have.
inline int fewest_round_trip_digits(double v) {
  for (int digits = 1; digits < 17; ++digits) {
    char text[40];
    std::snprintf(text, sizeof text, "%.*e", digits - 1, v);
    if (std::strtod(text, nullptr) == v) return digits;
  }
  return 17;
}

/// The significant digits of a number's text, trailing zeros not counted: "-0.03200e5" has 2.
inline int significant_digits(std::string text) {
  if (const auto e = text.find_first_of("eE"); e != std::string::npos) text.resize(e);
  std::string digits;
  for (const char c : text) {
    if (c >= '0' && c <= '9') digits += c;
  }
  const auto first = digits.find_first_not_of('0');
  if (first == std::string::npos) return 1;  // zero
  return static_cast<int>(digits.find_last_not_of('0') - first + 1);
}
