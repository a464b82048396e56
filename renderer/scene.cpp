#include "tptdg/render/scene.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>

#include "tptdg/error.hpp"

namespace tptdg::render {
namespace {

struct NamedColor {
  std::string_view name;
  std::uint32_t rgb;
};

// CSS colour values, so a name means what a web designer expects.
constexpr std::array<NamedColor, 20> k_named_colors{{
    {"black", 0x000000}, {"white", 0xffffff}, {"red", 0xff0000}, {"green", 0x008000},
    {"blue", 0x0000ff}, {"orange", 0xffa500}, {"yellow", 0xffff00}, {"cyan", 0x00ffff},
    {"magenta", 0xff00ff}, {"gray", 0x808080}, {"grey", 0x808080}, {"darkgray", 0xa9a9a9},
    {"lightgray", 0xd3d3d3}, {"purple", 0x800080}, {"brown", 0xa52a2a}, {"pink", 0xffc0cb},
    {"navy", 0x000080}, {"teal", 0x008080}, {"olive", 0x808000}, {"maroon", 0x800000},
}};

constexpr std::string_view k_color_names =
    "black, white, red, green, blue, orange, yellow, cyan, magenta, gray, grey, darkgray, "
    "lightgray, purple, brown, pink, navy, teal, olive, maroon";

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::string format_point(const Vec2& p) {
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

void check_point(const Vec2& p, const std::string& what) {
  if (!is_finite(p)) throw Error(what + " " + format_point(p) + " is not finite; pass finite coordinates");
}

void check_look(const Look& look, const std::string& what) {
  auto check = [&](double v, const char* field) {
    if (!std::isfinite(v) || v < 0.0) {
      throw Error(what + ": look." + field + " = " + std::to_string(v) +
                  " must be a finite length >= 0 pt");
    }
  };
  check(look.width_pt, "width_pt");
  check(look.marker_size_pt, "marker_size_pt");
  check(look.arrow_size_pt, "arrow_size_pt");
  for (double d : look.dash_pt) check(d, "dash_pt");
  if (!look.dash_pt.empty() &&
      std::accumulate(look.dash_pt.begin(), look.dash_pt.end(), 0.0) <= 0.0) {
    throw Error(what + ": look.dash_pt has zero total length; use an empty dash for a solid line");
  }
}

}  // namespace

Color Color::with_alpha(double alpha) const {
  Color c = *this;
  c.a = std::clamp(a * alpha, 0.0, 1.0);
  return c;
}

std::string_view color_names() { return k_color_names; }

Color parse_color(std::string_view text) {
  for (const auto& named : k_named_colors) {
    if (text == named.name) {
      return {((named.rgb >> 16) & 0xff) / 255.0, ((named.rgb >> 8) & 0xff) / 255.0,
              (named.rgb & 0xff) / 255.0, 1.0};
    }
  }
  if (!text.empty() && text[0] == '#' && (text.size() == 7 || text.size() == 9)) {
    std::array<double, 4> channel{0.0, 0.0, 0.0, 1.0};
    bool ok = true;
    for (std::size_t i = 0; i + 1 < text.size(); i += 2) {
      const int hi = hex_digit(text[i + 1]);
      const int lo = hex_digit(text[i + 2]);
      if (hi < 0 || lo < 0) {
        ok = false;
        break;
      }
      channel[i / 2] = (hi * 16 + lo) / 255.0;
    }
    if (ok) return {channel[0], channel[1], channel[2], channel[3]};
  }
  throw Error("bad colour '" + std::string(text) + "'; use #rrggbb, #rrggbbaa or one of: " +
              std::string(k_color_names));
}

Marker parse_marker(std::string_view text) {
  if (text == "square") return Marker::square;
  if (text == "circle") return Marker::circle;
  if (text == "triangle") return Marker::triangle;
  if (text == "diamond") return Marker::diamond;
  if (text == "cross") return Marker::cross;
  if (text == "plus") return Marker::plus;
  throw Error("bad marker '" + std::string(text) +
              "'; use square, circle, triangle, diamond, cross or plus");
}

double marker_half_extent(const Look& look) {
  const double stroke = look.stroke ? look.width_pt / 2.0 : 0.0;
  double r = look.marker_size_pt / 2.0;
  if (look.marker == Marker::triangle) r = look.marker_size_pt * k_triangle_radius;
  if (look.marker == Marker::diamond) r = look.marker_size_pt * k_diamond_radius;
  // Mitred corners of a square, a triangle or a diamond reach at most one stroke width past the
  // outline, so twice the half width bounds them.
  return r + 2.0 * stroke;
}

Rect Rect::from_corners(const Vec2& a, const Vec2& b) {
  return {a.cwiseMin(b), a.cwiseMax(b)};
}

void Rect::add(const Vec2& p) {
  if (empty()) {
    min = p;
    max = p;
    return;
  }
  min = min.cwiseMin(p);
  max = max.cwiseMax(p);
}

void Rect::add(const Rect& r) {
  if (r.empty()) return;
  add(r.min);
  add(r.max);
}

bool Rect::intersects(const Rect& r) const {
  if (empty() || r.empty()) return false;
  return min.x() <= r.max.x() && r.min.x() <= max.x() && min.y() <= r.max.y() &&
         r.min.y() <= max.y();
}

bool Rect::contains(const Rect& r, double tolerance) const {
  if (empty() || r.empty()) return false;
  return r.min.x() >= min.x() - tolerance && r.min.y() >= min.y() - tolerance &&
         r.max.x() <= max.x() + tolerance && r.max.y() <= max.y() + tolerance;
}

bool Rect::contains(const Vec2& p) const {
  return !empty() && p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
}

Rect Rect::expanded(double d) const {
  if (empty()) return *this;
  return {min - Vec2(d, d), max + Vec2(d, d)};
}

void Scene::push(Shape shape, const Look& look, ItemOptions options) {
  items_.push_back(Item{std::move(shape), look, std::move(options)});
}

void Scene::add_path(std::vector<Vec2> points, bool closed, const Look& look, ItemOptions options) {
  if (points.size() < 2) {
    throw Error("Scene::add_path: a path needs at least 2 points, got " +
                std::to_string(points.size()));
  }
  for (std::size_t i = 0; i < points.size(); ++i) {
    check_point(points[i], "Scene::add_path: point " + std::to_string(i));
  }
  check_look(look, "Scene::add_path");
  push(PathShape{std::move(points), closed}, look, std::move(options));
}

void Scene::add_circle(const Vec2& center, double radius, const Look& look, ItemOptions options) {
  check_point(center, "Scene::add_circle: centre");
  if (!std::isfinite(radius) || radius <= 0.0) {
    throw Error("Scene::add_circle: radius " + std::to_string(radius) +
                " must be finite and > 0 world units");
  }
  check_look(look, "Scene::add_circle");
  push(CircleShape{center, radius}, look, std::move(options));
}

void Scene::add_marker(const Vec2& at, const Look& look, ItemOptions options) {
  check_point(at, "Scene::add_marker: position");
  check_look(look, "Scene::add_marker");
  push(MarkerShape{at}, look, std::move(options));
}

void Scene::add_arrow(const Vec2& at, const Vec2& direction, const Look& look, double head_pt,
                      ItemOptions options) {
  check_point(at, "Scene::add_arrow: position");
  check_point(direction, "Scene::add_arrow: direction");
  if (direction.norm() == 0.0) {
    throw Error("Scene::add_arrow: direction is zero; pass the direction the arrow points to");
  }
  if (!std::isfinite(head_pt) || head_pt < 0.0) {
    throw Error("Scene::add_arrow: head_pt " + std::to_string(head_pt) +
                " must be >= 0 pt (0 uses the look's arrow size)");
  }
  check_look(look, "Scene::add_arrow");
  push(ArrowShape{at, direction.normalized(), head_pt}, look, std::move(options));
}

void Scene::add_arrow_along(const std::vector<Vec2>& path, double fraction, const Look& look,
                            double head_pt, ItemOptions options) {
  const auto [at, tangent] = point_along(path, fraction);
  add_arrow(at, tangent, look, head_pt, std::move(options));
}

void Scene::add_text(TextShape text, int z) {
  check_point(text.at, "Scene::add_text: anchor");
  check_point(text.offset_pt, "Scene::add_text: offset_pt");
  if (text.markup.empty()) throw Error("Scene::add_text: empty text; pass the text to show");
  if (!std::isfinite(text.size_pt) || text.size_pt < 0.0) {
    throw Error("Scene::add_text: size_pt " + std::to_string(text.size_pt) +
                " must be >= 0 pt (0 uses the style's base font size)");
  }
  Look look;
  look.stroke = std::nullopt;
  look.fill = text.color;
  push(std::move(text), look, ItemOptions{{}, z});
}

void Scene::add_image(std::shared_ptr<const Image> image, const Rect& where, int z) {
  if (!image || image->width < 1 || image->height < 1 ||
      image->pixels.size() != static_cast<std::size_t>(image->width) * image->height) {
    throw Error("Scene::add_image: the image is empty or its pixel count is not width x height");
  }
  if (where.empty() || where.width() <= 0.0 || where.height() <= 0.0 || !is_finite(where.min) ||
      !is_finite(where.max)) {
    throw Error("Scene::add_image: the world rectangle must be finite with positive width and "
                "height");
  }
  Look look;
  look.stroke = std::nullopt;
  push(RasterShape{std::move(image), where}, look, ItemOptions{{}, z});
}

std::vector<std::size_t> Scene::draw_order() const {
  std::vector<std::size_t> order(items_.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return items_[a].options.z < items_[b].options.z;
  });
  return order;
}

Rect Scene::bounds() const {
  Rect r;
  for (const Item& item : items_) {
    std::visit(
        [&](const auto& s) {
          using T = std::decay_t<decltype(s)>;
          if constexpr (std::is_same_v<T, PathShape>) {
            for (const Vec2& p : s.points) r.add(p);
          } else if constexpr (std::is_same_v<T, CircleShape>) {
            r.add(Rect{s.center - Vec2(s.radius, s.radius), s.center + Vec2(s.radius, s.radius)});
          } else if constexpr (std::is_same_v<T, RasterShape>) {
            r.add(s.where);
          } else {
            r.add(s.at);
          }
        },
        item.shape);
  }
  return r;
}

std::vector<LegendEntry> Scene::legend_entries() const {
  std::vector<LegendEntry> entries;
  for (const Item& item : items_) {
    if (item.options.legend.empty()) continue;
    std::optional<SampleKind> kind;
    if (const auto* p = std::get_if<PathShape>(&item.shape)) {
      kind = p->closed && item.look.fill ? SampleKind::patch : SampleKind::line;
    } else if (std::holds_alternative<CircleShape>(item.shape)) {
      kind = item.look.fill ? SampleKind::patch : SampleKind::line;
    } else if (std::holds_alternative<MarkerShape>(item.shape)) {
      kind = SampleKind::marker;
    } else if (std::holds_alternative<ArrowShape>(item.shape)) {
      kind = SampleKind::arrow;
    }
    if (!kind) continue;
    auto it = std::find_if(entries.begin(), entries.end(),
                           [&](const LegendEntry& e) { return e.label == item.options.legend; });
    if (it == entries.end()) {
      entries.push_back(LegendEntry{item.options.legend, {}});
      it = entries.end() - 1;
    }
    it->samples.push_back({*kind, item.look});
  }
  return entries;
}

std::pair<Vec2, Vec2> point_along(const std::vector<Vec2>& path, double fraction) {
  if (path.size() < 2) {
    throw Error("point_along: a path needs at least 2 points, got " + std::to_string(path.size()));
  }
  double total = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) total += (path[i] - path[i - 1]).norm();
  if (!(total > 0.0) || !std::isfinite(total)) {
    throw Error("point_along: the path has zero or non-finite length; pass distinct finite points");
  }
  const double target = std::clamp(std::isfinite(fraction) ? fraction : 0.0, 0.0, 1.0) * total;
  double walked = 0.0;
  Vec2 last_tangent = Vec2::Zero();
  for (std::size_t i = 1; i < path.size(); ++i) {
    const Vec2 d = path[i] - path[i - 1];
    const double len = d.norm();
    if (len == 0.0) continue;
    last_tangent = d / len;
    if (walked + len >= target) {
      const double t = std::clamp((target - walked) / len, 0.0, 1.0);
      return {path[i - 1] + t * d, last_tangent};
    }
    walked += len;
  }
  // Rounding left `target` a hair beyond the summed length: the end of the path.
  return {path.back(), last_tangent};
}

}  // namespace tptdg::render
