#pragma once
/// \file
/// A one-line terminal progress bar for long frame loops, redrawn in place and throttled.

#include <chrono>
#include <iosfwd>
#include <string>

namespace tptdg::render {

/// A progress bar "frames 123/300 [=====>    ]  41%  58.2 fps  ETA 0:03" redrawn in place with
/// '\r' on `out`. Does nothing when disabled. Not thread-safe: call from one thread.
class ProgressBar {
 public:
  using Clock = std::chrono::steady_clock;

  /// A bar for `total` items (>= 1) that starts its clock now; `width` is the line's maximum
  /// length in columns (<= 0: the terminal's width, 80 if unknown); `unit` names the items and
  /// `rate_unit` their rate ("frames", "fps"; a value grid's "blocks", "blocks/s").
  ProgressBar(std::ostream& out, bool enabled, int total, int width = 0, const char* unit = "frames",
              const char* rate_unit = "fps");
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  /// Redraws with `done` items finished, at most once per 100 ms.
  void update(int done);
  /// Draws the final state and ends the line.
  void finish(int done);
  /// Erases the line (before an error message), so the next output starts on a clean line.
  void clear();

  /// True if the bar draws anything.
  bool enabled() const { return enabled_; }

  /// The text of one bar state, at most `width` columns, no control characters.
  static std::string format_line(int done, int total, double elapsed_seconds, int width, const char* unit = "frames",
                                 const char* rate_unit = "fps");

 private:
  void draw(int done);

  std::ostream& out_;
  bool enabled_;
  int total_;
  int width_;
  const char* unit_;
  const char* rate_unit_;
  Clock::time_point start_;
  Clock::time_point last_draw_{};
  bool drawn_ = false;
};

/// Columns of the terminal on stderr, or 80 if it is not a terminal.
int terminal_width();

/// True if stderr is a terminal.
bool stderr_is_terminal();

}  // namespace tptdg::render
