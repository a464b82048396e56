#include "tptdg/grid/lattice.hpp"

#include <cmath>
#include <limits>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"
#include "tptdg/parse.hpp"

namespace tptdg::grid {
namespace {

// The comma-separated fields of a flag's value.
std::vector<std::string> fields(const std::string& text) {
  std::vector<std::string> out(1);
  for (const char c : text) {
    if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

constexpr std::uint64_t k_max_nodes = std::uint64_t{1} << 62;

}  // namespace

const char* to_string(Over over) { return over == Over::evader ? "evader" : "state"; }

Over parse_over(const std::string& text) {
  if (text == "evader") return Over::evader;
  if (text == "state") return Over::state;
  throw Error("unknown --over " + quote_input(text) + "; use evader (the pursuer fixed) or state (both players)");
}

std::uint64_t Lattice::node_count() const {
  std::uint64_t n = 1;
  for (const auto s : shape) n *= s;
  return n;
}

double Lattice::coordinate(std::size_t axis, std::uint64_t i) const {
  const double lo = box[axis % 2];
  const double hi = box[axis % 2 + 2];
  const std::uint64_t n = shape[axis];
  if (i + 1 == n) return hi;
  const double step = (hi - lo) / static_cast<double>(n - 1);
  return static_cast<double>(i) * step + lo;
}

std::vector<double> Lattice::axis_nodes(std::size_t axis) const {
  std::vector<double> out(shape[axis]);
  for (std::uint64_t i = 0; i < shape[axis]; ++i) out[i] = coordinate(axis, i);
  return out;
}

std::vector<std::string> Lattice::axis_names() const {
  if (over == Over::evader) return {"x", "y"};
  return {"xP", "yP", "xE", "yE"};
}

GameState Lattice::state_at(std::uint64_t flat, const Vec2& pursuer) const {
  std::array<std::uint64_t, 4> index{};
  for (std::size_t a = shape.size(); a-- > 0;) {
    index[a] = flat % shape[a];
    flat /= shape[a];
  }
  if (over == Over::evader) return {pursuer, {coordinate(0, index[0]), coordinate(1, index[1])}};
  return {{coordinate(0, index[0]), coordinate(1, index[1])}, {coordinate(2, index[2]), coordinate(3, index[3])}};
}

void validate(const Lattice& l) {
  const auto& b = l.box;
  for (const double v : b) {
    if (!limits::within(limits::coordinate, std::abs(v))) {
      throw Error("--box " + format_shortest(v) + ": every bound must be finite and at most " +
                  limits::format_value(limits::coordinate) + " in absolute value");
    }
  }
  if (!(b[0] < b[2]) || !(b[1] < b[3])) {
    throw Error("--box " + format_shortest(b[0]) + "," + format_shortest(b[1]) + "," + format_shortest(b[2]) + "," +
                format_shortest(b[3]) + ": needs XMIN < XMAX and YMIN < YMAX (XMIN,YMIN,XMAX,YMAX)");
  }
  const std::size_t axes = l.over == Over::evader ? 2 : 4;
  if (l.shape.size() != axes) {
    throw Error("--shape has " + std::to_string(l.shape.size()) + " axes; --over " + to_string(l.over) + " needs " +
                (axes == 2 ? "2 (NX,NY)" : "4 (NXP,NYP,NXE,NYE)"));
  }
  std::uint64_t n = 1;
  for (const auto s : l.shape) {
    if (s < 2) throw Error("--shape: every axis needs at least 2 nodes (both ends of the box), got " + std::to_string(s));
    if (n > k_max_nodes / s) {
      throw Error("--shape: the node count overflows (over 2^62 nodes); use fewer nodes per axis");
    }
    n *= s;
  }
}

Box parse_box(const std::string& text) {
  const auto f = fields(text);
  if (f.size() != 4) throw Error("--box " + quote_input(text) + ": expected XMIN,YMIN,XMAX,YMAX (four numbers)");
  Box b{};
  for (std::size_t i = 0; i < 4; ++i) b[i] = parse_number_argument(f[i], "--box");
  return b;
}

std::vector<std::uint64_t> parse_shape(const std::string& text) {
  std::vector<std::uint64_t> shape;
  for (const auto& f : fields(text)) {
    const double v = parse_number_argument(f, "--shape");
    if (!(v >= 2 && v == std::floor(v) && v < 0x1p62)) {
      throw Error("--shape " + quote_input(text) + ": every axis is a whole number of nodes, at least 2");
    }
    shape.push_back(static_cast<std::uint64_t>(v));
  }
  return shape;
}

std::pair<std::uint64_t, std::uint64_t> shard_range(std::uint64_t nodes, int index, int count) {
  // floor(nodes * k / count) without the product, which may not fit in 64 bits.
  const auto c = static_cast<std::uint64_t>(count);
  const auto at = [&](int k) {
    const auto kk = static_cast<std::uint64_t>(k);
    return nodes / c * kk + nodes % c * kk / c;
  };
  return {at(index), at(index + 1)};
}

}  // namespace tptdg::grid
