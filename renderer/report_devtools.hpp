#pragma once
// Private: a minimal Chrome DevTools Protocol client over --remote-debugging-pipe. Commands are
// JSON objects, each followed by a NUL byte, on one socket that Chromium sees as fds 3 and 4.
// It lets the browser check wait for the page's real events (load, a promise resolving) instead
// of guessing with virtual time, and gives console messages with their level.

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "report_process.hpp"
#include "report_util.hpp"

namespace tptdg::render::detail {

/// One headless Chromium driven over the DevTools pipe, attached to one page. Every wait is
/// bounded by the session's deadline (start + options.timeout_seconds); past it the process group
/// is killed and ChromiumFailure thrown.
class DevToolsSession {
 public:
  /// Starts Chromium with `flags` and a blank page, and attaches to that page.
  DevToolsSession(const ChromiumOptions& options, const std::vector<std::string>& flags);
  ~DevToolsSession();
  DevToolsSession(const DevToolsSession&) = delete;
  DevToolsSession& operator=(const DevToolsSession&) = delete;

  /// Sends `method` to the page (or to the browser if `to_browser`), waits for its reply and
  /// returns its "result"; throws ChromiumFailure if Chromium answers with an error.
  nlohmann::json call(const std::string& method, nlohmann::json params = nlohmann::json::object(),
                      bool to_browser = false);

  /// Waits until an event `method` of the page has arrived (possibly already) and returns it.
  nlohmann::json wait_for_event(const std::string& method);

  /// Every event of the page received so far, in order.
  const std::vector<nlohmann::json>& events() const { return events_; }

  /// Wall time since Chromium started, in seconds.
  double seconds() const;

  /// Closes the browser and waits (briefly) for it to exit.
  void close();

 private:
  nlohmann::json read_message();
  [[noreturn]] void fail(const std::string& what);

  ChromiumOptions options_;
  TempDir scratch_;
  ChromiumChild child_;
  int socket_ = -1;
  Clock::time_point deadline_;
  std::string buffer_;
  std::string session_id_;
  int next_id_ = 1;
  bool closed_ = false;
  std::vector<nlohmann::json> events_;
};

}  // namespace tptdg::render::detail
