#pragma once
/// \file
/// A synthetic animation that looks like a real game frame (white background, axes, a target disk,
/// two moving anti-aliased trajectories with dots, a label) plus a binary frame counter, for tests,
/// benchmarks and smoke runs of the encoders.

#include "tptdg/render/image.hpp"

namespace tptdg::render {

/// Bits of the frame counter: indices 0 to 2^k_test_pattern_bits - 1 are distinguishable.
inline constexpr int k_test_pattern_bits = 16;

/// Draws frame `index` of `count` into `frame` (any size of at least 64x48 px), overwriting every
/// pixel; the same arguments give the same pixels. Throws tptdg::Error if the frame is smaller.
void draw_test_pattern(Image& frame, int index, int count);

/// The frame index encoded in the counter drawn by draw_test_pattern, read back from a possibly
/// lossy copy (MP4, GIF), or -1 if the counter is unreadable.
int read_test_pattern_index(const Image& frame);

}  // namespace tptdg::render
