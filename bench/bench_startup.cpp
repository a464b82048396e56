// Start-up cost (issue 12): the CPU time (user + system) of whole `tptdg-figure` processes against
// a C++ hello world, run alternately in the same loop so that the machine's noise hits both; the
// median of each is reported with their ratio (target: `solve examples/circle.yaml` <= 12x).
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <string>
#include <vector>

namespace {

// CPU seconds of one child process running `argv`, its output discarded; negative on failure.
double child_cpu(std::vector<std::string> argv) {
  std::vector<char*> args;
  for (auto& a : argv) args.push_back(a.data());
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = ::open("/dev/null", O_WRONLY);
    dup2(null, STDOUT_FILENO);
    dup2(null, STDERR_FILENO);
    execv(args[0], args.data());
    _exit(127);
  }
  int status = 0;
  rusage usage{};
  wait4(pid, &status, 0, &usage);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) return -1.0;
  const auto seconds = [](const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_usec); };
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

void startup_cpu(benchmark::State& state, std::vector<std::string> command) {
  std::vector<double> ours, hello;
  for (auto _ : state) {
    for (int i = 0; i < 15; ++i) {
      hello.push_back(child_cpu({TPTDG_HELLO}));
      ours.push_back(child_cpu(command));
    }
    state.SetIterationTime(median(ours));
  }
  if (std::min(*std::min_element(ours.begin(), ours.end()), *std::min_element(hello.begin(), hello.end())) < 0) {
    state.SkipWithError("a child process failed");
    return;
  }
  state.counters["tptdg_ms"] = 1e3 * median(ours);
  state.counters["hello_ms"] = 1e3 * median(hello);
  state.counters["ratio"] = median(ours) / median(hello);
}

BENCHMARK_CAPTURE(startup_cpu, version, {TPTDG_CLI, "--version"})
    ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(2);
BENCHMARK_CAPTURE(startup_cpu, solve_circle, {TPTDG_CLI, "solve", TPTDG_SOURCE_DIR "/examples/circle.yaml"})
    ->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(2);

}  // namespace
