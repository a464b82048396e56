#pragma once
// Builds a list of figure jobs: in parallel, a shard of them, skipping those whose inputs and tool
// have not changed, or checking that committed figures are what the current code renders.

#include <string>
#include <vector>

#include "figure_job.hpp"

namespace tptdg::figures {

struct BuildOptions {
  std::string output_dir = ".";  ///< outputs are relative to it
  int jobs = 1;                  ///< figures rendered at once
  int shard_index = 0;           ///< this shard, 0-based: jobs i with i % shard_count == shard_index
  int shard_count = 1;
  bool check = false;            ///< render to a temporary place and compare instead of writing
  bool force = false;            ///< rebuild even when the fingerprint says unchanged
  /// --check: a PNG differs when a pixel of it differs by more than this in some channel
  /// (0-255: anti-aliasing noise); the differing 16x16 tiles are named (render::compare_images).
  int png_channel_tolerance = 16;
};

struct BuildReport {
  std::vector<std::string> lines;  ///< one per figure: written, unchanged, up to date or stale
  int written = 0, unchanged = 0, stale = 0;
};

/// Builds `jobs` (see BuildOptions). Without --check the outputs are written atomically and a
/// fingerprint per figure is kept in `<output_dir>/.tptdg-build.json`; a figure whose
/// fingerprint matches and whose outputs all exist is skipped. Throws tptdg::Error for bad input
/// (the first failing figure, named); with --check, stale figures are counted in the report.
BuildReport build_figures(const std::vector<FigureJob>& jobs, const BuildOptions& options);

/// What makes a figure what it is: the tool (version and binaries), the job, and its style file.
std::string job_fingerprint(const FigureJob& job);

/// Parses -j N (1..64); throws tptdg::Error otherwise.
int parse_jobs(const std::string& text);
/// Parses --shard K/N (1 <= K <= N <= 1000) into a 0-based index and a count.
std::pair<int, int> parse_shard(const std::string& text);
/// A command's output directory: created (with parents) if missing, and removed again, with what
/// was written into it, unless keep() is called (the command succeeded) — on an exception, and
/// on SIGINT or SIGTERM. One that existed before is never removed.
class OutputDirectory {
 public:
  /// Throws tptdg::Error if `dir` cannot be created.
  explicit OutputDirectory(const std::string& dir);
  ~OutputDirectory();
  OutputDirectory(const OutputDirectory&) = delete;
  OutputDirectory& operator=(const OutputDirectory&) = delete;
  void keep();

 private:
  std::string created_;  ///< the outermost directory this made; empty: it made none
};

}  // namespace tptdg::figures
