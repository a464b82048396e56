// Animation export against FFmpeg alone: 300 synthetic 1280x720 frames to H.264 MP4 through the
// frame pipeline (drawing included) vs the ffmpeg program encoding 300 testsrc2 frames of the
// same size with the same codec settings, measured in the same run so the ratio means something.
// Every case runs in a child process, timed from fork to exit, peak RSS from wait4().
//
//   cmake --build build --target benchmarks && build/bench/bench_encode
#include <benchmark/benchmark.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "tptdg/render/animation.hpp"
#include "tptdg/render/test_pattern.hpp"

extern char** environ;

namespace {

namespace render = tptdg::render;
using Clock = std::chrono::steady_clock;

constexpr int k_frames = 300;
constexpr int k_width = 1280;
constexpr int k_height = 720;

const std::string& scratch_dir() {
  static const std::string dir = [] {
    std::string pattern = (std::filesystem::temp_directory_path() / "bench_encode-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) std::abort();
    return pattern;
  }();
  return dir;
}

struct Run {
  double seconds = 0.0;
  double peak_mb = 0.0;
  bool ok = false;
};

Run finish(pid_t pid, Clock::time_point start) {
  int status = 0;
  rusage usage{};
  Run run;
  if (::wait4(pid, &status, 0, &usage) != pid) return run;
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  run.peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
  run.ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  return run;
}

// Exports the test pattern in a forked child, so its memory and threads are its own.
Run run_pipeline(const std::string& output, int threads, bool draw_only) {
  const auto start = Clock::now();
  const pid_t pid = ::fork();
  if (pid == 0) {
    try {
      if (draw_only) {
        render::Image frame(k_width, k_height);
        for (int i = 0; i < k_frames; ++i) render::draw_test_pattern(frame, i, k_frames);
        benchmark::DoNotOptimize(frame.pixels.data());
      } else {
        render::AnimationSpec spec;
        spec.output = output;
        spec.width = k_width;
        spec.height = k_height;
        spec.fps = 30;
        spec.frame_count = k_frames;
        render::AnimationOptions options;
        options.quiet = true;
        options.encoder.threads = threads;
        render::export_animation(
            spec,
            [](int i, render::Image& frame) { render::draw_test_pattern(frame, i, k_frames); },
            options);
      }
      ::_exit(0);
    } catch (...) {
      ::_exit(1);
    }
  }
  return finish(pid, start);
}

Run run_ffmpeg(const std::string& output) {
  std::vector<std::string> args = {
      "ffmpeg",    "-nostdin", "-loglevel", "error",
      "-f",        "lavfi",    "-i",        "testsrc2=size=1280x720:rate=30",
      "-frames:v", "300",      "-c:v",      "libx264",
      "-preset",   "veryfast", "-pix_fmt",  "yuv420p",
      "-y",        output};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto start = Clock::now();
  pid_t pid = -1;
  if (posix_spawnp(&pid, "ffmpeg", nullptr, nullptr, argv.data(), environ) != 0) return Run{};
  return finish(pid, start);
}

double g_ffmpeg_seconds = 0.0;  // best ffmpeg time, for the ratio reported by the pipeline cases

void report(benchmark::State& state, const std::vector<Run>& runs) {
  double best = 1e300, peak = 0.0;
  for (const Run& r : runs) {
    best = std::min(best, r.seconds);
    peak = std::max(peak, r.peak_mb);
  }
  state.counters["best_s"] = best;
  state.counters["frames_per_s"] = k_frames / best;
  state.counters["peak_MB"] = peak;
}

void BM_ffmpeg_alone(benchmark::State& state) {
  std::vector<Run> runs;
  for (auto _ : state) {
    const Run run = run_ffmpeg(scratch_dir() + "/ffmpeg.mp4");
    if (!run.ok) state.SkipWithError("ffmpeg failed (is it installed?)");
    state.SetIterationTime(run.seconds);
    runs.push_back(run);
  }
  report(state, runs);
  g_ffmpeg_seconds = state.counters["best_s"];
}

void BM_pipeline_mp4(benchmark::State& state) {
  std::vector<Run> runs;
  for (auto _ : state) {
    const Run run =
        run_pipeline(scratch_dir() + "/pipeline.mp4", static_cast<int>(state.range(0)), false);
    if (!run.ok) state.SkipWithError("pipeline failed");
    state.SetIterationTime(run.seconds);
    runs.push_back(run);
  }
  report(state, runs);
  if (g_ffmpeg_seconds > 0.0)
    state.counters["vs_ffmpeg"] = state.counters["best_s"] / g_ffmpeg_seconds;
}

void BM_pipeline_gif(benchmark::State& state) {
  std::vector<Run> runs;
  for (auto _ : state) {
    const Run run = run_pipeline(scratch_dir() + "/pipeline.gif", 1, false);
    if (!run.ok) state.SkipWithError("pipeline failed");
    state.SetIterationTime(run.seconds);
    runs.push_back(run);
  }
  report(state, runs);
}

void BM_draw_only(benchmark::State& state) {
  std::vector<Run> runs;
  for (auto _ : state) {
    const Run run = run_pipeline("", 1, true);
    if (!run.ok) state.SkipWithError("drawing failed");
    state.SetIterationTime(run.seconds);
    runs.push_back(run);
  }
  report(state, runs);
}

// Pairs of runs, ffmpeg then pipeline, back to back: on a shared machine the ratio within a pair
// is steadier than the ratio of separately taken bests. Reports the median pair ratio.
void BM_pipeline_vs_ffmpeg_pairs(benchmark::State& state) {
  std::vector<double> ratios;
  std::vector<Run> pipeline_runs;
  double ffmpeg_best = 1e300;
  for (auto _ : state) {
    const Run ffmpeg = run_ffmpeg(scratch_dir() + "/ffmpeg.mp4");
    const Run pipeline =
        run_pipeline(scratch_dir() + "/pipeline.mp4", static_cast<int>(state.range(0)), false);
    if (!ffmpeg.ok || !pipeline.ok) state.SkipWithError("a run failed");
    state.SetIterationTime(pipeline.seconds);
    ratios.push_back(pipeline.seconds / ffmpeg.seconds);
    pipeline_runs.push_back(pipeline);
    ffmpeg_best = std::min(ffmpeg_best, ffmpeg.seconds);
  }
  report(state, pipeline_runs);
  std::sort(ratios.begin(), ratios.end());
  state.counters["median_ratio"] = ratios[ratios.size() / 2];
  state.counters["ffmpeg_best_s"] = ffmpeg_best;
}

}  // namespace

// ffmpeg first: the pipeline cases divide by its time.
BENCHMARK(BM_ffmpeg_alone)->UseManualTime()->Iterations(3)->Unit(benchmark::kSecond);
BENCHMARK(BM_pipeline_mp4)
    ->ArgName("x264_threads")
    ->Arg(1)
    ->Arg(2)
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kSecond);
BENCHMARK(BM_pipeline_gif)->UseManualTime()->Iterations(3)->Unit(benchmark::kSecond);
BENCHMARK(BM_draw_only)->UseManualTime()->Iterations(3)->Unit(benchmark::kSecond);
BENCHMARK(BM_pipeline_vs_ffmpeg_pairs)
    ->ArgName("x264_threads")
    ->Arg(1)
    ->Arg(2)
    ->UseManualTime()
    ->Iterations(5)
    ->Unit(benchmark::kSecond);
