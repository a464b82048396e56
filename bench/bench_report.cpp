// The report generator on a two-section report (two tables, two Cairo SVGs, one PNG and one MP4
// per section): rendering the HTML alone, writing HTML + PDF (one headless Chromium start), and
// the browser check (another start). Chromium dominates; real time is what counts.
//
//   cmake --build build --target bench_report && build/bench/bench_report
#include <benchmark/benchmark.h>

#include <filesystem>

#include "report_fixtures.hpp"
#include "tptdg/render/report.hpp"
#include "tptdg/render/report_check.hpp"

using namespace tptdg::render;

namespace {

// Arg 0: the small test clip (320x240, 20 frames); arg 1: a 1280x720 clip of 150 frames (5 s at
// 30 fps), about the size of a real animation.
const ReportModel& model(int video) {
  static const ReportModel small = report_fixtures::two_section_model();
  static const ReportModel large = [] {
    ReportModel m = report_fixtures::two_section_model();
    const std::string path =
        (std::filesystem::temp_directory_path() / "tptdg-bench-720p.mp4").string();
    if (report_fixtures::shell(
            "ffmpeg -nostdin -loglevel error -y -f lavfi -i testsrc2=size=1280x720:rate=30 "
            "-frames:v 150 -c:v libx264 -preset veryfast -pix_fmt yuv420p '" +
            path + "'") != 0) {
      throw std::runtime_error("ffmpeg failed");
    }
    const auto mp4 = report_fixtures::read_bytes(path);
    std::filesystem::remove(path);
    for (auto& s : m.sections) {
      s.video->mp4 = mp4;
      s.video->poster_png = report_fixtures::cairo_png(1280, 720, 0.5, "Poster");
    }
    return m;
  }();
  return video == 0 ? small : large;
}

std::size_t html_bytes(const ReportModel& m) {
  return render_report_html(m, builtin_report_templates()).size();
}

void BM_render_html(benchmark::State& state) {
  const ReportModel& m = model(static_cast<int>(state.range(0)));
  const ReportTemplates templates = builtin_report_templates();
  for (auto _ : state) benchmark::DoNotOptimize(render_report_html(m, templates));
  state.counters["html_MB"] = static_cast<double>(html_bytes(m)) / 1e6;
}
BENCHMARK(BM_render_html)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_write_report_html_pdf(benchmark::State& state) {
  const ReportModel& m = model(static_cast<int>(state.range(0)));
  report_fixtures::ScratchDir dir;
  double chromium = 0;
  for (auto _ : state) chromium += write_report(m, "", dir.path).chromium_seconds;
  state.counters["chromium_s"] = chromium / static_cast<double>(state.iterations());
  state.counters["pdf_kB"] =
      static_cast<double>(std::filesystem::file_size(dir / "report.pdf")) / 1e3;
}
BENCHMARK(BM_write_report_html_pdf)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(3)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_check_page(benchmark::State& state) {
  const ReportModel& m = model(static_cast<int>(state.range(0)));
  report_fixtures::ScratchDir dir;
  write_report(m, "", dir.path, {false, {}});
  BrowserCheckOptions options;
  options.screenshot_path = dir / "shot.png";
  for (auto _ : state) {
    const BrowserCheck check = check_page_in_browser(dir / "report.html", options);
    if (!check.ok()) state.SkipWithError(check.summary().c_str());
  }
}
BENCHMARK(BM_check_page)
    ->Arg(0)
    ->Arg(1)
    ->Iterations(3)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace
