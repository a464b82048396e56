// tptdg-figure grid: a quantity (barrier, value, winner) on a lattice of states, written to a
// .npy, .h5, .mat or .csv file as it is computed; --shard K/N computes one contiguous part and
// --merge joins the parts into the file the whole run would have written.

#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "figure_build.hpp"
#include "json_output.hpp"
#include "run.hpp"
#include "scenario_options.hpp"
#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/grid/compute_grid.hpp"
#include "tptdg/grid/grid_reader.hpp"
#include "tptdg/grid/grid_writer.hpp"
#include "tptdg/grid/shard_merge.hpp"
#include "tptdg/parse.hpp"
#include "tptdg/render/atomic_output.hpp"
#include "tptdg/render/progress.hpp"

namespace tptdg::cli {
namespace {

// The output file, and for .npy its sidecar, each written to a temporary and renamed when done.
class GridOutput {
 public:
  GridOutput(const std::string& path, const grid::GridMetadata& metadata)
      : format_(grid::grid_format_of(path, "-o")), file_(path), metadata_(metadata) {
    if (format_ == grid::GridFormat::npy) sidecar_.emplace(grid::npy_sidecar_path(path));
    writer_ = grid::open_grid_writer(file_.temp_path(), format_, metadata);
  }
  grid::GridWriter& writer() { return *writer_; }
  // Completes both files; the output appears only now.
  void commit(std::ostream& out) {
    writer_->finish();
    if (sidecar_) {
      render::write_file_atomically(sidecar_->temp_path(), grid::to_json(metadata_) + "\n");
      sidecar_->commit();
    }
    file_.commit();
    out << "wrote: " << file_.final_path() << "\n";
    if (sidecar_) out << "wrote: " << sidecar_->final_path() << "\n";
  }

 private:
  grid::GridFormat format_;
  render::AtomicOutput file_;
  std::optional<render::AtomicOutput> sidecar_;
  grid::GridMetadata metadata_;
  std::unique_ptr<grid::GridWriter> writer_;
};

// The bar counts blocks of grid::k_grid_piece nodes (off when not on a terminal, or --quiet).
struct GridProgress {
  render::ProgressBar bar;
  GridProgress(bool quiet, std::uint64_t nodes)
      : bar(std::cerr, !quiet && render::stderr_is_terminal() && blocks(nodes) < k_max_blocks,
            static_cast<int>(std::min(blocks(nodes), k_max_blocks)), 0, "blocks", "blocks/s") {}
  ~GridProgress() { bar.clear(); }  // so an error message starts on a clean line
  GridProgress(const GridProgress&) = delete;
  GridProgress& operator=(const GridProgress&) = delete;
  static constexpr std::uint64_t k_max_blocks = std::uint64_t{1} << 30;  // what an int counts
  static std::uint64_t blocks(std::uint64_t nodes) { return (nodes + grid::k_grid_piece - 1) / grid::k_grid_piece; }
  void update(std::uint64_t done) { bar.update(static_cast<int>(blocks(done))); }
};

int threads_from(const cxxopts::ParseResult& args) {
  return args.count("threads") ? parse_whole_argument(args["threads"].as<std::string>(), "--threads", 1, 1024) : 0;
}

int merge(int argc, char** argv, std::ostream& out) {
  cxxopts::Options options("tptdg-figure grid --merge", "Joins the shards of a grid (grid --shard K/N) into its file.");
  options.positional_help("SHARD...");
  options.add_options()
      ("merge", "join the SHARD files (.npy, .h5, .mat; every K of one N once) into -o")
      ("shards", "the shard files", cxxopts::value<std::vector<std::string>>())
      ("o,output", "output file: .npy, .h5, .mat or .csv", cxxopts::value<std::string>())
      ("quiet", "no progress bar")
      ("h,help", "show this help");
  options.parse_positional({"shards"});
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  if (!args.count("shards")) throw Error("--merge needs the shard files: grid --merge SHARD... -o OUT");
  if (!args.count("output")) throw Error("no output file: pass -o FILE.npy, FILE.h5, FILE.mat or FILE.csv");
  const std::string path = args["output"].as<std::string>();
  grid::grid_format_of(path, "-o");  // an unknown extension fails before reading anything
  grid::ShardSet shards = grid::open_shards(args["shards"].as<std::vector<std::string>>());
  GridOutput output(path, shards.whole);
  GridProgress progress(args.count("quiet") > 0, shards.whole.lattice.node_count());
  grid::copy_shards(shards, output.writer(), [&](std::uint64_t done) { progress.update(done); });
  output.commit(out);
  return k_exit_ok;
}

}  // namespace

int grid_command(int argc, char** argv, std::ostream& out) {
  for (int i = 1; i < argc; ++i) {
    if (std::string(argv[i]) == "--merge") return merge(argc, argv, out);
  }
  cxxopts::Options options("tptdg-figure grid",
                           "A quantity on a lattice of states, written to a file as it is computed: nodes "
                           "linspace(min, max, N) on each axis; --over evader gives an (NX, NY) array indexed [x, y] "
                           "with the pursuer at its start, --over state an (NXP, NYP, NXE, NYE) array indexed "
                           "[xP, yP, xE, yE]. grid --merge SHARD... -o OUT joins shards.");
  add_scenario_options(options);
  options.add_options("grid")
      ("over", "evader (the pursuer fixed at its start) or state (both players over the box)",
       cxxopts::value<std::string>()->default_value("evader"))
      ("box", "XMIN,YMIN,XMAX,YMAX: the nodes' box (both players' for --over state)", cxxopts::value<std::string>())
      ("shape", "N1,N2 (evader) or N1,N2,N3,N4 (state): nodes per axis, each >= 2", cxxopts::value<std::string>())
      ("quantity", "barrier (B), value (signed: +Vc capture, -Va attack, NaN in the target) or winner (+1 "
                   "pursuer, -1 evader)", cxxopts::value<std::string>()->default_value("barrier"))
      ("o,output", "output file: .npy (with FILE.npy.json), .h5, .mat (v5) or .csv", cxxopts::value<std::string>())
      ("shard", "compute only shard K of N (K/N, 1-based): flat nodes [floor((K-1)T/N), floor(KT/N)) of T, as a "
                "1-D array; join them with --merge", cxxopts::value<std::string>())
      ("threads", "threads (default: all cores)", cxxopts::value<std::string>())
      ("quiet", "no progress bar (there is none unless stderr is a terminal)")
      ("merge", "join shards instead: grid --merge SHARD... -o OUT");
  cxxopts::ParseResult args;
  if (parse_or_help(options, argc, argv, args, out)) return k_exit_ok;
  if (!args.count("output")) throw Error("no output file: pass -o FILE.npy, FILE.h5, FILE.mat or FILE.csv");
  const std::string path = args["output"].as<std::string>();
  grid::grid_format_of(path, "-o");
  if (!args.count("box")) throw Error("no --box: pass XMIN,YMIN,XMAX,YMAX, the box the nodes span");
  if (!args.count("shape")) throw Error("no --shape: pass N1,N2 (--over evader) or N1,N2,N3,N4 (--over state)");
  grid::Lattice lattice;
  lattice.over = grid::parse_over(args["over"].as<std::string>());
  lattice.box = grid::parse_box(args["box"].as<std::string>());
  lattice.shape = grid::parse_shape(args["shape"].as<std::string>());
  grid::validate(lattice);
  const grid::Quantity quantity = grid::parse_quantity(args["quantity"].as<std::string>());
  const int threads = threads_from(args);
  std::optional<grid::Shard> shard;
  if (args.count("shard")) {
    const auto [index, count] = figures::parse_shard(args["shard"].as<std::string>());
    const auto [first, end] = grid::shard_range(lattice.node_count(), index, count);
    shard = grid::Shard{index, count, first, end};
  }
  const Scenario sc = scenario_from(args, Scenario::EvaderPosition::not_needed);
  validate_speeds(sc.speeds());
  const auto target = sc.target->build();
  print_warnings("grid", target->warnings());
  const grid::GridMetadata metadata{lattice, quantity, json_document("grid", sc)["inputs"].dump(), shard};
  const grid::GridProblem problem{*target, lattice, quantity, *sc.pursuer.position, sc.speeds().gamma()};

  GridOutput output(path, metadata);
  const std::uint64_t first = shard ? shard->first : 0;
  const std::uint64_t end = shard ? shard->end : lattice.node_count();
  GridProgress progress(args.count("quiet") > 0, end - first);
  grid::compute_grid(problem, first, end, threads, [&](std::span<const double> v) { output.writer().write(v); },
                     [&](std::uint64_t done) { progress.update(done); });
  output.commit(out);
  return k_exit_ok;
}

}  // namespace tptdg::cli
