#include "tptdg/render/figure.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include "detail/geometry.hpp"
#include "detail/text_engine.hpp"
#include "tptdg/error.hpp"

namespace tptdg::render {
namespace {

using detail::TextExtent;
using detail::TextSpec;

constexpr double k_min_plot_pt = 12.0;     // a plot smaller than this is an error
constexpr double k_min_plot_aspect = 0.2;  // flattest automatic plot (height / width)
constexpr double k_legend_clearance_pt = 1.5;  // empty space kept between legend and data
constexpr double k_label_halo_pt = 1.2;        // the outline under a label that crosses data
constexpr double k_label_clearance_pt = 0.5;   // and between a label placed by avoid_data and data
constexpr double k_eps = 1e-9;

// ------------------------------------------------------------------------------------------
// Text measurement, cached per layout: the iteration measures the same tick labels often.

class Texts {
 public:
  explicit Texts(const Style& style) : style_(style) {}

  TextBlock block(const std::string& markup, double size_pt, const std::string& what,
                  double wrap_width_pt = 0.0, bool centered = false) {
    if (checked_.insert(markup).second) detail::check_markup(markup, what);
    const Key key{markup, size_pt, wrap_width_pt, centered};
    auto it = cache_.find(key);
    if (it == cache_.end()) {
      TextSpec spec{markup, &style_.page.fonts, size_pt, wrap_width_pt,
                    centered ? PANGO_ALIGN_CENTER : PANGO_ALIGN_LEFT};
      try {
        it = cache_.emplace(key, detail::measure(spec)).first;
      } catch (const Error& e) {
        throw Error(what + ": " + e.what());  // say which text of the figure
      }
    }
    TextBlock b;
    b.markup = markup;
    b.size_pt = size_pt;
    b.wrap_width_pt = wrap_width_pt;
    b.centered = centered;
    b.color = style_.page.text_color;
    b.box = Rect{Vec2(0, 0), Vec2(it->second.width, it->second.height)};
    lines_ = it->second.lines;
    return b;
  }

  int last_lines() const { return lines_; }

 private:
  struct Key {
    std::string markup;
    double size;
    double wrap;
    bool centered;
    bool operator<(const Key& o) const {
      return std::tie(markup, size, wrap, centered) < std::tie(o.markup, o.size, o.wrap, o.centered);
    }
  };
  const Style& style_;
  std::map<Key, TextExtent> cache_;
  std::set<std::string> checked_;
  int lines_ = 1;
};

double block_width(const TextBlock& b) { return b.box.width(); }
double block_height(const TextBlock& b) { return b.box.height(); }

void place(TextBlock& b, const Vec2& top_left) {
  const double w = b.box.width();
  const double h = b.box.height();
  b.box = Rect{top_left, top_left + Vec2(w, h)};
}

TextBlock rotate(TextBlock b) {
  b.rotated = true;
  b.box = Rect{Vec2(0, 0), Vec2(b.box.height(), b.box.width())};
  return b;
}

// ------------------------------------------------------------------------------------------
// Ticks.

struct AxisTicks {
  std::vector<double> values;
  std::vector<TextBlock> labels;  // unplaced
  double step = 0.0;
};

constexpr std::size_t k_max_ticks = 11;  // at most ten intervals per axis

AxisTicks make_ticks(double lo, double hi, double step, double em, Texts& texts) {
  AxisTicks t;
  t.step = step;
  t.values = ticks_in(lo, hi, step);
  for (double v : t.values) t.labels.push_back(texts.block(format_tick(v, step), em, "tick label"));
  return t;
}

// Ticks are not crowded: at least 3 em apart along x and 2.2 em along y, and neighbouring labels
// keep 1 em (x) or 0.5 em (y) between them. The relaxed test (for small panels that would
// otherwise get fewer than 3 ticks) asks for 2 em and 1.6 em, and half those label gaps.
bool ticks_fit(const AxisTicks& t, double pt_per_unit, bool horizontal, double em,
               bool relaxed = false) {
  const double spacing = t.step * pt_per_unit;
  const double k = relaxed ? 0.5 : 1.0;
  if (spacing < (horizontal ? (relaxed ? 2.0 : 3.0) : (relaxed ? 1.6 : 2.2)) * em) return false;
  for (std::size_t i = 0; i + 1 < t.values.size(); ++i) {
    const TextBlock& a = t.labels[i];
    const TextBlock& b = t.labels[i + 1];
    const bool ok = horizontal
                        ? spacing >= (block_width(a) + block_width(b)) / 2.0 + k * em
                        : spacing >= std::max(block_height(a), block_height(b)) + k * 0.5 * em;
    if (!ok) return false;
  }
  return true;
}

// The smallest 1-2-5 step that fits, with at most k_max_ticks ticks; in a panel too small for
// 3 such ticks, the smallest that fits the relaxed test if it gives more.
AxisTicks choose_ticks(double lo, double hi, double length_pt, bool horizontal, const Style& style,
                       Texts& texts) {
  const double range = hi - lo;
  if (!(range > 0.0) || !(length_pt > 0.0)) return {};
  const double em = style.page.tick_font_size_pt;
  const double pt_per_unit = length_pt / range;
  const int k_top = static_cast<int>(std::floor(std::log10(range))) + 1;
  std::optional<AxisTicks> strict, relaxed;
  AxisTicks last;
  for (int k = k_top - 6; k <= k_top && !strict; ++k) {
    for (const double m : {1.0, 2.0, 5.0}) {
      const double step = m * std::pow(10.0, k);
      if (step * pt_per_unit < 1.6 * em || range / step > 2.0 * k_max_ticks) continue;
      AxisTicks candidate = make_ticks(lo, hi, step, em, texts);
      if (candidate.values.empty() || candidate.values.size() > k_max_ticks) continue;
      if (!relaxed && ticks_fit(candidate, pt_per_unit, horizontal, em, true)) relaxed = candidate;
      if (ticks_fit(candidate, pt_per_unit, horizontal, em)) {
        strict = std::move(candidate);
        break;
      }
      last = std::move(candidate);
    }
  }
  if (strict && (strict->values.size() >= 3 || !relaxed ||
                 relaxed->values.size() <= strict->values.size())) {
    return *strict;
  }
  if (relaxed) return *relaxed;
  // Nothing fits (a tiny plot): keep a single tick, the one nearest the middle.
  if (last.values.size() > 1) {
    const std::size_t mid = last.values.size() / 2;
    last.values = {last.values[mid]};
    last.labels = {last.labels[mid]};
  }
  return last;
}

// ------------------------------------------------------------------------------------------
// World bounds.

// An item's world box and how far it reaches beyond it in points (left, right, down, up).
struct Reach {
  Rect world;
  double left = 0, right = 0, down = 0, up = 0;
};

std::vector<Reach> item_reaches(const Scene& scene, const Style& style, Texts& texts) {
  std::vector<Reach> out;
  for (const Item& item : scene.items()) {
    Reach r;
    const double half_stroke = item.look.stroke ? item.look.width_pt / 2.0 : 0.0;
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, PathShape>) {
            for (const Vec2& p : s.points) r.world.add(p);
            r.left = r.right = r.down = r.up = half_stroke;
          } else if constexpr (std::is_same_v<T, CircleShape>) {
            r.world = Rect{s.center - Vec2(s.radius, s.radius), s.center + Vec2(s.radius, s.radius)};
            r.left = r.right = r.down = r.up = half_stroke;
          } else if constexpr (std::is_same_v<T, MarkerShape>) {
            r.world.add(s.at);
            r.left = r.right = r.down = r.up = marker_half_extent(item.look);
          } else if constexpr (std::is_same_v<T, ArrowShape>) {
            r.world.add(s.at);
            r.left = r.right = r.down = r.up = detail::arrow_head_length(s, item.look) * 0.6;
          } else if constexpr (std::is_same_v<T, TextShape>) {
            r.world.add(s.at);
            const double size = s.size_pt > 0.0 ? s.size_pt : style.page.font_size_pt;
            const TextBlock b = texts.block(s.markup, size, "scene text");
            // Box relative to the anchor point, in page orientation (y down).
            const Vec2 p(s.offset_pt.x(), -s.offset_pt.y());
            const Vec2 tl = detail::anchored_top_left(p, block_width(b), block_height(b), s.anchor);
            r.left = std::max(0.0, -tl.x());
            r.right = std::max(0.0, tl.x() + block_width(b));
            r.up = std::max(0.0, -tl.y());
            r.down = std::max(0.0, tl.y() + block_height(b));
          } else {
            r.world = s.where;
          }
        },
        item.shape);
    out.push_back(r);
  }
  return out;
}

// Automatic bounds before padding to the plot aspect, for a scale of `s` pt per world unit.
// `pad_pt` keeps labels and markers off the frame.
Rect reach_bounds(const std::vector<Reach>& reaches, const Rect& margin_box, double s,
                  double pad_pt) {
  Rect b = margin_box;
  for (const Reach& r : reaches) {
    if (r.world.empty()) continue;
    const double left = r.left > 0.0 ? r.left + pad_pt : 0.0;
    const double right = r.right > 0.0 ? r.right + pad_pt : 0.0;
    const double down = r.down > 0.0 ? r.down + pad_pt : 0.0;
    const double up = r.up > 0.0 ? r.up + pad_pt : 0.0;
    b.add(Vec2(r.world.min.x() - left / s, r.world.min.y() - down / s));
    b.add(Vec2(r.world.max.x() + right / s, r.world.max.y() + up / s));
  }
  return b;
}

// The data box plus the style's margin; never degenerate.
Rect margin_box(const Scene& scene, double data_margin) {
  Rect d = scene.bounds();
  if (d.empty()) return Rect{Vec2(-1, -1), Vec2(1, 1)};
  const double size = std::max(d.width(), d.height());
  const double pad = size > 0.0 ? data_margin * size : 1.0;
  d = d.expanded(pad);
  // A horizontal or vertical line: give the flat side some extent so the aspect stays finite.
  if (d.width() <= k_eps * size) d = Rect{d.min - Vec2(pad, 0), d.max + Vec2(pad, 0)};
  if (d.height() <= k_eps * size) d = Rect{d.min - Vec2(0, pad), d.max + Vec2(0, pad)};
  return d;
}

// Pads `b` to the aspect of a pw x ph plot: returns the shown world rectangle and the scale.
std::pair<Rect, double> pad_to_aspect(const Rect& b, double pw, double ph) {
  const double s = std::min(pw / b.width(), ph / b.height());
  const Vec2 half(pw / s / 2.0, ph / s / 2.0);
  return {Rect{b.center() - half, b.center() + half}, s};
}

// Fixed point of "bounds that hold every item's reach at the scale those bounds give".
Rect fitted_bounds(const std::vector<Reach>& reaches, const Rect& box, double pw, double ph,
                   double pad_pt) {
  double s = std::min(pw / box.width(), ph / box.height());
  Rect b = box;
  for (int i = 0; i < 60; ++i) {
    b = reach_bounds(reaches, box, s, pad_pt);
    const double next = std::min(pw / b.width(), ph / b.height());
    if (std::abs(next - s) <= 1e-12 * s) break;
    s = next;
  }
  // Re-evaluate at a hair below the final scale so the reach is never short by rounding.
  return reach_bounds(reaches, box, s * (1.0 - 1e-9), pad_pt);
}

// ------------------------------------------------------------------------------------------
// Legend geometry and placement.

struct LegendPlan {
  std::vector<LegendEntry> entries;
  std::vector<TextBlock> labels;  // unplaced
  double sample_w = 0.0;
  double row_h = 0.0;
};

LegendPlan plan_legend(std::vector<LegendEntry> entries, const Style& style, Texts& texts) {
  LegendPlan plan;
  plan.entries = std::move(entries);
  const LegendStyle& ls = style.legend;
  plan.sample_w = ls.sample_length_pt;
  double sample_h = 0.0;
  for (const LegendEntry& e : plan.entries) {
    plan.labels.push_back(texts.block(e.label, style.page.legend_font_size_pt, "legend label"));
    plan.row_h = std::max(plan.row_h, block_height(plan.labels.back()));
    for (const auto& sample : e.samples) {
      if (sample.kind == SampleKind::marker) {
        sample_h = std::max(sample_h, 2.0 * marker_half_extent(sample.look));
        plan.sample_w = std::max(plan.sample_w, 2.0 * marker_half_extent(sample.look));
      }
      if (sample.kind == SampleKind::arrow) {
        sample_h = std::max(sample_h, sample.look.arrow_size_pt);
      }
    }
  }
  plan.row_h = std::max(plan.row_h, sample_h);
  return plan;
}

struct LegendBoxSize {
  int columns = 1;
  double width = 0.0;
  double height = 0.0;
  std::vector<double> column_widths;
};

LegendBoxSize legend_size(const LegendPlan& plan, const LegendStyle& ls, int columns) {
  LegendBoxSize size;
  const int n = static_cast<int>(plan.entries.size());
  size.columns = std::clamp(columns, 1, std::max(1, n));
  const int rows = (n + size.columns - 1) / size.columns;
  size.column_widths.assign(size.columns, 0.0);
  for (int i = 0; i < n; ++i) {
    double& w = size.column_widths[i % size.columns];
    w = std::max(w, plan.sample_w + ls.sample_gap_pt + block_width(plan.labels[i]));
  }
  size.width = 2.0 * ls.padding_pt;
  for (double w : size.column_widths) size.width += w;
  size.width += (size.columns - 1) * ls.column_gap_pt;
  size.height = 2.0 * ls.padding_pt + rows * plan.row_h + std::max(0, rows - 1) * ls.row_gap_pt;
  return size;
}

// The most columns whose box fits in `available` width (at least one).
LegendBoxSize legend_size_for_width(const LegendPlan& plan, const LegendStyle& ls,
                                    double available) {
  LegendBoxSize best = legend_size(plan, ls, 1);
  for (int c = 2; c <= static_cast<int>(plan.entries.size()); ++c) {
    LegendBoxSize s = legend_size(plan, ls, c);
    if (s.width > available) break;
    best = s;
  }
  return best;
}

LegendLayout place_legend(const LegendPlan& plan, const LegendStyle& ls, const LegendBoxSize& size,
                          const Vec2& top_left, LegendPosition position) {
  LegendLayout out;
  out.position = position;
  out.box = Rect{top_left, top_left + Vec2(size.width, size.height)};
  const int n = static_cast<int>(plan.entries.size());
  for (int i = 0; i < n; ++i) {
    const int col = i % size.columns;
    const int row = i / size.columns;
    double x = top_left.x() + ls.padding_pt;
    for (int c = 0; c < col; ++c) x += size.column_widths[c] + ls.column_gap_pt;
    const double y = top_left.y() + ls.padding_pt + row * (plan.row_h + ls.row_gap_pt);
    LegendLayout::Row r;
    r.entry = plan.entries[i];
    r.sample = Rect{Vec2(x, y), Vec2(x + plan.sample_w, y + plan.row_h)};
    r.label = plan.labels[i];
    place(r.label, Vec2(x + plan.sample_w + ls.sample_gap_pt,
                        y + (plan.row_h - block_height(r.label)) / 2.0));
    out.rows.push_back(std::move(r));
  }
  return out;
}

// Where a text may go, as (anchor, page offset with y down), first choice first. A label that
// avoids data may take any of the eight places around its point: the eight anchors in a ring
// (east puts the label left of the point, then round through below, right and above), at the
// given offset's distance, tried nearest the given one first.
std::vector<std::pair<Anchor, Vec2>> text_placements(const TextShape& t) {
  const Vec2 given(t.offset_pt.x(), -t.offset_pt.y());
  constexpr std::array<Anchor, 8> ring{Anchor::east, Anchor::north_east, Anchor::north,
                                       Anchor::north_west, Anchor::west, Anchor::south_west,
                                       Anchor::south, Anchor::south_east};
  const auto first = std::find(ring.begin(), ring.end(), t.anchor);
  if (!t.avoid_data || first == ring.end()) return {{t.anchor, given}};
  const int k0 = static_cast<int>(first - ring.begin());
  const double d = given.norm();
  std::vector<std::pair<Anchor, Vec2>> out{{t.anchor, given}};
  for (int step = 1; step <= 4; ++step) {
    for (const int k : {k0 + step, k0 - step}) {
      const int i = ((k % 8) + 8) % 8;
      if (step == 4 && k == k0 - step) break;  // the opposite side, once
      // Label direction from the point: left for east, then 45 degrees on for each ring step
      // (page y down, so "below" is +y); diagonals a little closer, as their corner is nearest.
      const double angle = M_PI + i * M_PI / 4.0;
      const double r = i % 2 == 0 ? d : 0.8 * d * std::sqrt(2.0);
      out.emplace_back(ring[i], Vec2(r * std::cos(angle), -r * std::sin(angle)));
    }
  }
  return out;
}

// Which cells of the plot area the scene draws on, at a resolution of about a point.
class Coverage {
 public:
  Coverage(const Rect& plot, double cell) : origin_(plot.min), cell_(cell) {
    nx_ = std::max(1, static_cast<int>(std::ceil(plot.width() / cell)));
    ny_ = std::max(1, static_cast<int>(std::ceil(plot.height() / cell)));
    covered_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
  }

  // Every cell within `radius` of segment ab.
  void segment(const Vec2& a, const Vec2& b, double radius) {
    const double reach = radius + cell_ * 0.7072;
    const auto [i0, i1] = range_x(std::min(a.x(), b.x()) - reach, std::max(a.x(), b.x()) + reach);
    const auto [j0, j1] = range_y(std::min(a.y(), b.y()) - reach, std::max(a.y(), b.y()) + reach);
    const Vec2 d = b - a;
    const double len2 = d.squaredNorm();
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        const Vec2 c = center(i, j);
        const double t = len2 > 0.0 ? std::clamp((c - a).dot(d) / len2, 0.0, 1.0) : 0.0;
        if ((a + t * d - c).squaredNorm() <= reach * reach) mark(i, j);
      }
    }
  }

  // The inside of a closed polygon (even-odd), sampled at cell centres, plus its boundary cells.
  void polygon(const std::vector<Vec2>& pts) {
    if (pts.size() < 3) return;
    Rect bb;
    for (const Vec2& p : pts) bb.add(p);
    const auto [j0, j1] = range_y(bb.min.y(), bb.max.y());
    std::vector<double> xs;
    for (int j = j0; j <= j1; ++j) {
      const double y = origin_.y() + (j + 0.5) * cell_;
      xs.clear();
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const Vec2& p = pts[k];
        const Vec2& q = pts[(k + 1) % pts.size()];
        if ((p.y() <= y) != (q.y() <= y)) xs.push_back(p.x() + (y - p.y()) / (q.y() - p.y()) * (q.x() - p.x()));
      }
      std::sort(xs.begin(), xs.end());
      for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
        const auto [i0, i1] = range_x(xs[k], xs[k + 1]);
        for (int i = i0; i <= i1; ++i) mark(i, j);
      }
    }
    for (std::size_t k = 0; k < pts.size(); ++k) segment(pts[k], pts[(k + 1) % pts.size()], 0.0);
  }

  void box(const Rect& r) {
    const auto [i0, i1] = range_x(r.min.x(), r.max.x());
    const auto [j0, j1] = range_y(r.min.y(), r.max.y());
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) mark(i, j);
    }
  }

  // How many covered cells meet `r`, leaving out those centred within `radius` of `spared`.
  int count(const Rect& r, const Vec2& spared = Vec2::Zero(), double radius = 0.0) const {
    const auto [i0, i1] = range_x(r.min.x(), r.max.x());
    const auto [j0, j1] = range_y(r.min.y(), r.max.y());
    int n = 0;
    for (int j = j0; j <= j1; ++j) {
      for (int i = i0; i <= i1; ++i) {
        if (covered_[static_cast<std::size_t>(j) * nx_ + i] &&
            (center(i, j) - spared).squaredNorm() >= radius * radius) {
          ++n;
        }
      }
    }
    return n;
  }
  bool any(const Rect& r) const { return count(r) > 0; }

 private:
  Vec2 center(int i, int j) const { return origin_ + Vec2((i + 0.5) * cell_, (j + 0.5) * cell_); }
  void mark(int i, int j) { covered_[static_cast<std::size_t>(j) * nx_ + i] = 1; }
  std::pair<int, int> range_x(double a, double b) const { return range(a, b, origin_.x(), nx_); }
  std::pair<int, int> range_y(double a, double b) const { return range(a, b, origin_.y(), ny_); }
  // Cells [lo, hi] meeting the interval [a, b]; lo > hi when none do.
  std::pair<int, int> range(double a, double b, double o, int n) const {
    const double lo = std::floor((a - o) / cell_);
    const double hi = std::floor((b - o) / cell_);
    if (!(hi >= 0.0) || !(lo <= n - 1.0) || hi < lo) return {0, -1};
    return {static_cast<int>(std::max(lo, 0.0)), static_cast<int>(std::min(hi, n - 1.0))};
  }

  Vec2 origin_;
  double cell_;
  int nx_ = 1;
  int ny_ = 1;
  std::vector<unsigned char> covered_;
};

std::vector<Vec2> circle_polygon(const Vec2& c, double r, double scale_pt) {
  // Chords within 0.1 pt of the true circle.
  const double r_pt = r * scale_pt;
  const int n = std::clamp(static_cast<int>(std::ceil(M_PI / std::acos(std::max(
                               -1.0, 1.0 - 0.1 / std::max(r_pt, 0.1))))),
                           16, 720);
  std::vector<Vec2> pts;
  for (int k = 0; k < n; ++k) {
    const double a = 2.0 * M_PI * k / n;
    pts.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a));
  }
  return pts;
}

// Markers at (nearly) one place, such as the pursuer's final position on the capture point, would
// hide each other: each marker whose centre lies inside one drawn before it is drawn at
// k_nested_marker_ratio of that one's size, so every marker stays visible as a ring round the next.
constexpr double k_nested_marker_ratio = 0.6;

std::vector<double> nested_marker_sizes(const Scene& scene, const PanelLayout& pl) {
  const auto& items = scene.items();
  std::vector<double> sizes(items.size(), 0.0);
  std::vector<std::size_t> drawn;  // markers, in drawing order
  for (const std::size_t i : scene.draw_order()) {
    const auto* m = std::get_if<MarkerShape>(&items[i].shape);
    if (!m) continue;
    double size = items[i].look.marker_size_pt;
    const Vec2 at = pl.to_page(m->at);
    for (const std::size_t j : drawn) {
      Look under = items[j].look;
      under.marker_size_pt = sizes[j];
      const double reach = marker_half_extent(under);
      const Vec2 d = at - pl.to_page(std::get<MarkerShape>(items[j].shape).at);
      if (std::max(std::abs(d.x()), std::abs(d.y())) < reach) {
        size = std::min(size, k_nested_marker_ratio * sizes[j]);
      }
    }
    sizes[i] = size;
    drawn.push_back(i);
  }
  return sizes;
}

// What the scene draws on the plot: everything, or (for labels, which read well on a light fill
// but not on a line) strokes, markers and arrows only.
enum class CoverageOf { everything, lines };

Coverage build_coverage(const Scene& scene, const PanelLayout& pl,
                        CoverageOf what = CoverageOf::everything) {
  const bool fills = what == CoverageOf::everything, texts = what == CoverageOf::everything;
  const Rect& plot = pl.plot;
  // Outside-plot geometry is clipped when drawn, so only the plot area matters.
  Coverage cov(plot, std::max(0.5, std::max(plot.width(), plot.height()) / 500.0));
  std::size_t text_index = 0;
  for (const Item& item : scene.items()) {
    const Look& look = item.look;
    const double half = look.stroke ? look.width_pt / 2.0 : 0.0;
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, PathShape>) {
            std::vector<Vec2> page;
            page.reserve(s.points.size());
            for (const Vec2& p : s.points) page.push_back(pl.to_page(p));
            if (fills && s.closed && look.fill) cov.polygon(page);
            if (look.stroke) {
              for (std::size_t k = 1; k < page.size(); ++k) cov.segment(page[k - 1], page[k], half);
              if (s.closed) cov.segment(page.back(), page.front(), half);
            }
          } else if constexpr (std::is_same_v<T, CircleShape>) {
            std::vector<Vec2> page;
            for (const Vec2& p : circle_polygon(s.center, s.radius, pl.scale)) {
              page.push_back(pl.to_page(p));
            }
            if (fills && look.fill) cov.polygon(page);
            if (look.stroke) {
              for (std::size_t k = 0; k < page.size(); ++k) {
                cov.segment(page[k], page[(k + 1) % page.size()], half);
              }
            }
          } else if constexpr (std::is_same_v<T, MarkerShape>) {
            cov.box(Rect{pl.to_page(s.at), pl.to_page(s.at)}.expanded(
                marker_half_extent(look)));
          } else if constexpr (std::is_same_v<T, ArrowShape>) {
            cov.box(Rect{pl.to_page(s.at), pl.to_page(s.at)}.expanded(
                detail::arrow_head_length(s, look) * 0.6));
          } else if constexpr (std::is_same_v<T, TextShape>) {
            if (texts) cov.box(pl.scene_texts[text_index].box);
            ++text_index;
          }
          // Raster layers are backgrounds (a 3-D render under the labels): a legend may sit on one.
        },
        item.shape);
  }
  return cov;
}

// ------------------------------------------------------------------------------------------
// The layout proper.

struct Deco {
  double left = 0, right = 0, top = 0, bottom = 0;
};

bool grow(Deco& d, const Deco& need) {
  bool changed = false;
  auto up = [&](double& a, double b) {
    if (b > a + 1e-6) {
      a = b;
      changed = true;
    }
  };
  up(d.left, need.left);
  up(d.right, need.right);
  up(d.top, need.top);
  up(d.bottom, need.bottom);
  return changed;
}

struct PanelState {
  const Panel* panel = nullptr;
  std::size_t index = 0;
  int row = 0;
  int col = 0;
  std::vector<Reach> reaches;
  Rect margin_box;
  std::optional<TextBlock> title, x_label, y_label;
  LegendPlan legend;
  bool has_legend = false;
  LegendPosition legend_pos = LegendPosition::none;  // inside position, or outside_*
  LegendBoxSize legend_size;
  Deco deco;
  // Results of the latest pass.
  Rect plot;
  Rect world;
  double scale = 1.0;
  AxisTicks xt, yt;
  double x_label_drop = 0.0;  // extra gap under the plot so x and y tick labels clear
};

bool is_outside(LegendPosition p) {
  return p == LegendPosition::outside_right || p == LegendPosition::outside_below;
}

class Layouter {
 public:
  Layouter(const Figure& figure, const Style& style, double width_pt, double height_pt)
      : figure_(figure), style_(style), texts_(style) {
    if (figure.panels.empty()) throw Error("figure has no panels; add at least one Panel");
    if (figure.columns < 0) throw Error("Figure::columns must be >= 0 (0 puts all panels in a row)");
    const FigureSize& size = style.size(figure.size);
    width_ = width_pt > 0.0 ? width_pt : figure.width_pt > 0.0 ? figure.width_pt : size.width_pt;
    height_ = height_pt > 0.0 ? height_pt : figure.height_pt > 0.0 ? figure.height_pt : size.height_pt;
    if (!std::isfinite(width_) || !std::isfinite(height_) || width_ < 1.0 || height_ < 0.0) {
      throw Error("figure size " + std::to_string(width_) + " x " + std::to_string(height_) +
                  " pt is invalid; use a width >= 1 pt and a height >= 0 (0 = automatic)");
    }
    auto_height_ = height_ <= 0.0;
    const int n = static_cast<int>(figure.panels.size());
    cols_ = figure.columns > 0 ? std::min(figure.columns, n) : n;
    rows_ = (n + cols_ - 1) / cols_;
  }

  FigureLayout run() {
    const PageStyle& page = style_.page;
    const double inner_w = width_ - 2.0 * page.margin_pt;
    cell_w_ = (inner_w - (cols_ - 1) * page.panel_gap_pt) / cols_;
    if (cell_w_ < k_min_plot_pt) too_small(0, "its panels would be narrower than 12 pt");
    if (!figure_.caption.empty() && page.caption != CaptionPosition::none) {
      caption_ = texts_.block(figure_.caption, page.caption_font_size_pt, "caption", inner_w);
      if (texts_.last_lines() == 1) {
        caption_ = texts_.block(figure_.caption, page.caption_font_size_pt, "caption", 0.0);
      } else {
        caption_->centered = false;
      }
    }
    init_panels();
    // Panels whose automatic legend finds no free inside spot move outside and everything is
    // laid out again; a legend never moves back inside, so this ends after at most n + 1 passes.
    while (true) {
      solve();
      if (drop_hanging_legends()) continue;
      const std::vector<std::size_t> homeless = place_inside_legends();
      if (homeless.empty()) break;
      move_outside(homeless);
    }
    return assemble();
  }

 private:
  [[noreturn]] void too_small(std::size_t panel, const std::string& why) const {
    throw Error("figure of " + fmt(width_) + " x " + (auto_height_ ? "auto" : fmt(height_)) +
                " pt is too small: panel " + std::to_string(panel + 1) + " " + why +
                "; enlarge the figure, use fewer columns or shorten the labels");
  }
  static std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f", v);
    return buf;
  }

  void init_panels() {
    const PageStyle& page = style_.page;
    for (std::size_t i = 0; i < figure_.panels.size(); ++i) {
      const Panel& p = figure_.panels[i];
      PanelState st;
      st.panel = &p;
      st.index = i;
      st.row = static_cast<int>(i) / cols_;
      st.col = static_cast<int>(i) % cols_;
      const std::string where = "panel " + std::to_string(i + 1);
      if (p.bounds) {
        const Rect& b = *p.bounds;
        if (b.empty() || !is_finite(b.min) || !is_finite(b.max) || !(b.width() > 0.0) ||
            !(b.height() > 0.0)) {
          throw Error(where + ": explicit bounds must be finite with positive width and height; "
                              "fix Panel::bounds or leave it unset for automatic bounds");
        }
      }
      st.reaches = item_reaches(p.scene, style_, texts_);
      st.margin_box = margin_box(p.scene, style_.axes.data_margin);
      if (!p.title.empty()) {
        st.title = texts_.block(p.title, page.title_font_size_pt, where + " title", cell_w_, true);
        if (texts_.last_lines() == 1) {
          st.title = texts_.block(p.title, page.title_font_size_pt, where + " title", 0.0, false);
        }
      }
      if (p.axes && !p.x_label.empty()) {
        st.x_label = texts_.block(p.x_label, page.font_size_pt, where + " x label");
      }
      if (p.axes && !p.y_label.empty()) {
        st.y_label = texts_.block(p.y_label, page.font_size_pt, where + " y label");
        if (style_.axes.rotate_y_label) st.y_label = rotate(*st.y_label);
      }
      std::vector<LegendEntry> entries = p.legend_rows ? *p.legend_rows : p.scene.legend_entries();
      if (figure_.shared_legend) {
        // One row per label over all panels, in the look it first appears with.
        for (LegendEntry& e : entries) {
          const bool seen = std::any_of(shared_entries_.begin(), shared_entries_.end(),
                                        [&](const LegendEntry& s) { return s.label == e.label; });
          if (!seen) shared_entries_.push_back(std::move(e));
        }
        entries.clear();
      }
      st.legend = plan_legend(std::move(entries), style_, texts_);
      st.has_legend = !st.legend.entries.empty() && p.legend != LegendPosition::none;
      if (st.has_legend) {
        st.legend_pos = p.legend == LegendPosition::automatic ? LegendPosition::upper_right : p.legend;
        if (p.legend == LegendPosition::outside_below) {
          st.legend_size = legend_size_for_width(st.legend, style_.legend, cell_w_);
        } else {
          st.legend_size = legend_size(st.legend, style_.legend, 1);
        }
      }
      states_.push_back(std::move(st));
    }
    if (!shared_entries_.empty()) {
      shared_ = plan_legend(std::move(shared_entries_), style_, texts_);
      shared_size_ = legend_size_for_width(*shared_, style_.legend, width_ - 2.0 * page.margin_pt);
    }
  }

  // Height the figure-wide legend and the caption take under the panels.
  double below_panels() const {
    double h = 0.0;
    if (shared_) h += style_.legend.inset_pt + shared_size_.height;
    if (caption_) h += block_height(*caption_) + style_.page.caption_gap_pt;
    return h;
  }

  // A horizontal y label next to a tick label would read as one word ("y2"): keep half an em.
  double y_label_gap() const {
    const double gap = style_.axes.label_gap_pt;
    return style_.axes.rotate_y_label ? gap : std::max(gap, 0.5 * style_.page.font_size_pt);
  }

  // Space between the frame and the labels and markers nearest to it.
  double reach_pad() const {
    const AxesStyle& ax = style_.axes;
    return 0.3 * style_.page.font_size_pt + (ax.ticks_inward ? ax.tick_length_pt : 0.0) +
           ax.width_pt / 2.0;
  }

  double tick_out() const { return style_.axes.ticks_inward ? 0.0 : style_.axes.tick_length_pt; }

  // The decorations a panel needs around its plot, given its latest plot and ticks.
  Deco needed(PanelState& st) const {
    const AxesStyle& ax = style_.axes;
    const double pad = ax.width_pt + 0.5;
    Deco d{pad, pad, pad, pad};
    const Panel& p = *st.panel;
    st.x_label_drop = 0.0;
    if (p.axes) {
      double y_tick_w = 0.0;
      for (const TextBlock& b : st.yt.labels) y_tick_w = std::max(y_tick_w, block_width(b));
      double x_tick_h = 0.0;
      for (const TextBlock& b : st.xt.labels) x_tick_h = std::max(x_tick_h, block_height(b));
      const double out = tick_out();
      d.left = out + ax.tick_label_gap_pt + y_tick_w;
      if (st.y_label) d.left += y_label_gap() + block_width(*st.y_label);
      d.bottom = out + ax.tick_label_gap_pt + x_tick_h;
      if (st.x_label) d.bottom += ax.label_gap_pt + block_height(*st.x_label);
      // Tick labels at the ends of an axis stick out past the frame.
      for (std::size_t i = 0; i < st.xt.values.size(); ++i) {
        const double x = x_pos(st, st.xt.values[i]);
        const double w = block_width(st.xt.labels[i]);
        d.left = std::max(d.left, st.plot.min.x() - (x - w / 2.0));
        d.right = std::max(d.right, x + w / 2.0 - st.plot.max.x());
      }
      double y_bottom_reach = 0.0;
      for (std::size_t i = 0; i < st.yt.values.size(); ++i) {
        const double y = y_pos(st, st.yt.values[i]);
        const double h = block_height(st.yt.labels[i]);
        d.top = std::max(d.top, st.plot.min.y() - (y - h / 2.0));
        y_bottom_reach = std::max(y_bottom_reach, y + h / 2.0 - st.plot.max.y());
      }
      // The lowest y tick label and the leftmost x tick label meet at the corner: drop the x
      // tick labels until they clear.
      const double x_labels_top = out + ax.tick_label_gap_pt;
      if (y_bottom_reach > x_labels_top && !st.xt.values.empty()) {
        const double y_labels_right = st.plot.min.x() - out - ax.tick_label_gap_pt;
        const double x_left = x_pos(st, st.xt.values.front()) - block_width(st.xt.labels.front()) / 2;
        if (x_left < y_labels_right) st.x_label_drop = y_bottom_reach - x_labels_top + 0.5;
      }
      d.bottom += st.x_label_drop;
    }
    if (st.title) {
      if (style_.page.title_position == TitlePosition::above) {
        d.top += block_height(*st.title) + ax.label_gap_pt;
      } else {
        d.bottom += block_height(*st.title) + 2.0 * ax.label_gap_pt;
      }
    }
    if (st.has_legend && st.legend_pos == LegendPosition::outside_right) {
      d.right = std::max(d.right, style_.legend.inset_pt + st.legend_size.width + pad);
    }
    if (st.has_legend && st.legend_pos == LegendPosition::outside_below) {
      d.bottom += style_.legend.inset_pt + st.legend_size.height;
    }
    return d;
  }

  double x_pos(const PanelState& st, double x) const {
    return st.plot.min.x() + (x - st.world.min.x()) * st.scale;
  }
  double y_pos(const PanelState& st, double y) const {
    return st.plot.max.y() - (y - st.world.min.y()) * st.scale;
  }

  // World bounds and ticks for a plot of the current size.
  void fit(PanelState& st) {
    const double pw = st.plot.width();
    const double ph = st.plot.height();
    const Rect b = st.panel->bounds ? *st.panel->bounds : fitted_bounds(st.reaches, st.margin_box, pw, ph, reach_pad());
    std::tie(st.world, st.scale) = pad_to_aspect(b, pw, ph);
    if (st.panel->axes) {
      st.xt = choose_ticks(st.world.min.x(), st.world.max.x(), pw, true, style_, texts_);
      st.yt = choose_ticks(st.world.min.y(), st.world.max.y(), ph, false, style_, texts_);
      // One world unit is as long in x as in y, so one step for both draws square grid cells;
      // take the larger step if the other axis keeps at least 3 ticks with it.
      if (st.xt.step > 0.0 && st.yt.step > 0.0 && st.xt.step != st.yt.step) {
        const double em = style_.page.tick_font_size_pt;
        const bool x_larger = st.xt.step > st.yt.step;
        AxisTicks& other = x_larger ? st.yt : st.xt;
        const Rect& w = st.world;
        AxisTicks common =
            x_larger ? make_ticks(w.min.y(), w.max.y(), st.xt.step, em, texts_)
                     : make_ticks(w.min.x(), w.max.x(), st.yt.step, em, texts_);
        if (common.values.size() >= 3 && ticks_fit(common, st.scale, !x_larger, em)) {
          other = std::move(common);
        }
      }
    }
  }

  // Preferred plot height for an automatic figure height: the data's aspect, within limits.
  double preferred_height(const PanelState& st, double pw) const {
    Rect b;
    if (st.panel->bounds) {
      b = *st.panel->bounds;
    } else {
      // The x extent binds: iterate the scale on the width alone.
      double s = pw / st.margin_box.width();
      for (int i = 0; i < 60; ++i) {
        b = reach_bounds(st.reaches, st.margin_box, s, reach_pad());
        const double next = pw / b.width();
        if (std::abs(next - s) <= 1e-12 * s) break;
        s = next;
      }
    }
    const double aspect = std::clamp(b.height() / b.width(), k_min_plot_aspect,
                                     style_.page.max_plot_aspect);
    return pw * aspect;
  }

  // Plot rectangles for the current decorations, then bounds and ticks; repeats until the
  // decorations the ticks need are the ones the plots were sized with.
  void solve() {
    const PageStyle& page = style_.page;
    for (auto& st : states_) st.deco = Deco{};
    for (int iteration = 0; iteration < 40; ++iteration) {
      row_top_.assign(rows_, 0.0);
      row_bottom_.assign(rows_, 0.0);
      row_plot_h_.assign(rows_, 0.0);
      for (const auto& st : states_) {
        row_top_[st.row] = std::max(row_top_[st.row], st.deco.top);
        row_bottom_[st.row] = std::max(row_bottom_[st.row], st.deco.bottom);
      }
      const double caption_block = below_panels();
      for (auto& st : states_) {
        const double pw = cell_w_ - st.deco.left - st.deco.right;
        if (pw < k_min_plot_pt) too_small(st.index, "has a plot narrower than 12 pt");
        if (auto_height_) {
          row_plot_h_[st.row] = std::max(row_plot_h_[st.row], preferred_height(st, pw));
        } else {
          const double row_h =
              (height_ - 2.0 * page.margin_pt - caption_block - (rows_ - 1) * page.panel_gap_pt) /
              rows_;
          row_plot_h_[st.row] = row_h - row_top_[st.row] - row_bottom_[st.row];
          if (row_plot_h_[st.row] < k_min_plot_pt) too_small(st.index, "has a plot lower than 12 pt");
        }
      }
      double y = page.margin_pt;
      row_y_.assign(rows_, 0.0);
      for (int r = 0; r < rows_; ++r) {
        row_y_[r] = y;
        y += row_top_[r] + row_plot_h_[r] + row_bottom_[r] + page.panel_gap_pt;
      }
      bool changed = false;
      for (auto& st : states_) {
        const double cx = page.margin_pt + st.col * (cell_w_ + page.panel_gap_pt);
        const double top = row_y_[st.row] + row_top_[st.row];
        st.plot = Rect{Vec2(cx + st.deco.left, top),
                       Vec2(cx + cell_w_ - st.deco.right, top + row_plot_h_[st.row])};
        fit(st);
        changed = grow(st.deco, needed(st)) || changed;
      }
      if (!changed) return;
    }
  }

  Rect cell_of(const PanelState& st) const {
    const PageStyle& page = style_.page;
    const double cx = page.margin_pt + st.col * (cell_w_ + page.panel_gap_pt);
    const double cy = row_y_[st.row];
    return Rect{Vec2(cx, cy),
                Vec2(cx + cell_w_, cy + row_top_[st.row] + row_plot_h_[st.row] + row_bottom_[st.row])};
  }

  PanelLayout panel_layout_base(const PanelState& st) {
    PanelLayout pl;
    pl.cell = cell_of(st);
    pl.plot = st.plot;
    pl.world = st.world;
    pl.scale = st.scale;
    // Scene texts at their final places (the legend must avoid them too).
    std::vector<const TextShape*> shapes;
    for (const Item& item : st.panel->scene.items()) {
      const auto* t = std::get_if<TextShape>(&item.shape);
      if (!t) continue;
      const double size = t->size_pt > 0.0 ? t->size_pt : style_.page.font_size_pt;
      TextBlock b = texts_.block(t->markup, size, "scene text");
      b.color = t->color;
      const auto [anchor, offset] = text_placements(*t).front();  // a copy: the list is a temporary
      place(b, detail::anchored_top_left(pl.to_page(t->at) + offset, block_width(b), block_height(b), anchor));
      pl.scene_texts.push_back(std::move(b));
      shapes.push_back(t);
    }
    if (std::any_of(shapes.begin(), shapes.end(), [](const TextShape* t) { return t->avoid_data; })) {
      place_labels_off_data(*st.panel, shapes, pl);
    }
    pl.marker_sizes_pt = nested_marker_sizes(st.panel->scene, pl);
    return pl;
  }

  // Moves the texts that avoid data, in scene order, to their first place inside the plot that
  // covers no line, marker or other text (else to the one that covers least).
  void place_labels_off_data(const Panel& panel, const std::vector<const TextShape*>& shapes,
                             PanelLayout& pl) const {
    Coverage cov = build_coverage(panel.scene, pl, CoverageOf::lines);
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      if (!shapes[i]->avoid_data) cov.box(pl.scene_texts[i].box);
    }
    const Rect room = pl.plot.expanded(-(style_.axes.width_pt + k_label_clearance_pt));
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      if (!shapes[i]->avoid_data) continue;
      TextBlock& b = pl.scene_texts[i];
      const double w = block_width(b), h = block_height(b);
      const Vec2 at = pl.to_page(shapes[i]->at);
      std::optional<Vec2> best;
      int best_count = 0;
      for (const auto& [anchor, offset] : text_placements(*shapes[i])) {
        const Vec2 tl = detail::anchored_top_left(at + offset, w, h, anchor);
        const Rect box{tl, tl + Vec2(w, h)};
        if (best && !room.contains(box)) continue;  // the first place is always a fallback
        // The label's own point (and the marker drawn on it) lies within the offset's distance.
        const int n = cov.count(box.expanded(k_label_clearance_pt), at, offset.norm());
        if (!best || n < best_count) {
          best = tl;
          best_count = n;
        }
        if (n == 0) break;
      }
      place(b, *best);
      if (best_count > 0) b.halo_pt = k_label_halo_pt;
      cov.box(b.box);
    }
  }

  // Inside candidate boxes for a legend of `size` in `plot`, in preference order.
  std::vector<std::pair<LegendPosition, Vec2>> inside_candidates(const Rect& plot,
                                                                 const LegendBoxSize& size) const {
    const double in = style_.legend.inset_pt +
                      (style_.axes.ticks_inward ? style_.axes.tick_length_pt : 0.0) +
                      style_.axes.width_pt / 2.0;
    const double x0 = plot.min.x() + in;
    const double x1 = plot.max.x() - in - size.width;
    const double xc = plot.center().x() - size.width / 2.0;
    const double y0 = plot.min.y() + in;
    const double y1 = plot.max.y() - in - size.height;
    const double yc = plot.center().y() - size.height / 2.0;
    return {{LegendPosition::upper_right, {x1, y0}},  {LegendPosition::upper_left, {x0, y0}},
            {LegendPosition::lower_left, {x0, y1}},   {LegendPosition::lower_right, {x1, y1}},
            {LegendPosition::center_right, {x1, yc}}, {LegendPosition::center_left, {x0, yc}},
            {LegendPosition::lower_center, {xc, y1}}, {LegendPosition::upper_center, {xc, y0}}};
  }

  bool fits_inside(const Rect& plot, const LegendBoxSize& size) const {
    const double in = style_.legend.inset_pt +
                      (style_.axes.ticks_inward ? style_.axes.tick_length_pt : 0.0);
    return size.width + 2 * in <= plot.width() && size.height + 2 * in <= plot.height();
  }

  // A legend right of a plot lower than itself would hang into the texts under the plot: it
  // goes below instead. Returns true if one moved (the caller lays out again).
  bool drop_hanging_legends() {
    std::vector<std::size_t> hanging;
    for (const auto& st : states_) {
      if (st.has_legend && st.legend_pos == LegendPosition::outside_right &&
          st.legend_size.height > st.plot.height()) {
        hanging.push_back(st.index);
      }
    }
    move_legends(hanging, LegendPosition::outside_below);
    return !hanging.empty();
  }

  // Chooses inside spots for automatic legends; returns the panels whose legend found none.
  std::vector<std::size_t> place_inside_legends() {
    std::vector<std::size_t> homeless;
    for (auto& st : states_) {
      if (!st.has_legend || st.panel->legend != LegendPosition::automatic || is_outside(st.legend_pos)) {
        continue;
      }
      std::optional<LegendPosition> chosen;
      if (fits_inside(st.plot, st.legend_size)) {
        const PanelLayout pl = panel_layout_base(st);
        const Coverage cov = build_coverage(st.panel->scene, pl);
        for (const auto& [pos, tl] : inside_candidates(st.plot, st.legend_size)) {
          const Rect box{tl, tl + Vec2(st.legend_size.width, st.legend_size.height)};
          if (!cov.any(box.expanded(k_legend_clearance_pt))) {
            chosen = pos;
            break;
          }
        }
      }
      if (chosen) {
        st.legend_pos = *chosen;
      } else {
        homeless.push_back(st.index);
      }
    }
    return homeless;
  }

  void move_legends(const std::vector<std::size_t>& panels, LegendPosition where) {
    for (const std::size_t i : panels) {
      PanelState& st = states_[i];
      st.legend_pos = where;
      st.legend_size = where == LegendPosition::outside_below
                           ? legend_size_for_width(st.legend, style_.legend, cell_w_)
                           : legend_size(st.legend, style_.legend, 1);
    }
  }

  // Moves legends that found no inside spot outside. With an automatic height the figure grows
  // below the plot. With a fixed height the plot must shrink: try right and below, and keep the
  // one that draws the data larger (a legend to the right must not hang below its plot).
  void move_outside(const std::vector<std::size_t>& panels) {
    if (auto_height_) {
      move_legends(panels, LegendPosition::outside_below);
      return;
    }
    const std::vector<PanelState> saved = states_;
    auto smallest_scale = [&](LegendPosition where) -> double {
      states_ = saved;
      move_legends(panels, where);
      try {
        solve();
      } catch (const Error&) {
        return -1.0;  // too small this way
      }
      double scale = INFINITY;
      for (const std::size_t i : panels) {
        const PanelState& st = states_[i];
        if (where == LegendPosition::outside_right && st.legend_size.height > st.plot.height()) {
          return -1.0;
        }
        scale = std::min(scale, st.scale);
      }
      return scale;
    };
    const double right = smallest_scale(LegendPosition::outside_right);
    const double below = smallest_scale(LegendPosition::outside_below);
    states_ = saved;
    move_legends(panels, right >= below ? LegendPosition::outside_right
                                        : LegendPosition::outside_below);
  }

  FigureLayout assemble() {
    const PageStyle& page = style_.page;
    const AxesStyle& ax = style_.axes;
    FigureLayout fl;
    fl.width_pt = width_;
    double bottom = 0.0;
    for (auto& st : states_) {
      PanelLayout pl = panel_layout_base(st);
      const double out = tick_out();
      for (std::size_t i = 0; i < st.xt.values.size(); ++i) {
        Tick t;
        t.value = st.xt.values[i];
        t.position_pt = x_pos(st, t.value);
        t.label = st.xt.labels[i];
        place(t.label, Vec2(t.position_pt - block_width(t.label) / 2.0,
                            st.plot.max.y() + out + ax.tick_label_gap_pt + st.x_label_drop));
        pl.x_ticks.push_back(std::move(t));
      }
      double y_tick_w = 0.0;
      for (std::size_t i = 0; i < st.yt.values.size(); ++i) {
        Tick t;
        t.value = st.yt.values[i];
        t.position_pt = y_pos(st, t.value);
        t.label = st.yt.labels[i];
        y_tick_w = std::max(y_tick_w, block_width(t.label));
        place(t.label, Vec2(st.plot.min.x() - out - ax.tick_label_gap_pt - block_width(t.label),
                            t.position_pt - block_height(t.label) / 2.0));
        pl.y_ticks.push_back(std::move(t));
      }
      double x_tick_h = 0.0;
      for (const TextBlock& b : st.xt.labels) x_tick_h = std::max(x_tick_h, block_height(b));
      double y = st.plot.max.y() + (st.panel->axes ? out + ax.tick_label_gap_pt + x_tick_h +
                                                         st.x_label_drop
                                                   : 0.0);
      const double cx = st.plot.center().x();
      if (st.x_label) {
        TextBlock b = *st.x_label;
        place(b, Vec2(clamp_x(cx - block_width(b) / 2.0, block_width(b), pl.cell, st.index, "x label"),
                      y + ax.label_gap_pt));
        y = b.box.max.y();
        pl.x_label = std::move(b);
      }
      if (st.y_label) {
        TextBlock b = *st.y_label;
        const double x =
            st.plot.min.x() - out - ax.tick_label_gap_pt - y_tick_w - y_label_gap() - block_width(b);
        const double h = block_height(b);
        if (h > pl.cell.height()) too_small(st.index, "has a y label longer than the panel is high");
        const double ty = std::clamp(st.plot.center().y() - h / 2.0, pl.cell.min.y(),
                                     pl.cell.max.y() - h);
        place(b, Vec2(x, ty));
        pl.y_label = std::move(b);
      }
      if (st.has_legend) {
        Vec2 tl;
        if (st.legend_pos == LegendPosition::outside_right) {
          tl = Vec2(st.plot.max.x() + style_.legend.inset_pt, st.plot.min.y());
        } else if (st.legend_pos == LegendPosition::outside_below) {
          const double w = st.legend_size.width;
          tl = Vec2(clamp_x(cx - w / 2.0, w, pl.cell, st.index, "legend"), y + style_.legend.inset_pt);
          y = tl.y() + st.legend_size.height;
        } else {
          for (const auto& [pos, corner] : inside_candidates(st.plot, st.legend_size)) {
            if (pos == st.legend_pos) tl = corner;
          }
        }
        pl.legend = place_legend(st.legend, style_.legend, st.legend_size, tl, st.legend_pos);
      }
      if (st.title) {
        TextBlock b = *st.title;
        const double w = block_width(b);
        const double tx = clamp_x(cx - w / 2.0, w, pl.cell, st.index, "title");
        if (page.title_position == TitlePosition::above) {
          place(b, Vec2(tx, pl.cell.min.y()));
        } else {
          // At the bottom of the row, so the titles of a row share a baseline.
          place(b, Vec2(tx, pl.cell.max.y() - block_height(b) - ax.label_gap_pt));
        }
        pl.title = std::move(b);
      }
      bottom = std::max(bottom, pl.cell.max.y());
      fl.panels.push_back(std::move(pl));
    }
    if (shared_) {
      const double w = shared_size_.width;
      const Vec2 tl(page.margin_pt + (width_ - 2.0 * page.margin_pt - w) / 2.0,
                    bottom + style_.legend.inset_pt);
      fl.legend = place_legend(*shared_, style_.legend, shared_size_, tl,
                               LegendPosition::outside_below);
      bottom = fl.legend->box.max.y();
    }
    if (caption_) {
      TextBlock b = *caption_;
      const double inner_w = width_ - 2.0 * page.margin_pt;
      const double x = b.wrap_width_pt > 0.0 ? page.margin_pt
                                             : page.margin_pt + (inner_w - block_width(b)) / 2.0;
      if (b.wrap_width_pt > 0.0) b.box.max.x() = b.box.min.x() + inner_w;
      place(b, Vec2(x, bottom + page.caption_gap_pt));
      bottom = b.box.max.y();
      fl.caption = std::move(b);
    }
    fl.height_pt = auto_height_ ? bottom + page.margin_pt : height_;
    return fl;
  }

  double clamp_x(double x, double w, const Rect& cell, std::size_t panel, const char* what) const {
    if (w > cell.width() + 1e-6) {
      too_small(panel, std::string("has a ") + what + " wider than the panel (" + fmt(w) + " pt)");
    }
    return std::clamp(x, cell.min.x(), cell.max.x() - w);
  }

  const Figure& figure_;
  const Style& style_;
  Texts texts_;
  double width_ = 0.0;
  double height_ = 0.0;
  bool auto_height_ = false;
  int cols_ = 1;
  int rows_ = 1;
  double cell_w_ = 0.0;
  std::optional<TextBlock> caption_;
  std::vector<LegendEntry> shared_entries_;
  std::optional<LegendPlan> shared_;
  LegendBoxSize shared_size_;
  std::vector<PanelState> states_;
  std::vector<double> row_top_, row_bottom_, row_plot_h_, row_y_;
};

}  // namespace

Vec2 PanelLayout::to_page(const Vec2& p) const {
  return {plot.min.x() + (p.x() - world.min.x()) * scale,
          plot.max.y() - (p.y() - world.min.y()) * scale};
}

std::vector<Rect> FigureLayout::text_boxes() const {
  std::vector<Rect> out;
  for (const PanelLayout& p : panels) {
    for (const Tick& t : p.x_ticks) out.push_back(t.label.box);
    for (const Tick& t : p.y_ticks) out.push_back(t.label.box);
    if (p.x_label) out.push_back(p.x_label->box);
    if (p.y_label) out.push_back(p.y_label->box);
    if (p.title) out.push_back(p.title->box);
    if (p.legend) out.push_back(p.legend->box);
  }
  if (legend) out.push_back(legend->box);
  if (caption) out.push_back(caption->box);
  return out;
}

FigureLayout layout_figure(const Figure& figure, const Style& style, double width_pt,
                           double height_pt) {
  return Layouter(figure, style, width_pt, height_pt).run();
}

double nice_step(double raw_step) {
  if (!(raw_step > 0.0) || !std::isfinite(raw_step)) {
    throw Error("nice_step: the step must be finite and > 0");
  }
  const double p = std::pow(10.0, std::floor(std::log10(raw_step)));
  for (const double m : {1.0, 2.0, 5.0, 10.0}) {
    if (m * p >= raw_step * (1.0 - 1e-12)) return m * p;
  }
  return 10.0 * p;
}

std::vector<double> ticks_in(double lo, double hi, double step) {
  std::vector<double> out;
  if (!(step > 0.0) || !(hi >= lo) || !std::isfinite(lo) || !std::isfinite(hi)) return out;
  const double first = std::ceil(lo / step - 1e-9);
  const double last = std::floor(hi / step + 1e-9);
  if (last - first > 10000) return out;
  for (double k = first; k <= last; k += 1.0) out.push_back(k == 0.0 ? 0.0 : k * step);
  return out;
}

std::string format_tick(double value, double step) {
  if (std::abs(value) < step * 1e-6) value = 0.0;
  std::string exponent;
  const int e = static_cast<int>(std::floor(std::log10(step) + 1e-9));
  if ((e >= 5 || e <= -5) && value != 0.0) {
    value /= std::pow(10.0, e);
    step /= std::pow(10.0, e);
    exponent = "×10<sup>" + std::string(e < 0 ? "\u2212" : "") + std::to_string(std::abs(e)) +
               "</sup>";
  }
  const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  bool all_zero = true;
  for (char c : s) {
    if (c >= '1' && c <= '9') all_zero = false;
  }
  if (!s.empty() && s[0] == '-') {
    s = all_zero ? s.substr(1) : "\u2212" + s.substr(1);
  }
  return s + exponent;
}

}  // namespace tptdg::render
