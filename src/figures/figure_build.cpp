#include "figure_build.hpp"

#include <dlfcn.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "content_hash.hpp"
#include "game_panel.hpp"
#include "tptdg/error.hpp"
#include "tptdg/parse.hpp"
#include "tptdg/render/atomic_output.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/image.hpp"
#include "tptdg/render/image_compare.hpp"
#include "tptdg/render/preset.hpp"
#include "tptdg/render/style.hpp"
#include "tptdg/version.hpp"
#include "tptdg/format.hpp"

namespace tptdg::figures {
namespace {

namespace fs = std::filesystem;

constexpr const char* k_stamp_file = ".tptdg-build.json";

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The file a symbol was loaded from (the executable or a shared library).
std::string file_of(const void* symbol) {
  Dl_info info{};
  if (dladdr(symbol, &info) != 0 && info.dli_fname != nullptr) return info.dli_fname;
  return "/proc/self/exe";
}

// The tool itself: its version and the bytes of the program and the two libraries, so a
// rebuilt binary with the same version number still counts as a change.
const std::string& tool_fingerprint() {
  static const std::string fp = [] {
    ContentHash h;
    h.add(version());
    h.add(read_file("/proc/self/exe"));
    h.add(read_file(file_of(reinterpret_cast<const void*>(&tptdg::version))));
    h.add(read_file(file_of(reinterpret_cast<const void*>(&render::write_png))));
    return h.hex();
  }();
  return fp;
}

bool same_png(const std::string& a_path, const std::string& b_path, const BuildOptions& o, std::string& why) {
  const render::Image a = render::read_png(a_path), b = render::read_png(b_path);
  if (a.width != b.width || a.height != b.height) {
    why = "size " + std::to_string(b.width) + "x" + std::to_string(b.height) + " px, now " +
          std::to_string(a.width) + "x" + std::to_string(a.height);
    return false;
  }
  why = render::compare_images(a, b, o.png_channel_tolerance).describe();
  return why.empty();
}

// Where two texts first differ, as "line N", so a stale SVG says where to look.
std::string first_differing_line(const std::string& a, const std::string& b) {
  const auto where = std::mismatch(a.begin(), a.end(), b.begin(), b.end()).first;
  return "line " + std::to_string(1 + std::count(a.begin(), where, '\n'));
}

// --check for one job: what differs between the committed outputs and a fresh render.
std::vector<std::string> stale_outputs(const FigureJob& job, const BuildOptions& o, PlayCache& cache,
                                       const fs::path& scratch) {
  const std::vector<std::string> bytes = render_job(job, cache);
  std::vector<std::string> stale;
  for (std::size_t i = 0; i < job.outputs.size(); ++i) {
    const fs::path committed = fs::path(o.output_dir) / job.outputs[i];
    if (!fs::exists(committed)) {
      stale.push_back(job.outputs[i] + " is missing");
      continue;
    }
    if (render::format_from_path(job.outputs[i]) == render::OutputFormat::png) {
      const fs::path fresh = scratch / (job.name + "-" + std::to_string(i) + ".png");
      render::write_file_atomically(fresh.string(), bytes[i]);
      std::string why;
      if (!same_png(fresh.string(), committed.string(), o, why)) stale.push_back(job.outputs[i] + ": " + why);
    } else if (const std::string old = read_file(committed.string()); old != bytes[i]) {
      stale.push_back(job.outputs[i] + " differs from " + first_differing_line(old, bytes[i]) + " on");
    }
  }
  return stale;
}

std::map<std::string, std::string> read_stamps(const fs::path& path) {
  std::map<std::string, std::string> stamps;
  if (!fs::exists(path)) return stamps;
  try {
    const nlohmann::json j = nlohmann::json::parse(read_file(path.string()));  // must outlive items()
    for (const auto& [k, v] : j.items()) stamps[k] = v.get<std::string>();
  } catch (const std::exception&) {
    stamps.clear();  // an unreadable stamp file only means everything is rebuilt
  }
  return stamps;
}

}  // namespace

std::string job_fingerprint(const FigureJob& job) {
  ContentHash h;
  h.add(tool_fingerprint()).add(job.name).add(job.size).add(job.caption.value_or("\x01")).add(job.layers.to_string());
  h.add(read_file(render::style_path(job.style)));
  if (!job.preset.empty()) h.add(job.preset).add(read_file(render::presets_path()));
  // The font files too: a font package upgrade can move every text.
  for (const auto& font : render::find_style(job.style, game_roles()).page.fonts.files) h.add(read_file(font));
  for (const auto& p : job.panels) h.add(scenario_key(p.scenario)).add(p.title);
  h.add(std::to_string(job.raster.width_px.value_or(0)) + "x" + std::to_string(job.raster.height_px.value_or(0)) +
        "@" + std::to_string(job.raster.dpi.value_or(0)));
  for (const auto& o : job.outputs) h.add(o);
  return h.hex();
}

int parse_jobs(const std::string& text) { return parse_whole_argument(text, "-j", 1, 64); }

std::pair<int, int> parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  const std::string expected = "--shard " + quote_input(text) + ": expected K/N with 1 <= K <= N, e.g. 1/2";
  if (slash == std::string::npos) throw Error(expected);
  double k = 0, n = 0;
  try {
    k = parse_number_argument(text.substr(0, slash), "--shard");
    n = parse_number_argument(text.substr(slash + 1), "--shard");
  } catch (const Error&) {
    throw Error(expected);
  }
  if (k != std::floor(k) || n != std::floor(n) || k < 1 || n < 1 || k > n || n > 1000) throw Error(expected);
  return {static_cast<int>(k) - 1, static_cast<int>(n)};
}

OutputDirectory::OutputDirectory(const std::string& dir) {
  // The outermost directory that does not exist yet is what this run creates.
  for (fs::path p = fs::absolute(dir).lexically_normal(); !p.empty(); p = p.parent_path()) {
    std::error_code ec;
    if (fs::exists(fs::symlink_status(p, ec))) break;
    created_ = p.string();
    if (p == p.parent_path()) break;
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    std::error_code ignored;
    if (!created_.empty()) fs::remove_all(created_, ignored);
    throw Error("cannot create output directory '" + dir + "': " + (ec ? ec.message() : "not a directory") +
                "; choose another -o");
  }
  if (!created_.empty()) render::remove_on_interrupt(created_);
}

OutputDirectory::~OutputDirectory() {
  if (created_.empty()) return;
  std::error_code ignored;
  fs::remove_all(created_, ignored);
  render::forget_on_interrupt(created_);
}

void OutputDirectory::keep() {
  if (created_.empty()) return;
  render::forget_on_interrupt(created_);
  created_.clear();
}

BuildReport build_figures(const std::vector<FigureJob>& jobs, const BuildOptions& o) {
  std::vector<const FigureJob*> mine;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    if (static_cast<int>(i % static_cast<std::size_t>(o.shard_count)) == o.shard_index) mine.push_back(&jobs[i]);
  }
  const fs::path stamp_path = fs::path(o.output_dir) / k_stamp_file;
  std::map<std::string, std::string> stamps = o.check ? std::map<std::string, std::string>{} : read_stamps(stamp_path);
  PlayCache cache;
  // Every figure is checked before any is written: a bad one late in the list leaves the others
  // as they were.
  for (const FigureJob* job : mine) {
    try {
      check_job(*job, cache);
    } catch (const Error& e) {
      throw Error("figure '" + job->name + "': " + e.what());
    }
  }
  const fs::path scratch = fs::temp_directory_path() / ("tptdg-check-" + std::to_string(::getpid()));
  if (o.check) fs::create_directories(scratch);

  std::vector<std::string> lines(mine.size());
  std::vector<int> outcome(mine.size(), 0);  // 1 written, 2 unchanged, 3 stale, 4 up to date
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  const auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < mine.size();) {
      const FigureJob& job = *mine[k];
      try {
        if (o.check) {
          const std::vector<std::string> stale = stale_outputs(job, o, cache, scratch);
          std::string line = stale.empty() ? "up to date: " + job.name : "stale: " + job.name + " (";
          for (std::size_t i = 0; i < stale.size(); ++i) line += (i ? "; " : "") + stale[i];
          lines[k] = stale.empty() ? line : line + ")";
          outcome[k] = stale.empty() ? 4 : 3;
          continue;
        }
        const std::string fp = job_fingerprint(job);
        bool all_exist = true;
        for (const auto& out : job.outputs) all_exist &= fs::exists(fs::path(o.output_dir) / out);
        {
          std::lock_guard lock(mutex);
          if (!o.force && all_exist && stamps.count(job.name) && stamps[job.name] == fp) {
            lines[k] = "unchanged: " + job.name;
            outcome[k] = 2;
            continue;
          }
        }
        write_job(job, o.output_dir, cache);
        std::lock_guard lock(mutex);
        stamps[job.name] = fp;
        lines[k] = "wrote: " + job.name + " (" + std::to_string(job.outputs.size()) + (job.outputs.size() == 1 ? " file)" : " files)");
        outcome[k] = 1;
      } catch (const Error& e) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::make_exception_ptr(Error("figure '" + job.name + "': " + e.what()));
        next = mine.size();  // stop handing out work
      } catch (...) {
        std::lock_guard lock(mutex);
        if (!failure) failure = std::current_exception();
        next = mine.size();
      }
    }
  };
  std::vector<std::thread> threads;
  for (int t = 1; t < std::min<int>(o.jobs, static_cast<int>(mine.size())); ++t) threads.emplace_back(worker);
  worker();
  for (auto& t : threads) t.join();
  if (o.check) fs::remove_all(scratch);
  if (!o.check) {
    nlohmann::json j(stamps);
    render::write_file_atomically(stamp_path.string(), j.dump(1) + "\n");  // keeps what did get written
  }
  if (failure) std::rethrow_exception(failure);

  BuildReport report;
  for (std::size_t k = 0; k < mine.size(); ++k) {
    report.lines.push_back(lines[k]);
    report.written += outcome[k] == 1;
    report.unchanged += outcome[k] == 2;
    report.stale += outcome[k] == 3;
  }
  return report;
}

}  // namespace tptdg::figures
