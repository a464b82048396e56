// Value grids (src/grid/): lattices, shards, metadata, the readers and writers of every format,
// the computed values against the closed form and one-by-one solves, and the grid command.
#include <doctest/doctest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "temp_dir.hpp"
#include "test_support.hpp"
#include "tptdg/apollonius.hpp"
#include "tptdg/error.hpp"
#include "tptdg/grid/compute_grid.hpp"
#include "tptdg/grid/grid_metadata.hpp"
#include "tptdg/grid/grid_reader.hpp"
#include "tptdg/grid/grid_writer.hpp"
#include "tptdg/grid/lattice.hpp"
#include "tptdg/grid/shard_merge.hpp"

using namespace tptdg;
using namespace tptdg::grid;
namespace fs = std::filesystem;

namespace {

Lattice evader_lattice() { return {Over::evader, {-3.0, -2.5, 4.0, 3.0}, {7, 5}}; }
Lattice state_lattice() { return {Over::state, {-3.0, -3.0, 3.0, 3.0}, {3, 4, 5, 6}}; }

GridMetadata metadata_of(const Lattice& l, Quantity q = Quantity::barrier) {
  return {l, q, R"({"target":{"circle":{"center":[0,0],"radius":1}}})", std::nullopt};
}

// Values that differ at every node and are exact in float64.
std::vector<double> ramp(std::uint64_t n) {
  std::vector<double> v(n);
  for (std::uint64_t i = 0; i < n; ++i) v[i] = static_cast<double>(i) * 0.25 - 3.0;
  return v;
}

// Writes `values` for `m` to `path`, in pieces of `piece` values.
void write_grid(const std::string& path, const GridMetadata& m, const std::vector<double>& values, std::size_t piece) {
  const auto w = open_grid_writer(path, grid_format_of(path, "-o"), m);
  for (std::size_t at = 0; at < values.size(); at += piece) {
    w->write(std::span<const double>(values).subspan(at, std::min(piece, values.size() - at)));
  }
  w->finish();
  if (grid_format_of(path, "-o") == GridFormat::npy) {
    std::ofstream(npy_sidecar_path(path)) << to_json(m);
  }
}

void write_bytes(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

// The closed form of the circle's barrier (Garcia et al.): B = |C - c| - rho - R, with the
// distance to the disc 0 for C inside it.
double circle_barrier(const Vec2& centre, double rho, const GameState& s, double gamma) {
  const ApolloniusCircle a = apollonius_circle(s.pursuer, s.evader, gamma);
  return std::max((a.center - centre).norm() - rho, 0.0) - a.radius;
}

}  // namespace

TEST_SUITE("grid") {
  TEST_CASE("Lattice: nodes are NumPy's linspace, both ends exact, and flat indices are C order") {
    const Lattice l = evader_lattice();
    validate(l);
    CHECK(l.node_count() == 35);
    const auto x = l.axis_nodes(0);
    REQUIRE(x.size() == 7);
    CHECK(x.front() == -3.0);
    CHECK(x.back() == 4.0);
    // linspace: min + i * ((max - min) / (N - 1)) below the last node
    CHECK(x[3] == 3.0 * (7.0 / 6.0) + -3.0);
    CHECK(l.axis_nodes(1)[4] == 3.0);
    const GameState s = l.state_at(2 * 5 + 3, {1.0, 2.0});
    CHECK(s.pursuer == Vec2(1.0, 2.0));
    CHECK(s.evader == Vec2(x[2], l.coordinate(1, 3)));
    const Lattice f = state_lattice();
    const GameState t = f.state_at(((1 * 4 + 2) * 5 + 3) * 6 + 4, {9.0, 9.0});
    CHECK(t.pursuer == Vec2(f.coordinate(0, 1), f.coordinate(1, 2)));
    CHECK(t.evader == Vec2(f.coordinate(2, 3), f.coordinate(3, 4)));
    CHECK(f.axis_names() == std::vector<std::string>{"xP", "yP", "xE", "yE"});
  }

  TEST_CASE("validate: a box with min >= max, a wrong axis count or an overflowing shape is refused") {
    CHECK(error_of([] { validate({Over::evader, {1, 0, 1, 1}, {3, 3}}); }).find("XMIN < XMAX") != std::string::npos);
    CHECK(error_of([] { validate({Over::evader, {0, 2, 1, 1}, {3, 3}}); }).find("YMIN < YMAX") != std::string::npos);
    CHECK(error_of([] { validate({Over::evader, {0, 0, 1, 1}, {3, 3, 3, 3}}); }).find("--over evader needs 2") != std::string::npos);
    CHECK(error_of([] { validate({Over::state, {0, 0, 1, 1}, {3, 3}}); }).find("--over state needs 4") != std::string::npos);
    CHECK(error_of([] { validate({Over::state, {0, 0, 1, 1}, {1u << 20, 1u << 20, 1u << 20, 1u << 20}}); })
              .find("overflows") != std::string::npos);
    CHECK(error_of([] { validate({Over::evader, {0, 0, 1e300, 1}, {3, 3}}); }).find("--box") != std::string::npos);
    CHECK(error_of([] { parse_shape("3,1"); }).find("at least 2") != std::string::npos);
    CHECK(error_of([] { parse_shape("3,2.5"); }).find("whole number") != std::string::npos);
    CHECK(error_of([] { parse_box("0,0,1"); }).find("four numbers") != std::string::npos);
    CHECK(parse_box("-1,-2,3,4.5") == Box{-1, -2, 3, 4.5});
    CHECK(parse_shape("49,49,49,49") == std::vector<std::uint64_t>{49, 49, 49, 49});
  }

  TEST_CASE("shard_range: the shards in order cover the nodes once, sizes differing by at most one") {
    for (const std::uint64_t nodes : {std::uint64_t{1}, std::uint64_t{7}, std::uint64_t{1000003}, std::uint64_t{1} << 61}) {
      for (const int count : {1, 2, 3, 7, 1000}) {
        std::uint64_t next = 0, lo = nodes, hi = 0;
        for (int k = 0; k < count; ++k) {
          const auto [first, end] = shard_range(nodes, k, count);
          CHECK(first == next);
          lo = std::min(lo, end - first);
          hi = std::max(hi, end - first);
          next = end;
        }
        CHECK(next == nodes);
        CHECK(hi - lo <= 1);
      }
    }
  }

  TEST_CASE("metadata: to_json and metadata_from_json round-trip, other JSON is refused") {
    GridMetadata m = metadata_of(state_lattice(), Quantity::winner);
    CHECK(metadata_from_json(to_json(m), "m") == m);
    const auto [first, end] = shard_range(m.lattice.node_count(), 1, 3);
    m.shard = Shard{1, 3, first, end};
    CHECK(metadata_from_json(to_json(m), "m") == m);
    CHECK(array_shape(m) == std::vector<std::uint64_t>{end - first});
    CHECK(error_of([] { metadata_from_json("[1]", "f"); }).rfind("f: ", 0) == 0);
    CHECK(error_of([] { metadata_from_json(R"({"format":"tptdg-grid","version":1})", "f"); }).find("missing") != std::string::npos);
    m.shard->end += 1;
    CHECK(error_of([&] { metadata_from_json(to_json(m), "f"); }).find("shard") != std::string::npos);
  }

  TEST_CASE("readers: every format reads back what its writer wrote, with the metadata, from any pieces") {
    TempDir dir("grid-formats");
    for (const Lattice& l : {evader_lattice(), state_lattice()}) {
      const GridMetadata m = metadata_of(l, Quantity::value);
      std::vector<double> values = ramp(l.node_count());
      values[3] = std::numeric_limits<double>::quiet_NaN();
      for (const char* ext : {".npy", ".h5", ".mat"}) {
        CAPTURE(ext);
        const std::string a = dir / (std::string("a") + ext), b = dir / (std::string("b") + ext);
        write_grid(a, m, values, 4);
        write_grid(b, m, values, 1000);
        CHECK(read_file(a) == read_file(b));  // the same bytes whatever the pieces
        const GridArray g = read_grid(a);
        CHECK(g.shape == l.shape);
        REQUIRE(g.values.size() == values.size());
        CHECK(std::isnan(g.values[3]));
        for (std::size_t i = 0; i < values.size(); ++i) {
          if (i != 3) CHECK(g.values[i] == values[i]);
        }
        REQUIRE(g.metadata);
        CHECK(*g.metadata == m);
        // A piece from the middle.
        const auto reader = open_grid_reader(a);
        std::vector<double> piece(9);
        reader->read(11, piece);
        CHECK(piece == std::vector<double>(values.begin() + 11, values.begin() + 20));
        CHECK(error_of([&] { reader->read(values.size() - 2, piece); }).find("past the end") != std::string::npos);
      }
    }
  }

  TEST_CASE("writers: a shard is a 1-D array with its K/N, the CSV has one row per node") {
    TempDir dir("grid-shard");
    GridMetadata m = metadata_of(evader_lattice());
    const auto [first, end] = shard_range(35, 1, 2);
    m.shard = Shard{1, 2, first, end};
    const std::vector<double> values = ramp(end - first);
    for (const char* ext : {".npy", ".h5", ".mat"}) {
      const std::string path = dir / (std::string("s") + ext);
      write_grid(path, m, values, 5);
      const GridArray g = read_grid(path);
      CHECK(g.shape == std::vector<std::uint64_t>{end - first});
      CHECK(g.values == values);
      REQUIRE(g.metadata);
      CHECK(g.metadata->shard == m.shard);
    }
    m.shard.reset();
    write_grid(dir / "g.csv", m, ramp(35), 6);
    const std::string csv = read_file(dir / "g.csv");
    CHECK(csv.rfind("x,y,barrier\n-3,-2.5,-3\n-3,-1.125,-2.75\n", 0) == 0);
    CHECK(std::count(csv.begin(), csv.end(), '\n') == 36);
    CHECK(csv.find("\n4,3,5.5\n") != std::string::npos);  // the last node
  }

  TEST_CASE("open_shards and copy_shards: the shards of one run, in any order, give the whole grid") {
    TempDir dir("grid-merge");
    const GridMetadata whole = metadata_of(state_lattice(), Quantity::winner);
    const std::vector<double> values = ramp(whole.lattice.node_count());
    std::vector<std::string> paths;
    const char* formats[] = {".h5", ".npy", ".mat", ".h5"};
    for (int k = 0; k < 4; ++k) {
      GridMetadata m = whole;
      const auto [first, end] = shard_range(whole.lattice.node_count(), k, 4);
      m.shard = Shard{k, 4, first, end};
      paths.push_back(dir / ("s" + std::to_string(k) + formats[k]));
      write_grid(paths.back(), m, std::vector<double>(values.begin() + static_cast<std::ptrdiff_t>(first),
                                                      values.begin() + static_cast<std::ptrdiff_t>(end)), 50);
    }
    ShardSet set = open_shards({paths[2], paths[0], paths[3], paths[1]});
    CHECK(set.whole == whole);
    write_grid(dir / "whole.npy", whole, values, 1000);
    {
      const auto w = open_grid_writer(dir / "merged.npy", GridFormat::npy, set.whole);
      copy_shards(set, *w);
      w->finish();
    }
    CHECK(read_file(dir / "merged.npy") == read_file(dir / "whole.npy"));
    CHECK(error_of([&] { open_shards({paths[0], paths[1], paths[3]}); }) == "shards missing: 3/4; pass every shard of the run");
    CHECK(error_of([&] { open_shards({paths[0], paths[0]}); }).find("given twice") != std::string::npos);
    CHECK(error_of([&] { open_shards({paths[0], dir / "whole.npy"}); }).find("is not a shard") != std::string::npos);
    GridMetadata other = whole;
    other.quantity = Quantity::barrier;
    other.shard = Shard{1, 4, 0, 0};
    std::tie(other.shard->first, other.shard->end) = shard_range(whole.lattice.node_count(), 1, 4);
    write_grid(dir / "other.h5", other, std::vector<double>(other.shard->end - other.shard->first), 50);
    CHECK(error_of([&] { open_shards({paths[0], dir / "other.h5"}); }).find("another grid") != std::string::npos);
  }

  TEST_CASE("readers: corrupt, truncated or foreign files are one-line errors naming the file") {
    TempDir dir("grid-corrupt");
    const GridMetadata m = metadata_of(evader_lattice());
    for (const char* ext : {".npy", ".h5", ".mat"}) {
      CAPTURE(ext);
      const std::string good = dir / (std::string("good") + ext);
      write_grid(good, m, ramp(35), 35);
      const std::string bytes = read_file(good);
      const std::string bad = dir / (std::string("bad") + ext);
      for (const std::size_t keep : {std::size_t{0}, std::size_t{5}, std::size_t{100}, bytes.size() / 2, bytes.size() - 8}) {
        CAPTURE(keep);
        write_bytes(bad, bytes.substr(0, keep));
        const std::string e = error_of([&] { read_grid(bad); });
        CHECK(e.find("bad") != std::string::npos);
        CHECK(e.find('\n') == std::string::npos);
      }
      write_bytes(bad, std::string(bytes.size(), 'x'));
      CHECK(error_of([&] { read_grid(bad); }).find("bad") != std::string::npos);
    }
    // A .npy whose header promises more data than it holds; one of an unsupported dtype.
    std::string npy = read_file(dir / "good.npy");
    const auto at = npy.find("(7, 5)");
    REQUIRE(at != std::string::npos);
    write_bytes(dir / "big.npy", npy.substr(0, at) + "(9, 9)" + npy.substr(at + 6));
    CHECK(error_of([&] { read_grid(dir / "big.npy"); }).find("truncated") != std::string::npos);
    write_bytes(dir / "c16.npy", npy.replace(npy.find("<f8"), 3, "<c8"));
    CHECK(error_of([&] { read_grid(dir / "c16.npy"); }).find("dtype") != std::string::npos);
    CHECK(error_of([&] { read_grid(dir / "none.h5"); }).find("no such file") != std::string::npos);
    CHECK(error_of([&] { read_grid(dir / "x.csv"); }).find("unknown grid format") != std::string::npos);
    // A sidecar that does not match the array.
    std::ofstream(npy_sidecar_path(dir / "good.npy")) << to_json(metadata_of(state_lattice()));
    CHECK(error_of([&] { read_grid(dir / "good.npy"); }).find("does not match") != std::string::npos);
  }

  TEST_CASE("readers: a file with any one byte changed is read or refused with tptdg::Error, never a crash") {
    TempDir dir("grid-flips");
    const GridMetadata m = metadata_of(evader_lattice());
    for (const char* ext : {".npy", ".h5", ".mat"}) {
      CAPTURE(ext);
      const std::string good = dir / (std::string("good") + ext);
      write_grid(good, m, ramp(35), 35);
      const std::string bytes = read_file(good);
      const std::string bad = dir / (std::string("flip") + ext);
      int refused = 0;
      for (std::size_t at = 0; at < bytes.size(); at += 23) {
        std::string b = bytes;
        b[at] = static_cast<char>(b[at] ^ 0x5a);
        write_bytes(bad, b);
        try {
          const GridArray g = read_grid(bad);
          CHECK(g.values.size() <= bytes.size());
        } catch (const Error& e) {
          ++refused;
          CHECK(std::string(e.what()).find('\n') == std::string::npos);
        }
      }
      CHECK(refused > 0);
    }
  }

  TEST_CASE("compute_values: the barrier and winner of a circle are the closed form, the value is signed") {
    const auto target = make_circle_target({0.5, -0.25}, 1.0);
    const Lattice l = state_lattice();
    const double gamma = 0.6;
    for (const Quantity q : {Quantity::barrier, Quantity::winner, Quantity::value}) {
      std::vector<double> one(l.node_count()), two(l.node_count());
      const GridProblem p{*target, l, q, {}, gamma};
      compute_values(p, 0, one, 1);
      compute_values(p, 0, two, 2);
      CHECK(std::memcmp(one.data(), two.data(), one.size() * sizeof(double)) == 0);  // NaN too
      for (std::uint64_t i = 0; i < l.node_count(); ++i) {
        const GameState s = l.state_at(i, {});
        const double b = circle_barrier({0.5, -0.25}, 1.0, s, gamma);
        if (q == Quantity::barrier) CHECK(one[i] == doctest::Approx(b).epsilon(1e-12));
        if (q == Quantity::winner && std::abs(b) > 1e-9) CHECK(one[i] == (b > 0 ? 1.0 : -1.0));
        if (q == Quantity::value) {
          if (target->h(s.evader) <= 0.0) {
            CHECK(std::isnan(one[i]));
          } else if (std::abs(b) > 1e-9) {
            CHECK((one[i] > 0) == (b > 0));
            if (b > 0) CHECK(one[i] == doctest::Approx(b).epsilon(1e-12));
            else CHECK(one[i] == doctest::Approx(-solve_game(*target, s, {1.0, gamma}).value).epsilon(1e-6));
          }
        }
      }
    }
    std::vector<double> out(3);
    CHECK(error_of([&] { compute_values({*target, l, Quantity::barrier, {}, gamma}, l.node_count() - 2, out); })
              .find("outside the lattice") != std::string::npos);
  }

  TEST_CASE("compute_values: at equal speeds the value is NaN in the capture set, -Va in the attack set") {
    const auto target = make_circle_target({0, 0}, 1.0);
    const Lattice l{Over::evader, {-4, -4, 4, 4}, {9, 9}};
    std::vector<double> v(81), b(81);
    compute_values({*target, l, Quantity::value, {0, -2}, 1.0}, 0, v);
    compute_values({*target, l, Quantity::barrier, {0, -2}, 1.0}, 0, b);
    int attack = 0;
    for (std::size_t i = 0; i < 81; ++i) {
      const GameState s = l.state_at(i, {0, -2});
      if (b[i] > 0.0 || target->h(s.evader) <= 0.0) {
        CHECK(std::isnan(v[i]));
      } else if (b[i] < -1e-9) {
        ++attack;
        CHECK(v[i] == doctest::Approx(-solve_game(*target, s, {1.0, 1.0}).value).epsilon(1e-6));
      }
    }
    CHECK(attack > 5);
  }

  TEST_CASE("compute_grid: the pieces arrive in order and are compute_values' values") {
    const auto target = make_circle_target({0, 0}, 1.0);
    const Lattice l{Over::state, {-2, -2, 2, 2}, {17, 17, 17, 17}};  // 83521 nodes: two pieces
    const GridProblem p{*target, l, Quantity::barrier, {}, 0.5};
    std::vector<double> whole(l.node_count()), streamed;
    compute_values(p, 0, whole);
    std::vector<std::uint64_t> done;
    compute_grid(p, 0, l.node_count(), 2, [&](std::span<const double> v) { streamed.insert(streamed.end(), v.begin(), v.end()); },
                 [&](std::uint64_t n) { done.push_back(n); });
    CHECK(streamed == whole);
    CHECK(done == std::vector<std::uint64_t>{k_grid_piece, l.node_count()});
  }
}

TEST_SUITE("grid") {
  const std::string k_circle = std::string(TPTDG_SOURCE_DIR) + "/examples/circle.yaml";

  TEST_CASE("grid command: the file holds compute_values' values and the lattice, help lists the flags") {
    TempDir dir("grid-cli");
    const CliResult r = run_cli({"grid", k_circle, "--box", "-3,-2,3,2", "--shape", "9,7", "--quantity", "winner", "-o", dir / "w.h5"});
    REQUIRE(r.status == 0);
    CHECK(r.out == "wrote: " + (dir / "w.h5") + "\n");
    const GridArray g = read_grid(dir / "w.h5");
    REQUIRE(g.metadata);
    CHECK(g.metadata->lattice == Lattice{Over::evader, {-3, -2, 3, 2}, {9, 7}});
    CHECK(g.metadata->quantity == Quantity::winner);
    CHECK(g.metadata->scenario.find("\"circle\"") != std::string::npos);
    const auto target = make_circle_target({0, 0}, 1.0);
    std::vector<double> expected(63);
    compute_values({*target, g.metadata->lattice, Quantity::winner, {0, -2}, 0.6}, 0, expected);
    CHECK(g.values == expected);
    const CliResult help = run_cli({"grid", "--help"});
    CHECK(help.status == 0);
    for (const char* flag : {"--over", "--box", "--shape", "--quantity", "--shard", "--merge", "--quiet"}) {
      CHECK(help.out.find(flag) != std::string::npos);
    }
  }

  TEST_CASE("grid command: a grid of 2^23 nodes streams to the file in flat memory") {
    TempDir dir("grid-stream");
    const CliResult small = run_cli({"grid", k_circle, "--over", "state", "--box", "-3,-3,3,3", "--shape", "4,4,4,4", "-o", dir / "s.npy"});
    const CliResult big = run_cli({"grid", k_circle, "--over", "state", "--box", "-3,-3,3,3", "--shape", "64,64,64,32", "-o", dir / "b.npy"});
    REQUIRE(small.status == 0);
    REQUIRE(big.status == 0);
    CHECK(fs::file_size(dir / "b.npy") == 128 + (std::uint64_t{1} << 23) * 8);  // 64 MiB of values
    // Within 16 MiB of a 256-node run: pieces of 2^16 values, never the array.
    CHECK(big.peak_rss_kb < small.peak_rss_kb + 16 * 1024);
  }

  TEST_CASE("grid command: bad input is one line, exit 2, and nothing written") {
    TempDir dir("grid-bad");
    const std::string out = dir / "g.npy";
    const auto bad = [&](std::vector<std::string> args, const std::string& message) {
      args.insert(args.begin(), {"grid", k_circle});
      args.insert(args.end(), {"-o", out});
      check_bad_input(args, message);
      CHECK(dir.entries().empty());
    };
    bad({"--box", "-1,-1,1,1", "--shape", "5,5,5,5"}, "--over evader needs 2");
    bad({"--over", "state", "--box", "-1,-1,1,1", "--shape", "4000000,4000000,4000000,4000000"}, "overflows");
    bad({"--box", "1,-1,-1,1", "--shape", "5,5"}, "XMIN < XMAX");
    bad({"--box", "-1,-1,1", "--shape", "5,5"}, "four numbers");
    bad({"--box", "-1,-1,1,1", "--shape", "5,1"}, "at least 2");
    bad({"--box", "-1,-1,1,1", "--shape", "5,5", "--over", "both"}, "unknown --over");
    bad({"--box", "-1,-1,1,1", "--shape", "5,5", "--shard", "0/2"}, "--shard");
    bad({"--shape", "5,5"}, "no --box");
    check_bad_input({"grid", k_circle, "--box", "-1,-1,1,1", "--shape", "5,5", "-o", dir / "g.png"}, "unknown grid format");
    check_bad_input({"grid", "--merge", "-o", out}, "needs the shard files");
    CHECK(dir.entries().empty());
  }
}
