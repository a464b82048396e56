#include "report_devtools.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include "tptdg/error.hpp"

namespace tptdg::render::detail {

DevToolsSession::DevToolsSession(const ChromiumOptions& options,
                                 const std::vector<std::string>& flags)
    : options_(options), scratch_("tptdg-devtools-") {
  int pair[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, pair) != 0) {
    throw ChromiumFailure(std::string("cannot create the DevTools socket: ") +
                          std::strerror(errno));
  }
  socket_ = pair[0];
  // Chromium reads commands from fd 3 and writes replies to fd 4; both are the child's end of
  // the socket. Moved above 4 first, so that dup2 onto 3 and 4 never is a no-op that keeps
  // close-on-exec.
  const int child_end = ::fcntl(pair[1], F_DUPFD_CLOEXEC, 10);
  ::close(pair[1]);
  if (child_end < 0) {
    ::close(socket_);
    throw ChromiumFailure(std::string("cannot set up the DevTools socket: ") +
                          std::strerror(errno));
  }
  std::vector<std::string> args = flags;
  args.push_back("--remote-debugging-pipe");
  args.push_back("about:blank");
  try {
    child_ = spawn_chromium(options, scratch_.path(), args, {{child_end, 3}, {child_end, 4}});
  } catch (...) {
    ::close(child_end);
    ::close(socket_);
    throw;
  }
  ::close(child_end);
  deadline_ = child_.start + timeout_of(options);

  try {
    std::string target_id;
    const nlohmann::json targets = call("Target.getTargets", nlohmann::json::object(), true);
    for (const auto& t : targets.value("targetInfos", nlohmann::json::array())) {
      if (t.value("type", "") == "page") {
        target_id = t.value("targetId", "");
        break;
      }
    }
    if (target_id.empty()) {
      target_id = call("Target.createTarget", {{"url", "about:blank"}}, true).value("targetId", "");
    }
    const nlohmann::json attached =
        call("Target.attachToTarget", {{"targetId", target_id}, {"flatten", true}}, true);
    session_id_ = attached.value("sessionId", "");
    if (session_id_.empty()) fail("gave no DevTools session for its page");
  } catch (...) {
    end_process_group(child_);
    closed_ = true;
    ::close(socket_);
    throw;
  }
}

DevToolsSession::~DevToolsSession() {
  if (!closed_) end_process_group(child_);
  if (socket_ >= 0) ::close(socket_);
}

double DevToolsSession::seconds() const {
  return std::chrono::duration<double>(Clock::now() - child_.start).count();
}

void DevToolsSession::fail(const std::string& what) {
  if (!closed_) {
    end_process_group(child_);
    closed_ = true;
  }
  std::string log;
  try {
    log = read_whole_file(scratch_.path() + "/stderr");
  } catch (const Error&) {
  }
  throw ChromiumFailure("Chromium " + what + " (last log line: " + last_log_line(log) + ")");
}

nlohmann::json DevToolsSession::read_message() {
  for (;;) {
    const std::size_t nul = buffer_.find('\0');
    if (nul != std::string::npos) {
      nlohmann::json message = nlohmann::json::parse(buffer_.substr(0, nul), nullptr, false);
      buffer_.erase(0, nul + 1);
      if (message.is_discarded()) fail("sent a DevTools message that is not JSON");
      return message;
    }
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(deadline_ - Clock::now());
    if (left.count() <= 0) {
      fail("did not finish within " + seconds_text(options_.timeout_seconds) +
           " s and was killed; raise the time-out or check the page");
    }
    pollfd p{socket_, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::min<long long>(left.count(), 1000)));
    if (ready < 0 && errno != EINTR)
      fail(std::string("DevTools socket failed: ") + std::strerror(errno));
    if (ready <= 0) continue;
    char chunk[65536];
    const ssize_t n = ::recv(socket_, chunk, sizeof chunk, 0);
    if (n == 0) fail("closed the DevTools pipe (it exited or crashed)");
    if (n < 0) {
      if (errno == EINTR || errno == EAGAIN) continue;
      fail(std::string("DevTools socket failed: ") + std::strerror(errno));
    }
    buffer_.append(chunk, static_cast<std::size_t>(n));
  }
}

nlohmann::json DevToolsSession::call(const std::string& method, nlohmann::json params,
                                     bool to_browser) {
  const int id = next_id_++;
  nlohmann::json command{{"id", id}, {"method", method}, {"params", std::move(params)}};
  if (!to_browser) command["sessionId"] = session_id_;
  std::string bytes = command.dump();
  bytes.push_back('\0');
  for (std::size_t sent = 0; sent < bytes.size();) {
    // MSG_NOSIGNAL: a browser that died must give an error here, not SIGPIPE for the caller.
    const ssize_t n = ::send(socket_, bytes.data() + sent, bytes.size() - sent, MSG_NOSIGNAL);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("stopped reading DevTools commands (" + std::string(std::strerror(errno)) + ")");
    }
    sent += static_cast<std::size_t>(n);
  }
  for (;;) {
    nlohmann::json message = read_message();
    if (message.contains("id")) {
      if (message["id"] != id) continue;
      if (message.contains("error")) {
        fail("refused " + method + ": " +
             message["error"].value("message", message["error"].dump()));
      }
      return message.value("result", nlohmann::json::object());
    }
    if (message.value("sessionId", "") == session_id_ && !session_id_.empty()) {
      events_.push_back(std::move(message));
    }
  }
}

nlohmann::json DevToolsSession::wait_for_event(const std::string& method) {
  for (std::size_t seen = 0;;) {
    for (; seen < events_.size(); ++seen) {
      if (events_[seen].value("method", "") == method) return events_[seen];
    }
    nlohmann::json message = read_message();
    if (!message.contains("id") && message.value("sessionId", "") == session_id_) {
      events_.push_back(std::move(message));
    }
  }
}

void DevToolsSession::close() {
  if (closed_) return;
  nlohmann::json command{
      {"id", next_id_++}, {"method", "Browser.close"}, {"params", nlohmann::json::object()}};
  std::string bytes = command.dump();
  bytes.push_back('\0');
  const ssize_t ignored = ::send(socket_, bytes.data(), bytes.size(), MSG_NOSIGNAL);
  (void)ignored;
  wait_for_exit(child_, std::min(deadline_, Clock::now() + std::chrono::seconds(5)));
  end_process_group(child_);
  closed_ = true;
}

}  // namespace tptdg::render::detail
