// The frame pipeline: drawing overlaps encoding through a bounded queue, holds, failures and
// interrupts leave nothing behind, progress goes to terminals only, memory is flat in frame count.
#include <doctest/doctest.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "temp_dir.hpp"
#include "test_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/animation.hpp"
#include "tptdg/render/test_pattern.hpp"

extern char** environ;

namespace fs = std::filesystem;
using namespace tptdg::render;
using namespace std::chrono_literals;

namespace {

// A fresh directory, removed at the end of the test.
struct SuiteDir : TempDir {
  SuiteDir() : TempDir("animation") {}
};

using Clock = std::chrono::steady_clock;

struct Interval {
  Clock::time_point begin, end;
};

// A sink that keeps nothing but facts: which frames came, on which thread, when, how far drawing
// ran ahead of encoding.
class RecordingSink final : public FrameSink {
 public:
  RecordingSink(AnimationSpec spec, std::chrono::milliseconds delay, const std::atomic<int>& drawn,
                int fail_at = -1)
      : FrameSink(std::move(spec)), delay_(delay), drawn_(drawn), fail_at_(fail_at) {}
  std::string description() const override { return "recording sink"; }
  void write_frame(const Image& frame) override {
    const auto begin = Clock::now();
    threads.insert(std::this_thread::get_id());
    if (static_cast<int>(indices.size()) == fail_at_)
      throw EncodeError("cannot write 'x': disk on fire");
    std::this_thread::sleep_for(delay_);
    indices.push_back(read_test_pattern_index(frame));
    max_lead = std::max(max_lead, drawn_.load() - static_cast<int>(indices.size()) + 1);
    std::lock_guard lock(mutex);
    encoding.push_back({begin, Clock::now()});
  }
  void repeat_last_frame() override { ++repeats; }
  void close() override { closed = true; }
  void commit() override { committed = true; }

  std::vector<int> indices;
  std::set<std::thread::id> threads;
  int repeats = 0;
  int max_lead = 0;
  bool closed = false, committed = false;
  std::mutex mutex;
  std::vector<Interval> encoding;

 private:
  std::chrono::milliseconds delay_;
  const std::atomic<int>& drawn_;
  int fail_at_;
};

AnimationSpec small_spec(int frames) {
  AnimationSpec spec;
  spec.output = "recorded.mp4";  // never written: RecordingSink
  spec.width = 128;
  spec.height = 72;
  spec.fps = 30;
  spec.frame_count = frames;
  return spec;
}

AnimationOptions quiet() {
  AnimationOptions options;
  options.quiet = true;
  return options;
}

// The test driver (tests/animation_driver.cpp) run as a child process.
struct Child {
  pid_t pid = -1;
  int status = 0;
  long max_rss_kb = 0;
  std::string stderr_text;
  std::string stderr_path;

  void start(const std::vector<std::string>& args, const std::string& err_path, int err_fd = -1) {
    stderr_path = err_path;
    std::vector<std::string> argv_strings{TPTDG_ANIMATION_DRIVER};
    argv_strings.insert(argv_strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& s : argv_strings) argv.push_back(s.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
    if (err_fd >= 0) {
      posix_spawn_file_actions_adddup2(&actions, err_fd, STDERR_FILENO);
    } else {
      posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, err_path.c_str(),
                                       O_WRONLY | O_CREAT | O_TRUNC, 0644);
    }
    REQUIRE(posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ) == 0);
    posix_spawn_file_actions_destroy(&actions);
  }

  void wait() {
    rusage usage{};
    REQUIRE(::wait4(pid, &status, 0, &usage) == pid);
    max_rss_kb = usage.ru_maxrss;
    if (!stderr_path.empty()) {
      std::ifstream in(stderr_path);
      stderr_text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
  }

  int exit_code() const { return WIFEXITED(status) ? WEXITSTATUS(status) : -WTERMSIG(status); }
};

Child run_driver(const std::vector<std::string>& args, const std::string& err_path) {
  Child child;
  child.start(args, err_path);
  child.wait();
  return child;
}

// Waits until `dir` has an entry (the sink's temporary), then a little longer so frames flow.
void wait_for_output_to_start(const SuiteDir& dir) {
  const auto deadline = Clock::now() + 20s;
  while (dir.entries().empty() && Clock::now() < deadline) std::this_thread::sleep_for(10ms);
  REQUIRE_FALSE(dir.entries().empty());
  std::this_thread::sleep_for(400ms);
}

}  // namespace

TEST_SUITE("animation") {
  TEST_CASE("encode_animation: draws on the calling thread while a worker encodes, queue bounded") {
    const int frames = 24;
    std::atomic<int> drawn{0};
    RecordingSink sink(small_spec(frames), 8ms, drawn);
    std::set<std::thread::id> draw_threads;
    std::vector<Interval> drawing;
    AnimationOptions options = quiet();
    options.queue_frames = 2;
    const AnimationSummary summary = encode_animation(
        sink,
        [&](int i, Image& frame) {
          const auto begin = Clock::now();
          draw_threads.insert(std::this_thread::get_id());
          draw_test_pattern(frame, i, frames);
          std::this_thread::sleep_for(8ms);
          drawing.push_back({begin, Clock::now()});
          ++drawn;
        },
        options);
    CHECK(summary.frames_drawn == frames);
    CHECK(summary.frames_written == frames);
    CHECK(sink.closed);
    CHECK(sink.committed);
    std::vector<int> expected(frames);
    for (int i = 0; i < frames; ++i) expected[i] = i;
    CHECK(sink.indices == expected);  // in order, none lost or repeated
    CHECK(draw_threads == std::set<std::thread::id>{std::this_thread::get_id()});
    REQUIRE(sink.threads.size() == 1);
    CHECK(*sink.threads.begin() != std::this_thread::get_id());
    // Bounded: at most queue_frames + 2 frames exist between drawing and encoding.
    CHECK(sink.max_lead <= options.queue_frames + 2);
    // Overlap: most frames are drawn while an earlier one is being encoded.
    int overlapping = 0;
    for (const Interval& d : drawing) {
      for (const Interval& e : sink.encoding) {
        if (d.begin < e.end && e.begin < d.end) {
          ++overlapping;
          break;
        }
      }
    }
    MESSAGE("frames drawn while encoding: " << overlapping << "/" << frames);
    CHECK(overlapping >= frames / 2);
  }

  TEST_CASE("encode_animation: holds the last frame for round(hold * fps) repeats") {
    std::atomic<int> drawn{0};
    AnimationSpec spec = small_spec(5);
    spec.hold_seconds = 0.5;
    RecordingSink sink(spec, 0ms, drawn);
    const AnimationSummary summary = encode_animation(
        sink, [&](int i, Image& frame) { draw_test_pattern(frame, i, 5); }, quiet());
    CHECK(sink.indices.size() == 5);
    CHECK(sink.repeats == 15);
    CHECK(summary.frames_written == 20);
    CHECK(summary.duration_seconds == doctest::Approx(20.0 / 30.0));
  }

  TEST_CASE("encode_animation: a failing sink stops the run uncommitted and says so") {
    std::atomic<int> drawn{0};
    RecordingSink sink(small_spec(50), 0ms, drawn, 7);
    CHECK_THROWS_WITH_AS(
        encode_animation(
            sink, [&](int i, Image& frame) { draw_test_pattern(frame, i, 50); }, quiet()),
        "cannot write 'x': disk on fire; 'recorded.mp4' not written", EncodeError);
    CHECK_FALSE(sink.committed);
    CHECK(drawn.load() <= 50);
  }

  TEST_CASE("encode_animation: failures of the drawing callback name the frame") {
    std::atomic<int> drawn{0};
    SUBCASE("std::exception") {
      RecordingSink sink(small_spec(10), 0ms, drawn);
      CHECK_THROWS_WITH_AS(encode_animation(
                               sink,
                               [&](int i, Image& frame) {
                                 if (i == 3) throw std::runtime_error("no scene");
                                 draw_test_pattern(frame, i, 10);
                               },
                               quiet()),
                           "drawing frame 3 failed: no scene; 'recorded.mp4' not written",
                           EncodeError);
      CHECK_FALSE(sink.committed);
    }
    SUBCASE("tptdg::Error keeps its type") {
      RecordingSink sink(small_spec(10), 0ms, drawn);
      CHECK_THROWS_WITH_AS(encode_animation(
                               sink,
                               [&](int i, Image&) {
                                 if (i == 2) throw tptdg::Error("bad style 'x'");
                               },
                               quiet()),
                           "frame 2: bad style 'x'; 'recorded.mp4' not written", tptdg::Error);
    }
    SUBCASE("a frame of the wrong size") {
      RecordingSink sink(small_spec(10), 0ms, drawn);
      CHECK_THROWS_WITH_AS(
          encode_animation(
              sink, [&](int, Image& frame) { frame = Image(10, 10); }, quiet()),
          doctest::Contains("frame 0: animation frame is 10x10 px, expected 128x72"), tptdg::Error);
    }
    SUBCASE("no callback, bad queue") {
      RecordingSink sink(small_spec(10), 0ms, drawn);
      CHECK_THROWS_AS(encode_animation(sink, DrawFrame{}, quiet()), tptdg::Error);
      AnimationOptions options = quiet();
      options.queue_frames = 0;
      CHECK_THROWS_WITH_AS(encode_animation(
                               sink, [](int, Image&) {}, options),
                           doctest::Contains("queue_frames 0 is out of range"), tptdg::Error);
    }
  }

  TEST_CASE("encode_animation: progress bar only when asked or on a terminal, verbose lines") {
    std::atomic<int> drawn{0};
    const auto draw = [&](int i, Image& frame) { draw_test_pattern(frame, i, 8); };
    SUBCASE("always") {
      RecordingSink sink(small_spec(8), 0ms, drawn);
      std::ostringstream log;
      AnimationOptions options;
      options.log = &log;
      options.progress = ProgressMode::always;
      encode_animation(sink, draw, options);
      const std::string text = log.str();
      CHECK(text.find("\rframes 8/8 [") != std::string::npos);
      CHECK(text.back() == '\n');
      CHECK(std::count(text.begin(), text.end(), '\n') == 1);  // one line, redrawn in place
    }
    SUBCASE("automatic on a stream that is not stderr: nothing") {
      RecordingSink sink(small_spec(8), 0ms, drawn);
      std::ostringstream log;
      AnimationOptions options;
      options.log = &log;
      encode_animation(sink, draw, options);
      CHECK(log.str().empty());
    }
    SUBCASE("quiet beats always and verbose") {
      RecordingSink sink(small_spec(8), 0ms, drawn);
      std::ostringstream log;
      AnimationOptions options;
      options.log = &log;
      options.progress = ProgressMode::always;
      options.verbose = true;
      options.quiet = true;
      encode_animation(sink, draw, options);
      CHECK(log.str().empty());
    }
    SUBCASE("verbose") {
      RecordingSink sink(small_spec(8), 0ms, drawn);
      std::ostringstream log;
      AnimationOptions options;
      options.log = &log;
      options.verbose = true;
      encode_animation(sink, draw, options);
      const std::string text = log.str();
      CHECK(text.find("animation: writing 'recorded.mp4': recording sink\n") != std::string::npos);
      CHECK(text.find("animation: 8 frames + 0 held = 8 frames, 0.27 s at 30 fps\n") !=
            std::string::npos);
      CHECK(text.find("s on the worker\n") != std::string::npos);
      CHECK(text.find('\r') == std::string::npos);
    }
  }

  TEST_CASE("export_animation: the call the animate command makes") {
    SuiteDir dir;
    std::ostringstream log;
    const std::string out = dir / "game.mp4";
    const AnimationSpec spec{.output = out,
                             .width = 320,
                             .height = 180,
                             .fps = 25,
                             .frame_count = 50,
                             .hold_seconds = 1};
    AnimationOptions options;
    options.verbose = true;
    options.log = &log;
    const AnimationSummary summary = export_animation(
        spec, [](int i, Image& frame) { draw_test_pattern(frame, i, 50); }, options);
    CHECK(summary.output == out);
    CHECK(summary.frames_drawn == 50);
    CHECK(summary.frames_written == 75);
    CHECK(summary.duration_seconds == doctest::Approx(3.0));
    CHECK(summary.bytes == fs::file_size(out));
    CHECK(summary.wall_seconds > 0.0);
    CHECK(summary.draw_seconds > 0.0);
    CHECK(summary.encode_seconds > 0.0);
    const std::string text = log.str();
    CHECK(text.find("animation: writing '" + out +
                    "': H.264 MP4 (libx264 preset veryfast, crf 20") != std::string::npos);
    CHECK(text.find("320x180 px, 25/1 fps\n") != std::string::npos);
    CHECK(text.find("50 frames + 25 held = 75 frames, 3.00 s at 25 fps") != std::string::npos);
    CHECK(text.find("animation: wrote '" + out + "', 75 frames, 3.00 s") != std::string::npos);
    CHECK(dir.entries() == std::vector<std::string>{"game.mp4"});
  }

  TEST_CASE("driver: a progress bar on a terminal, none on a file") {
    SuiteDir dir, logs;
    {
      const Child child =
          run_driver({dir / "a.gif", "--frames", "20", "--size", "128x72"}, logs / "err");
      CHECK(child.exit_code() == 0);
      CHECK(child.stderr_text.empty());
    }
    // A pseudo-terminal as stderr.
    const int master = ::posix_openpt(O_RDWR | O_NOCTTY);
    REQUIRE(master >= 0);
    REQUIRE(::grantpt(master) == 0);
    REQUIRE(::unlockpt(master) == 0);
    const int slave = ::open(::ptsname(master), O_RDWR | O_NOCTTY);
    REQUIRE(slave >= 0);
    Child child;
    child.start({dir / "b.gif", "--frames", "20", "--size", "128x72", "--delay-ms", "20"}, "",
                slave);
    ::close(slave);
    std::string text;
    char buf[4096];
    for (;;) {
      pollfd p{master, POLLIN, 0};
      if (::poll(&p, 1, 10000) <= 0) break;
      const ssize_t n = ::read(master, buf, sizeof buf);
      if (n <= 0) break;  // EIO once the child closed its end
      text.append(buf, static_cast<std::size_t>(n));
    }
    child.wait();
    ::close(master);
    CHECK(child.exit_code() == 0);
    CHECK(text.find("\rframes 20/20 [") != std::string::npos);
    CHECK(text.find("fps") != std::string::npos);
    CHECK(std::count(text.begin(), text.end(), '\r') >= 2);  // redrawn, not reprinted
  }

  TEST_CASE("driver: SIGINT or SIGTERM mid-run stops cleanly and leaves no output") {
    for (const std::string name : {"run.mp4", "run.gif", "frames"}) {
      for (const int sig : {SIGINT, SIGTERM}) {
        CAPTURE(name);
        CAPTURE(sig);
        SuiteDir dir, logs;
        Child child;
        child.start({dir / name, "--frames", "1000", "--delay-ms", "20", "--size", "640x360"},
                    logs / "err");
        wait_for_output_to_start(dir);
        REQUIRE(::kill(child.pid, sig) == 0);
        child.wait();
        CHECK(child.exit_code() == 128 + sig);
        CHECK(child.stderr_text == "interrupted: '" + (dir / name) + "' not written\n");
        CHECK(dir.entries().empty());  // neither the output nor a temporary
      }
    }
  }

  TEST_CASE("driver: a second signal ends the run at once and still leaves no output") {
    for (const std::string name : {"run.mp4", "run.gif", "frames"}) {
      CAPTURE(name);
      SuiteDir dir, logs;
      Child child;
      // Slow frames: the second signal arrives while the first is still unnoticed, so it takes the
      // signal handler's immediate path (which must empty a frame directory itself).
      child.start({dir / name, "--frames", "1000", "--delay-ms", "300", "--size", "640x360"},
                  logs / "err");
      wait_for_output_to_start(dir);
      REQUIRE(::kill(child.pid, SIGINT) == 0);
      std::this_thread::sleep_for(30ms);
      REQUIRE(::kill(child.pid, SIGINT) == 0);
      child.wait();
      CHECK(child.exit_code() == 130);
      CHECK(child.stderr_text.find("interrupted: '" + (dir / name) + "' not written") !=
            std::string::npos);
      CHECK(dir.entries().empty());
    }
  }

  TEST_CASE("driver: a drawing failure or a full disk mid-run leaves no output") {
    for (const std::string name : {"run.mp4", "run.gif", "frames"}) {
      CAPTURE(name);
      SuiteDir dir, logs;
      const Child failed = run_driver(
          {dir / name, "--frames", "60", "--fail-at", "40", "--size", "640x360"}, logs / "err");
      CHECK(failed.exit_code() == 1);
      CHECK(failed.stderr_text == "failed: drawing frame 40 failed: synthetic drawing failure; '" +
                                      (dir / name) + "' not written\n");
      CHECK(dir.entries().empty());

      // RLIMIT_FSIZE makes writes past 20 kB fail with EFBIG, as a full disk fails with ENOSPC.
      const Child full = run_driver(
          {dir / name, "--frames", "1000", "--size", "640x360", "--fsize-limit", "20000"},
          logs / "err2");
      CHECK(full.exit_code() == 1);
      CHECK(full.stderr_text.find("File too large") != std::string::npos);
      CHECK(full.stderr_text.find("not written\n") != std::string::npos);
      CHECK(std::count(full.stderr_text.begin(), full.stderr_text.end(), '\n') == 1);
      CHECK(dir.entries().empty());
    }
  }

  TEST_CASE("driver: bad input exits 2 with one line before anything is written") {
    SuiteDir dir, logs;
    const Child child = run_driver({dir / "odd.mp4", "--size", "641x360"}, logs / "err");
    CHECK(child.exit_code() == 2);
    CHECK(child.stderr_text.find("needs an even frame size") != std::string::npos);
    CHECK(std::count(child.stderr_text.begin(), child.stderr_text.end(), '\n') == 1);
    CHECK(dir.entries().empty());
  }

  TEST_CASE("driver: peak memory is flat in the number of frames (1280x720)" *
            doctest::skip(k_sanitized_build)) {  // ASan's quarantine and shadow memory swamp the numbers
    for (const std::string name : {"mem.mp4", "mem.gif"}) {
      CAPTURE(name);
      SuiteDir dir, logs;
      const Child short_run = run_driver({dir / name, "--frames", "100", "--quiet"}, logs / "a");
      const Child long_run = run_driver({dir / name, "--frames", "1000", "--quiet"}, logs / "b");
      REQUIRE(short_run.exit_code() == 0);
      REQUIRE(long_run.exit_code() == 0);
      const auto short_kb = static_cast<double>(short_run.max_rss_kb);
      const auto long_kb = static_cast<double>(long_run.max_rss_kb);
      MESSAGE(name << ": peak RSS " << short_kb / 1024.0 << " MB for 100 frames, "
                   << long_kb / 1024.0 << " MB for 1000 frames");
      const double ratio = long_kb / short_kb;
      CHECK(ratio < 1.2);
      CHECK(ratio > 1.0 / 1.2);
      CHECK(long_run.max_rss_kb < 200 * 1024);
    }
  }

}  // TEST_SUITE
