#pragma once
/// \file
/// Text that stays readable in small raster frames. A figure is laid out at a physical width and
/// scaled to its pixels, so a 640 px video frame of a 960 pt slide shows 16 pt ticks 10.7 px
/// high: too small. Laying such a frame out narrower keeps every font at or above a pixel size.

#include <algorithm>

#include "tptdg/render/style.hpp"

namespace tptdg::render {

/// The smallest font size, in pixels, a raster frame shows (tick labels at 640 x 360 included).
inline constexpr double k_min_text_px = 12.0;

/// The style's smallest font size in points (ticks, legend, labels, titles, caption).
inline double smallest_font_pt(const Style& style) {
  const PageStyle& p = style.page;
  return std::min({p.font_size_pt, p.tick_font_size_pt, p.legend_font_size_pt, p.title_font_size_pt,
                   p.caption_font_size_pt});
}

/// At most this much narrower than meant: tinier frames (a 320 px thumbnail of a slide) keep
/// smaller text rather than leave no room for the plot.
inline constexpr double k_max_narrowing = 1.5;

/// The physical width to lay out a figure meant to be `width_pt` wide when it is drawn
/// `width_px` pixels wide: `width_pt` itself when that shows the smallest font at
/// k_min_text_px or more, else as much narrower as it takes (the text then fills more of the
/// picture, in proportion), down to width_pt / k_max_narrowing.
inline double legible_width_pt(const Style& style, double width_pt, int width_px) {
  const double legible = width_px * smallest_font_pt(style) / k_min_text_px;
  return std::clamp(legible, width_pt / k_max_narrowing, width_pt);
}

}  // namespace tptdg::render
