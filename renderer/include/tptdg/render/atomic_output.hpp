#pragma once
/// \file
/// Output files appear complete or not at all: write to a temporary sibling, rename when done.

#include <sys/types.h>

#include <stdexcept>
#include <string>
#include <string_view>

namespace tptdg::render {

/// A write that failed while working (a full disk, a quota, an I/O error): a failure, exit 1 as
/// for an encoder that gives up; an output that cannot be written at all (no such directory, not
/// writable) is bad input, tptdg::Error, found before any work.
class WriteError : public std::runtime_error {
 public:
  explicit WriteError(const std::string& message) : std::runtime_error(message) {}
};

/// A temporary path next to `final_path` that becomes `final_path` on commit(). If the object is
/// destroyed uncommitted (an exception, an early return), the temporary is removed. While it is
/// alive, SIGINT and SIGTERM remove the temporary too before the process dies, so an interrupted
/// run leaves no half-written file. The temporary may be a file or a directory. Temporaries of
/// the same final path left by a run that was killed outright (SIGKILL) are removed on creation.
class AtomicOutput {
 public:
  /// Checks that the directory of `final_path` exists and is writable; throws tptdg::Error
  /// ("cannot write 'DIR': ...; create it or choose another -o") if not.
  explicit AtomicOutput(std::string final_path);
  ~AtomicOutput();
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;

  /// Where to write; in the same directory as the final path, so rename() is atomic.
  const std::string& temp_path() const { return temp_path_; }
  const std::string& final_path() const { return final_path_; }

  /// Renames the temporary onto the final path (replacing an existing file or directory).
  void commit();

 private:
  std::string final_path_;
  std::string temp_path_;
  bool committed_ = false;
};

/// Throws tptdg::Error unless the directory that will hold `output` exists and is writable; the
/// message says which ancestor is missing or is a file, not a directory (-o /etc/passwd/x.png).
void check_parent_directory(const std::string& output);

/// Writes `bytes` to `path` through an AtomicOutput: the complete file or none. Throws
/// tptdg::Error naming the path for a missing or unwritable directory, WriteError for a failed write.
void write_file_atomically(const std::string& path, std::string_view bytes);

/// Until forget_on_interrupt(`path`), a SIGINT or SIGTERM that ends the process removes `path`
/// (a file or a directory tree) first: for scratch directories. AtomicOutput does this itself.
void remove_on_interrupt(const std::string& path);
void forget_on_interrupt(const std::string& path);

/// Until forget_process_group_on_interrupt(`pgid`), a SIGINT or SIGTERM that ends the process
/// first kills the process group `pgid` (a child started as its group's leader, such as
/// Chromium) with SIGKILL and reaps the leader, before it removes files. Up to 16 groups.
void end_process_group_on_interrupt(pid_t pgid);
void forget_process_group_on_interrupt(pid_t pgid);

/// Makes SIGINT and SIGTERM print "interrupted: <what> not written" after cleanup; idempotent.
void set_interrupt_message(const std::string& what);

}  // namespace tptdg::render

namespace tptdg::render {

/// While one of these is alive, the first SIGINT or SIGTERM only sets a flag that the owner polls
/// with interrupt_requested() (between frames, say) to stop cleanly and let AtomicOutput remove
/// its temporary; a second signal, or a signal with no guard alive, removes the registered
/// temporary files at once and ends the process with status 128 + signal.
class CooperativeInterrupts {
 public:
  CooperativeInterrupts();
  ~CooperativeInterrupts();
  CooperativeInterrupts(const CooperativeInterrupts&) = delete;
  CooperativeInterrupts& operator=(const CooperativeInterrupts&) = delete;
};

/// True once SIGINT or SIGTERM arrived under a CooperativeInterrupts guard.
bool interrupt_requested();

/// The signal number that set interrupt_requested(), or 0.
int interrupt_signal();

}  // namespace tptdg::render
