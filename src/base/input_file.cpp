#include "tptdg/input_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "tptdg/error.hpp"
#include "tptdg/format.hpp"
#include "tptdg/limits.hpp"

namespace tptdg {
namespace {

const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISCHR(mode) || S_ISBLK(mode)) return "a device";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace

std::string read_input_file(const std::string& path) {
  const std::string name = escape_control(path);
  // O_NONBLOCK: opening a FIFO must not wait for a writer before fstat() can refuse it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) throw Error(name + ": cannot open file (" + std::strerror(errno) + "); check the path");
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw Error(name + ": cannot read file (" + std::strerror(errno) + ")");
  if (!S_ISREG(st.st_mode)) throw Error(name + ": " + kind_of(st.st_mode) + "; give a regular file");
  limits::check(limits::file_size, static_cast<double>(st.st_size), name, "give a smaller file");
  std::string bytes;
  bytes.reserve(static_cast<std::size_t>(st.st_size));
  char chunk[1 << 16];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Error(name + ": cannot read file (" + std::strerror(errno) + ")");
    if (n == 0) break;
    bytes.append(chunk, static_cast<std::size_t>(n));
    // The file may grow after fstat(): the cap holds for what is read.
    limits::check(limits::file_size, static_cast<double>(bytes.size()), name, "give a smaller file");
  }
  return bytes;
}

}  // namespace tptdg
