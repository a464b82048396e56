#include "tptdg/render/pgf_canvas.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <tuple>

#include "detail/figure_walk.hpp"
#include "tptdg/render/polyline.hpp"
#include "tptdg/error.hpp"

namespace tptdg::render {
namespace {

using detail::fixed_number;

std::string pt(double v) { return fixed_number(v, 3); }

// One sub-path in page points (y down).
struct SubPath {
  enum class Kind { polyline, circle, box } kind = Kind::polyline;
  std::vector<Vec2> points;  // polyline; box: top-left and size; circle: centre and (r, 0)
  bool closed = false;
};

// The Pen of the shared figure walk, writing PGF or TikZ.
class PgfPen final : public detail::Pen {
 public:
  PgfPen(const Style& style, bool tikz, double width_pt, double height_pt)
      : style_(style), tikz_(tikz), width_(width_pt), height_(height_pt) {}

  const std::string& body() const { return body_; }
  const std::string& colors() const { return color_defs_; }

  void paint(const Color& color) override { fill_page(color, width_, height_); }
  void save() override { body_ += tikz_ ? "\\begin{scope}\n" : "\\begin{pgfscope}\n"; }
  void restore() override { body_ += tikz_ ? "\\end{scope}\n" : "\\end{pgfscope}\n"; }
  void clip(const Rect& r) override {
    box(r.min, r.width(), r.height());
    body_ += tikz_ ? "\\clip " + path_text() + ";\n" : path_text() + "\\pgfusepath{clip}\n";
    path_.clear();
  }
  void move_to(const Vec2& p) override { path_.push_back({SubPath::Kind::polyline, {p}, false}); }
  void line_to(const Vec2& p) override {
    if (path_.empty() || path_.back().kind != SubPath::Kind::polyline) {
      path_.push_back({SubPath::Kind::polyline, {p}, false});
    } else if (path_.back().closed) {  // after a close, a line starts where the closed one did
      path_.push_back({SubPath::Kind::polyline, {path_.back().points.front(), p}, false});
    } else {
      path_.back().points.push_back(p);
    }
  }
  void close_path() override {
    if (!path_.empty()) path_.back().closed = true;
  }
  void circle(const Vec2& c, double r) override { path_.push_back({SubPath::Kind::circle, {c, Vec2(r, 0.0)}, true}); }
  void box(const Vec2& tl, double w, double h) override {
    path_.push_back({SubPath::Kind::box, {tl, Vec2(w, h)}, true});
  }

  void draw(const Look& look, bool round_joins) override {
    const bool fills = look.fill.has_value();
    const bool strokes = look.stroke.has_value() && look.width_pt > 0.0;
    if ((fills || strokes) && !path_.empty()) {
      const bool round_caps = look.dash_pt.empty() && round_joins;
      if (tikz_) {
        std::string opts;
        const auto add = [&](const std::string& o) { opts += (opts.empty() ? "" : ",") + o; };
        if (fills) {
          add("fill=" + color(*look.fill));
          if (look.fill->a < 1.0) add("fill opacity=" + fixed_number(look.fill->a, 4));
        }
        if (strokes) {
          add("draw=" + color(*look.stroke));
          if (look.stroke->a < 1.0) add("draw opacity=" + fixed_number(look.stroke->a, 4));
          add("line width=" + pt(look.width_pt) + "bp");
          if (!look.dash_pt.empty()) {
            std::string d;
            for (std::size_t i = 0; i < look.dash_pt.size(); ++i) {
              d += std::string(i == 0 ? "" : " ") + (i % 2 == 0 ? "on " : "off ") + pt(look.dash_pt[i]) + "bp";
            }
            add("dash pattern=" + d);
          }
          add(round_caps ? "line cap=round" : "line cap=butt");
          add(round_joins ? "line join=round" : "line join=miter");
        }
        body_ += "\\path[" + opts + "] " + path_text() + ";\n";
      } else {
        body_ += "\\begin{pgfscope}";
        if (fills) {
          body_ += "\\pgfsetfillcolor{" + color(*look.fill) + "}";
          if (look.fill->a < 1.0) body_ += "\\pgfsetfillopacity{" + fixed_number(look.fill->a, 4) + "}";
        }
        if (strokes) {
          body_ += "\\pgfsetstrokecolor{" + color(*look.stroke) + "}";
          if (look.stroke->a < 1.0) body_ += "\\pgfsetstrokeopacity{" + fixed_number(look.stroke->a, 4) + "}";
          body_ += "\\pgfsetlinewidth{" + pt(look.width_pt) + "bp}";
          if (!look.dash_pt.empty()) {
            std::string d;
            for (const double v : look.dash_pt) d += "{" + pt(v) + "bp}";
            body_ += "\\pgfsetdash{" + d + "}{0bp}";
          }
          body_ += round_caps ? "\\pgfsetroundcap" : "\\pgfsetbuttcap";
          body_ += round_joins ? "\\pgfsetroundjoin" : "\\pgfsetmiterjoin";
        }
        body_ += "\n" + path_text();
        body_ += fills && strokes ? "\\pgfusepath{fill,stroke}" : fills ? "\\pgfusepath{fill}" : "\\pgfusepath{stroke}";
        body_ += "\\end{pgfscope}\n";
      }
    }
    path_.clear();
  }

  void text(const TextBlock& b, Anchor anchor) override {
    const Vec2 at = flip(detail::anchor_point(b.box, anchor));
    std::string latex = style_.latex_of(b.markup);
    const std::string size = "\\fontsize{" + pt(b.size_pt) + "}{" + pt(b.size_pt * 1.2) + "}\\selectfont ";
    const std::string ink = color(b.color);
    if (tikz_) {
      std::string opts = "inner sep=0pt,anchor=" + tikz_anchor(anchor);
      if (b.rotated) opts += ",rotate=90";
      if (b.wrap_width_pt > 0.0) opts += ",text width=" + pt(b.wrap_width_pt) + "bp" + (b.centered ? ",align=center" : ",align=left");
      opts += ",font=" + size + ",text=" + ink;
      body_ += "\\node[" + opts + "] at (" + pt(at.x()) + "," + pt(at.y()) + ") {" + latex + "};\n";
      return;
    }
    if (b.wrap_width_pt > 0.0) {
      latex = "\\parbox[t]{" + pt(b.wrap_width_pt) + "bp}{" + size + (b.centered ? "\\centering " : "\\raggedright ") + latex + "}";
    } else {
      latex = size + latex;
    }
    std::string opts = pgf_anchor(anchor);
    if (b.rotated) opts += (opts.empty() ? "" : ",") + std::string("rotate=90");
    opts += (opts.empty() ? "" : ",") + std::string("at=") + point(at);
    body_ += "\\pgftext[" + opts + "]{\\color{" + ink + "}" + latex + "}\n";
  }

  void raster(const RasterShape&, const Vec2&, const Vec2&) override {
    throw Error("this figure has a raster layer (a colour map), which PGF and TikZ output cannot hold; "
                "write it as .png, .svg or .pdf");
  }

 private:
  Vec2 flip(const Vec2& page) const { return Vec2(page.x(), height_ - page.y()); }

  std::string point(const Vec2& p) const {
    return tikz_ ? "(" + pt(p.x()) + "," + pt(p.y()) + ")" : "\\pgfqpoint{" + pt(p.x()) + "bp}{" + pt(p.y()) + "bp}";
  }

  // The current path, polylines thinned to k_pgf_thinning_pt.
  std::string path_text() const {
    std::string out;
    for (const SubPath& s : path_) {
      switch (s.kind) {
        case SubPath::Kind::polyline: {
          const std::vector<Vec2> pts = thin_polyline(s.points, k_pgf_thinning_pt);
          for (std::size_t i = 0; i < pts.size(); ++i) {
            if (tikz_) {
              out += (i == 0 ? (out.empty() ? "" : " ") : " -- ") + point(flip(pts[i]));
            } else {
              out += (i == 0 ? "\\pgfpathmoveto{" : "\\pgfpathlineto{") + point(flip(pts[i])) + "}";
              if (i % 4 == 3) out += "\n";  // lines of a readable length
            }
          }
          if (s.closed) out += tikz_ ? " -- cycle" : "\\pgfpathclose";
          break;
        }
        case SubPath::Kind::circle:
          out += tikz_ ? (out.empty() ? "" : " ") + point(flip(s.points[0])) + " circle[radius=" + pt(s.points[1].x()) + "]"
                       : "\\pgfpathcircle{" + point(flip(s.points[0])) + "}{" + pt(s.points[1].x()) + "bp}";
          break;
        case SubPath::Kind::box: {
          const Vec2 ll = flip(Vec2(s.points[0].x(), s.points[0].y() + s.points[1].y()));
          out += tikz_ ? (out.empty() ? "" : " ") + point(ll) + " rectangle " + point(ll + s.points[1])
                       : "\\pgfpathrectangle{" + point(ll) + "}{" + point(s.points[1]) + "}";
          break;
        }
      }
    }
    if (!tikz_ && !out.empty() && out.back() != '\n') out += "\n";
    return out;
  }

  // The name of a colour, defined once at the top of the picture in first-use order.
  std::string color(const Color& c) {
    const auto key = std::make_tuple(fixed_number(c.r, 4), fixed_number(c.g, 4), fixed_number(c.b, 4));
    auto it = color_names_.find(key);
    if (it == color_names_.end()) {
      const std::string name = "tptdg" + letters(color_names_.size());
      it = color_names_.emplace(key, name).first;
      color_defs_ += "\\definecolor{" + name + "}{rgb}{" + std::get<0>(key) + "," + std::get<1>(key) + "," +
                     std::get<2>(key) + "}\n";
    }
    return it->second;
  }

  // Colour names of letters only (a TeX-safe name): a, b, ..., z, ba, bb, ...
  static std::string letters(std::size_t n) {
    std::string s;
    do {
      s.insert(s.begin(), static_cast<char>('a' + n % 26));
      n /= 26;
    } while (n > 0);
    return s;
  }

  static std::string pgf_anchor(Anchor a) {
    switch (a) {
      case Anchor::center: return "";
      case Anchor::north: return "top";
      case Anchor::south: return "bottom";
      case Anchor::east: return "right";
      case Anchor::west: return "left";
      case Anchor::north_east: return "top,right";
      case Anchor::north_west: return "top,left";
      case Anchor::south_east: return "bottom,right";
      case Anchor::south_west: return "bottom,left";
    }
    return "";
  }

  static std::string tikz_anchor(Anchor a) {
    switch (a) {
      case Anchor::center: return "center";
      case Anchor::north: return "north";
      case Anchor::south: return "south";
      case Anchor::east: return "east";
      case Anchor::west: return "west";
      case Anchor::north_east: return "north east";
      case Anchor::north_west: return "north west";
      case Anchor::south_east: return "south east";
      case Anchor::south_west: return "south west";
    }
    return "center";
  }

  const Style& style_;
  bool tikz_;
  double width_;
  double height_;
  std::vector<SubPath> path_;
  std::string body_;
  std::string color_defs_;
  std::map<std::tuple<std::string, std::string, std::string>, std::string> color_names_;
};

}  // namespace

std::string render_pgf(const Figure& figure, const Style& style, OutputFormat format, const RenderOptions& options) {
  if (format != OutputFormat::pgf && format != OutputFormat::tikz) {
    throw Error("render_pgf writes .pgf or .tikz, not another format");
  }
  const bool tikz = format == OutputFormat::tikz;
  const auto [layout, size] = resolve_render(figure, style, options);
  PgfPen pen(style, tikz, size.width_pt, size.height_pt);
  detail::walk_figure(figure, layout, style, pen);
  const std::string w = pt(size.width_pt), h = pt(size.height_pt);
  std::string out = "% tptdg figure, " + w + " x " + h + " bp, " +
                    (tikz ? "TikZ: \\input it in a document that loads tikz" : "PGF: \\input it in a document that loads pgf") +
                    ".\n% The texts are LaTeX, set in the document's fonts.\n";
  if (tikz) {
    out += "\\begin{tikzpicture}[x=1bp,y=1bp]%\n" + pen.colors() + "\\useasboundingbox (0,0) rectangle (" + w + "," + h + ");\n";
  } else {
    out += "\\begin{pgfpicture}%\n" + pen.colors() + "\\pgfpathrectangle{\\pgfqpoint{0bp}{0bp}}{\\pgfqpoint{" + w + "bp}{" +
           h + "bp}}\\pgfusepath{use as bounding box}\n";
  }
  out += pen.body();
  out += tikz ? "\\end{tikzpicture}%\n" : "\\end{pgfpicture}%\n";
  return out;
}

std::string latex_preamble(const Style& style) {
  std::string out =
      "% tptdg figures: \\input{FIGURE.pgf} (PGF basic layer) needs only pgf; .tikz files need tikz instead.\n"
      "\\usepackage{pgf}\n"
      "% \\usepackage{tikz} % for .tikz figures (tikz loads pgf)\n";
  if (!style.latex.preamble.empty()) out += "% for the labels of style '" + style.name + "':\n";
  for (const std::string& line : style.latex.preamble) out += line + "\n";
  return out;
}

}  // namespace tptdg::render
