#include "tptdg/grid/compare.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <thread>

#include "tptdg/barrier_curve.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/grid/compute_grid.hpp"
#include "tptdg/grid/parallel_states.hpp"

namespace tptdg::grid {
namespace {

// Points on the barrier curve sampled for the zero-level error (as `barrier --points`' default).
constexpr int k_curve_samples = 400;

std::string shape_text(const std::vector<std::uint64_t>& shape) {
  std::string out = "(";
  for (std::size_t a = 0; a < shape.size(); ++a) out += (a ? ", " : "") + std::to_string(shape[a]);
  return out + (shape.size() == 1 ? ",)" : ")");
}

double step(const Lattice& l, std::size_t axis) {
  return (l.box[axis % 2 + 2] - l.box[axis % 2]) / static_cast<double>(l.shape[axis] - 1);
}

std::vector<std::uint64_t> index_of(const Lattice& l, std::uint64_t flat) {
  std::vector<std::uint64_t> index(l.shape.size());
  for (std::size_t a = l.shape.size(); a-- > 0;) {
    index[a] = flat % l.shape[a];
    flat /= l.shape[a];
  }
  return index;
}

bool names_wrong_winner(double value, double barrier_value, Sign sign) {
  if (std::isnan(value)) return true;
  const bool tool_says_pursuer = sign == Sign::pursuer_positive ? value > 0.0 : value < 0.0;
  return tool_says_pursuer != (barrier_value > 0.0);
}

// Histogram bin of a distance in cells: [0, 1) is 0, [2^(k-1), 2^k) is k.
std::size_t bin_of(double cells) {
  if (cells < 1.0) return 0;
  return static_cast<std::size_t>(std::floor(std::log2(cells))) + 1;
}

// The zero level of the bilinear interpolation of w (C order [x, y], pursuer wins where w > 0) on
// an evader-plane lattice, traced by marching squares: per cell, the points where w crosses 0 on
// its edges (exact for the bilinear interpolant) joined by straight segments.
class ZeroLevel {
 public:
  ZeroLevel(const Lattice& l, std::vector<double> w) : l_(l), w_(std::move(w)), x_(l.axis_nodes(0)), y_(l.axis_nodes(1)) {}

  // Whether any cell has a segment (else every distance() would search the whole plane).
  bool empty() const {
    for (std::uint64_t i = 0; i + 1 < l_.shape[0]; ++i) {
      for (std::uint64_t j = 0; j + 1 < l_.shape[1]; ++j) {
        if (!segments(i, j).empty()) return false;
      }
    }
    return true;
  }

  // Distance from p to the nearest segment, searching rings of cells round p's cell; infinity if
  // there is no zero level.
  double distance(const Vec2& p) const {
    const auto nx = static_cast<long>(l_.shape[0] - 1), ny = static_cast<long>(l_.shape[1] - 1);
    const double hmin = std::min(step(l_, 0), step(l_, 1));
    const long ci = std::clamp(static_cast<long>(std::floor((p.x() - l_.box[0]) / step(l_, 0))), 0L, nx - 1);
    const long cj = std::clamp(static_cast<long>(std::floor((p.y() - l_.box[1]) / step(l_, 1))), 0L, ny - 1);
    double best = std::numeric_limits<double>::infinity();
    for (long r = 0; r <= std::max(nx, ny); ++r) {
      for (long i = ci - r; i <= ci + r; ++i) {
        for (long j = cj - r; j <= cj + r; ++j) {
          if (std::max(std::abs(i - ci), std::abs(j - cj)) != r || i < 0 || j < 0 || i >= nx || j >= ny) continue;
          for (const auto& [a, b] : segments(static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j))) {
            best = std::min(best, segment_distance(p, a, b));
          }
        }
      }
      // Cells of ring r + 1 are at least r whole cells away.
      if (best <= static_cast<double>(r) * hmin) break;
    }
    return best;
  }

 private:
  double w(std::uint64_t i, std::uint64_t j) const { return w_[i * l_.shape[1] + j]; }

  std::vector<std::pair<Vec2, Vec2>> segments(std::uint64_t i, std::uint64_t j) const {
    const std::array<Vec2, 4> corner{Vec2{x_[i], y_[j]}, Vec2{x_[i + 1], y_[j]}, Vec2{x_[i + 1], y_[j + 1]},
                                     Vec2{x_[i], y_[j + 1]}};
    const std::array<double, 4> v{w(i, j), w(i + 1, j), w(i + 1, j + 1), w(i, j + 1)};
    for (const double c : v) {
      if (std::isnan(c)) return {};
    }
    std::vector<Vec2> cross;  // on edges 0-1, 1-2, 2-3, 3-0 in turn
    for (int e = 0; e < 4; ++e) {
      const double a = v[static_cast<std::size_t>(e)], b = v[static_cast<std::size_t>((e + 1) % 4)];
      if ((a > 0.0) == (b > 0.0)) continue;
      const double t = a / (a - b);
      cross.push_back(corner[static_cast<std::size_t>(e)] +
                      t * (corner[static_cast<std::size_t>((e + 1) % 4)] - corner[static_cast<std::size_t>(e)]));
    }
    if (cross.size() == 2) return {{cross[0], cross[1]}};
    if (cross.size() != 4) return {};
    // A saddle: the centre's sign (the bilinear interpolant there) says which corners connect.
    const bool centre_like_first = ((v[0] + v[1] + v[2] + v[3]) / 4.0 > 0.0) == (v[0] > 0.0);
    if (centre_like_first) return {{cross[0], cross[1]}, {cross[2], cross[3]}};
    return {{cross[3], cross[0]}, {cross[1], cross[2]}};
  }

  static double segment_distance(const Vec2& p, const Vec2& a, const Vec2& b) {
    const Vec2 d = b - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * d)).norm();
  }

  Lattice l_;
  std::vector<double> w_;
  std::vector<double> x_, y_;
};

std::optional<ZeroLevelError> zero_level_error(const Target& target, const Lattice& plane, const Vec2& pursuer,
                                               double gamma, std::vector<double> w, std::string& note) {
  const ZeroLevel zero(plane, std::move(w));
  if (zero.empty()) {
    note += "the values have no zero level on the evader plane (one winner everywhere)";
    return std::nullopt;
  }
  ZeroLevelError e;
  const double cell = std::min(step(plane, 0), step(plane, 1));
  double sum = 0.0;
  for (const Vec2& p : barrier_curve(target, pursuer, gamma, k_curve_samples).points()) {
    if (p.x() < plane.box[0] || p.x() > plane.box[2] || p.y() < plane.box[1] || p.y() > plane.box[3]) continue;
    const double d = zero.distance(p);
    ++e.samples;
    sum += d;
    e.max_distance = std::max(e.max_distance, d);
  }
  if (e.samples == 0) {
    note += "the exact barrier curve does not pass through the box";
    return std::nullopt;
  }
  e.mean_distance = sum / static_cast<double>(e.samples);
  e.max_cells = e.max_distance / cell;
  e.mean_cells = e.mean_distance / cell;
  return e;
}

class ArrayReader : public GridReader {
 public:
  ArrayReader(std::vector<std::uint64_t> shape, std::span<const double> values) : values_(values) {
    shape_ = std::move(shape);
    if (size() != values.size()) throw Error("array_reader: the values do not fill the shape");
  }
  void read(std::uint64_t first, std::span<double> out) override {
    if (first > values_.size() || out.size() > values_.size() - first) throw Error("array_reader: out of range");
    std::copy_n(values_.begin() + static_cast<std::ptrdiff_t>(first), out.size(), out.begin());
  }

 private:
  std::span<const double> values_;
};

}  // namespace

const char* to_string(Sign sign) { return sign == Sign::pursuer_positive ? "pursuer-positive" : "evader-positive"; }

Sign parse_sign(const std::string& text) {
  if (text == "pursuer-positive") return Sign::pursuer_positive;
  if (text == "evader-positive") return Sign::evader_positive;
  throw Error("unknown --sign " + quote_input(text) +
              "; use pursuer-positive (value > 0: the pursuer wins) or evader-positive (value < 0: the pursuer wins)");
}

double cells_from_barrier(const CompareProblem& p, std::uint64_t flat, double b) {
  if (b == 0.0) return 0.0;  // on the barrier, whatever the gradient
  const Lattice& l = p.lattice;
  const auto index = index_of(l, flat);
  double g2 = 0.0;
  double extent = 0.0;
  std::uint64_t stride = 1;
  for (std::size_t a = l.shape.size(); a-- > 0;) {
    const auto at = [&](std::uint64_t f) { return barrier(p.target, l.state_at(f, p.pursuer), p.gamma); };
    const bool lo = index[a] > 0, hi = index[a] + 1 < l.shape[a];
    const double up = hi ? at(flat + stride) : b;
    const double down = lo ? at(flat - stride) : b;
    const double g = (up - down) / ((lo && hi) ? 2.0 : 1.0);
    g2 += g * g;
    extent = std::max(extent, static_cast<double>(l.shape[a] - 1));
    stride *= l.shape[a];
  }
  const double d = std::abs(b) / std::sqrt(g2);
  return std::isfinite(d) ? std::min(d, extent) : extent;
}

std::optional<std::uint64_t> pursuer_slice(const Lattice& l, const Vec2& at) {
  std::array<std::uint64_t, 2> node{};
  for (std::size_t a = 0; a < 2; ++a) {
    const double h = step(l, a);
    const double x = a == 0 ? at.x() : at.y();
    const double u = std::round((x - l.box[a]) / h);
    if (!(u >= 0.0 && u < static_cast<double>(l.shape[a]))) return std::nullopt;
    node[a] = static_cast<std::uint64_t>(u);
    if (!(std::abs(l.coordinate(a, node[a]) - x) <= 1e-9 * h)) return std::nullopt;
  }
  return (node[0] * l.shape[1] + node[1]) * l.shape[2] * l.shape[3];
}

Comparison compare_values(const CompareProblem& p, GridReader& values, int threads,
                          const std::function<void(std::uint64_t, double)>& on_wrong,
                          const std::function<void(std::uint64_t)>& progress) {
  const Lattice& l = p.lattice;
  validate(l);
  if (values.shape() != l.shape) {
    throw Error(p.values_name + ": the array's shape " + shape_text(values.shape()) + " does not match the lattice's " +
                shape_text(l.shape) + "; pass the --over and --shape the array was computed on");
  }
  const int count = threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
  Comparison c;
  c.nodes = l.node_count();
  const GridProblem exact{p.target, l, Quantity::barrier, p.pursuer, p.gamma};
  const auto piece_size = static_cast<std::size_t>(std::min(c.nodes, k_grid_piece));
  std::vector<double> v(piece_size), b(piece_size), cells;
  std::vector<std::uint64_t> wrong;
  std::vector<std::uint64_t> histogram;
  for (std::uint64_t first = 0; first < c.nodes;) {
    const auto n = static_cast<std::size_t>(std::min<std::uint64_t>(c.nodes - first, piece_size));
    values.read(first, std::span(v.data(), n));
    compute_values(exact, first, std::span(b.data(), n), count);
    wrong.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (names_wrong_winner(v[i], b[i], p.sign)) wrong.push_back(i);
    }
    cells.assign(wrong.size(), 0.0);
    for_each_state(wrong.size(), count, [&](std::size_t k) { cells[k] = cells_from_barrier(p, first + wrong[k], b[wrong[k]]); });
    for (std::size_t k = 0; k < wrong.size(); ++k) {
      const std::uint64_t flat = first + wrong[k];
      c.max_cells_from_barrier = std::max(c.max_cells_from_barrier, cells[k]);
      const std::size_t bin = bin_of(cells[k]);
      if (bin >= histogram.size()) histogram.resize(bin + 1, 0);
      ++histogram[bin];
      if (c.first_wrong.size() < k_listed_wrong_nodes) {
        WrongNode w{flat, index_of(l, flat), {}, v[wrong[k]], b[wrong[k]], cells[k]};
        for (std::size_t a = 0; a < w.index.size(); ++a) w.coordinates.push_back(l.coordinate(a, w.index[a]));
        c.first_wrong.push_back(std::move(w));
      }
      if (on_wrong) on_wrong(flat, b[wrong[k]]);
    }
    c.wrong += wrong.size();
    first += n;
    if (progress) progress(first);
  }
  c.wrong_share = static_cast<double>(c.wrong) / static_cast<double>(c.nodes);
  for (std::size_t k = 0; k < histogram.size(); ++k) {
    c.histogram.push_back({k == 0 ? 0.0 : std::ldexp(1.0, static_cast<int>(k) - 1), std::ldexp(1.0, static_cast<int>(k)), histogram[k]});
  }

  // The zero level on the evader plane, its values turned pursuer-positive.
  Lattice plane{Over::evader, l.box, {l.shape[0], l.shape[1]}};
  std::uint64_t first = 0;
  if (l.over == Over::state) {
    const auto slice = pursuer_slice(l, p.pursuer);
    if (!slice) {
      c.zero_level_note = "the scenario's pursuer " + format_shortest_point(p.pursuer) +
                          " is no lattice node: no evader-plane slice to measure";
      return c;
    }
    first = *slice;
    plane.shape = {l.shape[2], l.shape[3]};
    c.zero_level_note = "measured on the slice at the pursuer " + format_shortest_point(p.pursuer) + ": ";
  }
  std::vector<double> w(static_cast<std::size_t>(plane.node_count()));
  values.read(first, w);
  if (p.sign == Sign::evader_positive) {
    for (double& x : w) x = -x;
  }
  c.zero_level = zero_level_error(p.target, plane, p.pursuer, p.gamma, std::move(w), c.zero_level_note);
  if (c.zero_level && l.over == Over::state) c.zero_level_note.resize(c.zero_level_note.size() - 2);
  return c;
}

std::unique_ptr<GridReader> array_reader(std::vector<std::uint64_t> shape, std::span<const double> values) {
  return std::make_unique<ArrayReader>(std::move(shape), values);
}

}  // namespace tptdg::grid
