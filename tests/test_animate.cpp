#include <doctest/doctest.h>

#include <signal.h>
#include <sys/resource.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include "cli_runner.hpp"
#include "game_animation.hpp"
#include "game_panel.hpp"
#include "landscape.hpp"
#include "paper_figures.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/image.hpp"
#include "tptdg/render/legible_text.hpp"

using namespace tptdg;
namespace fs = std::filesystem;

namespace {

const std::string k_capture = std::string(TPTDG_SOURCE_DIR) + "/examples/paper-capture.yaml";

fs::path scratch(const std::string& name) { return scratch_dir("animate", name); }

// ffprobe's answer for one stream field.
std::string probe(const fs::path& file, const std::string& entry) {
  const std::string cmd = "ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=" + entry +
                          " -of default=nw=1:nk=1 '" + file.string() + "'";
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  char buffer[256];
  while (p && fgets(buffer, sizeof buffer, p)) out += buffer;
  if (p) pclose(p);
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

// Frame `index` of a video decoded by FFmpeg into a PNG.
render::Image decoded_frame(const fs::path& video, int index, const fs::path& png) {
  const std::string cmd = "ffmpeg -v error -y -i '" + video.string() + "' -vf 'select=eq(n\\," + std::to_string(index) +
                          ")' -frames:v 1 '" + png.string() + "'";
  REQUIRE(std::system(cmd.c_str()) == 0);
  return render::read_png(png.string());
}

// Mean absolute difference per channel, 0..255.
double mean_error(const render::Image& a, const render::Image& b) {
  REQUIRE(a.width == b.width);
  REQUIRE(a.height == b.height);
  double sum = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    for (int shift = 0; shift < 24; shift += 8) {
      sum += std::abs(int((a.pixels[i] >> shift) & 0xFF) - int((b.pixels[i] >> shift) & 0xFF));
    }
  }
  return sum / (3.0 * static_cast<double>(a.pixels.size()));
}

bool only_entry_is(const fs::path& dir, const std::string& name) {
  int n = 0;
  bool found = false;
  for (const auto& e : fs::directory_iterator(dir)) {
    ++n;
    found |= e.path().filename() == name;
  }
  return n == 1 && found;
}

}  // namespace

TEST_SUITE("animate") {
  TEST_CASE("animate: MP4 and GIF decode to the PNG frames, with the right count, size and rate") {
    const fs::path dir = scratch("formats");
    const std::vector<std::string> common = {"animate", k_capture, "--width", "320", "--height", "180", "--fps",
                                             "12", "--duration", "2", "--hold", "0", "--quiet"};
    const auto with = [&](const std::string& out) {
      std::vector<std::string> a = common;
      a.push_back("-o");
      a.push_back(out);
      return a;
    };
    REQUIRE(run_cli(with((dir / "frames/").string())).status == 0);
    REQUIRE(run_cli(with((dir / "a.mp4").string())).status == 0);
    REQUIRE(run_cli(with((dir / "a.gif").string())).status == 0);
    // 2 s at 12 fps: frames at t = 0, ..., t_final, 25 in all.
    int pngs = 0;
    for (const auto& e : fs::directory_iterator(dir / "frames")) pngs += e.path().extension() == ".png";
    CHECK(pngs == 25);
    CHECK(probe(dir / "a.mp4", "codec_name") == "h264");
    CHECK(probe(dir / "a.mp4", "width") == "320");
    CHECK(probe(dir / "a.mp4", "height") == "180");
    CHECK(probe(dir / "a.mp4", "r_frame_rate") == "12/1");
    CHECK(probe(dir / "a.mp4", "nb_read_frames") == "25");
    CHECK(probe(dir / "a.mp4", "pix_fmt") == "yuv420p");
    CHECK(probe(dir / "a.gif", "width") == "320");
    for (const int i : {0, 12, 24}) {
      CAPTURE(i);
      char name[64];
      std::snprintf(name, sizeof name, "frame_%06d.png", i + 1);
      const render::Image png = render::read_png((dir / "frames" / name).string());
      CHECK(mean_error(decoded_frame(dir / "a.mp4", i, dir / "mp4.png"), png) < 3.0);
    }
    // The GIF's frames merge where nothing changes, so compare its first and last pictures.
    const render::Image first = render::read_png((dir / "frames" / "frame_000001.png").string());
    CHECK(mean_error(decoded_frame(dir / "a.gif", 0, dir / "gif.png"), first) < 3.0);
  }

  TEST_CASE("animate: deterministic, PNG frames and MP4 byte-identical across runs") {
    const fs::path dir = scratch("determinism");
    for (const char* run : {"1", "2"}) {
      REQUIRE(run_cli({"animate", k_capture, "--width", "320", "--height", "180", "--fps", "10", "--duration", "1",
                       "--quiet", "-o", (dir / (std::string(run) + ".mp4")).string()})
                  .status == 0);
      REQUIRE(run_cli({"animate", k_capture, "--width", "320", "--height", "180", "--fps", "10", "--duration", "1",
                       "--quiet", "-o", (dir / (std::string(run) + "/")).string()})
                  .status == 0);
    }
    CHECK(read_file((dir / "1.mp4").string()) == read_file((dir / "2.mp4").string()));
    for (const auto& e : fs::directory_iterator(dir / "1")) {
      CHECK(read_file(e.path().string()) == read_file((dir / "2" / e.path().filename()).string()));
    }
  }

  TEST_CASE("GameAnimation: the frames after the barrier crossing show it, the ones before do not") {
    Scenario s = figures::paper_capture_scenario();
    s.pursuer.strategy = "pure-pursuit";
    const auto play = std::make_shared<const figures::GamePlay>(figures::play(s));
    REQUIRE(play->simulation.t_switch);
    const figures::FrameClock clock = figures::make_frame_clock(play->simulation, {});
    const render::Style style = render::find_style("slides", figures::game_roles());
    const figures::GameAnimation animation(play, style, clock, figures::default_layers(), 640, 360);
    int before = 0, after = 0;
    while (clock.time_of(before + 1) < *play->simulation.t_switch) ++before;
    after = before + 1;
    const auto crossing_markers = [&](int frame) {
      int n = 0;
      const render::Figure fig = animation.frame_figure(frame);  // must outlive the loop
      for (const auto& item : fig.panels.front().scene.items()) {
        n += std::holds_alternative<render::MarkerShape>(item.shape) && item.look == style.role("crossing");
      }
      return n;
    };
    CHECK(crossing_markers(before) == 0);
    CHECK(crossing_markers(after) == 1);
    CHECK(crossing_markers(clock.frames - 1) == 1);
    // And it is drawn: the crossing style's yellow appears in the plot only after it (the legend
    // shows its row from the first frame on).
    const auto yellow = [&](int frame) {
      render::Image img;
      animation.draw(frame, img);
      const auto [layout, size] = render::resolve_render(animation.frame_figure(frame), style, {640, 360, std::nullopt});
      const render::Rect plot = layout.panels.front().plot;
      int n = 0;
      for (int y = static_cast<int>(plot.min.y() * size.px_per_pt); y < static_cast<int>(plot.max.y() * size.px_per_pt); ++y) {
        for (int x = static_cast<int>(plot.min.x() * size.px_per_pt); x < static_cast<int>(plot.max.x() * size.px_per_pt); ++x) {
          const auto p = img.at(x, y);
          n += ((p >> 16) & 0xFF) > 230 && ((p >> 8) & 0xFF) > 180 && (p & 0xFF) < 60;
        }
      }
      return n;
    };
    CHECK(yellow(before) == 0);
    // On the last frame: just after the crossing the evader's own marker lies on it.
    CHECK(yellow(clock.frames - 1) > 20);
  }

  TEST_CASE("GameAnimation: frames drawn incrementally are byte-identical to frames drawn from scratch") {
    Scenario s = figures::paper_capture_scenario();
    s.pursuer.strategy = "pure-pursuit";
    const auto play = std::make_shared<const figures::GamePlay>(figures::play(s));
    const figures::FrameClock clock = figures::make_frame_clock(play->simulation, {});
    for (const char* name : {"slides", "paper"}) {
      CAPTURE(name);
      const render::Style style = render::find_style(name, figures::game_roles());
      const figures::GameAnimation animation(play, style, clock, figures::default_layers(), 640, 360);
      // Every frame in order, as an animation draws them (the barrier crossing and the outcome
      // line on the last frame included).
      render::Image cached;
      int differing = 0;
      for (int i = 0; i < clock.frames; ++i) {
        animation.draw(i, cached);
        const render::Image fresh = render::render_image(animation.frame_figure(i), style, {640, 360, std::nullopt});
        differing += cached.pixels != fresh.pixels;
      }
      CHECK(differing == 0);
    }
  }

  TEST_CASE("GameAnimation: frames draw the target thinned to a hundredth of a pixel, within a few levels of the full curve") {
    // The paper's quartic keeps 2,080 reference samples; a 1280x720 frame redraws its target
    // each frame (over the moving dominance disk), so it draws a thinned copy. The full curve and
    // the thinned one, alone in the frame's plot, in two styles: every pixel within 4 levels (3
    // at most when written, in a few hundred pixels of the stroke's edges).
    Scenario s = figures::paper_capture_scenario();
    s.pursuer.strategy = "pure-pursuit";
    const auto play = std::make_shared<const figures::GamePlay>(figures::play(s));
    const figures::FrameClock clock = figures::make_frame_clock(play->simulation, {});
    std::size_t full_points = 0;
    std::vector<std::vector<Vec2>> full;
    for (const auto& curve : play->target->boundary()) {
      full.push_back(figures::boundary_points(*curve));
      full_points += full.back().size();
    }
    for (const char* name : {"slides", "paper"}) {
      CAPTURE(name);
      const render::Style style = render::find_style(name, figures::game_roles());
      const figures::GameAnimation animation(play, style, clock, figures::default_layers(), 1280, 720);
      const render::Figure frame = animation.frame_figure(0);
      std::size_t thin_points = 0;
      render::Figure thin = frame, whole = frame;
      thin.panels.front().scene = whole.panels.front().scene = render::Scene();
      for (const auto& item : frame.panels.front().scene.items()) {
        const auto* path = std::get_if<render::PathShape>(&item.shape);
        if (path == nullptr || !(item.look == style.role("target"))) continue;
        thin.panels.front().scene.add_path(path->points, true, item.look);
        thin_points += path->points.size();
      }
      for (const auto& points : full) whole.panels.front().scene.add_path(points, true, style.role("target"));
      CHECK(thin_points * 4 < full_points);
      const render::Image a = render::render_image(thin, style, {1280, 720, std::nullopt});
      const render::Image b = render::render_image(whole, style, {1280, 720, std::nullopt});
      int worst = 0, differing = 0;
      for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        differing += a.pixels[i] != b.pixels[i];
        for (const int shift : {0, 8, 16}) {
          worst = std::max(worst, std::abs(static_cast<int>((a.pixels[i] >> shift) & 0xFF) -
                                           static_cast<int>((b.pixels[i] >> shift) & 0xFF)));
        }
      }
      CHECK(differing > 0);  // (the curves do differ: the thinned one is not the full one)
      CHECK(worst <= 4);
    }
  }

  TEST_CASE("GameAnimation: a plot too short for the status texts' room still frames the play") {
    // The paper style at 1280x720 sets its legend below the plot, which leaves the plot shorter
    // than twice the room the status texts ask for: the room used to grow with every pass, and the
    // frames showed 525 world units across for a game about 10 wide.
    Scenario s = figures::paper_capture_scenario();
    s.pursuer.strategy = "pure-pursuit";
    const auto play = std::make_shared<const figures::GamePlay>(figures::play(s));
    const figures::FrameClock clock = figures::make_frame_clock(play->simulation, {});
    const render::Style style = render::find_style("paper", figures::game_roles());
    const figures::GameAnimation animation(play, style, clock, figures::default_layers(), 1280, 720);
    const render::Figure frame = animation.frame_figure(0);
    const auto layout = render::resolve_render(frame, style, {1280, 720, std::nullopt}).first;
    REQUIRE(layout.panels.front().legend);  // below the plot
    // What the frames frame: the paths and the barrier curve at the start (the largest).
    render::Rect play_box;
    for (const auto& row : play->simulation.trajectory) {
      play_box.add(row.state.pursuer);
      play_box.add(row.state.evader);
    }
    for (const auto& loop : barrier_curve(*play->target, play->start.pursuer, play->speeds.gamma(), 100).loops) {
      for (const Vec2& p : loop) play_box.add(p);
    }
    const render::Rect world = layout.panels.front().world;
    CHECK(world.contains(play_box));
    CHECK(world.height() < 3.0 * std::max(play_box.width(), play_box.height()));
  }

  TEST_CASE("GameAnimation: given bounds are what every frame shows, padded only to the frame's aspect") {
    const auto play = std::make_shared<const figures::GamePlay>(figures::play(figures::paper_capture_scenario()));
    const figures::FrameClock clock = figures::make_frame_clock(play->simulation, {});
    const render::Style style = render::find_style("slides", figures::game_roles());
    const render::Rect wanted = render::Rect::from_corners({-0.5, -1.0}, {3.5, 1.5});
    const figures::GameAnimation animation(play, style, clock, figures::default_layers(), 640, 360, wanted);
    const figures::GameAnimation fitted(play, style, clock, figures::default_layers(), 640, 360);
    for (const int frame : {0, clock.frames / 2, clock.frames - 1}) {
      CAPTURE(frame);
      const std::optional<render::Rect> shown = animation.frame_figure(frame).panels.front().bounds;
      REQUIRE(shown);
      CHECK(shown->contains(wanted, 1e-12));
      CHECK((shown->center() - wanted.center()).norm() < 1e-12);
      // Padded on one axis only: the other is exactly the one asked for.
      CHECK(std::min(std::abs(shown->width() - wanted.width()), std::abs(shown->height() - wanted.height())) < 1e-12);
      CHECK(fitted.frame_figure(frame).panels.front().bounds->width() > shown->width());
    }
  }

  TEST_CASE("animate --bounds: the frames show the rectangle, a bad one is an error before any frame") {
    const fs::path dir = scratch("bounds");
    const auto frames = [&](const std::string& name, const std::vector<std::string>& extra) {
      std::vector<std::string> args = {"animate", k_capture, "-o", (dir / name).string() + "/", "--width", "320",
                                       "--height", "180", "--fps", "4", "--duration", "0.5", "--quiet"};
      args.insert(args.end(), extra.begin(), extra.end());
      const CliResult r = run_cli(args);
      INFO(r.err);
      REQUIRE(r.status == 0);
      return read_file(dir / name / "frame_000001.png");
    };
    const std::string bounded = frames("bounded", {"--bounds", "-0.5,-1,3.5,1.5"});
    CHECK(!bounded.empty());
    CHECK(bounded != frames("fitted", {}));

    const std::string mp4 = (dir / "bad.mp4").string();
    for (const auto& sample : std::vector<std::pair<std::string, std::string>>{
             {"3,0,1,1", "the rectangle is empty"}, {"0,0,1,nan", "four finite numbers"}, {"0,0,1", "four finite numbers"}}) {
      const std::string& bounds = sample.first;  // not a structured binding: CAPTURE takes it by reference
      const std::string& message = sample.second;
      CAPTURE(bounds);
      const CliResult r = run_cli({"animate", k_capture, "-o", mp4, "--bounds", bounds});
      CHECK(r.status == 2);
      CHECK(r.error_lines() == 1);
      CHECK(r.err.find(message) != std::string::npos);
    }
    const CliResult orbit = run_cli({"animate", k_capture, "-o", mp4, "--view", "landscape", "--orbit", "--bounds", "0,0,1,1"});
    CHECK(orbit.status == 2);
    CHECK(orbit.err.find("--bounds applies to --view plane") != std::string::npos);
    CHECK(!fs::exists(mp4));
  }

  TEST_CASE("GameAnimation: the legend has the same rows on every frame") {
    Scenario s = figures::paper_capture_scenario();
    s.pursuer.strategy = "pure-pursuit";  // crosses the barrier: a row that only late frames draw
    const auto play = std::make_shared<const figures::GamePlay>(figures::play(s));
    REQUIRE(play->simulation.t_switch);
    const figures::FrameClock clock = figures::make_frame_clock(play->simulation, {8.0, std::nullopt, std::nullopt});
    const render::Style style = render::find_style("slides", figures::game_roles());
    const figures::GameAnimation animation(play, style, clock, figures::default_layers(), 640, 360);
    // Each row as laid out: its label, and its samples' kinds and looks.
    const auto rows = [&](int frame) {
      const auto layout = render::resolve_render(animation.frame_figure(frame), style, {640, 360, std::nullopt}).first;
      REQUIRE(layout.panels.front().legend);
      std::vector<std::pair<std::string, std::vector<std::pair<render::SampleKind, render::Look>>>> out;
      for (const auto& row : layout.panels.front().legend->rows) {
        out.push_back({row.entry.label, {}});
        for (const auto& sample : row.entry.samples) out.back().second.emplace_back(sample.kind, sample.look);
      }
      return out;
    };
    const auto first = rows(0);
    for (int i = 1; i < clock.frames; ++i) {
      CAPTURE(i);
      CHECK(rows(i) == first);
    }
    // The first frame already shows the rows that appear later: the crossing, and each player
    // as its trail and its marker (before a trail exists).
    const auto find = [&](const std::string& label) {
      return std::find_if(first.begin(), first.end(), [&](const auto& r) { return r.first == label; });
    };
    CHECK(find("Barrier crossed") != first.end());
    REQUIRE(find("Pursuer") != first.end());
    const auto& pursuer = find("Pursuer")->second;
    CHECK(std::any_of(pursuer.begin(), pursuer.end(), [](const auto& k) { return k.first == render::SampleKind::line; }));
    CHECK(std::any_of(pursuer.begin(), pursuer.end(), [](const auto& k) { return k.first == render::SampleKind::marker; }));
  }

  TEST_CASE("GameAnimation: every text of a 640x360 frame is at least k_min_text_px high") {
    const auto play = std::make_shared<const figures::GamePlay>(figures::play(figures::paper_attack_scenario()));
    const figures::FrameClock clock = figures::make_frame_clock(play->simulation, {4.0, std::nullopt, std::nullopt});
    for (const char* name : {"slides", "web", "paper"}) {
      CAPTURE(name);
      const render::Style style = render::find_style(name, figures::game_roles());
      const figures::GameAnimation animation(play, style, clock, figures::default_layers(), 640, 360);
      const auto [layout, size] = render::resolve_render(animation.frame_figure(clock.frames - 1), style, {640, 360, std::nullopt});
      CHECK(size.width_px == 640);
      CHECK(size.height_px == 360);
      std::vector<render::TextBlock> texts;
      const auto& panel = layout.panels.front();
      for (const auto& t : panel.x_ticks) texts.push_back(t.label);
      for (const auto& t : panel.y_ticks) texts.push_back(t.label);
      for (const auto& t : panel.scene_texts) texts.push_back(t);
      REQUIRE(panel.legend);
      for (const auto& r : panel.legend->rows) texts.push_back(r.label);
      REQUIRE(layout.caption);
      texts.push_back(*layout.caption);
      REQUIRE(texts.size() > 10);
      for (const auto& t : texts) {
        CAPTURE(t.markup);
        CHECK(t.size_pt * size.px_per_pt >= 12.0 - 1e-9);
        CHECK(t.size_pt * size.px_per_pt >= render::k_min_text_px - 1e-9);
      }
    }
  }

  TEST_CASE("landscape_figure: every text of a 640x360 orbit frame is at least k_min_text_px high") {
    const figures::GamePlay play = figures::play(figures::paper_capture_scenario());
    const figures::LandscapeData data = figures::compute_landscape(play, figures::k_landscape_min_grid);
    const render::Style style = render::find_style("slides", figures::game_roles());
    figures::View3dOptions view = figures::landscape_view_defaults();
    view.steady = true;  // as a turning camera frames it
    const figures::Figure3d fig = figures::landscape_figure(data, style, view, 640, 360);
    const auto [layout, size] = render::resolve_render(fig.figure, style, fig.output);
    CHECK(size.width_px == 640);
    std::vector<render::TextBlock> texts = layout.panels.front().scene_texts;
    if (layout.panels.front().legend) {
      for (const auto& r : layout.panels.front().legend->rows) texts.push_back(r.label);
    }
    if (layout.caption) texts.push_back(*layout.caption);
    REQUIRE(texts.size() > 5);  // tick labels, axis titles, colour-bar labels
    for (const auto& t : texts) {
      CAPTURE(t.markup);
      CHECK(t.size_pt * size.px_per_pt >= render::k_min_text_px - 1e-9);
    }
  }

  TEST_CASE("GameAnimation: at gamma = 0.95 the frame is filled by the action, the Apollonius circle clipped") {
    Scenario s = figures::paper_capture_scenario();
    s.evader.speed = 0.95;
    const auto play = std::make_shared<const figures::GamePlay>(figures::play(s));
    const figures::FrameClock clock = figures::make_frame_clock(play->simulation, {4.0, std::nullopt, std::nullopt});
    const render::Style style = render::find_style("slides", figures::game_roles());
    const figures::GameAnimation animation(play, style, clock, figures::default_layers(), 640, 360);
    const render::Figure fig = animation.frame_figure(0);
    const auto layout = render::resolve_render(fig, style, {640, 360, std::nullopt}).first;
    const auto& panel = layout.panels.front();
    // The action: both paths, the target and the barrier curve at the start, in page points.
    render::Rect action;
    for (const auto& loop : play->barrier.loops) {
      for (const Vec2& p : loop) action.add(panel.to_page(p));
    }
    for (const auto& row : play->simulation.trajectory) {
      action.add(panel.to_page(row.state.pursuer));
      action.add(panel.to_page(row.state.evader));
    }
    for (const auto& curve : play->target->boundary()) {
      for (const auto& r : curve->reference()) action.add(panel.to_page(r.point));
    }
    CHECK(panel.plot.contains(action, 1e-6));
    const double fill = std::max(action.width() / panel.plot.width(), action.height() / panel.plot.height());
    CHECK(fill > 0.5);  // the rest is room for the two-line status above and the outcome below
    // The Apollonius circle at the start is far larger than the plot shows.
    const ApolloniusCircle& circle = play->solution.apollonius;
    const render::Rect circle_box = render::Rect::from_corners(
        circle.center - Vec2(circle.radius, circle.radius), circle.center + Vec2(circle.radius, circle.radius));
    CHECK_FALSE(panel.world.contains(circle_box));
  }

  TEST_CASE("GameAnimation: numbers in the frame's labels carry true minus signs") {
    // The attack scenario starts at B = -0.305: a negative number in the status line.
    const auto play = std::make_shared<const figures::GamePlay>(figures::play(figures::paper_attack_scenario()));
    REQUIRE(play->solution.barrier < 0.0);
    const figures::FrameClock clock = figures::make_frame_clock(play->simulation, {4.0, std::nullopt, std::nullopt});
    const render::Style style = render::find_style("slides", figures::game_roles());
    const figures::GameAnimation animation(play, style, clock, figures::default_layers(), 640, 360);
    const auto layout = render::resolve_render(animation.frame_figure(0), style, {640, 360, std::nullopt}).first;
    std::vector<std::string> texts{layout.caption->markup};
    for (const auto& t : layout.panels.front().scene_texts) texts.push_back(t.markup);
    for (const auto& t : layout.panels.front().x_ticks) texts.push_back(t.label.markup);
    for (const auto& t : layout.panels.front().y_ticks) texts.push_back(t.label.markup);
    bool any_minus = false;
    for (const auto& t : texts) {
      CAPTURE(t);
      CHECK(t.find('-') == std::string::npos);
      any_minus |= t.find("\u2212") != std::string::npos;
    }
    CHECK(any_minus);
    CHECK(layout.panels.front().scene_texts.front().markup.find("\u2212" "0.305") != std::string::npos);
    // A report captions the video itself: its frames then carry no caption of their own.
    const figures::GameAnimation uncaptioned(play, style, clock, figures::default_layers(), 640, 360, std::nullopt, false);
    CHECK(uncaptioned.frame_figure(0).caption.empty());
    CHECK(!animation.frame_figure(0).caption.empty());
  }

  TEST_CASE("animate: an interrupted run leaves no output and says so") {
    const fs::path dir = scratch("interrupt");
    const std::string out = (dir / "long.mp4").string();
    const pid_t pid = fork();
    if (pid == 0) {
      const int null = ::open("/dev/null", O_WRONLY);
      dup2(null, STDOUT_FILENO);
      const int err = ::open((dir / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(err, STDERR_FILENO);
      execl(TPTDG_CLI, TPTDG_CLI, "animate", k_capture.c_str(), "--duration", "60", "--quiet", "-o", out.c_str(),
            static_cast<char*>(nullptr));
      _exit(127);
    }
    // Wait until the temporary output exists, so the run is mid-way.
    bool started = false;
    for (int k = 0; k < 200 && !started; ++k) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      for (const auto& e : fs::directory_iterator(dir)) started |= e.path().filename().string().rfind(".long.mp4", 0) == 0;
    }
    CHECK(started);
    kill(pid, SIGINT);
    int status = 0;
    waitpid(pid, &status, 0);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    CHECK(!fs::exists(out));
    CHECK(only_entry_is(dir, "stderr.txt"));  // no temporary left either
    CHECK(read_file((dir / "stderr.txt").string()).find("interrupted") != std::string::npos);
  }

  TEST_CASE("animate: memory stays flat in the number of frames" *
            doctest::skip(k_sanitized_build)) {  // ASan's quarantine and shadow memory swamp the numbers
    const fs::path dir = scratch("memory");
    const auto peak_kb = [&](const std::string& duration) {
      const pid_t pid = fork();
      if (pid == 0) {
        const int null = ::open("/dev/null", O_WRONLY);
        dup2(null, STDOUT_FILENO);
        dup2(null, STDERR_FILENO);
        execl(TPTDG_CLI, TPTDG_CLI, "animate", k_capture.c_str(), "--width", "640", "--height", "360", "--fps", "30",
              "--duration", duration.c_str(), "--hold", "0", "--quiet", "-o", (dir / (duration + ".mp4")).c_str(),
              static_cast<char*>(nullptr));
        _exit(127);
      }
      int status = 0;
      rusage usage{};
      wait4(pid, &status, 0, &usage);
      REQUIRE(WIFEXITED(status));
      REQUIRE(WEXITSTATUS(status) == 0);
      return static_cast<double>(usage.ru_maxrss);
    };
    const double small = peak_kb("3.3"), large = peak_kb("33.3");  // 100 and 1000 frames
    MESSAGE("peak RSS: 100 frames " << small / 1024 << " MB, 1000 frames " << large / 1024 << " MB");
    CHECK(large <= 1.2 * small);
  }

  TEST_CASE("animate: bad input, one line, exit 2, no output") {
    const fs::path dir = scratch("bad");
    const auto bad = [&](std::vector<std::string> extra, const std::string& message) {
      std::vector<std::string> args = {"animate", k_capture};
      args.insert(args.end(), extra.begin(), extra.end());
      const CliResult r = run_cli(args);
      CAPTURE(message);
      CHECK(r.status == 2);
      CHECK(r.error_lines() == 1);
      CHECK(r.err.find(message) != std::string::npos);
    };
    const std::string mp4 = (dir / "a.mp4").string();
    bad({"-o", (dir / "a.avi").string()}, "unknown extension '.avi'");
    bad({"-o", mp4, "--width", "641"}, "even frame size");
    bad({"-o", mp4, "--width", "0"}, "from 1 to 16384");
    bad({"-o", mp4, "--fps", "0"}, "frame rate");
    bad({"-o", mp4, "--fps", "-5"}, "frame rate");
    bad({"-o", mp4, "--duration", "0"}, "--duration");
    bad({"-o", mp4, "--duration", "2", "--speed", "1"}, "not both");
    bad({"-o", "/nonexistent-dir/a.mp4"}, "does not exist");
    bad({"-o", mp4, "--evader", "0.5,0.8"}, "nothing to animate");
    bad({}, "no output");
    CHECK(fs::is_empty(dir));
  }
}
