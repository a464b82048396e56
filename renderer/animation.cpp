#include "tptdg/render/animation.hpp"

#include <pthread.h>
#include <signal.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <deque>
#include <exception>
#include <filesystem>
#include <iostream>
#include <mutex>
#include <thread>
#include <vector>

#include "frame_sinks_internal.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/atomic_output.hpp"
#include "tptdg/render/progress.hpp"

namespace tptdg::render {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// How often the waiting calling thread wakes to poll interrupts and redraw the progress bar.
constexpr auto k_poll_interval = std::chrono::milliseconds(50);

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

std::string fixed(double x, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
  return buf;
}

std::uintmax_t size_on_disk(const std::string& path) {
  std::error_code ec;
  if (!fs::is_directory(path, ec)) {
    const auto size = fs::file_size(path, ec);
    return ec ? 0 : size;
  }
  std::uintmax_t total = 0;
  for (const auto& entry : fs::directory_iterator(path, ec)) {
    const auto size = entry.file_size(ec);
    if (!ec) total += size;
  }
  return total;
}

// Work for the encoding thread, in order.
struct Item {
  enum class Kind { frame, hold, end };
  Kind kind = Kind::end;
  Image* image = nullptr;  // Kind::frame: returned to the free list once encoded
  int count = 0;           // Kind::hold: repeats of the last frame
};

// State shared by the calling thread and the encoding thread; everything but the atomics is
// guarded by `mutex`.
struct Shared {
  std::mutex mutex;
  std::condition_variable changed;
  std::deque<Image*> free;  // at most queue_frames + 2 entries: memory stays flat
  std::deque<Item> ready;   // at most queue_frames + 2 entries
  std::atomic<bool> abort{false};
  bool finished = false;     // the worker has returned (closed the sink or failed)
  bool closed = false;       // the sink was closed successfully
  std::exception_ptr error;  // the worker's failure
  std::atomic<int> written{0};
  double encode_seconds = 0.0;
};

void encode_items(FrameSink& sink, Shared& shared) {
  double busy = 0.0;
  try {
    for (;;) {
      Item item;
      {
        std::unique_lock lock(shared.mutex);
        shared.changed.wait(lock, [&] { return shared.abort.load() || !shared.ready.empty(); });
        if (shared.abort.load()) break;
        item = shared.ready.front();
        shared.ready.pop_front();
      }
      const auto start = Clock::now();
      if (item.kind == Item::Kind::frame) {
        sink.write_frame(*item.image);
        ++shared.written;
        std::lock_guard lock(shared.mutex);
        shared.free.push_back(item.image);
      } else if (item.kind == Item::Kind::hold) {
        for (int k = 0; k < item.count && !shared.abort.load(); ++k) {
          sink.repeat_last_frame();
          ++shared.written;
        }
      } else {
        sink.close();
        busy += seconds_since(start);
        std::lock_guard lock(shared.mutex);
        shared.closed = true;
        break;
      }
      busy += seconds_since(start);
      shared.changed.notify_all();
    }
  } catch (...) {
    std::lock_guard lock(shared.mutex);
    shared.error = std::current_exception();
  }
  std::lock_guard lock(shared.mutex);
  shared.encode_seconds = busy;
  shared.finished = true;
  shared.changed.notify_all();
}

// Starts `body` on a thread that never receives SIGINT or SIGTERM, so the signals reach the
// calling thread, which polls for them between frames.
std::thread start_without_signals(std::function<void()> body) {
  sigset_t block, old;
  sigemptyset(&block);
  sigaddset(&block, SIGINT);
  sigaddset(&block, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &block, &old);
  std::thread thread;
  try {
    thread = std::thread(std::move(body));
  } catch (...) {
    pthread_sigmask(SIG_SETMASK, &old, nullptr);
    throw;
  }
  pthread_sigmask(SIG_SETMASK, &old, nullptr);
  return thread;
}

std::string not_written(const std::string& output) {
  return "; '" + output + "' not written";
}

[[noreturn]] void rethrow_with_output(std::exception_ptr error, const std::string& output) {
  try {
    std::rethrow_exception(error);
  } catch (const Error& e) {
    throw Error(e.what() + not_written(output));
  } catch (const std::exception& e) {
    throw EncodeError(e.what() + not_written(output));
  } catch (...) {
    throw EncodeError("encoding failed with an unknown exception" + not_written(output));
  }
}

[[noreturn]] void throw_interrupted(const std::string& output) {
  throw Interrupted("interrupted: '" + output + "' not written", interrupt_signal());
}

}  // namespace

AnimationSummary encode_animation(FrameSink& sink, const DrawFrame& draw,
                                  const AnimationOptions& options) {
  const AnimationSpec& spec = sink.spec();
  if (!draw) throw Error("animation has no drawing callback; pass a function that draws frame i");
  if (options.queue_frames < 1 || options.queue_frames > 8) {
    throw Error("animation queue_frames " + std::to_string(options.queue_frames) +
                " is out of range; use 1 to 8 (2 is plenty)");
  }
  std::ostream& log = options.log != nullptr ? *options.log : std::cerr;
  const bool on_stderr = options.log == nullptr || options.log == &std::cerr;
  const bool show_progress =
      !options.quiet &&
      (options.progress == ProgressMode::always ||
       (options.progress == ProgressMode::automatic && on_stderr && stderr_is_terminal()));
  const bool verbose = options.verbose && !options.quiet;
  const int hold = hold_frame_count(spec);
  const int total = spec.frame_count + hold;
  const double duration = total / spec.fps;

  CooperativeInterrupts interrupts;
  const auto start = Clock::now();
  if (verbose) {
    log << "animation: writing '" << spec.output << "': " << sink.description() << "\n"
        << "animation: " << spec.frame_count << " frames + " << hold << " held = " << total
        << " frames, " << fixed(duration, 2) << " s at " << spec.fps << " fps\n"
        << std::flush;
  }

  Shared shared;
  std::vector<Image> pool(static_cast<std::size_t>(options.queue_frames) + 2,
                          Image(spec.width, spec.height));
  for (Image& image : pool) shared.free.push_back(&image);

  ProgressBar bar(log, show_progress, total);
  std::thread worker = start_without_signals([&] { encode_items(sink, shared); });
  const auto stop_worker = [&] {
    if (!worker.joinable()) return;
    {
      std::lock_guard lock(shared.mutex);
      shared.abort = true;
    }
    shared.changed.notify_all();
    worker.join();
  };

  // Waits until `ready()` holds (called with the lock held), polling for interrupts and worker
  // failures and redrawing the progress bar meanwhile.
  const auto wait_for = [&](auto ready) {
    std::unique_lock lock(shared.mutex);
    for (;;) {
      if (shared.error) rethrow_with_output(shared.error, spec.output);
      if (ready()) return;
      if (shared.finished) {
        throw EncodeError("the encoder stopped early" + not_written(spec.output));
      }
      if (interrupt_requested()) throw_interrupted(spec.output);
      shared.changed.wait_for(lock, k_poll_interval);
      lock.unlock();
      bar.update(shared.written.load());
      lock.lock();
    }
  };
  const auto push = [&](Item item) {
    {
      std::lock_guard lock(shared.mutex);
      shared.ready.push_back(item);
    }
    shared.changed.notify_all();
  };

  double draw_seconds = 0.0;
  try {
    for (int i = 0; i < spec.frame_count; ++i) {
      if (interrupt_requested()) throw_interrupted(spec.output);
      Image* image = nullptr;
      wait_for([&] { return !shared.free.empty(); });
      {
        std::lock_guard lock(shared.mutex);
        image = shared.free.front();
        shared.free.pop_front();
      }
      const auto drawing = Clock::now();
      try {
        draw(i, *image);
      } catch (const Error& e) {
        throw Error("frame " + std::to_string(i) + ": " + e.what() + not_written(spec.output));
      } catch (const std::exception& e) {
        throw EncodeError("drawing frame " + std::to_string(i) + " failed: " + e.what() +
                          not_written(spec.output));
      } catch (...) {
        throw EncodeError("drawing frame " + std::to_string(i) +
                          " failed with an unknown exception" + not_written(spec.output));
      }
      draw_seconds += seconds_since(drawing);
      try {
        detail::check_frame_size(*image, spec);
      } catch (const Error& e) {
        throw Error("frame " + std::to_string(i) + ": " + e.what() + not_written(spec.output));
      }
      push(Item{Item::Kind::frame, image, 0});
      bar.update(shared.written.load());
    }
    if (hold > 0) push(Item{Item::Kind::hold, nullptr, hold});
    push(Item{Item::Kind::end, nullptr, 0});
    wait_for([&] { return shared.closed; });
    worker.join();
    // A signal during close() still counts: the output is not visible yet.
    if (interrupt_requested()) throw_interrupted(spec.output);
    try {
      sink.commit();
    } catch (const std::exception& e) {
      throw EncodeError(e.what() + not_written(spec.output));
    }
  } catch (...) {
    bar.clear();
    stop_worker();
    throw;
  }
  bar.finish(shared.written.load());

  AnimationSummary summary;
  summary.output = spec.output;
  summary.frames_drawn = spec.frame_count;
  summary.frames_written = shared.written.load();
  summary.duration_seconds = summary.frames_written / spec.fps;
  summary.wall_seconds = seconds_since(start);
  summary.draw_seconds = draw_seconds;
  summary.encode_seconds = shared.encode_seconds;
  summary.bytes = size_on_disk(spec.output);
  if (verbose) {
    log << "animation: wrote '" << spec.output << "', " << summary.frames_written << " frames, "
        << fixed(summary.duration_seconds, 2) << " s, "
        << fixed(static_cast<double>(summary.bytes) / 1e6, 2) << " MB\n"
        << "animation: " << fixed(summary.wall_seconds, 2) << " s wall ("
        << fixed(summary.frames_written / std::max(summary.wall_seconds, 1e-9), 1)
        << " frames/s): drawing " << fixed(summary.draw_seconds, 2)
        << " s on the calling thread, encoding " << fixed(summary.encode_seconds, 2)
        << " s on the worker\n"
        << std::flush;
  }
  return summary;
}

AnimationSummary export_animation(const AnimationSpec& spec, const DrawFrame& draw,
                                  const AnimationOptions& options) {
  const std::unique_ptr<FrameSink> sink = make_frame_sink(spec, options.encoder);
  return encode_animation(*sink, draw, options);
}

}  // namespace tptdg::render
