// Scoring value arrays against the exact barrier (src/grid/compare.cpp) and the compare command:
// known flipped nodes, the sign conventions, the distance in cells against a brute-force distance
// to the barrier curve, the zero-level error, and bad input.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "temp_dir.hpp"
#include "tptdg/barrier_curve.hpp"
#include "tptdg/error.hpp"
#include "tptdg/grid/compare.hpp"
#include "tptdg/grid/compute_grid.hpp"
#include "tptdg/grid/grid_writer.hpp"

using namespace tptdg;
using namespace tptdg::grid;
namespace fs = std::filesystem;

namespace {

// examples/circle.yaml: the unit disc, pursuer (0, -2), vP = 1, vE = 0.6.
const auto k_disc = make_circle_target({0, 0}, 1.0);
constexpr double k_gamma = 0.6;
const Vec2 k_pursuer{0, -2};
const Lattice k_plane{Over::evader, {-3.0, -2.5, 4.0, 3.5}, {36, 31}};

std::vector<double> exact_barrier(const Lattice& l, const Vec2& pursuer = k_pursuer) {
  std::vector<double> b(static_cast<std::size_t>(l.node_count()));
  compute_values({*k_disc, l, Quantity::barrier, pursuer, k_gamma}, 0, b);
  return b;
}

CompareProblem problem(const Lattice& l, const Vec2& pursuer = k_pursuer, Sign sign = Sign::pursuer_positive) {
  return {*k_disc, l, pursuer, k_gamma, sign, "the values"};
}

Comparison compare(const Lattice& l, const std::vector<double>& values, Sign sign = Sign::pursuer_positive,
                   std::vector<std::uint64_t>* wrong = nullptr) {
  const auto reader = array_reader(l.shape, values);
  return compare_values(problem(l, k_pursuer, sign), *reader, 2,
                        [&](std::uint64_t flat, double) { if (wrong) wrong->push_back(flat); });
}

// Every 7th node, and those at the box's corners: a known set with nodes of both winners.
std::vector<std::uint64_t> flipped_set(std::uint64_t n) {
  std::vector<std::uint64_t> out;
  for (std::uint64_t i = 0; i < n; i += 7) out.push_back(i);
  if (out.back() != n - 1) out.push_back(n - 1);
  return out;
}

std::vector<double> flipped(std::vector<double> b, const std::vector<std::uint64_t>& nodes) {
  for (const auto i : nodes) b[i] = b[i] > 0.0 ? -b[i] : 1.0 - b[i];  // B <= 0 becomes > 0
  return b;
}

// The distance in cells of `p` to the barrier curve, brute force over many curve points.
double cells_to_curve(const Lattice& l, const Vec2& p, const std::vector<Vec2>& curve) {
  const double hx = (l.box[2] - l.box[0]) / static_cast<double>(l.shape[0] - 1);
  const double hy = (l.box[3] - l.box[1]) / static_cast<double>(l.shape[1] - 1);
  double best = 1e300;
  for (const Vec2& q : curve) best = std::min(best, std::hypot((q.x() - p.x()) / hx, (q.y() - p.y()) / hy));
  return best;
}

}  // namespace

TEST_SUITE("compare") {
  TEST_CASE("compare_values: the exact barrier has no wrong node, flipped nodes are exactly those reported") {
    const auto b = exact_barrier(k_plane);
    const Comparison exact = compare(k_plane, b);
    CHECK(exact.nodes == k_plane.node_count());
    CHECK(exact.wrong == 0);
    CHECK(exact.wrong_share == 0.0);
    CHECK(exact.first_wrong.empty());
    CHECK(exact.histogram.empty());
    CHECK(exact.max_cells_from_barrier == 0.0);

    const auto set = flipped_set(k_plane.node_count());
    std::vector<std::uint64_t> reported;
    const Comparison c = compare(k_plane, flipped(b, set), Sign::pursuer_positive, &reported);
    CHECK(c.wrong == set.size());
    CHECK(c.wrong_share == doctest::Approx(static_cast<double>(set.size()) / static_cast<double>(k_plane.node_count())));
    CHECK(reported == set);
    REQUIRE(c.first_wrong.size() == std::min(set.size(), k_listed_wrong_nodes));
    std::uint64_t in_bins = 0;
    for (const auto& bin : c.histogram) in_bins += bin.count;
    CHECK(in_bins == c.wrong);
    for (std::size_t k = 0; k < c.first_wrong.size(); ++k) {
      const WrongNode& w = c.first_wrong[k];
      CHECK(w.flat == set[k]);
      CHECK(w.index == std::vector<std::uint64_t>{set[k] / 31, set[k] % 31});
      CHECK(w.coordinates == std::vector<double>{k_plane.coordinate(0, w.index[0]), k_plane.coordinate(1, w.index[1])});
      CHECK(w.barrier == b[set[k]]);
      CHECK(w.cells_from_barrier <= c.max_cells_from_barrier);
    }
  }

  TEST_CASE("compare_values: --sign evader-positive reads the negated array as the same, unnegated, every B != 0 is wrong") {
    const auto b = exact_barrier(k_plane);
    const auto set = flipped_set(k_plane.node_count());
    auto negated = flipped(b, set);
    for (double& v : negated) v = -v;
    const Comparison c = compare(k_plane, negated, Sign::evader_positive);
    CHECK(c.wrong == set.size());
    REQUIRE(c.zero_level);
    CHECK(c.zero_level->max_cells == doctest::Approx(compare(k_plane, flipped(b, set)).zero_level->max_cells));
    const auto nonzero = static_cast<std::uint64_t>(std::count_if(b.begin(), b.end(), [](double v) { return v != 0.0; }));
    CHECK(compare(k_plane, b, Sign::evader_positive).wrong == nonzero);
    CHECK(parse_sign("evader-positive") == Sign::evader_positive);
    CHECK_THROWS_WITH_AS(parse_sign("negative"), doctest::Contains("unknown --sign"), Error);
  }

  TEST_CASE("compare_values: NaN names no winner and is wrong") {
    auto b = exact_barrier(k_plane);
    b[5] = std::nan("");
    const Comparison c = compare(k_plane, b);
    CHECK(c.wrong == 1);
    REQUIRE(c.first_wrong.size() == 1);
    CHECK(c.first_wrong[0].flat == 5);
  }

  TEST_CASE("cells_from_barrier: near the barrier, the brute-force distance to the curve in cells") {
    const auto b = exact_barrier(k_plane);
    const auto curve = barrier_curve(*k_disc, k_pursuer, k_gamma, 20000).points();
    const CompareProblem p = problem(k_plane);
    int checked = 0;
    for (std::uint64_t f = 0; f < k_plane.node_count(); ++f) {
      const double truth = cells_to_curve(k_plane, k_plane.state_at(f, k_pursuer).evader, curve);
      const Vec2 e = k_plane.state_at(f, k_pursuer).evader;
      // B = max(|C| - 1, 0) - R is smooth but at xE = xP (R's cone) and where the Apollonius centre
      // C enters the disc (B = -R inside): no first-order estimate holds across those, so nodes whose
      // difference stencil (C moves 0.2 / (1 - gamma^2) per cell) reaches the disc are left out.
      const double g2 = k_gamma * k_gamma;
      const Vec2 centre = (e - g2 * k_pursuer) / (1 - g2);
      if (truth > 3.0 || (e - k_pursuer).norm() < 0.8 || centre.norm() <= 1.0 + 0.2 / (1 - g2)) continue;
      CAPTURE(e.x());
      CAPTURE(e.y());
      // First order in the cell: exact to within the curve's bending over three cells.
      CHECK(cells_from_barrier(p, f, b[f]) == doctest::Approx(truth).epsilon(0.15).scale(0.05));
      ++checked;
    }
    CHECK(checked > 50);
    CHECK(cells_from_barrier(p, 0, 0.0) == 0.0);  // a node on the barrier
  }

  TEST_CASE("compare_values: the zero level of the exact barrier is within a small part of a cell, a shift moves it") {
    const auto b = exact_barrier(k_plane);
    const Comparison exact = compare(k_plane, b);
    REQUIRE(exact.zero_level);
    CHECK(exact.zero_level->samples > 100);
    CHECK(exact.zero_level->max_cells < 0.1);
    CHECK(exact.zero_level->mean_cells <= exact.zero_level->max_cells);
    const double cell = (k_plane.box[3] - k_plane.box[1]) / 30.0;  // the smaller side
    CHECK(exact.zero_level->max_distance == doctest::Approx(exact.zero_level->max_cells * cell));
    // Near the barrier B = |C| - 1 - R with C = (xE - g^2 xP) / (1 - g^2), R = g |xE - xP| / (1 - g^2):
    // |grad B| lies in [1 / (1 + g), 1 / (1 - g)], so a shift of B by s moves the level by s (1 - g) to s (1 + g).
    auto shifted = b;
    for (double& v : shifted) v += 0.1;
    const Comparison s = compare(k_plane, shifted);
    REQUIRE(s.zero_level);
    CHECK(s.zero_level->mean_distance > 0.1 * (1 - k_gamma) - exact.zero_level->max_distance);
    CHECK(s.zero_level->max_distance < 0.1 * (1 + k_gamma) + exact.zero_level->max_distance);
    CHECK(s.zero_level->mean_cells > 10 * exact.zero_level->mean_cells);
    // One winner everywhere: no zero level.
    std::vector<double> all(b.size(), 1.0);
    const Comparison none = compare(k_plane, all);
    CHECK_FALSE(none.zero_level);
    CHECK(none.zero_level_note.find("no zero level") != std::string::npos);
  }

  TEST_CASE("compare_values: --over state scores all nodes and measures the zero level on the pursuer's slice") {
    const Lattice state{Over::state, {-3.0, -3.0, 3.0, 3.0}, {7, 7, 25, 25}};
    const auto b = exact_barrier(state);
    REQUIRE(pursuer_slice(state, k_pursuer) == std::optional<std::uint64_t>((3 * 7 + 1) * 625));
    CHECK_FALSE(pursuer_slice(state, {0.5, -2}));
    const auto set = flipped_set(state.node_count());
    const auto values = flipped(b, set);
    const Comparison c = compare(state, values);
    CHECK(c.wrong == set.size());
    REQUIRE(c.zero_level);
    CHECK(c.zero_level_note.find("slice at the pursuer") != std::string::npos);
    // The same as the evader plane of that slice.
    const Lattice plane{Over::evader, state.box, {25, 25}};
    const auto slice_b = exact_barrier(plane);
    CHECK(std::equal(slice_b.begin(), slice_b.end(), b.begin() + (3 * 7 + 1) * 625));
    const std::vector<double> slice(values.begin() + (3 * 7 + 1) * 625, values.begin() + (3 * 7 + 2) * 625);
    CHECK(c.zero_level->max_distance == compare(plane, slice).zero_level->max_distance);
    const auto reader = array_reader(state.shape, b);
    const Comparison off = compare_values(problem(state, {0.5, -2}), *reader, 1);
    CHECK_FALSE(off.zero_level);
    CHECK(off.zero_level_note.find("no lattice node") != std::string::npos);
  }

  TEST_CASE("compare_values: an array of another shape is refused, naming both shapes") {
    const std::vector<double> v(36 * 30, 1.0);
    const auto reader = array_reader({36, 30}, v);
    CHECK_THROWS_WITH_AS(compare_values(problem(k_plane), *reader, 1),
                         doctest::Contains("shape (36, 30) does not match the lattice's (36, 31)"), Error);
  }

  const std::string k_circle = std::string(TPTDG_SOURCE_DIR) + "/examples/circle.yaml";

  TEST_CASE("compare command: JSON reports the flipped nodes of a file, -o draws them") {
    TempDir dir("compare-cli");
    const auto set = flipped_set(k_plane.node_count());
    const auto values = flipped(exact_barrier(k_plane), set);
    {
      const auto w = open_grid_writer(dir / "v.h5", GridFormat::h5, {k_plane, Quantity::barrier, "{}", std::nullopt});
      w->write(values);
      w->finish();
    }
    const CliResult r = run_cli({"compare", k_circle, "--values", dir / "v.h5", "--box", "-3,-2.5,4,3.5", "--shape",
                                 "36,31", "--format", "json", "-o", dir / "c.png"});
    CAPTURE(r.err);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.out);
    CHECK(j["command"] == "compare");
    CHECK(j["wrong_nodes"] == set.size());
    CHECK(j["wrong_share"].get<double>() == doctest::Approx(static_cast<double>(set.size()) / 1116.0));
    CHECK(j["first_wrong_nodes"].size() == std::min(set.size(), k_listed_wrong_nodes));
    CHECK(j["first_wrong_nodes"][1]["index"].get<std::vector<int>>() == std::vector<int>{0, 7});
    CHECK(j["lattice"]["shape"].get<std::vector<int>>() == std::vector<int>{36, 31});
    CHECK(j["zero_level_error"]["max_cells"].get<double>() > 0.0);
    CHECK(fs::file_size(dir / "c.png") > 1000);
    const CliResult text = run_cli({"compare", k_circle, "--values", dir / "v.h5", "--box", "-3,-2.5,4,3.5", "--shape", "36,31"});
    REQUIRE(text.status == 0);
    CHECK(text.out.find(std::to_string(set.size()) + " nodes, share") != std::string::npos);
    CHECK(text.out.find("zero level from barrier") != std::string::npos);
  }

  TEST_CASE("compare command: bad input is one line, exit 2, and nothing written") {
    TempDir dir("compare-bad");
    {
      const auto w = open_grid_writer(dir / "v.npy", GridFormat::npy, {k_plane, Quantity::barrier, "{}", std::nullopt});
      w->write(exact_barrier(k_plane));
      w->finish();
    }
    { std::ofstream(dir / "t.npy") << read_file(dir / "v.npy").substr(0, 500); }
    const auto bad = [&](std::vector<std::string> args, const std::string& message) {
      args.insert(args.begin(), {"compare", k_circle});
      args.insert(args.end(), {"-o", dir / "c.svg"});
      check_bad_input(args, message);
      CHECK_FALSE(fs::exists(dir / "c.svg"));
    };
    bad({"--values", dir / "v.npy", "--box", "-3,-2.5,4,3.5", "--shape", "31,36"}, "does not match the lattice's (31, 36)");
    bad({"--values", dir / "t.npy", "--box", "-3,-2.5,4,3.5", "--shape", "36,31"}, "t.npy");
    bad({"--values", dir / "v.npy", "--box", "4,-2.5,-3,3.5", "--shape", "36,31"}, "XMIN < XMAX");
    bad({"--values", dir / "v.npy", "--box", "-3,-2.5,4,3.5", "--shape", "36,x"}, "--shape");
    bad({"--values", dir / "v.npy", "--box", "-3,-2.5,4,3.5", "--shape", "36,1"}, "at least 2");
    bad({"--values", dir / "v.npy", "--box", "-3,-2.5,4,3.5", "--shape", "36,31", "--sign", "up"}, "unknown --sign");
    bad({"--values", dir / "missing.npy", "--box", "-3,-2.5,4,3.5", "--shape", "36,31"}, "no such file");
    bad({"--box", "-3,-2.5,4,3.5", "--shape", "36,31"}, "no --values");
    bad({"--values", dir / "v.npy", "--over", "state", "--box", "-3,-3,3,3", "--shape", "6,6,6,6"}, "no lattice node");
    check_bad_input({"compare", k_circle, "--values", dir / "v.npy", "--box", "-3,-2.5,4,3.5", "--shape", "36,31", "-o",
                     dir / "c.mp4"}, "mp4");
    CHECK_FALSE(fs::exists(dir / "c.mp4"));
  }
}
