#include "tptdg/render/report_chromium.hpp"

#include <fcntl.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "report_process.hpp"
#include "report_util.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/atomic_output.hpp"

extern char** environ;

namespace tptdg::render {
namespace {

namespace fs = std::filesystem;

bool is_executable_file(const std::string& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) && ::access(path.c_str(), X_OK) == 0;
}

std::string search_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::istringstream dirs(path);
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/" + name;
    if (is_executable_file(candidate)) return candidate;
  }
  return {};
}

std::string resolve_chromium(const ChromiumOptions& options, std::string* problem) {
  auto explicit_path = [&](const std::string& path, const std::string& what) -> std::string {
    const std::string found = path.find('/') == std::string::npos ? search_path(path) : path;
    if (!found.empty() && is_executable_file(found)) return found;
    *problem = what + " names '" + path + "', which is not an executable file";
    return {};
  };
  if (!options.executable.empty()) return explicit_path(options.executable, "the Chromium option");
  if (const char* env = std::getenv("TPTDG_CHROMIUM"); env != nullptr && *env != '\0') {
    return explicit_path(env, "$TPTDG_CHROMIUM");
  }
  if (is_executable_file("/usr/bin/chromium")) return "/usr/bin/chromium";
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"}) {
    if (std::string found = search_path(name); !found.empty()) return found;
  }
  *problem = "Chromium was not found (looked for /usr/bin/chromium and chromium on $PATH)";
  return {};
}

}  // namespace

std::string find_chromium(const ChromiumOptions& options) {
  std::string problem;
  std::string path = resolve_chromium(options, &problem);
  if (path.empty()) {
    throw Error(problem +
                "; install it with 'apt-get install chromium' (or set $TPTDG_CHROMIUM), or skip "
                "the PDF");
  }
  return path;
}

bool chromium_available(const ChromiumOptions& options) {
  std::string problem;
  return !resolve_chromium(options, &problem).empty();
}

std::vector<std::string> chromium_base_flags() {
  std::vector<std::string> flags{"--headless"};
  // Chromium refuses to start as root with its sandbox (it needs an unprivileged user); anyone
  // else keeps it.
  if (::geteuid() == 0) flags.emplace_back("--no-sandbox");
  const std::vector<std::string> rest{
          "--disable-gpu",
          "--disable-quic",
          "--no-first-run",
          "--no-default-browser-check",
          "--disable-background-networking",
          "--disable-component-update",
          "--disable-sync",
          "--disable-extensions",
          "--disable-crash-reporter",
          "--disable-dev-shm-usage",
          "--mute-audio",
          "--hide-scrollbars",
          "--force-device-scale-factor=1",
          "--font-render-hinting=none",
          // No network, whatever a page asks for (a template without the built-in CSP, say):
          // every host name fails to resolve, and every request, loopback included ("<-loopback>"
          // drops Chromium's implicit bypass), goes to a proxy on the discard port, which refuses.
          "--host-resolver-rules=MAP * ~NOTFOUND",
          "--proxy-server=127.0.0.1:9",
          "--proxy-bypass-list=<-loopback>",
          "--force-webrtc-ip-handling-policy=disable_non_proxied_udp",
          "--disable-domain-reliability",
          "--dns-prefetch-disable",
          "--no-pings"};
  flags.insert(flags.end(), rest.begin(), rest.end());
  return flags;
}

namespace detail {

std::string last_log_line(const std::string& log) {
  std::istringstream in(log);
  std::string best;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line.find("dbus") != std::string::npos ||
        line.find("Floss") != std::string::npos || line.find("vaapi") != std::string::npos ||
        line.find("vkCreateInstance") != std::string::npos ||
        line.find("bytes written to file") != std::string::npos) {
      continue;
    }
    best = line;
  }
  if (best.size() > 240) best = best.substr(0, 240) + "...";
  return best.empty() ? "no message" : best;
}

std::string seconds_text(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", seconds);
  return buffer;
}

Clock::duration timeout_of(const ChromiumOptions& options) {
  return std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(options.timeout_seconds));
}

ChromiumChild spawn_chromium(const ChromiumOptions& options, const std::string& scratch,
                             const std::vector<std::string>& args,
                             const std::vector<std::pair<int, int>>& fds) {
  const std::string executable = find_chromium(options);
  if (!(options.timeout_seconds > 0.0)) {
    throw Error("Chromium time-out " + seconds_text(options.timeout_seconds) +
                " s is not positive; give a time-out in seconds such as 60");
  }
  const std::string profile = scratch + "/profile";
  const std::string home = scratch + "/home";
  const std::string tmp = scratch + "/tmp";
  const std::string out_path = scratch + "/stdout";
  const std::string err_path = scratch + "/stderr";
  std::error_code ec;
  fs::create_directory(profile, ec);
  fs::create_directory(home, ec);
  fs::create_directory(tmp, ec);

  std::vector<std::string> argv_text{executable};
  for (auto& flag : chromium_base_flags()) argv_text.push_back(std::move(flag));
  argv_text.push_back("--user-data-dir=" + profile);
  argv_text.insert(argv_text.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argv_text) argv.push_back(a.data());
  argv.push_back(nullptr);

  // Chromium writes caches and a certificate store under $HOME, and shared memory and
  // singleton sockets under $TMPDIR: point both into the scratch folder, which is removed
  // whatever happens.
  std::vector<std::string> env_text;
  for (char** e = environ; *e != nullptr; ++e) {
    if (std::strncmp(*e, "HOME=", 5) != 0 && std::strncmp(*e, "TMPDIR=", 7) != 0) env_text.emplace_back(*e);
  }
  env_text.push_back("HOME=" + home);
  env_text.push_back("TMPDIR=" + tmp);
  std::vector<char*> envp;
  for (auto& e : env_text) envp.push_back(e.data());
  envp.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, out_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0600);
  for (const auto& [parent_fd, child_fd] : fds) {
    posix_spawn_file_actions_adddup2(&actions, parent_fd, child_fd);
  }
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // Its own process group, so a time-out can end Chromium and every helper process it started.
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETSIGMASK);
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);

  // SIGINT and SIGTERM held back until the signal handler knows the group, so an interrupt can
  // never leave a Chromium running that nobody ends.
  sigset_t held, previous;
  sigemptyset(&held);
  sigaddset(&held, SIGINT);
  sigaddset(&held, SIGTERM);
  ::pthread_sigmask(SIG_BLOCK, &held, &previous);
  ChromiumChild child;
  child.start = Clock::now();
  const int rc =
      ::posix_spawn(&child.pid, executable.c_str(), &actions, &attr, argv.data(), envp.data());
  if (rc == 0) end_process_group_on_interrupt(child.pid);
  ::pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    throw ChromiumFailure("cannot start Chromium '" + executable + "': " + std::strerror(rc));
  }
  return child;
}

bool wait_for_exit(const ChromiumChild& child, Clock::time_point deadline) {
  for (;;) {
    siginfo_t info{};
    const int rc =
        ::waitid(P_PID, static_cast<id_t>(child.pid), &info, WEXITED | WNOHANG | WNOWAIT);
    if (rc == 0 && info.si_pid == child.pid) return true;
    if (rc != 0 && errno != EINTR) return true;  // nothing to wait for
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}

int end_process_group(const ChromiumChild& child) {
  ::kill(-child.pid, SIGKILL);  // helpers that outlived the browser, or everything on a time-out
  forget_process_group_on_interrupt(child.pid);  // before the reap frees the pid for reuse
  int raw = 0;
  while (::waitpid(child.pid, &raw, 0) < 0 && errno == EINTR) {
  }
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
}

}  // namespace detail

ChromiumRun run_chromium(const std::vector<std::string>& args, const ChromiumOptions& options) {
  detail::TempDir scratch("tptdg-chromium-");
  const detail::ChromiumChild child = detail::spawn_chromium(options, scratch.path(), args);
  const bool finished = detail::wait_for_exit(child, child.start + detail::timeout_of(options));
  const int status = detail::end_process_group(child);

  ChromiumRun run;
  run.seconds = std::chrono::duration<double>(detail::Clock::now() - child.start).count();
  run.out = detail::read_whole_file(scratch.path() + "/stdout");
  run.err = detail::read_whole_file(scratch.path() + "/stderr");
  if (!finished) {
    throw ChromiumFailure(
        "Chromium did not finish within " + detail::seconds_text(options.timeout_seconds) +
        " s and was killed; raise the time-out or check the page (last log line: " +
        detail::last_log_line(run.err) + ")");
  }
  if (status != 0) {
    throw ChromiumFailure("Chromium exited with status " + std::to_string(status) + ": " +
                          detail::last_log_line(run.err));
  }
  return run;
}

double print_to_pdf(const std::string& html_path, const std::string& pdf_path,
                    const ChromiumOptions& options) {
  std::error_code ec;
  fs::remove(pdf_path, ec);
  const ChromiumRun run =
      run_chromium({"--no-pdf-header-footer", "--generate-pdf-document-outline",
                    "--virtual-time-budget=" + std::to_string(options.virtual_time_budget_ms),
                    "--print-to-pdf=" + pdf_path, detail::file_url(html_path)},
                   options);
  if (!fs::is_regular_file(pdf_path, ec) || fs::file_size(pdf_path, ec) == 0) {
    throw ChromiumFailure("Chromium wrote no PDF for '" + html_path +
                          "': " + detail::last_log_line(run.err));
  }
  std::string pdf = detail::read_whole_file(pdf_path);
  if (pdf.rfind("%PDF", 0) != 0) {
    throw ChromiumFailure("Chromium's output '" + pdf_path + "' is not a PDF");
  }
  normalize_pdf(pdf);
  detail::write_whole_file(pdf_path, pdf);
  return run.seconds;
}

namespace {

int normalize_pdf_dates(std::string& pdf) {
  std::time_t epoch = 0;
  if (const char* sde = std::getenv("SOURCE_DATE_EPOCH"); sde != nullptr && *sde != '\0') {
    char* end = nullptr;
    const long long value = std::strtoll(sde, &end, 10);
    if (end != sde && *end == '\0' && value >= 0) epoch = static_cast<std::time_t>(value);
  }
  std::tm utc{};
  gmtime_r(&epoch, &utc);
  char digits[32];
  std::strftime(digits, sizeof digits, "%Y%m%d%H%M%S", &utc);

  int replaced = 0;
  for (const std::string key : {"/CreationDate", "/ModDate"}) {
    for (std::size_t at = pdf.find(key); at != std::string::npos; at = pdf.find(key, at + 1)) {
      std::size_t p = at + key.size();
      while (p < pdf.size() && pdf[p] == ' ') ++p;
      if (pdf.compare(p, 3, "(D:") != 0) continue;
      p += 3;
      std::size_t n = 0;
      while (n < 14 && p + n < pdf.size() && pdf[p + n] >= '0' && pdf[p + n] <= '9') ++n;
      if (n != 14) continue;
      pdf.replace(p, 14, digits, 14);
      p += 14;
      // Time zone: "Z", or "+HH'mm'" / "-HH'mm'": make it "+00'00'" in the same number of bytes.
      if (p < pdf.size() && (pdf[p] == '+' || pdf[p] == '-')) {
        pdf[p] = '+';
        for (std::size_t q = p + 1; q < pdf.size() && pdf[q] != ')'; ++q) {
          if (pdf[q] >= '0' && pdf[q] <= '9') pdf[q] = '0';
        }
      }
      ++replaced;
    }
  }
  return replaced;
}

// "(node00000319)": Chromium's DOMNodeIds, counted across everything the renderer ever built.
int normalize_pdf_node_ids(std::string& pdf) {
  static const std::string k_open = "(node";
  struct Hit {
    std::size_t at;
    std::size_t width;
    unsigned long long value;
  };
  std::vector<Hit> hits;
  for (std::size_t at = pdf.find(k_open); at != std::string::npos; at = pdf.find(k_open, at + 1)) {
    const std::size_t digits = at + k_open.size();
    std::size_t end = digits;
    while (end < pdf.size() && pdf[end] >= '0' && pdf[end] <= '9') ++end;
    if (end == digits || end >= pdf.size() || pdf[end] != ')' || end - digits > 18) continue;
    hits.push_back({digits, end - digits, std::stoull(pdf.substr(digits, end - digits))});
  }
  std::vector<unsigned long long> values;
  for (const Hit& h : hits) values.push_back(h.value);
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  for (const Hit& h : hits) {
    // Distinct positive ids in increasing order: rank <= value, so the rank fits the width.
    const auto rank = static_cast<unsigned long long>(
        std::lower_bound(values.begin(), values.end(), h.value) - values.begin() + 1);
    std::string text = std::to_string(rank);
    if (text.size() > h.width) continue;
    text.insert(0, h.width - text.size(), '0');
    pdf.replace(h.at, h.width, text);
  }
  return static_cast<int>(hits.size());
}

}  // namespace

PdfNormalization normalize_pdf(std::string& pdf) {
  PdfNormalization n;
  n.dates = normalize_pdf_dates(pdf);
  n.node_ids = normalize_pdf_node_ids(pdf);
  return n;
}

}  // namespace tptdg::render
