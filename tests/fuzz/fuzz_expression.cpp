// libFuzzer target: the expression parser and the tapes compiled from it. Any text must either
// parse (and then evaluate without a crash) or throw tptdg::Error.
#include <cstdint>
#include <string>

#include "tptdg/error.hpp"
#include "tptdg/expression.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tptdg::Expression h = tptdg::Expression::parse(text);
    (void)h.jet(tptdg::Vec2(0.5, -0.25));
    (void)h.value(tptdg::Vec2(0.0, 0.0));  // where log, sqrt and 1/x are at their edges
  } catch (const tptdg::Error&) {
  }
  return 0;
}
