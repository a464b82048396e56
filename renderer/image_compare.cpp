#include "tptdg/render/image_compare.hpp"

#include <algorithm>
#include <cstdlib>

#include "tptdg/error.hpp"

namespace tptdg::render {

std::string ImageDifference::describe() const {
  if (tiles.empty()) return "";
  int x0 = tiles.front().x, y0 = tiles.front().y, x1 = x0, y1 = y0;
  for (const Tile& t : tiles) {
    x0 = std::min(x0, t.x);
    y0 = std::min(y0, t.y);
    x1 = std::max(x1, t.x);
    y1 = std::max(y1, t.y);
  }
  const std::string side = std::to_string(tile);
  return std::to_string(tiles.size()) + " of " + std::to_string(tile_count) + " " + side + "x" + side +
         " px tiles differ, in x " + std::to_string(x0) + "-" + std::to_string(std::min(width, x1 + tile) - 1) +
         ", y " + std::to_string(y0) + "-" + std::to_string(std::min(height, y1 + tile) - 1) + " px (the first at x " +
         std::to_string(tiles.front().x) + ", y " + std::to_string(tiles.front().y) + "), by up to " +
         std::to_string(max_channel_change) + "/255 in a channel";
}

ImageDifference compare_images(const Image& fresh, const Image& reference, int channel_tolerance, int tile) {
  if (fresh.width != reference.width || fresh.height != reference.height) {
    throw Error("cannot compare images of different sizes: " + std::to_string(fresh.width) + "x" +
                std::to_string(fresh.height) + " and " + std::to_string(reference.width) + "x" +
                std::to_string(reference.height) + " px");
  }
  if (channel_tolerance < 0 || channel_tolerance > 255) {
    throw Error("image comparison: channel tolerance " + std::to_string(channel_tolerance) + " is not in 0-255");
  }
  if (tile < 1) throw Error("image comparison: tile side " + std::to_string(tile) + " is not >= 1 px");
  ImageDifference d;
  d.width = fresh.width;
  d.height = fresh.height;
  d.tile = tile;
  const int columns = (fresh.width + tile - 1) / tile, rows = (fresh.height + tile - 1) / tile;
  d.tile_count = columns * rows;
  for (int ty = 0; ty < rows; ++ty) {
    for (int tx = 0; tx < columns; ++tx) {
      bool changed = false;
      for (int y = ty * tile; y < std::min(fresh.height, (ty + 1) * tile); ++y) {
        for (int x = tx * tile; x < std::min(fresh.width, (tx + 1) * tile); ++x) {
          const std::uint32_t a = fresh.at(x, y), b = reference.at(x, y);
          for (int shift = 0; shift < 32; shift += 8) {
            const int change = std::abs(static_cast<int>((a >> shift) & 0xFFu) - static_cast<int>((b >> shift) & 0xFFu));
            d.max_channel_change = std::max(d.max_channel_change, change);
            changed = changed || change > channel_tolerance;
          }
        }
      }
      if (changed) d.tiles.push_back({tx * tile, ty * tile});
    }
  }
  return d;
}

}  // namespace tptdg::render
