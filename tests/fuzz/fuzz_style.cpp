// libFuzzer target: the style loader (YAML text with fonts, lengths, colours and roles). Any
// text must load or throw tptdg::Error.
#include <cstdint>
#include <string>

#include "game_panel.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/style.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tptdg::render::Style style =
        tptdg::render::load_style_text(text, "fuzz.yaml", tptdg::figures::game_roles());
    (void)style.size();
  } catch (const tptdg::Error&) {
  }
  return 0;
}
