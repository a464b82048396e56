#include "tptdg/render/palette.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tptdg/error.hpp"

namespace tptdg::render {
namespace {

constexpr int k_table_bits = 17;
constexpr std::uint32_t k_table_size = 1u << k_table_bits;
// Exact colours kept before falling back to 5-bit bins; keeps the hash table at most half full.
constexpr std::size_t k_max_exact = 65536;

std::uint32_t slot_of(std::uint32_t key) {
  return (key * 2654435761u) >> (32 - k_table_bits);
}

struct Box {
  std::uint32_t begin, end;  // range of order_
  double w, s[3], q[3];      // weight, weighted sums and sums of squares per channel
  double sse;                // sum of squared distances to the weighted mean
};

double sse_of(double w, const double s[3], const double q[3]) {
  if (w <= 0.0) return 0.0;
  double e = 0.0;
  for (int c = 0; c < 3; ++c) e += q[c] - s[c] * s[c] / w;
  return std::max(0.0, e);
}

}  // namespace

PaletteBuilder::PaletteBuilder() : table_(k_table_size, 0) {
  entries_.reserve(1024);
  palette_.reserve(256);
}

void PaletteBuilder::clear() {
  for (const std::uint32_t s : used_slots_) table_[s] = 0;
  used_slots_.clear();
  entries_.clear();
  palette_.clear();
  binned_ = false;
  last_valid_ = false;
}

std::uint32_t PaletteBuilder::key_of(std::uint32_t rgb) const {
  if (!binned_) return rgb & 0xFFFFFFu;
  return (((rgb >> 19) & 0x1Fu) << 10) | (((rgb >> 11) & 0x1Fu) << 5) | ((rgb >> 3) & 0x1Fu);
}

PaletteBuilder::Entry* PaletteBuilder::find(std::uint32_t key) {
  if (binned_) {
    const std::uint32_t e = table_[key];
    return e == 0 ? nullptr : &entries_[e - 1];
  }
  for (std::uint32_t s = slot_of(key);; s = (s + 1) & (k_table_size - 1)) {
    const std::uint32_t e = table_[s];
    if (e == 0) return nullptr;
    if (entries_[e - 1].key == key) return &entries_[e - 1];
  }
}

PaletteBuilder::Entry& PaletteBuilder::insert(std::uint32_t key) {
  std::uint32_t s = binned_ ? key : slot_of(key);
  if (!binned_) {
    while (table_[s] != 0) s = (s + 1) & (k_table_size - 1);
  }
  entries_.push_back(Entry{{0, 0, 0}, 0, key, 0});
  table_[s] = static_cast<std::uint32_t>(entries_.size());
  used_slots_.push_back(s);
  return entries_.back();
}

void PaletteBuilder::switch_to_bins() {
  std::vector<Entry> exact;
  exact.swap(entries_);
  for (const std::uint32_t s : used_slots_) table_[s] = 0;
  used_slots_.clear();
  binned_ = true;
  for (const Entry& x : exact) {
    const std::uint32_t key = key_of(x.key);
    Entry* e = find(key);
    if (e == nullptr) e = &insert(key);
    e->count += x.count;
    for (int c = 0; c < 3; ++c) e->sum[c] += x.sum[c];
  }
  last_valid_ = false;
}

void PaletteBuilder::add(std::uint32_t pixel) {
  const std::uint32_t rgb = pixel & 0xFFFFFFu;
  Entry* e = find(key_of(rgb));
  if (e == nullptr) {
    if (!binned_ && entries_.size() >= k_max_exact) {
      switch_to_bins();
      e = find(key_of(rgb));
    }
    if (e == nullptr) e = &insert(key_of(rgb));
  }
  e->count += 1;
  e->sum[0] += (rgb >> 16) & 0xFFu;
  e->sum[1] += (rgb >> 8) & 0xFFu;
  e->sum[2] += rgb & 0xFFu;
}

void PaletteBuilder::add(const std::uint32_t* pixels, std::size_t count) {
  std::size_t i = 0;
  while (i < count) {
    // Runs of one colour (backgrounds) cost one lookup.
    std::size_t j = i + 1;
    const std::uint32_t rgb = pixels[i] & 0xFFFFFFu;
    while (j < count && (pixels[j] & 0xFFFFFFu) == rgb) ++j;
    add(rgb);
    Entry* e = find(key_of(rgb));
    const auto extra = static_cast<std::uint32_t>(j - i - 1);
    e->count += extra;
    e->sum[0] += std::uint64_t{(rgb >> 16) & 0xFFu} * extra;
    e->sum[1] += std::uint64_t{(rgb >> 8) & 0xFFu} * extra;
    e->sum[2] += std::uint64_t{rgb & 0xFFu} * extra;
    i = j;
  }
}

std::uint8_t PaletteBuilder::nearest(const double rgb[3]) const {
  std::uint8_t best = 0;
  double best_d = 1e300;
  for (std::size_t i = 0; i < palette_.size(); ++i) {
    const std::uint32_t p = palette_[i];
    const double dr = rgb[0] - static_cast<double>((p >> 16) & 0xFFu);
    const double dg = rgb[1] - static_cast<double>((p >> 8) & 0xFFu);
    const double db = rgb[2] - static_cast<double>(p & 0xFFu);
    const double d = dr * dr + dg * dg + db * db;
    if (d < best_d) {
      best_d = d;
      best = static_cast<std::uint8_t>(i);
    }
  }
  return best;
}

const std::vector<std::uint32_t>& PaletteBuilder::build(int max_colours) {
  if (max_colours < 1 || max_colours > 256) {
    throw Error("palette size " + std::to_string(max_colours) + " is out of range; use 1 to 256");
  }
  palette_.clear();
  last_valid_ = false;
  const std::size_t n = entries_.size();
  if (n == 0) return palette_;

  std::vector<double> colour(3 * n);
  for (std::size_t i = 0; i < n; ++i) {
    for (int c = 0; c < 3; ++c) {
      colour[3 * i + c] = static_cast<double>(entries_[i].sum[c]) / entries_[i].count;
    }
  }
  const auto rounded = [](const double* c) {
    const auto q = [](double v) {
      return static_cast<std::uint32_t>(std::clamp(std::lround(v), 0L, 255L));
    };
    return (q(c[0]) << 16) | (q(c[1]) << 8) | q(c[2]);
  };

  if (n <= static_cast<std::size_t>(max_colours)) {
    for (std::size_t i = 0; i < n; ++i) {
      palette_.push_back(rounded(&colour[3 * i]));
      entries_[i].index = static_cast<std::uint8_t>(i);
    }
    return palette_;
  }

  // Median cut that splits the box with the largest squared error, along its widest channel, at
  // the position minimising the two halves' squared error (Wan, Wong & Prusinkiewicz 1988).
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  const auto make_box = [&](std::uint32_t begin, std::uint32_t end) {
    Box b{begin, end, 0.0, {0, 0, 0}, {0, 0, 0}, 0.0};
    for (std::uint32_t k = begin; k < end; ++k) {
      const std::uint32_t i = order_[k];
      const double w = entries_[i].count;
      b.w += w;
      for (int c = 0; c < 3; ++c) {
        b.s[c] += w * colour[3 * i + c];
        b.q[c] += w * colour[3 * i + c] * colour[3 * i + c];
      }
    }
    b.sse = end - begin > 1 ? sse_of(b.w, b.s, b.q) : 0.0;
    return b;
  };
  std::vector<Box> boxes;
  boxes.reserve(static_cast<std::size_t>(max_colours));
  boxes.push_back(make_box(0, static_cast<std::uint32_t>(n)));
  while (boxes.size() < static_cast<std::size_t>(max_colours)) {
    std::size_t worst = 0;
    for (std::size_t b = 1; b < boxes.size(); ++b) {
      if (boxes[b].sse > boxes[worst].sse) worst = b;
    }
    Box box = boxes[worst];
    if (box.sse <= 0.0) break;
    int axis = 0;
    double widest = -1.0;
    for (int c = 0; c < 3; ++c) {
      const double var = box.q[c] / box.w - (box.s[c] / box.w) * (box.s[c] / box.w);
      if (var > widest) {
        widest = var;
        axis = c;
      }
    }
    std::sort(order_.begin() + box.begin, order_.begin() + box.end,
              [&](std::uint32_t a, std::uint32_t b) {
                if (colour[3 * a + axis] != colour[3 * b + axis]) {
                  return colour[3 * a + axis] < colour[3 * b + axis];
                }
                return a < b;  // a total order keeps the result deterministic
              });
    double lw = 0.0, ls[3] = {0, 0, 0}, lq[3] = {0, 0, 0};
    double best = 1e300;
    std::uint32_t cut = box.begin + 1;
    for (std::uint32_t k = box.begin; k + 1 < box.end; ++k) {
      const std::uint32_t i = order_[k];
      const double w = entries_[i].count;
      lw += w;
      double rs[3], rq[3];
      for (int c = 0; c < 3; ++c) {
        ls[c] += w * colour[3 * i + c];
        lq[c] += w * colour[3 * i + c] * colour[3 * i + c];
        rs[c] = box.s[c] - ls[c];
        rq[c] = box.q[c] - lq[c];
      }
      if (colour[3 * i + axis] == colour[3 * order_[k + 1] + axis])
        continue;  // split between values
      const double e = sse_of(lw, ls, lq) + sse_of(box.w - lw, rs, rq);
      if (e < best) {
        best = e;
        cut = k + 1;
      }
    }
    if (best ==
        1e300) {  // all equal along the axis (cannot happen with sse > 0 on it); split evenly
      cut = box.begin + (box.end - box.begin) / 2;
    }
    boxes[worst] = make_box(box.begin, cut);
    boxes.push_back(make_box(cut, box.end));
  }

  for (const Box& b : boxes) {
    const double mean[3] = {b.s[0] / b.w, b.s[1] / b.w, b.s[2] / b.w};
    palette_.push_back(rounded(mean));
  }

  // One k-means step: move each palette colour to the mean of the colours now nearest to it.
  std::vector<double> acc(4 * palette_.size(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t p = nearest(&colour[3 * i]);
    const double w = entries_[i].count;
    acc[4 * p + 3] += w;
    for (int c = 0; c < 3; ++c) acc[4 * p + c] += w * colour[3 * i + c];
  }
  for (std::size_t p = 0; p < palette_.size(); ++p) {
    if (acc[4 * p + 3] <= 0.0) continue;
    const double mean[3] = {acc[4 * p] / acc[4 * p + 3], acc[4 * p + 1] / acc[4 * p + 3],
                            acc[4 * p + 2] / acc[4 * p + 3]};
    palette_[p] = rounded(mean);
  }
  for (std::size_t i = 0; i < n; ++i) entries_[i].index = nearest(&colour[3 * i]);
  return palette_;
}

std::uint8_t PaletteBuilder::index_of(std::uint32_t pixel) {
  const std::uint32_t rgb = pixel & 0xFFFFFFu;
  if (last_valid_ && rgb == last_pixel_) return last_index_;
  const Entry* e = find(key_of(rgb));
  std::uint8_t index;
  if (e != nullptr) {
    index = e->index;
  } else {
    const double c[3] = {static_cast<double>((rgb >> 16) & 0xFFu),
                         static_cast<double>((rgb >> 8) & 0xFFu), static_cast<double>(rgb & 0xFFu)};
    index = nearest(c);
  }
  last_pixel_ = rgb;
  last_index_ = index;
  last_valid_ = true;
  return index;
}

}  // namespace tptdg::render
