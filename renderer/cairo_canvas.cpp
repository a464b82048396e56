#include "tptdg/render/cairo_canvas.hpp"

#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include "detail/cairo_paint.hpp"
#include "detail/figure_walk.hpp"
#include "detail/text_engine.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/atomic_output.hpp"
#include "tptdg/render/pgf_canvas.hpp"
#include "tptdg/render/svg_text_canvas.hpp"

namespace tptdg::render {
namespace {

// The creation date written into every PDF and EPS, so the bytes do not depend on the clock.
constexpr const char* k_pdf_date = "2000-01-01T00:00:00Z";

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

cairo_status_t append_to_string(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

void check_status(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string("drawing failed (") + what + "): " + cairo_status_to_string(status));
  }
}

std::string add_pdf_date_prefix(std::string pdf);
std::string fix_eps_date(std::string eps);

void set_color(cairo_t* cr, const Color& c) { cairo_set_source_rgba(cr, c.r, c.g, c.b, c.a); }

// The Pen of the shared figure walk (detail/figure_walk.hpp), on a Cairo context.
class CairoPen final : public detail::Pen {
 public:
  CairoPen(cairo_t* cr, const Style& style) : cr_(cr), style_(style) {}

  void paint(const Color& color) override {
    set_color(cr_, color);
    cairo_paint(cr_);
  }
  void save() override { cairo_save(cr_); }
  void restore() override { cairo_restore(cr_); }
  // A clip through the rectangle's four corners: cairo_rectangle takes a width and a height and
  // rounds them to cairo's 1/256 grid on their own; a width computed as max - min carries the
  // low bits of min, so a box whose exact size sits on half a grid step would be clipped one
  // step larger or smaller depending on where the data put it.
  void clip(const Rect& r) override {
    move_to(r.min);
    line_to(Vec2(r.max.x(), r.min.y()));
    line_to(r.max);
    line_to(Vec2(r.min.x(), r.max.y()));
    close_path();
    cairo_clip(cr_);
  }
  void move_to(const Vec2& p) override { cairo_move_to(cr_, p.x(), p.y()); }
  void line_to(const Vec2& p) override { cairo_line_to(cr_, p.x(), p.y()); }
  void close_path() override { cairo_close_path(cr_); }
  void circle(const Vec2& c, double radius) override {
    cairo_new_sub_path(cr_);
    cairo_arc(cr_, c.x(), c.y(), radius, 0.0, 2.0 * M_PI);
    cairo_close_path(cr_);
  }
  void box(const Vec2& top_left, double width, double height) override {
    cairo_rectangle(cr_, top_left.x(), top_left.y(), width, height);
  }

  void draw(const Look& look, bool round_joins) override {
    if (look.fill) {
      set_color(cr_, *look.fill);
      look.stroke ? cairo_fill_preserve(cr_) : cairo_fill(cr_);
    }
    if (look.stroke) {
      set_color(cr_, *look.stroke);
      cairo_set_line_width(cr_, look.width_pt);
      cairo_set_dash(cr_, look.dash_pt.empty() ? nullptr : look.dash_pt.data(),
                     static_cast<int>(look.dash_pt.size()), 0.0);
      // Round caps would lengthen every dash; solid lines get round ends and joins.
      cairo_set_line_cap(cr_, look.dash_pt.empty() && round_joins ? CAIRO_LINE_CAP_ROUND
                                                                  : CAIRO_LINE_CAP_BUTT);
      cairo_set_line_join(cr_, round_joins ? CAIRO_LINE_JOIN_ROUND : CAIRO_LINE_JOIN_MITER);
      cairo_stroke(cr_);
    }
    cairo_new_path(cr_);
  }

  void raster(const RasterShape& s, const Vec2& tl, const Vec2& br) override {
    const Image& image = *s.image;
    // ARGB32 rows are 4-byte aligned, so Cairo's stride is exactly width * 4, Image's layout.
    const int stride = cairo_format_stride_for_width(CAIRO_FORMAT_ARGB32, image.width);
    if (stride != image.width * 4) throw Error("raster layer: unexpected Cairo stride");
    // Cairo only reads a source surface; the cast does not lead to writes.
    SurfacePtr surface(cairo_image_surface_create_for_data(
        reinterpret_cast<unsigned char*>(const_cast<std::uint32_t*>(image.pixels.data())),
        CAIRO_FORMAT_ARGB32, image.width, image.height, stride));
    cairo_save(cr_);
    cairo_translate(cr_, tl.x(), tl.y());
    cairo_scale(cr_, (br.x() - tl.x()) / image.width, (br.y() - tl.y()) / image.height);
    cairo_set_source_surface(cr_, surface.get(), 0.0, 0.0);
    cairo_pattern_set_filter(cairo_get_source(cr_), CAIRO_FILTER_GOOD);
    cairo_rectangle(cr_, 0, 0, image.width, image.height);
    cairo_fill(cr_);
    cairo_restore(cr_);
  }

  // Pango sets the text exactly as the layout measured it, so the anchor does not matter here.
  void text(const TextBlock& b, Anchor) override {
    const detail::LayoutPtr layout = detail::block_layout(b, style_);
    const detail::TextExtent e = detail::extent_of(layout.get());
    cairo_save(cr_);
    if (b.rotated) {
      cairo_translate(cr_, b.box.min.x(), b.box.max.y());
      cairo_rotate(cr_, -M_PI / 2.0);
    }
    const Vec2 origin = detail::block_origin(b, e);
    if (b.halo_pt > 0.0) {
      cairo_move_to(cr_, origin.x(), origin.y());
      pango_cairo_layout_path(cr_, layout.get());
      set_color(cr_, style_.page.background.value_or(Color{1, 1, 1, 1}));
      cairo_set_line_width(cr_, 2.0 * b.halo_pt);
      cairo_set_line_join(cr_, CAIRO_LINE_JOIN_ROUND);
      cairo_stroke(cr_);
    }
    set_color(cr_, b.color);
    cairo_move_to(cr_, origin.x(), origin.y());
    pango_cairo_show_layout(cr_, layout.get());
    cairo_restore(cr_);
  }

  cairo_t* cr_;
  const Style& style_;
};

void paint(cairo_surface_t* surface, double px_per_pt, const Figure& figure, const Style& style,
           const FigureLayout& layout, const detail::WalkParts& parts = {},
           const std::vector<detail::PixelBox>& clip = {}) {
  ContextPtr cr(cairo_create(surface));
  // Whole pixels in device space: the clip changes no pixel inside it.
  for (const detail::PixelBox& b : clip) cairo_rectangle(cr.get(), b.x0, b.y0, b.x1 - b.x0, b.y1 - b.y0);
  if (!clip.empty()) cairo_clip(cr.get());
  cairo_scale(cr.get(), px_per_pt, px_per_pt);
  CairoPen pen(cr.get(), style);
  detail::walk_figure(figure, layout, style, pen, parts);
  check_status(cairo_status(cr.get()), "figure");
}

void check_px(const std::optional<int>& v, const char* name) {
  if (v && (*v < 1 || *v > k_max_image_side)) {
    throw Error(std::string(name) + " " + std::to_string(*v) + " px is out of range; use 1 to " +
                std::to_string(k_max_image_side) + " px");
  }
}

Image draw_image(const Figure& figure, const Style& style, const FigureLayout& layout,
                 const RenderSize& size) {
  detail::check_render_size(size);
  Image image(size.width_px, size.height_px, 0u);
  detail::paint_image(image, size.px_per_pt, figure, style, layout);
  return image;
}

std::string draw_vector(OutputFormat format, const Figure& figure, const Style& style,
                        const FigureLayout& layout, const RenderSize& size) {
  std::string bytes;
  SurfacePtr surface;
  if (format == OutputFormat::svg) {
    surface.reset(cairo_svg_surface_create_for_stream(append_to_string, &bytes, size.width_pt,
                                                      size.height_pt));
    cairo_svg_surface_restrict_to_version(surface.get(), CAIRO_SVG_VERSION_1_1);
    cairo_svg_surface_set_document_unit(surface.get(), CAIRO_SVG_UNIT_PT);
  } else if (format == OutputFormat::eps) {
    surface.reset(cairo_ps_surface_create_for_stream(append_to_string, &bytes, size.width_pt,
                                                     size.height_pt));
    cairo_ps_surface_set_eps(surface.get(), true);
  } else {
    surface.reset(cairo_pdf_surface_create_for_stream(append_to_string, &bytes, size.width_pt,
                                                      size.height_pt));
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATE_DATE, k_pdf_date);
    cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "tptdg");
  }
  check_status(cairo_surface_status(surface.get()), "vector surface");
  paint(surface.get(), 1.0, figure, style, layout);
  cairo_surface_finish(surface.get());
  check_status(cairo_surface_status(surface.get()), "vector output");
  surface.reset();
  if (format == OutputFormat::svg) return renumber_svg_ids(bytes);
  return format == OutputFormat::eps ? fix_eps_date(bytes) : add_pdf_date_prefix(bytes);
}

std::string encode(const Figure& figure, const Style& style, OutputFormat format,
                   const RenderOptions& options) {
  if (options.svg_text) {
    if (format != OutputFormat::svg) throw Error("svg_text (--svg-text) applies to .svg output only");
    return render_svg_text(figure, style, options);
  }
  if (format == OutputFormat::pgf || format == OutputFormat::tikz) return render_pgf(figure, style, format, options);
  const auto [layout, size] = resolve_render(figure, style, options);
  if (format == OutputFormat::png) {
    return encode_png(draw_image(figure, style, layout, size));
  }
  return draw_vector(format, figure, style, layout, size);
}

// Cairo 1.16 writes a date set with cairo_pdf_surface_set_metadata() without the "D:" prefix
// the PDF date syntax asks for (fixed in 1.17). Insert it, and move the byte offsets in the
// cross-reference table and startxref past the insertion. Any surprise leaves `pdf` unchanged.
std::string add_pdf_date_prefix(std::string pdf) {
  static constexpr std::string_view k_key = "/CreationDate (";
  const std::size_t key = pdf.find(k_key);
  if (key == std::string::npos) return pdf;
  const std::size_t insert_at = key + k_key.size();
  if (pdf.compare(insert_at, 2, "D:") == 0) return pdf;
  const std::size_t xref = pdf.rfind("\nxref\n");
  const std::size_t startxref = pdf.rfind("\nstartxref\n");
  if (xref == std::string::npos || startxref == std::string::npos || xref < insert_at ||
      startxref < xref) {
    return pdf;
  }
  std::string out = pdf;
  out.insert(insert_at, "D:");
  constexpr std::size_t k_shift = 2;
  std::size_t line = xref + k_shift + 6;  // after "\nxref\n", in `out`
  std::size_t first = 0;
  std::size_t count = 0;
  if (std::sscanf(out.c_str() + line, "%zu %zu", &first, &count) != 2) return pdf;
  line = out.find('\n', line);
  if (line == std::string::npos) return pdf;
  ++line;
  for (std::size_t k = 0; k < count; ++k, line += 20) {
    // Entries are exactly 20 bytes: "nnnnnnnnnn ggggg n\r\n" or "... n \n".
    if (line + 20 > out.size() || out[line + 10] != ' ') return pdf;
    const std::size_t offset = std::stoul(out.substr(line, 10));
    if (out[line + 17] == 'n' && offset > insert_at) {
      char buf[11];
      std::snprintf(buf, sizeof buf, "%010zu", offset + k_shift);
      out.replace(line, 10, buf);
    }
  }
  const std::size_t number = startxref + k_shift + 11;  // after "\nstartxref\n"
  std::size_t end = number;
  while (end < out.size() && std::isdigit(static_cast<unsigned char>(out[end]))) ++end;
  if (end == number) return pdf;
  const std::size_t value = std::stoul(out.substr(number, end - number));
  out.replace(number, end - number, std::to_string(value + k_shift));
  return out;
}

// Cairo writes the clock's time as the EPS %%CreationDate (a DSC comment, free text); a fixed
// one keeps the bytes the same run to run. PostScript has no byte offsets to move.
std::string fix_eps_date(std::string eps) {
  static constexpr std::string_view k_key = "%%CreationDate: ";
  const std::size_t key = eps.find(k_key);
  if (key == std::string::npos) return eps;
  const std::size_t end = eps.find('\n', key);
  if (end == std::string::npos) return eps;
  eps.replace(key + k_key.size(), end - key - k_key.size(), k_pdf_date);
  return eps;
}

bool id_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_' || c == '.' ||
         c == ':';
}

}  // namespace

void detail::check_render_size(const RenderSize& size) {
  if (size.width_px < 1 || size.height_px < 1 || size.width_px > k_max_image_side ||
      size.height_px > k_max_image_side) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "figure of %.0f x %.0f pt at %g dpi is %d x %d px, out of range; use 1 to %d px "
                  "per side (lower the dpi or give a pixel size)",
                  size.width_pt, size.height_pt, size.px_per_pt * 72.0, size.width_px,
                  size.height_px, k_max_image_side);
    throw Error(buf);
  }
  check_image_size(size.width_px, size.height_px, "figure");  // the pixel budget
}

void detail::paint_image(Image& image, double px_per_pt, const Figure& figure, const Style& style,
                         const FigureLayout& layout, const WalkParts& parts,
                         const std::vector<PixelBox>& clip) {
  SurfacePtr surface(cairo_image_surface_create_for_data(
      reinterpret_cast<unsigned char*>(image.pixels.data()), CAIRO_FORMAT_ARGB32, image.width,
      image.height, image.width * 4));
  check_status(cairo_surface_status(surface.get()), "image surface");
  paint(surface.get(), px_per_pt, figure, style, layout, parts, clip);
  cairo_surface_flush(surface.get());
}

OutputFormat format_from_path(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext == ".png") return OutputFormat::png;
  if (ext == ".svg") return OutputFormat::svg;
  if (ext == ".pdf") return OutputFormat::pdf;
  if (ext == ".eps") return OutputFormat::eps;
  if (ext == ".pgf") return OutputFormat::pgf;
  if (ext == ".tikz") return OutputFormat::tikz;
  throw Error("cannot write '" + path + "': unsupported extension '" +
              std::filesystem::path(path).extension().string() + "'; use .png, .svg, .pdf, .eps, .pgf or .tikz");
}

std::pair<FigureLayout, RenderSize> resolve_render(const Figure& figure, const Style& style,
                                                   const RenderOptions& options) {
  check_px(options.width_px, "width");
  check_px(options.height_px, "height");
  if (options.dpi && !(std::isfinite(*options.dpi) && *options.dpi > 0.0)) {
    throw Error("dpi " + std::to_string(*options.dpi) + " is invalid; use a number > 0");
  }
  const double width_pt =
      figure.width_pt > 0.0 ? figure.width_pt : style.size(figure.size).width_pt;
  double height_pt = 0.0;  // 0: the figure's own (possibly automatic) height
  if (options.width_px && options.height_px) {
    height_pt = width_pt * *options.height_px / *options.width_px;
  }
  FigureLayout layout = layout_figure(figure, style, 0.0, height_pt);
  RenderSize size;
  size.width_pt = layout.width_pt;
  size.height_pt = layout.height_pt;
  if (options.width_px) {
    size.px_per_pt = *options.width_px / layout.width_pt;
  } else if (options.height_px) {
    size.px_per_pt = *options.height_px / layout.height_pt;
  } else {
    size.px_per_pt = options.dpi.value_or(style.page.dpi) / 72.0;
  }
  const auto px = [&](double pt) {
    const double v = std::round(pt * size.px_per_pt);
    return v > 1e9 ? 1000000000 : static_cast<int>(v);
  };
  size.width_px = options.width_px.value_or(px(layout.width_pt));
  size.height_px = options.height_px.value_or(px(layout.height_pt));
  return {std::move(layout), size};
}

Image render_image(const Figure& figure, const Style& style, const RenderOptions& options) {
  const auto [layout, size] = resolve_render(figure, style, options);
  return draw_image(figure, style, layout, size);
}

std::string render_bytes(const Figure& figure, const Style& style, OutputFormat format,
                         const RenderOptions& options) {
  return encode(figure, style, format, options);
}

void render_file(const Figure& figure, const Style& style, const std::string& path,
                 const RenderOptions& options) {
  const OutputFormat format = format_from_path(path);
  if (options.svg_text && format != OutputFormat::svg) {
    throw Error("cannot write '" + path + "' with --svg-text: it applies to .svg output only");
  }
  { AtomicOutput check(path); }  // the directory is checked before any drawing
  write_file_atomically(path, encode(figure, style, format, options));
}

std::string renumber_svg_ids(std::string_view svg) {
  static constexpr std::array<std::string_view, 3> k_openers{" id=\"", "href=\"#", "url(#"};
  std::map<std::string, std::string, std::less<>> renamed;
  std::map<std::string, int, std::less<>> counters;
  std::string out;
  out.reserve(svg.size());
  std::size_t i = 0;
  while (i < svg.size()) {
    std::size_t best = std::string_view::npos;
    std::size_t opener_len = 0;
    for (const std::string_view opener : k_openers) {
      const std::size_t at = svg.find(opener, i);
      if (at < best) {
        best = at;
        opener_len = opener.size();
      }
    }
    if (best == std::string_view::npos) {
      out.append(svg.substr(i));
      break;
    }
    const std::size_t start = best + opener_len;
    std::size_t end = start;
    while (end < svg.size() && id_char(svg[end])) ++end;
    out.append(svg.substr(i, start - i));
    const std::string_view id = svg.substr(start, end - start);
    std::size_t stem_len = 0;
    while (stem_len < id.size() && std::isalpha(static_cast<unsigned char>(id[stem_len]))) {
      ++stem_len;
    }
    if (stem_len == 0 || stem_len == id.size()) {
      out.append(id);  // no number in it: not from a counter
    } else {
      auto it = renamed.find(id);
      if (it == renamed.end()) {
        const std::string stem(id.substr(0, stem_len));
        it = renamed.emplace(std::string(id), stem + std::to_string(++counters[stem])).first;
      }
      out.append(it->second);
    }
    i = end;
  }
  return out;
}

}  // namespace tptdg::render
