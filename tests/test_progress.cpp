// ProgressBar: the line's content and width, in-place redraws, throttling, disabled output.
#include <doctest/doctest.h>

#include <algorithm>
#include <sstream>
#include <string>

#include "tptdg/render/progress.hpp"

using tptdg::render::ProgressBar;

TEST_SUITE("progress") {
  TEST_CASE("format_line: frames, percentage, rate and time left within the width") {
    const std::string line = ProgressBar::format_line(150, 300, 3.0, 80);
    CHECK(line.rfind("frames 150/300 [", 0) == 0);
    CHECK(line.find(" 50%") != std::string::npos);
    CHECK(line.find("50.0 fps") != std::string::npos);
    CHECK(line.find("ETA 0:03") != std::string::npos);
    CHECK(line.size() <= 79);
    CHECK(line.find_first_of("\r\n\x1b") == std::string::npos);

    const std::string done = ProgressBar::format_line(300, 300, 65.0, 80);
    CHECK(done.find("100%") != std::string::npos);
    CHECK(done.find("1:05") != std::string::npos);  // elapsed time once finished
    CHECK(done.find("ETA") == std::string::npos);
    CHECK(ProgressBar::format_line(0, 300, 0.0, 80).find("ETA --:--") != std::string::npos);
    CHECK(ProgressBar::format_line(10, 100, 1.0, 4000).find("ETA 0:09") != std::string::npos);
    CHECK(ProgressBar::format_line(1, 10, 7300.0, 80).find("ETA 18:15:00") != std::string::npos);
  }

  TEST_CASE("format_line: narrow terminals drop the bar, never wrap") {
    for (const int width : {20, 30, 45, 60}) {
      CAPTURE(width);
      CHECK(static_cast<int>(ProgressBar::format_line(12, 3000, 1.0, width).size()) <= width - 1);
    }
    CHECK(ProgressBar::format_line(12, 3000, 1.0, 40).find('[') == std::string::npos);
  }

  TEST_CASE("format_line: the items' unit and rate are named as given (a value grid's blocks)") {
    const std::string line = ProgressBar::format_line(5, 20, 2.0, 100, "blocks", "blocks/s");
    CHECK(line.rfind("blocks  5/20 ", 0) == 0);
    CHECK(line.find("2.5 blocks/s") != std::string::npos);
    CHECK(line.find("fps") == std::string::npos);
  }

  TEST_CASE("ProgressBar: redraws in place, throttled, and ends the line") {
    std::ostringstream out;
    ProgressBar bar(out, true, 1000, 80);
    for (int i = 0; i < 1000; ++i) bar.update(i);  // far faster than 10 redraws per second
    bar.finish(1000);
    const std::string text = out.str();
    const auto redraws = std::count(text.begin(), text.end(), '\r');
    CHECK(redraws >= 2);  // the first update and the final state
    CHECK(redraws <= 5);  // throttled to one per 100 ms
    CHECK(text.find("frames 1000/1000") != std::string::npos);
    CHECK(text.back() == '\n');
    CHECK(std::count(text.begin(), text.end(), '\n') == 1);
  }

  TEST_CASE("ProgressBar: clear() erases the line, disabled bars print nothing") {
    std::ostringstream out;
    ProgressBar bar(out, true, 10, 80);
    bar.update(3);
    bar.clear();
    CHECK(out.str().size() > 4);
    CHECK(out.str().substr(out.str().size() - 4) == "\r\x1b[K");

    std::ostringstream silent;
    ProgressBar off(silent, false, 10, 80);
    off.update(3);
    off.clear();
    off.finish(10);
    CHECK(silent.str().empty());
  }

}  // TEST_SUITE
