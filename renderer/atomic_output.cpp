#include "tptdg/render/atomic_output.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>

#include "tptdg/error.hpp"

namespace tptdg::render {
namespace {

namespace fs = std::filesystem;

// The signal handler may only touch async-signal-safe state: fixed buffers, atomics, unlink().
constexpr std::size_t k_slots = 64;
constexpr std::size_t k_path_max = 4096;
struct Slot {
  std::atomic<bool> claimed{false};  // owned by some AtomicOutput
  std::atomic<bool> ready{false};    // path written; the handler may use it
  std::array<char, k_path_max> path{};
};
std::array<Slot, k_slots> g_slots;
std::array<std::atomic<pid_t>, 16> g_groups{};  // process groups to end first (0: free)
std::array<char, 512> g_message{};
std::atomic<int> g_cooperative{0};
std::atomic<int> g_signal{0};
std::mutex g_install_mutex;

// Removes `name` under the directory `dir_fd` and, for a directory, all it holds, with system calls
// only (opendir() and std::filesystem are not async-signal-safe). Depth is bounded: a fixed buffer
// per level on the handler's stack; Chromium's profile is about ten levels deep.
void remove_tree_at(int dir_fd, const char* name, int depth) {
  if (::unlinkat(dir_fd, name, 0) == 0 || errno == ENOENT) return;
  if ((errno != EISDIR && errno != EPERM) || depth > 32) return;
  for (int attempt = 0; attempt < 3; ++attempt) {  // a worker may add a file meanwhile
    if (::unlinkat(dir_fd, name, AT_REMOVEDIR) == 0 || errno == ENOENT) return;
    const int fd = ::openat(dir_fd, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return;
    alignas(8) char buf[2048];
    for (;;) {
      const ssize_t n = ::getdents64(fd, buf, sizeof buf);
      if (n <= 0) break;
      for (ssize_t off = 0; off < n;) {
        const auto* entry = reinterpret_cast<const struct dirent64*>(buf + off);
        const char* child = entry->d_name;
        if (std::strcmp(child, ".") != 0 && std::strcmp(child, "..") != 0) remove_tree_at(fd, child, depth + 1);
        off += entry->d_reclen;
      }
    }
    ::close(fd);
  }
}

void remove_registered_files() {
  for (auto& slot : g_slots) {
    if (!slot.ready.load()) continue;
    remove_tree_at(AT_FDCWD, slot.path.data(), 0);
  }
}

// SIGKILL for every registered group, and its leader (our child) reaped, so nothing of it can
// write into a scratch directory that is removed next.
void end_registered_groups() {
  for (auto& group : g_groups) {
    const pid_t pgid = group.load();
    if (pgid <= 0) continue;
    ::kill(-pgid, SIGKILL);
    int status = 0;
    while (::waitpid(pgid, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

void write_message() {
  const char* prefix = "interrupted: ";
  ssize_t ignored = ::write(STDERR_FILENO, prefix, std::strlen(prefix));
  const char* what = g_message[0] != '\0' ? g_message.data() : "output";
  ignored = ::write(STDERR_FILENO, what, std::strlen(what));
  const char* suffix = " not written\n";
  ignored = ::write(STDERR_FILENO, suffix, std::strlen(suffix));
  (void)ignored;
}

extern "C" void on_signal(int sig) {
  const bool first = g_signal.exchange(sig) == 0;
  if (first && g_cooperative.load() > 0) return;  // the owner polls and cleans up itself
  end_registered_groups();
  remove_registered_files();
  write_message();
  ::_exit(128 + sig);
}

// Installs the handler for SIGINT and SIGTERM wherever it is not the current one: at the first
// registration, and again if something replaced it since (a test framework's crash handler).
void install_handlers() {
  std::lock_guard lock(g_install_mutex);
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sa.sa_flags = SA_RESTART;  // a cooperative interrupt must not fail a write() in progress
  sigemptyset(&sa.sa_mask);
  for (const int sig : {SIGINT, SIGTERM}) {
    struct sigaction current {};
    if (sigaction(sig, nullptr, &current) == 0 && current.sa_handler != on_signal) sigaction(sig, &sa, nullptr);
  }
}

void register_path(const std::string& path) {
  install_handlers();
  if (path.size() + 1 > k_path_max) return;
  for (auto& slot : g_slots) {
    bool expected = false;
    if (!slot.claimed.compare_exchange_strong(expected, true)) continue;
    std::memcpy(slot.path.data(), path.c_str(), path.size() + 1);
    slot.ready.store(true);
    return;
  }
}

void unregister_path(const std::string& path) {
  for (auto& slot : g_slots) {
    if (slot.ready.load() && path == slot.path.data()) {
      slot.ready.store(false);
      slot.claimed.store(false);
      return;
    }
  }
}

constexpr const char* k_temp_infix = ".tmp-";

// Temporaries of `final_path` left by a run that was killed (SIGKILL, a power cut): named
// ".NAME.tmp-PID-N" with a PID no process has any more. Another live run's are left alone.
void remove_stale_temporaries(const fs::path& dir, const fs::path& final_path) {
  const std::string prefix = "." + final_path.filename().string() + k_temp_infix;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string rest = name.substr(prefix.size());
    const std::size_t dash = rest.find('-');
    if (dash == 0 || dash == std::string::npos || rest.find_first_not_of("0123456789") != dash) continue;
    if (dash > 9) continue;  // not a pid_t
    const auto pid = static_cast<pid_t>(std::stol(rest.substr(0, dash)));
    if (pid == ::getpid() || pid <= 0 || ::kill(pid, 0) == 0 || errno != ESRCH) continue;
    std::error_code ignored;
    fs::remove_all(it->path(), ignored);
  }
}

std::string unique_temp_name(const fs::path& final_path) {
  static std::atomic<unsigned> counter{0};
  // Built with append(): GCC 12 warns falsely (-Wrestrict) on chained operator+ here.
  std::string name = ".";
  name.append(final_path.filename().string())
      .append(k_temp_infix)
      .append(std::to_string(::getpid()))
      .append("-")
      .append(std::to_string(counter.fetch_add(1)));
  return (final_path.parent_path() / name).string();
}

}  // namespace

void check_parent_directory(const std::string& output) {
  fs::path dir = fs::path(output).parent_path();
  if (dir.empty()) dir = ".";
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    // The nearest ancestor that exists says why: missing, or a file where a directory should be.
    fs::path existing = dir;
    while (!existing.empty() && !fs::exists(existing, ec) && existing.has_relative_path()) existing = existing.parent_path();
    if (!existing.empty() && fs::exists(existing, ec) && !fs::is_directory(existing, ec)) {
      throw Error("cannot write '" + output + "': '" + existing.string() +
                  "' is a file, not a directory; choose another output path");
    }
    throw Error("cannot write '" + output + "': directory '" + dir.string() +
                "' does not exist; create it or choose another output path");
  }
  if (::access(dir.c_str(), W_OK | X_OK) != 0) {
    throw Error("cannot write '" + output + "': directory '" + dir.string() +
                "' is not writable; choose another output path");
  }
}

AtomicOutput::AtomicOutput(std::string final_path) : final_path_(std::move(final_path)) {
  const fs::path target(final_path_);
  if (target.filename().empty()) {
    throw Error("output path '" + final_path_ + "' names no file; give a file name");
  }
  check_parent_directory(final_path_);
  fs::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  remove_stale_temporaries(dir, target);
  temp_path_ = unique_temp_name(target);
  register_path(temp_path_);
}

AtomicOutput::~AtomicOutput() {
  unregister_path(temp_path_);
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(temp_path_, ec);
  }
}

void AtomicOutput::commit() {
  std::error_code ec;
  if (fs::is_directory(temp_path_, ec) && fs::is_directory(final_path_, ec)) {
    // rename() cannot replace a non-empty directory. Swap the two atomically where the file
    // system can, so the final path never goes missing, then delete the old one, which now sits
    // at the (still registered) temporary path.
    if (::renameat2(AT_FDCWD, temp_path_.c_str(), AT_FDCWD, final_path_.c_str(),
                    RENAME_EXCHANGE) == 0) {
      committed_ = true;
      fs::remove_all(temp_path_, ec);
      unregister_path(temp_path_);
      return;
    }
    fs::remove_all(final_path_, ec);
  }
  if (::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    throw WriteError("cannot write '" + final_path_ + "': " + std::strerror(errno));
  }
  committed_ = true;
  unregister_path(temp_path_);
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  AtomicOutput out(path);
  {
    errno = 0;
    std::ofstream file(out.temp_path(), std::ios::binary | std::ios::trunc);
    if (!file.is_open()) {
      throw Error("cannot write '" + path + "': cannot create a file in its directory (" + std::strerror(errno) +
                  "); choose another output path");
    }
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    file.close();
    if (!file) throw WriteError("cannot write '" + path + "': write failed (disk full?)");
  }
  out.commit();
}

void remove_on_interrupt(const std::string& path) { register_path(path); }

void forget_on_interrupt(const std::string& path) { unregister_path(path); }

void end_process_group_on_interrupt(pid_t pgid) {
  install_handlers();
  for (auto& group : g_groups) {
    pid_t expected = 0;
    if (group.compare_exchange_strong(expected, pgid)) return;
  }
}

void forget_process_group_on_interrupt(pid_t pgid) {
  for (auto& group : g_groups) {
    pid_t expected = pgid;
    if (group.compare_exchange_strong(expected, 0)) return;
  }
}

void set_interrupt_message(const std::string& what) {
  install_handlers();
  const std::size_t n = std::min(what.size(), g_message.size() - 1);
  std::memcpy(g_message.data(), what.data(), n);
  g_message[n] = '\0';
}

CooperativeInterrupts::CooperativeInterrupts() {
  install_handlers();
  g_cooperative.fetch_add(1);
}

CooperativeInterrupts::~CooperativeInterrupts() { g_cooperative.fetch_sub(1); }

bool interrupt_requested() { return g_signal.load() != 0; }

int interrupt_signal() { return g_signal.load(); }

}  // namespace tptdg::render
