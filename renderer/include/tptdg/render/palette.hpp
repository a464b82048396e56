#pragma once
/// \file
/// Colour quantisation to at most 256 colours, for GIF frames: a variance-minimising median cut
/// over the exact colours (or 5-bit bins when there are more than 65536 of them), refined by one
/// k-means step, then nearest-colour mapping. Exact when there are no more colours than entries.

#include <cstdint>
#include <vector>

namespace tptdg::render {

/// Builds a palette from a histogram of opaque 0x..RRGGBB pixels (the top byte is ignored) and
/// maps pixels to it. Reuses its buffers between frames, so memory does not grow.
class PaletteBuilder {
 public:
  PaletteBuilder();

  /// Forgets the histogram and the palette.
  void clear();
  /// Adds `count` pixels to the histogram.
  void add(const std::uint32_t* pixels, std::size_t count);
  /// Adds one pixel to the histogram.
  void add(std::uint32_t pixel);
  /// Computes at most `max_colours` (1 to 256) palette entries from the histogram and returns
  /// them as 0x00RRGGBB; fewer if the histogram has fewer distinct colours.
  const std::vector<std::uint32_t>& build(int max_colours);
  /// The palette from the last build().
  const std::vector<std::uint32_t>& palette() const { return palette_; }
  /// Index of the palette entry nearest `pixel` (exact for histogram colours when the palette has
  /// room for all of them). Requires build().
  std::uint8_t index_of(std::uint32_t pixel);
  /// Distinct colours in the histogram (bins once more than 65536 colours were added).
  std::size_t distinct_colours() const { return entries_.size(); }

 private:
  struct Entry {
    std::uint64_t sum[3];  // channel sums over the pixels of this colour or bin
    std::uint32_t count;
    std::uint32_t key;
    std::uint8_t index;  // palette index, after build()
  };
  std::uint32_t key_of(std::uint32_t rgb) const;
  Entry* find(std::uint32_t key);
  Entry& insert(std::uint32_t key);
  void switch_to_bins();
  std::uint8_t nearest(const double rgb[3]) const;

  bool binned_ = false;
  std::vector<Entry> entries_;
  std::vector<std::uint32_t> table_;  // open addressing: entry index + 1, 0 = empty
  std::vector<std::uint32_t> used_slots_;
  std::vector<std::uint32_t> palette_;
  std::vector<std::uint32_t> order_;
  std::uint32_t last_pixel_ = 0;
  std::uint8_t last_index_ = 0;
  bool last_valid_ = false;
};

}  // namespace tptdg::render
