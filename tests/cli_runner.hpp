#pragma once
// Runs the tptdg-figure binary as a child process and captures its exit status, stdout, stderr.

#include <doctest/doctest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "test_support.hpp"

struct CliResult {
  int status = -1;
  std::string out, err;
  long peak_rss_kb = 0;    ///< the child's peak resident memory
  bool timed_out = false;  ///< killed at the deadline
  /// The lines of stderr that are not warnings.
  int error_lines() const {
    std::istringstream in(err);
    int n = 0;
    for (std::string line; std::getline(in, line);) n += line.find(": warning: ") == std::string::npos;
    return n;
  }
};

/// Runs TPTDG_CLI with `args` (no shell), in `directory` if given, with `env` added to the
/// environment; a `file_size_limit` (bytes, RLIMIT_FSIZE) makes writes past it fail with EFBIG, as
/// on a full disk; the child is killed after `deadline_seconds` (if positive), which a hung run
/// then reports as timed_out.
inline CliResult run_cli(const std::vector<std::string>& args, const std::string& directory = "",
                         const std::vector<std::pair<std::string, std::string>>& env = {},
                         rlim_t file_size_limit = 0, double deadline_seconds = 0) {
  char out_path[] = "/tmp/tptdg-cli-out-XXXXXX";
  char err_path[] = "/tmp/tptdg-cli-err-XXXXXX";
  const int out_fd = mkstemp(out_path), err_fd = mkstemp(err_path);
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out_fd, STDOUT_FILENO);
    dup2(err_fd, STDERR_FILENO);
    if (!directory.empty() && chdir(directory.c_str()) != 0) _exit(126);
    for (const auto& [name, value] : env) setenv(name.c_str(), value.c_str(), 1);
    if (file_size_limit > 0) {
      signal(SIGXFSZ, SIG_IGN);
      const rlimit limit{file_size_limit, file_size_limit};
      if (setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(125);
    }
    std::vector<char*> argv{const_cast<char*>(TPTDG_CLI)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(TPTDG_CLI, argv.data());
    _exit(127);
  }
  int raw = 0;
  rusage usage{};
  CliResult r;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(deadline_seconds);
  while (wait4(pid, &raw, deadline_seconds > 0 ? WNOHANG : 0, &usage) == 0) {
    if (std::chrono::steady_clock::now() > deadline) {
      r.timed_out = true;
      kill(pid, SIGKILL);
      wait4(pid, &raw, 0, &usage);
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  r.peak_rss_kb = usage.ru_maxrss;
  close(out_fd);
  close(err_fd);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  r.out = read_file(out_path);
  r.err = read_file(err_path);
  unlink(out_path);
  unlink(err_path);
  return r;
}

/// Bad input: exit 2, nothing on stdout, one line on stderr that contains `message`.
inline void check_bad_input(const std::vector<std::string>& args, const std::string& message) {
  CAPTURE(message);
  const CliResult r = run_cli(args);
  CHECK(r.status == 2);
  CHECK(r.out.empty());
  CHECK(r.error_lines() == 1);
  CHECK(r.err.find(message) != std::string::npos);
}
