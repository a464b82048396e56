#pragma once
/// \file
/// Comparing two rasters so that anti-aliasing noise passes while a small change anywhere is
/// caught: a whole-image budget (say 0.1% of the pixels) lets a 40x40 square through on a large
/// figure, so the comparison is local, tile by tile.

#include <string>
#include <vector>

#include "tptdg/render/image.hpp"

namespace tptdg::render {

/// Where two images of the same size differ.
struct ImageDifference {
  int width = 0, height = 0;  ///< of the images, pixels
  int tile = 16;              ///< side of the square tiles (the last row and column may be smaller)
  int tile_count = 0;         ///< tiles in the image
  struct Tile {
    int x = 0, y = 0;  ///< top-left pixel
  };
  std::vector<Tile> tiles;     ///< the tiles that differ, row by row
  int max_channel_change = 0;  ///< largest change of one channel of one pixel, 0-255

  bool same() const { return tiles.empty(); }
  /// "" when the images are the same, else one line: how many tiles differ, their bounding box
  /// in pixels, the first one and the largest channel change.
  std::string describe() const;
};

/// Compares `fresh` with `reference` tile by tile: a pixel has changed when one of its channels
/// (alpha included) differs by more than `channel_tolerance` (0-255, the anti-aliasing noise
/// allowed), and a tile with any changed pixel is a difference. Throws tptdg::Error if the sizes
/// differ or the tolerance or tile side is out of range.
ImageDifference compare_images(const Image& fresh, const Image& reference, int channel_tolerance,
                               int tile = 16);

}  // namespace tptdg::render
