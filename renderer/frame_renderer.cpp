#include "tptdg/render/frame_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <variant>
#include <vector>

#include "detail/cairo_paint.hpp"

namespace tptdg::render {

// Equal for two frames exactly when their static parts are drawn alike: the layout without the
// moving items' texts and marker sizes, the still items with theirs, and which panels have
// moving items (where frames draw).
struct detail::FrameStaticPart {
  struct Still {
    std::size_t panel = 0;
    Item item;
    double marker_size_pt = 0.0;
    std::optional<TextBlock> text;
    bool under = false;  // drawn before the first moving item

    bool operator==(const Still&) const = default;
  };
  RenderSize size;
  FigureLayout layout;
  std::vector<bool> axes;          // per panel
  std::vector<bool> moving;        // per panel: holds a moving item
  std::vector<Still> still;

  bool operator==(const FrameStaticPart& o) const {
    return size == o.size && layout == o.layout && axes == o.axes && moving == o.moving && still == o.still;
  }

  // Where frames draw: the pixels of the plots with moving items (their clip reaches partly
  // covered pixels), and the same in page points.
  std::vector<detail::PixelBox> region;
  std::vector<Rect> near;
};

namespace {

std::shared_ptr<detail::FrameStaticPart> static_part(const Figure& figure, FigureLayout layout,
                                                       const RenderSize& size) {
  auto part = std::make_shared<detail::FrameStaticPart>();
  part->size = size;
  bool seen_moving = false;  // in the walk's order: panels in turn, each in draw order
  for (std::size_t p = 0; p < figure.panels.size(); ++p) {
    const Scene& scene = figure.panels[p].scene;
    PanelLayout& pl = layout.panels[p];
    const auto& items = scene.items();
    std::vector<std::optional<TextBlock>> texts(items.size());
    for (std::size_t i = 0, next = 0; i < items.size(); ++i) {
      if (std::holds_alternative<TextShape>(items[i].shape)) texts[i] = pl.scene_texts.at(next++);
    }
    bool moving = false;
    for (const std::size_t i : scene.draw_order()) {
      if (!items[i].options.still) {
        moving = seen_moving = true;
        continue;
      }
      part->still.push_back({p, items[i], pl.marker_sizes_pt.at(i), texts[i], !seen_moving});
    }
    pl.scene_texts.clear();
    pl.marker_sizes_pt.clear();
    part->axes.push_back(figure.panels[p].axes);
    part->moving.push_back(moving);
    if (!moving) continue;
    const auto px = [&](double pt, int limit, bool up) {
      const double v = up ? std::ceil(pt * size.px_per_pt) + 1.0 : std::floor(pt * size.px_per_pt) - 1.0;
      return static_cast<int>(std::clamp(v, 0.0, static_cast<double>(limit)));
    };
    const detail::PixelBox box{px(pl.plot.min.x(), size.width_px, false), px(pl.plot.min.y(), size.height_px, false),
                               px(pl.plot.max.x(), size.width_px, true), px(pl.plot.max.y(), size.height_px, true)};
    part->region.push_back(box);
    part->near.push_back(Rect{Vec2(box.x0, box.y0) / size.px_per_pt, Vec2(box.x1, box.y1) / size.px_per_pt});
  }
  part->layout = std::move(layout);
  return part;
}

}  // namespace

FrameRenderer::FrameRenderer(Style style, RenderOptions options)
    : style_(std::move(style)), options_(options) {}

void FrameRenderer::draw(const Figure& figure, Image& out) const {
  std::lock_guard lock(mutex_);
  const auto [layout, size] = resolve_render(figure, style_, options_);
  detail::check_render_size(size);
  std::shared_ptr<detail::FrameStaticPart> part = static_part(figure, layout, size);
  if (!part_ || !(*part == *part_)) {
    all_ = Image(size.width_px, size.height_px, 0u);
    detail::paint_image(all_, size.px_per_pt, figure, style_, layout, {detail::WalkParts::Mode::still, {}});
    under_ = Image(size.width_px, size.height_px, 0u);
    detail::paint_image(under_, size.px_per_pt, figure, style_, layout, {detail::WalkParts::Mode::before_moving, {}});
    part_ = std::move(part);
    ++static_draws_;
  }
  if (out.width != size.width_px || out.height != size.height_px) out = Image(size.width_px, size.height_px, 0u);
  // Each pixel copied once: what lies under the moving items inside the plots they move in, the
  // whole static part elsewhere.
  std::vector<std::pair<int, int>> spans;  // of one row, inside the region
  for (int y = 0; y < out.height; ++y) {
    spans.clear();
    for (const detail::PixelBox& b : part_->region) {
      if (y >= b.y0 && y < b.y1) spans.emplace_back(b.x0, b.x1);
    }
    std::sort(spans.begin(), spans.end());
    const auto row = static_cast<std::ptrdiff_t>(y) * out.width;
    const auto copy = [&](const Image& from, int x0, int x1) {
      if (x1 > x0) std::copy(from.pixels.begin() + row + x0, from.pixels.begin() + row + x1, out.pixels.begin() + row + x0);
    };
    int x = 0;
    for (const auto& [x0, x1] : spans) {
      copy(all_, x, x0);
      copy(under_, std::max(x, x0), x1);
      x = std::max(x, x1);
    }
    copy(all_, x, out.width);
  }
  if (part_->region.empty()) return;
  detail::paint_image(out, size.px_per_pt, figure, style_, layout, {detail::WalkParts::Mode::from_moving, part_->near},
                      part_->region);
}

int FrameRenderer::static_draws() const {
  std::lock_guard lock(mutex_);
  return static_draws_;
}

}  // namespace tptdg::render
