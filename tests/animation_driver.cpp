// Test driver: exports the synthetic test pattern through the frame pipeline like the animate
// command will, with knobs to make it slow, fail mid-run or hit a file size limit. Exit status as
// the CLI: 0 done, 2 bad input (tptdg::Error), 1 failure, 128 + signal when interrupted.
//
//   tptdg_animation_driver OUT [--frames N] [--size WxH] [--fps F] [--hold S] [--delay-ms D]
//                              [--fail-at K] [--fsize-limit BYTES] [--threads T] [--crf C]
//                              [--preset P] [--quiet]
//                              [--verbose] [--progress]
#include <sys/resource.h>

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>
#include <thread>

#include "tptdg/error.hpp"
#include "tptdg/render/animation.hpp"
#include "tptdg/render/test_pattern.hpp"

namespace render = tptdg::render;

int main(int argc, char** argv) {
  try {
    if (argc < 2) throw tptdg::Error("usage: tptdg_animation_driver OUT [options]");
    render::AnimationSpec spec;
    spec.output = argv[1];
    spec.width = 1280;
    spec.height = 720;
    spec.frame_count = 30;
    render::AnimationOptions options;
    int delay_ms = 0;
    int fail_at = -1;
    for (int i = 2; i < argc; ++i) {
      const std::string arg = argv[i];
      const auto value = [&]() -> std::string {
        if (i + 1 >= argc) throw tptdg::Error(arg + " needs a value");
        return argv[++i];
      };
      if (arg == "--frames")
        spec.frame_count = std::stoi(value());
      else if (arg == "--size") {
        const std::string v = value();
        spec.width = std::stoi(v.substr(0, v.find('x')));
        spec.height = std::stoi(v.substr(v.find('x') + 1));
      } else if (arg == "--fps")
        spec.fps = std::stod(value());
      else if (arg == "--hold")
        spec.hold_seconds = std::stod(value());
      else if (arg == "--delay-ms")
        delay_ms = std::stoi(value());
      else if (arg == "--fail-at")
        fail_at = std::stoi(value());
      else if (arg == "--threads")
        options.encoder.threads = std::stoi(value());
      else if (arg == "--crf")
        options.encoder.crf = std::stoi(value());
      else if (arg == "--preset")
        options.encoder.preset = value();
      else if (arg == "--quiet")
        options.quiet = true;
      else if (arg == "--verbose")
        options.verbose = true;
      else if (arg == "--progress")
        options.progress = render::ProgressMode::always;
      else if (arg == "--fsize-limit") {
        // Simulates a full disk: writes past the limit fail with EFBIG instead of killing us.
        std::signal(SIGXFSZ, SIG_IGN);
        rlimit limit{};
        limit.rlim_cur = limit.rlim_max = std::stoull(value());
        if (setrlimit(RLIMIT_FSIZE, &limit) != 0) throw std::runtime_error("setrlimit failed");
      } else {
        throw tptdg::Error("unknown option '" + arg + "'");
      }
    }
    const int count = spec.frame_count;
    const render::AnimationSummary summary = render::export_animation(
        spec,
        [&](int index, render::Image& frame) {
          if (index == fail_at) throw std::runtime_error("synthetic drawing failure");
          if (delay_ms > 0) std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
          render::draw_test_pattern(frame, index, count);
        },
        options);
    if (!options.quiet) {
      std::printf("%d frames %.3f s wall %.3f s draw %.3f s encode %ju bytes\n",
                  summary.frames_written, summary.wall_seconds, summary.draw_seconds,
                  summary.encode_seconds, summary.bytes);
    }
    return 0;
  } catch (const render::Interrupted& e) {
    std::cerr << e.what() << "\n";
    return 128 + e.signal();
  } catch (const tptdg::Error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "failed: " << e.what() << "\n";
    return 1;
  }
}
