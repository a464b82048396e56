// Animation speed targets (issue 4): 10 s at 30 fps, 1280x720 MP4 (300 frames, the barrier curve
// recomputed every frame) under 6 s wall and within 2.5x of FFmpeg itself encoding 300 synthetic
// frames of that size, measured in the same run (issue 12: within 1.15x in CPU time); peak memory
// under 200 MB. Both run as child processes so wall time, CPU time and peak RSS are theirs alone.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <vector>

namespace {

struct Run {
  double seconds = 0.0;
  double cpu_seconds = 0.0;  // user + system, all threads: a loaded machine inflates it least
  double peak_mb = 0.0;
};

Run run(std::vector<std::string> argv) {
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    execvp(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return {-1.0, 0.0, 0.0};
  const auto cpu = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return {seconds, cpu(usage.ru_utime) + cpu(usage.ru_stime), static_cast<double>(usage.ru_maxrss) / 1024.0};
}

void animate_paper_300_frames(benchmark::State& state) {
  const auto out = std::filesystem::temp_directory_path() / "tptdg-bench-animate.mp4";
  const auto ref = std::filesystem::temp_directory_path() / "tptdg-bench-ffmpeg.mp4";
  Run ours, ffmpeg;
  for (auto _ : state) {
    ours = run({TPTDG_CLI, "animate", TPTDG_SOURCE_DIR "/examples/paper-capture.yaml", "--pursuer-strategy",
                "pure-pursuit", "--duration", "10", "--fps", "30", "--hold", "0", "--quiet", "-o", out.string()});
    ffmpeg = run({"ffmpeg", "-v", "error", "-y", "-f", "lavfi", "-i", "testsrc2=size=1280x720:rate=30", "-frames:v",
                  "300", "-c:v", "libx264", "-preset", "veryfast", "-pix_fmt", "yuv420p", ref.string()});
    state.SetIterationTime(ours.seconds);
  }
  state.counters["tptdg_s"] = ours.seconds;
  state.counters["ffmpeg_s"] = ffmpeg.seconds;
  state.counters["ratio"] = ours.seconds / ffmpeg.seconds;
  state.counters["tptdg_cpu_s"] = ours.cpu_seconds;
  state.counters["ffmpeg_cpu_s"] = ffmpeg.cpu_seconds;
  state.counters["cpu_ratio"] = ours.cpu_seconds / ffmpeg.cpu_seconds;
  state.counters["peak_MB"] = ours.peak_mb;
  std::filesystem::remove(out);
  std::filesystem::remove(ref);
}
BENCHMARK(animate_paper_300_frames)->UseManualTime()->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace
