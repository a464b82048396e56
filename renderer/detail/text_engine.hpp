#pragma once
// Private: Pango text shaping and measurement shared by the figure layout and the Cairo canvas.
// Layout and drawing use the same per-thread context (72 dpi, no hinting, no glyph-position
// rounding), so a text measured during layout occupies exactly that box when drawn, at any
// output scale and on any surface. Each style's font set has its own private fontconfig
// configuration holding only its files, so no other installed font can change a glyph.

#include <pango/pangocairo.h>

#include <memory>
#include <string>

#include "tptdg/render/scene.hpp"
#include "tptdg/render/style.hpp"

namespace tptdg::render::detail {

struct GObjectDeleter {
  void operator()(void* p) const;
};
using LayoutPtr = std::unique_ptr<PangoLayout, GObjectDeleter>;

/// How to set a text.
struct TextSpec {
  std::string markup;
  const FontSet* fonts = nullptr;  // the style's; must outlive the layout
  double size_pt = 8.0;
  double wrap_width_pt = 0.0;  // > 0 wraps at words (inside a word only if it is too long)
  PangoAlignment align = PANGO_ALIGN_LEFT;
};

/// The logical box of a laid-out text in points: ink may stick out a little (italics), but
/// boxes of neighbouring texts never overlap when these do not.
struct TextExtent {
  double x = 0.0;  // of the logical rectangle, relative to the layout origin
  double y = 0.0;
  double width = 0.0;
  double height = 0.0;
  double baseline = 0.0;  // from the layout origin down to the first line's baseline
  int lines = 1;
};

/// Throws tptdg::Error naming `what` and the parse problem if `markup` is not valid Pango markup.
void check_markup(const std::string& markup, const std::string& what);

/// Escapes &, < and > so `text` shows literally inside markup.
std::string escape_markup(const std::string& text);

/// A PangoLayout for `spec` in this thread's context for its font set (the markup must be
/// valid), shared with earlier calls for the same spec on this thread: read it, never change it.
/// Throws tptdg::Error naming the character (U+XXXX) and the text if a character is in none of
/// the font set's files.
LayoutPtr make_layout(const TextSpec& spec);

/// The logical extent of a layout.
TextExtent extent_of(PangoLayout* layout);

/// make_layout() then extent_of().
TextExtent measure(const TextSpec& spec);

}  // namespace tptdg::render::detail
