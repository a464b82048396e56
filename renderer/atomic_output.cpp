#include "tptdg/render/atomic_output.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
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
std::array<char, 512> g_message{};
std::atomic<int> g_cooperative{0};
std::atomic<int> g_signal{0};
std::mutex g_install_mutex;
bool g_installed = false;

// Removes a directory and the files directly in it (temporary frame directories are flat) with
// system calls only: opendir() and std::filesystem are not async-signal-safe.
void remove_flat_directory(const char* path) {
  for (int attempt = 0; attempt < 3; ++attempt) {  // a worker may add a file meanwhile
    if (::rmdir(path) == 0 || errno == ENOENT) return;
    const int fd = ::open(path, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    alignas(8) char buf[4096];
    for (;;) {
      const ssize_t n = ::getdents64(fd, buf, sizeof buf);
      if (n <= 0) break;
      for (ssize_t off = 0; off < n;) {
        const auto* entry = reinterpret_cast<const struct dirent64*>(buf + off);
        const char* name = entry->d_name;
        if (std::strcmp(name, ".") != 0 && std::strcmp(name, "..") != 0) ::unlinkat(fd, name, 0);
        off += entry->d_reclen;
      }
    }
    ::close(fd);
  }
}

void remove_registered_files() {
  for (auto& slot : g_slots) {
    if (!slot.ready.load()) continue;
    if (::unlink(slot.path.data()) != 0 && (errno == EISDIR || errno == EPERM)) {
      remove_flat_directory(slot.path.data());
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
  remove_registered_files();
  write_message();
  ::_exit(128 + sig);
}

void install_handlers() {
  std::lock_guard lock(g_install_mutex);
  if (g_installed) return;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sa.sa_flags = SA_RESTART;  // a cooperative interrupt must not fail a write() in progress
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  g_installed = true;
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

std::string unique_temp_name(const fs::path& final_path) {
  static std::atomic<unsigned> counter{0};
  // Built with append(): GCC 12 warns falsely (-Wrestrict) on chained operator+ here.
  std::string name = ".";
  name.append(final_path.filename().string())
      .append(".tmp-")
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
