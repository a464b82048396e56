#include "tptdg/render/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ostream>

namespace tptdg::render {
namespace {

constexpr auto k_redraw_interval = std::chrono::milliseconds(100);

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "--:--";
  const long long s = std::llround(seconds);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%lld:%02lld", s / 60, s % 60);
  }
  return buf;
}

}  // namespace

int terminal_width() {
  winsize ws{};
  if (::ioctl(STDERR_FILENO, TIOCGWINSZ, &ws) == 0 && ws.ws_col > 0) return ws.ws_col;
  return 80;
}

bool stderr_is_terminal() {
  return ::isatty(STDERR_FILENO) == 1;
}

std::string ProgressBar::format_line(int done, int total, double elapsed_seconds, int width, const char* unit,
                                     const char* rate_unit) {
  total = std::max(total, 1);
  done = std::clamp(done, 0, total);
  const double rate = elapsed_seconds > 0.0 ? done / elapsed_seconds : 0.0;
  const double eta = rate > 0.0 ? (total - done) / rate : -1.0;
  const int percent = static_cast<int>(100.0 * done / total);
  char head[96], tail[128];
  const int digits = static_cast<int>(std::to_string(total).size());
  std::snprintf(head, sizeof head, "%.20s %*d/%d ", unit, digits, done, total);
  if (done == total) {
    std::snprintf(tail, sizeof tail, " %3d%%  %5.1f %.20s  %s", percent, rate, rate_unit,
                  clock_text(elapsed_seconds).c_str());
  } else {
    std::snprintf(tail, sizeof tail, " %3d%%  %5.1f %.20s  ETA %s", percent, rate, rate_unit,
                  clock_text(eta).c_str());
  }
  std::string line = head;
  // The bar gets what is left of the line; the line must stay shorter than the terminal or it
  // wraps and '\r' no longer returns to its start.
  const int room = width - 1 - static_cast<int>(line.size() + std::strlen(tail)) - 2;
  if (room >= 10) {
    const int bar = std::min(room, 40);
    const int filled = static_cast<int>(static_cast<long long>(bar) * done / total);
    line += '[';
    line.append(static_cast<std::size_t>(filled), '=');
    if (filled < bar) {
      line += '>';
      line.append(static_cast<std::size_t>(bar - filled - 1), ' ');
    }
    line += ']';
  }
  line += tail;
  if (width > 1 && static_cast<int>(line.size()) > width - 1)
    line.resize(static_cast<std::size_t>(width - 1));
  return line;
}

ProgressBar::ProgressBar(std::ostream& out, bool enabled, int total, int width, const char* unit,
                         const char* rate_unit)
    : out_(out),
      enabled_(enabled),
      total_(std::max(total, 1)),
      width_(width > 0 ? width : terminal_width()),
      unit_(unit),
      rate_unit_(rate_unit),
      start_(Clock::now()) {}

ProgressBar::~ProgressBar() = default;

void ProgressBar::draw(int done) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
  // "\r" back to the line start, the bar, then erase whatever a longer earlier line left.
  out_ << '\r' << format_line(done, total_, elapsed, width_, unit_, rate_unit_) << "\x1b[K" << std::flush;
  drawn_ = true;
  last_draw_ = Clock::now();
}

void ProgressBar::update(int done) {
  if (!enabled_) return;
  const auto now = Clock::now();
  if (drawn_ && now - last_draw_ < k_redraw_interval) return;
  draw(done);
}

void ProgressBar::finish(int done) {
  if (!enabled_) return;
  draw(done);
  out_ << '\n' << std::flush;
  drawn_ = false;
}

void ProgressBar::clear() {
  if (!enabled_ || !drawn_) return;
  out_ << "\r\x1b[K" << std::flush;
  drawn_ = false;
}

}  // namespace tptdg::render
