#pragma once
// Private: starting Chromium as a child process in its own process group, waiting for it with a
// deadline, and ending the whole group. Shared by run_chromium() and the DevTools session.

#include <sys/types.h>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "tptdg/render/report_chromium.hpp"

namespace tptdg::render::detail {

using Clock = std::chrono::steady_clock;

/// A running Chromium: its pid (also its process group id) and when it started.
struct ChromiumChild {
  pid_t pid = -1;
  Clock::time_point start;
};

/// Starts Chromium with chromium_base_flags(), --user-data-dir=`scratch`/profile, then `args`,
/// with $HOME=`scratch`/home and $TMPDIR=`scratch`/tmp, stdin /dev/null, stdout and stderr to `scratch`/stdout and
/// `scratch`/stderr, and each (parent fd, child fd) of `fds` duplicated into the child. Throws
/// tptdg::Error if Chromium is missing or the time-out is not positive, ChromiumFailure if it
/// cannot start. Until end_process_group(), SIGINT and SIGTERM end the group (see
/// end_process_group_on_interrupt()).
ChromiumChild spawn_chromium(const ChromiumOptions& options, const std::string& scratch,
                             const std::vector<std::string>& args,
                             const std::vector<std::pair<int, int>>& fds = {});

/// True once `child` has exited (left a zombie, so its pid cannot be reused yet); false if
/// `deadline` passed first.
bool wait_for_exit(const ChromiumChild& child, Clock::time_point deadline);

/// Kills whatever is left of the child's process group, reaps the child, returns its exit status
/// (128 + signal if it was killed).
int end_process_group(const ChromiumChild& child);

/// The last line of a Chromium log that is not one of its routine complaints (no D-Bus, no GPU).
std::string last_log_line(const std::string& log);

/// `seconds` as short text, for messages.
std::string seconds_text(double seconds);

/// options.timeout_seconds as a duration.
Clock::duration timeout_of(const ChromiumOptions& options);

}  // namespace tptdg::render::detail
