#include "tptdg/render/svg_text_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "detail/figure_walk.hpp"
#include "tptdg/error.hpp"

namespace tptdg::render {
namespace {

using detail::fixed_number;

std::string num(double v) { return fixed_number(v, 3); }

std::string hex(const Color& c) {
  const auto byte = [](double v) { return static_cast<int>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", byte(c.r), byte(c.g), byte(c.b));
  return buf;
}

// `name`="#rrggbb" and, for a translucent colour, `name`-opacity.
std::string paint_attributes(const std::string& name, const Color& c) {
  std::string out = " " + name + "=\"" + hex(c) + "\"";
  if (c.a < 1.0) out += " " + name + "-opacity=\"" + fixed_number(c.a, 4) + "\"";
  return out;
}

std::string escape_xml(std::string_view text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// The Pen of the shared figure walk, writing SVG elements.
class SvgPen final : public detail::Pen {
 public:
  SvgPen(const Style& style, double width_pt, double height_pt)
      : style_(style), width_(width_pt), height_(height_pt) {}

  const std::string& defs() const { return defs_; }
  const std::string& body() const { return body_; }

  void paint(const Color& color) override { fill_page(color, width_, height_); }
  void save() override { open_groups_.push_back(0); }
  void restore() override {
    if (open_groups_.empty()) return;
    for (int i = 0; i < open_groups_.back(); ++i) body_ += "</g>\n";
    open_groups_.pop_back();
  }
  void clip(const Rect& r) override {
    const std::string id = "clip" + std::to_string(++clips_);
    defs_ += "<clipPath id=\"" + id + "\"><path d=\"M" + num(r.min.x()) + " " + num(r.min.y()) + "H" +
             num(r.max.x()) + "V" + num(r.max.y()) + "H" + num(r.min.x()) + "Z\"/></clipPath>\n";
    body_ += "<g clip-path=\"url(#" + id + ")\">\n";
    if (!open_groups_.empty()) ++open_groups_.back();
    else ++unscoped_groups_;
  }
  void move_to(const Vec2& p) override { path_ += "M" + point(p); }
  void line_to(const Vec2& p) override { path_ += (path_.empty() ? "M" : "L") + point(p); }
  void close_path() override { path_ += "Z"; }
  // Two half arcs, clockwise on the page as cairo_arc draws it (the direction matters to the
  // nonzero fill rule when a circle and another sub-path share a fill).
  void circle(const Vec2& c, double r) override {
    const std::string radius = num(r) + " " + num(r);
    path_ += "M" + point(c + Vec2(r, 0.0)) + "A" + radius + " 0 0 1 " + point(c - Vec2(r, 0.0)) + "A" + radius +
             " 0 0 1 " + point(c + Vec2(r, 0.0)) + "Z";
  }
  void box(const Vec2& tl, double w, double h) override {
    path_ += "M" + point(tl) + "H" + num(tl.x() + w) + "V" + num(tl.y() + h) + "H" + num(tl.x()) + "Z";
  }

  void draw(const Look& look, bool round_joins) override {
    const bool strokes = look.stroke.has_value() && look.width_pt > 0.0;
    if ((look.fill || strokes) && !path_.empty()) {
      body_ += "<path d=\"" + path_ + "\"";
      body_ += look.fill ? paint_attributes("fill", *look.fill) : std::string(" fill=\"none\"");
      if (strokes) {
        body_ += paint_attributes("stroke", *look.stroke) + " stroke-width=\"" + num(look.width_pt) + "\"";
        if (!look.dash_pt.empty()) {
          std::string d;
          for (const double v : look.dash_pt) d += (d.empty() ? "" : ",") + num(v);
          body_ += " stroke-dasharray=\"" + d + "\"";
        }
        // As the Cairo canvas: round caps only for solid lines, which would lengthen every dash.
        body_ += look.dash_pt.empty() && round_joins ? " stroke-linecap=\"round\"" : "";
        body_ += round_joins ? " stroke-linejoin=\"round\"" : "";
      }
      body_ += "/>\n";
    }
    path_.clear();
  }

  // One <text> per block, a <tspan> per Pango run at the position, size and baseline Pango gave
  // it, in the run's font (the style's family, or its fallback for the characters it lacks).
  void text(const TextBlock& b, Anchor) override {
    const detail::LayoutPtr layout = detail::block_layout(b, style_);
    const detail::TextExtent e = detail::extent_of(layout.get());
    const Vec2 origin = detail::block_origin(b, e);
    std::string attrs = paint_attributes("fill", b.color);
    if (b.halo_pt > 0.0) {
      attrs += paint_attributes("stroke", style_.page.background.value_or(Color{1, 1, 1, 1})) + " stroke-width=\"" +
               num(2.0 * b.halo_pt) + "\" stroke-linejoin=\"round\" paint-order=\"stroke\"";
    }
    if (b.rotated) {
      body_ += "<g transform=\"translate(" + point(Vec2(b.box.min.x(), b.box.max.y())) + ") rotate(-90)\">\n";
    }
    body_ += "<text xml:space=\"preserve\"" + attrs + ">";
    const char* all = pango_layout_get_text(layout.get());
    PangoLayoutIter* it = pango_layout_get_iter(layout.get());
    do {
      const PangoLayoutRun* run = pango_layout_iter_get_run_readonly(it);
      if (run == nullptr) continue;  // the end of a line
      PangoRectangle logical;
      pango_layout_iter_get_run_extents(it, nullptr, &logical);
      const double x = origin.x() + static_cast<double>(logical.x) / PANGO_SCALE;
      const double y = origin.y() + static_cast<double>(pango_layout_iter_get_baseline(it) - run->y_offset) / PANGO_SCALE;
      PangoFontDescription* font = pango_font_describe(run->item->analysis.font);
      const PangoStyle slant = pango_font_description_get_style(font);
      const PangoWeight weight = pango_font_description_get_weight(font);
      body_ += "<tspan x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-family=\"" +
               escape_xml(pango_font_description_get_family(font)) + "\" font-size=\"" +
               num(static_cast<double>(pango_font_description_get_size(font)) / PANGO_SCALE) + "\"";
      if (slant != PANGO_STYLE_NORMAL) body_ += slant == PANGO_STYLE_ITALIC ? " font-style=\"italic\"" : " font-style=\"oblique\"";
      if (weight != PANGO_WEIGHT_NORMAL) body_ += " font-weight=\"" + std::to_string(static_cast<int>(weight)) + "\"";
      body_ += ">" + escape_xml(std::string_view(all + run->item->offset, static_cast<std::size_t>(run->item->length))) +
               "</tspan>";
      pango_font_description_free(font);
    } while (pango_layout_iter_next_run(it));
    pango_layout_iter_free(it);
    body_ += "</text>\n";
    if (b.rotated) body_ += "</g>\n";
  }

  void raster(const RasterShape&, const Vec2&, const Vec2&) override {
    throw Error("this figure has a raster layer (a colour map), which SVG with --svg-text cannot hold; "
                "write it without --svg-text");
  }

  // Groups a clip opened outside any save(): closed at the end of the document.
  int unscoped_groups() const { return unscoped_groups_; }

 private:
  static std::string point(const Vec2& p) { return num(p.x()) + " " + num(p.y()); }

  const Style& style_;
  double width_;
  double height_;
  std::string path_;
  std::string defs_;
  std::string body_;
  std::vector<int> open_groups_;  // per save(): clip groups opened since
  int unscoped_groups_ = 0;
  int clips_ = 0;
};

}  // namespace

std::string render_svg_text(const Figure& figure, const Style& style, const RenderOptions& options) {
  const auto [layout, size] = resolve_render(figure, style, options);
  SvgPen pen(style, size.width_pt, size.height_pt);
  detail::walk_figure(figure, layout, style, pen);
  const std::string w = num(size.width_pt), h = num(size.height_pt);
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
                    "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "pt\" height=\"" + h +
                    "pt\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  if (!pen.defs().empty()) out += "<defs>\n" + pen.defs() + "</defs>\n";
  out += pen.body();
  for (int i = 0; i < pen.unscoped_groups(); ++i) out += "</g>\n";
  return out + "</svg>\n";
}

}  // namespace tptdg::render
