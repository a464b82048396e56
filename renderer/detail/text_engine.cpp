#include "detail/text_engine.hpp"

#include <fontconfig/fontconfig.h>
#include <glib-object.h>
#include <pango/pangofc-fontmap.h>

#include <cstdio>
#include <map>
#include <memory>
#include <algorithm>
#include <mutex>
#include <optional>
#include <tuple>
#include <vector>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"

namespace tptdg::render::detail {
namespace {

// One font map and context per thread and font set: Pango objects are not thread-safe (Pango
// keeps a per-thread default font map for the same reason), so two threads never share one.
// Creating a PangoFcFontMap starts fontconfig's process-wide initialisation on Pango's helper
// threads; that happens once per thread and is cheap, so it is serialised as a precaution rather
// than relying on every library version tolerating two first initialisations at once. Everything
// after creation runs unlocked: the parallel tests render byte-identical output from two threads,
// and a ThreadSanitizer run reports nothing in tptdg code (only inside the uninstrumented
// glib/Pango/cairo libraries, whose futex and atomic synchronisation it cannot see).
std::mutex g_font_map_creation;

// A fontconfig configuration with the font set's files and nothing else: no system fonts, no
// substitution rules (so no alias can pull in another font), no cache.
FcConfig* private_config(const FontSet& fonts) {
  FcConfig* config = FcConfigCreate();
  if (config == nullptr || !FcConfigBuildFonts(config)) throw Error("fontconfig: cannot create a font configuration");
  for (const std::string& file : fonts.files) {
    if (!FcConfigAppFontAddFile(config, reinterpret_cast<const FcChar8*>(file.c_str()))) {
      FcConfigDestroy(config);
      throw Error(file + ": fontconfig cannot read this font file; name another in the style's page.fonts");
    }
  }
  return config;
}

// Pango and GLib print their own warnings to stderr; the tool reports problems itself in one line
// (sizes and texts Pango would complain about are refused before they reach it).
void silence_pango_logging() {
  static std::once_flag once;
  std::call_once(once, [] {
    const auto ignore = [](const gchar*, GLogLevelFlags, const gchar*, gpointer) {};
    const auto levels = static_cast<GLogLevelFlags>(G_LOG_LEVEL_MASK & ~G_LOG_LEVEL_ERROR);
    for (const char* domain : {"Pango", "GLib", "GLib-GObject", "HarfBuzz"}) g_log_set_handler(domain, levels, ignore, nullptr);
  });
}

// Largest font size a markup asks for (`<span size="...">`), in pt; 0 if none.
double largest_markup_size(PangoAttrList* attributes) {
  double largest = 0.0;
  PangoAttrIterator* it = pango_attr_list_get_iterator(attributes);
  do {
    for (const PangoAttrType type : {PANGO_ATTR_SIZE, PANGO_ATTR_ABSOLUTE_SIZE}) {
      if (const PangoAttribute* a = pango_attr_iterator_get(it, type)) {
        largest = std::max(largest, static_cast<double>(reinterpret_cast<const PangoAttrSize*>(a)->size) / PANGO_SCALE);
      }
    }
  } while (pango_attr_iterator_next(it));
  pango_attr_iterator_destroy(it);
  return largest;
}

class ThreadContext {
 public:
  explicit ThreadContext(const FontSet& fonts) {
    FcConfig* config = private_config(fonts);
    {
      std::lock_guard lock(g_font_map_creation);
      silence_pango_logging();
      font_map_ = pango_cairo_font_map_new();
    }
    if (!PANGO_IS_FC_FONT_MAP(font_map_)) {
      FcConfigDestroy(config);
      g_object_unref(font_map_);
      throw Error("Pango's Cairo font map is not fontconfig-based here; tptdg needs the fontconfig backend");
    }
    pango_fc_font_map_set_config(PANGO_FC_FONT_MAP(font_map_), config);  // takes a reference
    FcConfigDestroy(config);
    context_ = pango_font_map_create_context(font_map_);
    // Points as the layout unit, no hinting, unrounded glyph positions: text advances scale
    // linearly, so measurements made here hold at any output resolution and surface type.
    pango_cairo_context_set_resolution(context_, 72.0);
    cairo_font_options_t* options = cairo_font_options_create();
    cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
    cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
    cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
    pango_cairo_context_set_font_options(context_, options);
    cairo_font_options_destroy(options);
    pango_context_set_round_glyph_positions(context_, FALSE);
  }
  ~ThreadContext() {
    g_object_unref(context_);
    g_object_unref(font_map_);
  }
  ThreadContext(const ThreadContext&) = delete;
  ThreadContext& operator=(const ThreadContext&) = delete;

  PangoContext* context() const { return context_; }

  // The layout of a text set before, or nullptr. Layouts are reused as they are, never changed:
  // an animation sets the same tick labels, legend and caption on every frame.
  PangoLayout* cached(const TextSpec& spec) const {
    const auto it = layouts_.find(key(spec));
    return it == layouts_.end() ? nullptr : it->second.get();
  }
  void keep(const TextSpec& spec, PangoLayout* layout) {
    // Memory stays flat when every frame has new texts (a clock): past the bound, start afresh.
    if (layouts_.size() >= k_max_layouts) layouts_.clear();
    layouts_.emplace(key(spec), LayoutPtr(PANGO_LAYOUT(g_object_ref(layout))));
  }

 private:
  static constexpr std::size_t k_max_layouts = 1024;
  // The context is per font files; the families' order is the layout's own.
  using Key = std::tuple<std::vector<std::string>, std::string, double, double, int>;
  static Key key(const TextSpec& spec) {
    return {spec.fonts->families, spec.markup, spec.size_pt, spec.wrap_width_pt, static_cast<int>(spec.align)};
  }

  PangoFontMap* font_map_ = nullptr;
  PangoContext* context_ = nullptr;
  std::map<Key, LayoutPtr> layouts_;
};

ThreadContext& thread_context(const FontSet& fonts) {
  if (fonts.families.empty() || fonts.files.empty()) {
    throw Error("the style names no fonts; list them under page.fonts (see templates/styles/paper.yaml)");
  }
  thread_local std::map<std::vector<std::string>, std::unique_ptr<ThreadContext>> contexts;
  std::unique_ptr<ThreadContext>& context = contexts[fonts.files];
  if (!context) context = std::make_unique<ThreadContext>(fonts);
  return *context;
}

std::string joined(const std::vector<std::string>& names, const char* separator) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : separator) + n;
  return out;
}

// A glyph Pango could not find in any font of the set (it would draw a hex box) is an error.
void check_glyphs(PangoLayout* layout, const FontSet& fonts) {
  PangoLayoutIter* iter = pango_layout_get_iter(layout);
  std::optional<PangoGlyph> missing;
  do {
    const PangoLayoutRun* run = pango_layout_iter_get_run_readonly(iter);
    for (int i = 0; run != nullptr && i < run->glyphs->num_glyphs && !missing; ++i) {
      const PangoGlyph g = run->glyphs->glyphs[i].glyph;
      if ((g & PANGO_GLYPH_UNKNOWN_FLAG) != 0 && g != PANGO_GLYPH_EMPTY && g != PANGO_GLYPH_INVALID_INPUT) {
        missing = g & ~PANGO_GLYPH_UNKNOWN_FLAG;
      }
    }
  } while (!missing && pango_layout_iter_next_run(iter));
  pango_layout_iter_free(iter);
  if (!missing) return;
  char code[16];
  std::snprintf(code, sizeof code, "U+%04X", static_cast<unsigned>(*missing));
  gchar utf8[8] = {};
  g_unichar_to_utf8(static_cast<gunichar>(*missing), utf8);
  throw Error(std::string(code) + " '" + utf8 + "' is in none of the style's fonts (" +
              joined(fonts.families, ", ") + "), in the text \"" + pango_layout_get_text(layout) +
              "\"; add a font that has it to the style's page.fonts, or change the text");
}

}  // namespace

void GObjectDeleter::operator()(void* p) const {
  if (p != nullptr) g_object_unref(p);
}

void check_markup(const std::string& markup, const std::string& what) {
  // Layout time grows faster than the length: 10,000 characters took 15 s.
  limits::check_text(markup, what);
  GError* error = nullptr;
  PangoAttrList* attributes = nullptr;
  if (!pango_parse_markup(markup.c_str(), -1, 0, &attributes, nullptr, nullptr, &error)) {
    std::string message = error != nullptr ? error->message : "unknown error";
    if (error != nullptr) g_error_free(error);
    throw Error(what + ": bad text markup " + quote_input(markup) + ": " + escape_control(message) +
                "; use Pango markup (<i>, <b>, <sub>, <sup>) and write & < > as &amp; &lt; &gt;");
  }
  const double size = largest_markup_size(attributes);
  pango_attr_list_unref(attributes);
  limits::check(limits::font_size, size, what + " " + quote_input(markup) + ": markup font size", "use a smaller size");
}

std::string escape_markup(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      default: out += c;
    }
  }
  return out;
}

LayoutPtr make_layout(const TextSpec& spec) {
  const FontSet& fonts = *spec.fonts;
  ThreadContext& context = thread_context(fonts);
  if (PangoLayout* cached = context.cached(spec)) return LayoutPtr(PANGO_LAYOUT(g_object_ref(cached)));
  LayoutPtr layout(pango_layout_new(context.context()));
  PangoFontDescription* font = pango_font_description_new();
  // A family list: the fallbacks in the style's order, not fontconfig's.
  pango_font_description_set_family(font, joined(fonts.families, ",").c_str());
  pango_font_description_set_absolute_size(font, spec.size_pt * PANGO_SCALE);
  pango_layout_set_font_description(layout.get(), font);
  pango_font_description_free(font);
  if (spec.wrap_width_pt > 0.0) {
    pango_layout_set_width(layout.get(), static_cast<int>(spec.wrap_width_pt * PANGO_SCALE));
    pango_layout_set_wrap(layout.get(), PANGO_WRAP_WORD_CHAR);
  }
  pango_layout_set_alignment(layout.get(), spec.align);
  pango_layout_set_markup(layout.get(), spec.markup.c_str(), -1);
  check_glyphs(layout.get(), fonts);
  context.keep(spec, layout.get());
  return layout;
}

TextExtent extent_of(PangoLayout* layout) {
  PangoRectangle logical;
  pango_layout_get_extents(layout, nullptr, &logical);
  TextExtent e;
  e.x = static_cast<double>(logical.x) / PANGO_SCALE;
  e.y = static_cast<double>(logical.y) / PANGO_SCALE;
  e.width = static_cast<double>(logical.width) / PANGO_SCALE;
  e.height = static_cast<double>(logical.height) / PANGO_SCALE;
  e.baseline = static_cast<double>(pango_layout_get_baseline(layout)) / PANGO_SCALE;
  e.lines = pango_layout_get_line_count(layout);
  return e;
}

TextExtent measure(const TextSpec& spec) { return extent_of(make_layout(spec).get()); }

}  // namespace tptdg::render::detail
