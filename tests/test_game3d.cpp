// Tests of the game in space (game3d.hpp): simulated paths that end where the solution says, the
// content's surfaces and legend, renders that are byte-identical and show the target where it
// projects, and `render` of a 3-D scenario from the command line with its errors.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_runner.hpp"
#include "game3d.hpp"
#include "game3d_animation.hpp"
#include "game_panel.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/image.hpp"

using namespace tptdg;
using render::Vec3;

namespace {

const std::string k_examples = std::string(TPTDG_SOURCE_DIR) + "/examples/";

const figures::Game3dData& example(const std::string& name) {
  static const figures::Game3dData sphere = figures::compute_game3d(load_scenario(k_examples + "sphere-3d.yaml"));
  static const figures::Game3dData ellipsoid =
      figures::compute_game3d(load_scenario(k_examples + "ellipsoid-3d.yaml"));
  return name == "sphere" ? sphere : ellipsoid;
}

const render::Style& style(const std::string& name = "paper") {
  static const render::Style paper = render::find_style("paper", figures::game_roles());
  static const render::Style slides = render::find_style("slides", figures::game_roles());
  static const render::Style web = render::find_style("web", figures::game_roles());
  return name == "slides" ? slides : name == "web" ? web : paper;
}

struct Rgb {
  int r, g, b;
};

Rgb pixel(const render::Image& image, double x, double y) {
  const std::uint32_t p = image.at(static_cast<int>(x), static_cast<int>(y));
  return {static_cast<int>((p >> 16) & 0xFF), static_cast<int>((p >> 8) & 0xFF), static_cast<int>(p & 0xFF)};
}

bool has_label(const std::vector<figures::LegendEntry3d>& legend, const std::string& label) {
  return std::any_of(legend.begin(), legend.end(), [&](const auto& e) { return e.label.find(label) != std::string::npos; });
}

}  // namespace

TEST_SUITE("game3d") {
  TEST_CASE("compute_game3d: the simulated optimal paths are straight and end where the solution's terminal point says") {
    // Optimal play runs straight at the terminal point: every kept sample lies on the chord.
    const auto straight = [](const std::vector<Vec3>& path) {
      double off = 0.0;
      const Vec3 u = (path.back() - path.front()).normalized();
      for (const Vec3& p : path) off = std::max(off, ((p - path.front()) - (p - path.front()).dot(u) * u).norm());
      return off;
    };
    SUBCASE("capture game (sphere): both players reach x* together, to the capture radius") {
      const figures::Game3dData& d = example("sphere");
      REQUIRE(d.solution.game == GameKind::capture);
      REQUIRE(d.simulation.outcome == Outcome::capture);
      REQUIRE(d.pursuer_path.size() >= 2u);
      CHECK(d.pursuer_path.size() == d.simulation.trajectory.size());
      CHECK((d.pursuer_path.front() - d.start.pursuer).norm() == 0.0);
      CHECK((d.evader_path.front() - d.start.evader).norm() == 0.0);
      CHECK(straight(d.pursuer_path) < 1e-9);
      CHECK(straight(d.evader_path) < 1e-9);
      // Caught when the gap closes to r: up to r / (vP - vE) before both would stand on x*.
      const double r = d.simulation.capture_radius, left = d.solution.terminal_time - d.simulation.t_final;
      CHECK((d.evader_path.back() - d.pursuer_path.back()).norm() <= r * (1.0 + 1e-9));
      CHECK(left >= -1e-9);
      CHECK(left <= r / (d.speeds.pursuer - d.speeds.evader));
      CHECK((d.pursuer_path.back() - d.solution.point).norm() == doctest::Approx(d.speeds.pursuer * left).epsilon(1e-7));
      CHECK((d.evader_path.back() - d.solution.point).norm() == doctest::Approx(d.speeds.evader * left).epsilon(1e-7));
      // x* lies outside the target by the value Vc = B.
      CHECK(d.target->project(d.solution.point).distance == doctest::Approx(d.solution.value).epsilon(1e-9));
    }
    SUBCASE("attack game (ellipsoid): the evader reaches x+, the pursuer is Va short of it") {
      const figures::Game3dData& d = example("ellipsoid");
      REQUIRE(d.solution.game == GameKind::attack);
      REQUIRE(d.simulation.outcome == Outcome::attack);
      REQUIRE(d.evader_path.size() >= 2u);
      CHECK(straight(d.pursuer_path) < 1e-9);
      CHECK(straight(d.evader_path) < 1e-9);
      CHECK((d.evader_path.back() - d.solution.point).norm() < 1e-8);
      CHECK(std::abs(d.target->h(d.solution.point)) < 1e-6);
      CHECK((d.pursuer_path.back() - d.solution.point).norm() == doctest::Approx(d.solution.value).epsilon(1e-8));
      CHECK(d.simulation.t_final == doctest::Approx(d.solution.terminal_time).epsilon(1e-9));
    }
    CHECK(example("sphere").caption.find("the pursuer wins") != std::string::npos);
    CHECK(example("ellipsoid").caption.find("the evader wins") != std::string::npos);
    CHECK(example("ellipsoid").caption.find("ellipsoid centre") != std::string::npos);
  }

  TEST_CASE("compute_game3d: 2-D scenarios and strategies with a point of the plane are errors") {
    CHECK_THROWS_AS(figures::compute_game3d(load_scenario(k_examples + "circle.yaml")), Error);
    Scenario s = load_scenario(k_examples + "sphere-3d.yaml");
    s.evader.strategy = "straight:1,2";
    CHECK_THROWS_WITH_AS(figures::compute_game3d(s), doctest::Contains("use straight:X,Y,Z"), Error);
    s.evader.strategy = "pure-pursuit";
    CHECK_THROWS_WITH_AS(figures::compute_game3d(s), doctest::Contains("pure-evasion or straight:X,Y,Z"), Error);
  }

  TEST_CASE("compute_game3d: any strategy plays, pure pursuit from the sphere's start is simulated, not drawn straight") {
    Scenario s = load_scenario(k_examples + "sphere-3d.yaml");
    s.pursuer.strategy = "pure-pursuit";
    s.evader.strategy = "straight:0,0,0";  // at the target's centre
    const figures::Game3dData d = figures::compute_game3d(s);
    CHECK(d.pursuer_path.size() == d.simulation.trajectory.size());
    CHECK(d.pursuer_path.size() > 2u);  // a curve: pure pursuit bends towards a moving evader
    CHECK(d.evader_path.back() == d.simulation.final_state.evader);
    CHECK(d.caption.find("pursuer pure pursuit, evader straight to (0,0,0)") != std::string::npos);
    CHECK(d.caption.find(to_string(d.simulation.outcome)) != std::string::npos);
    // The straight evader heads for the centre until the game ends: at the sphere (attack) or caught.
    const Vec3 u = (d.evader_path.back() - d.start.evader).normalized();
    CHECK((u + d.start.evader.normalized()).norm() < 1e-9);
    if (d.simulation.outcome == Outcome::attack) CHECK(d.evader_path.back().norm() == doctest::Approx(1.0).epsilon(1e-9));
  }

  TEST_CASE("game3d_at: the players move along their simulated paths and optimal play keeps the terminal point") {
    for (const std::string name : {"sphere", "ellipsoid"}) {
      CAPTURE(name);
      const figures::Game3dData& d = example(name);
      const double end = d.simulation.t_final;
      for (const double f : {0.0, 0.3, 0.75, 1.0}) {
        CAPTURE(f);
        const figures::Game3dData now = figures::game3d_at(d, f * end);
        const double moved = std::min(f, 1.0 - 1e-6);
        // Optimal play is straight at the players' speeds along their optimal headings.
        const double t = moved * end;
        CHECK((now.start.pursuer - (d.start.pursuer + d.speeds.pursuer * t * d.solution.u_pursuer)).norm() < 1e-9);
        CHECK((now.start.evader - (d.start.evader + d.speeds.evader * t * d.solution.u_evader)).norm() < 1e-9);
        CHECK(now.solution.game == d.solution.game);
        CHECK((now.solution.point - d.solution.point).norm() < 1e-5 * d.target->size());
        CHECK(now.solution.terminal_time == doctest::Approx(d.solution.terminal_time - t).epsilon(1e-5));
        CHECK(now.pursuer_path == d.pursuer_path);
        // The barrier surface is the one of the pursuer where it is now: B = 0 on it.
        for (std::size_t i = 0; i < now.barrier_mesh.vertices.size(); i += 211) {
          CHECK(std::abs(barrier(*now.target, {now.start.pursuer, now.barrier_mesh.vertices[i]}, now.speeds.gamma())) < 1e-9);
        }
      }
      CHECK_THROWS_AS(figures::game3d_at(d, -0.1), Error);
      CHECK_THROWS_AS(figures::game3d_at(d, 1.01 * end), Error);
    }
  }

  TEST_CASE("Game3dAnimation: the clock spans the play, the first frame is the still's state") {
    const figures::Game3dData& d = example("sphere");
    figures::AnimationTiming timing;
    timing.fps = 10.0;
    timing.duration = 1.0;
    const figures::FrameClock clock = figures::game3d_frame_clock(d, timing);
    CHECK(clock.t_final == d.simulation.t_final);
    CHECK(clock.frames == 11);
    CHECK(clock.time_of(clock.frames - 1) == d.simulation.t_final);
    figures::Game3dAnimation animation(d, style(), clock, 320, 240, false);
    render::Image first, last;
    animation.draw(0, first);
    animation.draw(clock.frames - 1, last);
    CHECK(first.width == 320);
    CHECK(first.pixels != last.pixels);
  }

  TEST_CASE("game3d_content: an opaque target, translucent surfaces, a box around it all, a full legend") {
    for (const std::string name : {"sphere", "ellipsoid"}) {
      CAPTURE(name);
      const figures::Game3dData& d = example(name);
      const figures::View3dContent c = figures::game3d_content(d, style());
      REQUIRE(c.scene.meshes.size() == 2u);
      CHECK(c.scene.meshes[0].color.a == 1.0f);
      CHECK(c.scene.meshes[0].positions.size() == d.target_mesh.vertices.size());
      const render::GlMesh& translucent = c.scene.meshes[1];
      CHECK(translucent.positions.size() > d.barrier_mesh.vertices.size());  // barrier and Apollonius sphere
      CHECK(std::all_of(translucent.colors.begin(), translucent.colors.end(), [](const auto& k) { return k.a < 1.0f; }));
      for (const Vec3& p : translucent.positions) {
        CHECK((p.array() >= c.box.min.array()).all());
        CHECK((p.array() <= c.box.max.array()).all());
      }
      // The Apollonius sphere, cut at the box: its vertices on the sphere |z - C| = R, or on a
      // chord of it where a wall cuts it (within the sagitta of a mesh edge, under 1% here).
      const std::size_t first = d.barrier_mesh.vertices.size();
      REQUIRE(translucent.positions.size() > first + 100);
      int on_sphere = 0;
      for (std::size_t i = first; i < translucent.positions.size(); ++i) {
        const double r = (translucent.positions[i] - d.solution.apollonius.center).norm();
        CHECK(r == doctest::Approx(d.solution.apollonius.radius).epsilon(0.01));
        on_sphere += std::abs(r - d.solution.apollonius.radius) <= 1e-12 * d.solution.apollonius.radius;
      }
      CHECK(on_sphere > 100);
      // The target and the barrier surface are whole in the box (the sphere is cut to it).
      for (const Vec3& p : d.target_mesh.vertices) {
        CHECK((p.array() >= c.box.min.array()).all());
        CHECK((p.array() <= c.box.max.array()).all());
      }
      for (const char* label : {"Target", "Barrier surface", "Apollonius sphere", "Pursuer", "Evader"}) {
        CHECK(has_label(c.legend, label));
      }
      CHECK(has_label(c.legend, d.solution.game == GameKind::capture ? "Capture point" : "Attack point"));
      CHECK(c.caption == d.caption);
    }
  }

  TEST_CASE("game3d_content: at equal speeds there is no Apollonius sphere") {
    Scenario s = load_scenario(k_examples + "sphere-3d.yaml");
    s.evader.speed = s.pursuer.speed;
    const figures::Game3dData d = figures::compute_game3d(s);
    const figures::View3dContent c = figures::game3d_content(d, style());
    CHECK(c.scene.meshes[1].positions.size() == d.barrier_mesh.vertices.size());
    CHECK_FALSE(has_label(c.legend, "Apollonius"));
  }

  TEST_CASE("prepare: the translucent triangles are sorted back to front for the camera") {
    const figures::Game3dData& d = example("ellipsoid");
    figures::View3dContent c = figures::game3d_content(d, style());
    const figures::Figure3d f = figures::compose_view3d(c, style(), figures::game3d_view_defaults(), 400, 300);
    REQUIRE(c.prepare);
    render::GlScene scene = c.scene;
    c.prepare(scene, f.view);
    const render::GlMesh& m = scene.meshes[1];
    double last = 2.0;
    int out_of_order = 0;
    for (std::size_t t = 0; t + 2 < m.triangles.size(); t += 3) {
      const Vec3 centre = (m.positions[m.triangles[t]] + m.positions[m.triangles[t + 1]] + m.positions[m.triangles[t + 2]]) / 3.0;
      const double depth = f.view.project(centre).depth;
      out_of_order += depth > last;
      last = depth;
    }
    CHECK(out_of_order == 0);
    CHECK(m.triangles.size() == c.scene.meshes[1].triangles.size());
    CHECK(scene.meshes[0].triangles == c.scene.meshes[0].triangles);  // the opaque target is left as it is
  }

  TEST_CASE("render_game3d: byte-identical renders in every style and at the size asked for") {
    for (const std::string name : {"paper", "slides", "web"}) {
      CAPTURE(name);
      const render::Image a = figures::render_game3d(example("sphere"), style(name), figures::game3d_view_defaults(), 480, 360);
      const render::Image b = figures::render_game3d(example("sphere"), style(name), figures::game3d_view_defaults(), 480, 360);
      CHECK(a.width == 480);
      CHECK(a.height == 360);
      CHECK(a.pixels == b.pixels);
    }
  }

  TEST_CASE("game3d_figure: the target shows where its centre projects, through the translucent barrier") {
    for (const std::string name : {"sphere", "ellipsoid"}) {
      CAPTURE(name);
      const figures::Game3dData& d = example(name);
      const figures::View3dOptions options = figures::game3d_view_defaults();
      const figures::View3dContent full = figures::game3d_content(d, style());
      // The target alone, in the same box (so the same view): its lit grey, no red.
      figures::View3dContent alone = full;
      alone.scene.meshes.resize(1);
      alone.scene.lines.clear();
      alone.scene.markers.clear();
      // The surfaces without the paths and markers (a path may cross the target's centre).
      figures::View3dContent surfaces = full;
      surfaces.scene.lines.clear();
      surfaces.scene.markers.clear();
      const figures::Figure3d fa = figures::compose_view3d(alone, style(), options, 640, 480);
      const figures::Figure3d fs = figures::compose_view3d(surfaces, style(), options, 640, 480);
      const figures::Figure3d ff = figures::compose_view3d(full, style(), options, 640, 480);
      const render::GlProjected centre = ff.view.project(d.target->interior_point());
      const render::GlProjected centre_alone = fa.view.project(d.target->interior_point());
      REQUIRE(centre.in_front);
      CHECK(centre.x == doctest::Approx(centre_alone.x));
      CHECK(centre.y == doctest::Approx(centre_alone.y));
      CHECK(fs.view.project(d.target->interior_point()).x == doctest::Approx(centre.x));
      const render::Image ia = render::render_image(fa.figure, style(), fa.output);
      const render::Image iff = render::render_image(ff.figure, style(), ff.output);
      const Rgb t = pixel(ia, centre.x, centre.y);
      CAPTURE(t.r);
      CAPTURE(t.g);
      CAPTURE(t.b);
      CHECK(std::abs(t.r - t.g) <= 4);
      CHECK(std::abs(t.g - t.b) <= 4);
      CHECK(t.r > 60);
      CHECK(t.r < 240);  // not the white background
      // With the barrier surface in front of it: the same grey tinted red (the barrier's colour).
      const Rgb seen = pixel(render::render_image(fs.figure, style(), fs.output), centre.x, centre.y);
      CAPTURE(seen.r);
      CAPTURE(seen.g);
      CAPTURE(seen.b);
      CHECK(seen.r - seen.g >= 15);
      CHECK(seen.g < 240);
      // A point far outside the box, beyond its corner: the background shows there.
      const Vec3 span = full.box.max - full.box.min;
      const Vec3 outside = full.box.max + Vec3(0.6 * span.x(), -1.2 * span.y(), 0.0);
      const render::GlProjected far = ff.view.project(outside);
      CAPTURE(far.x);
      CAPTURE(far.y);
      REQUIRE(far.in_front);
      REQUIRE(far.x >= 0.0);
      REQUIRE(far.x < iff.width);
      REQUIRE(far.y >= 0.0);
      REQUIRE(far.y < iff.height);
      const Rgb bg = pixel(iff, far.x, far.y);
      CHECK(bg.r == 255);
      CHECK(bg.g == 255);
      CHECK(bg.b == 255);
    }
  }

  TEST_CASE("render of a 3-D scenario from the command line, and its errors") {
    const std::filesystem::path dir = scratch_dir("game3d", "cli");
    SUBCASE("the examples as PNG, SVG and PDF, the camera as asked") {
      for (const std::string name : {"sphere-3d", "ellipsoid-3d"}) {
        CAPTURE(name);
        const std::string png = (dir / (name + ".png")).string();
        const CliResult r = run_cli({"render", k_examples + name + ".yaml", "--width", "480", "--height", "360",
                                     "--azimuth", "-40", "--elevation", "30", "-o", png});
        CHECK(r.status == 0);
        CHECK(r.error_lines() == 0);
        const render::Image image = render::read_png(png);
        CHECK(image.width == 480);
        CHECK(image.height == 360);
      }
      for (const std::string ext : {"svg", "pdf"}) {
        const std::string out = (dir / ("sphere." + ext)).string();
        const CliResult r = run_cli({"render", k_examples + "sphere-3d.yaml", "--width", "400", "-o", out});
        CHECK(r.status == 0);
        const std::string bytes = read_file(out);
        CHECK(bytes.find(ext == "svg" ? "<svg" : "%PDF") != std::string::npos);
        if (ext == "svg") CHECK(bytes.find("<image") != std::string::npos);  // the raster under vector labels
      }
    }
    SUBCASE("render and animate with other strategies: the simulated play, byte-identical run to run") {
      const auto render_with = [&](const std::string& pursuer, const std::string& evader, const std::string& name) {
        const std::string png = (dir / name).string();
        const CliResult r = run_cli({"render", k_examples + "sphere-3d.yaml", "--width", "320", "--height", "240",
                                     "--pursuer-strategy", pursuer, "--evader-strategy", evader, "-o", png});
        INFO(r.err);
        CHECK(r.status == 0);
        CHECK(r.error_lines() == 0);
        return read_file(png);
      };
      const std::string optimal = render_with("optimal", "optimal", "optimal.png");
      const std::string chase = render_with("pure-pursuit", "straight:0,0,0", "chase.png");
      CHECK(chase == render_with("pure-pursuit", "straight:0,0,0", "chase-again.png"));
      CHECK(chase != optimal);
      const std::string frames = (dir / "chase-frames").string() + "/";
      const CliResult a = run_cli({"animate", k_examples + "sphere-3d.yaml", "--pursuer-strategy", "pure-pursuit",
                                   "--evader-strategy", "pure-evasion", "--dt", "0.01", "--duration", "0.25", "--fps", "4",
                                   "--hold", "0", "--width", "160", "--height", "120", "--quiet", "-o", frames});
      INFO(a.err);
      CHECK(a.status == 0);
      CHECK(std::distance(std::filesystem::directory_iterator(frames), std::filesystem::directory_iterator{}) == 2);
    }
    SUBCASE("animate: PNG frames of optimal play with a turning camera, byte-identical run to run") {
      const std::string frames = (dir / "frames").string() + "/";
      const std::vector<std::string> args{"animate", k_examples + "ellipsoid-3d.yaml", "--duration", "0.5", "--fps", "6",
                                          "--hold", "0", "--width", "320", "--height", "180", "--orbit", "--quiet",
                                          "-o", frames};
      const CliResult r = run_cli(args);
      INFO(r.err);
      REQUIRE(r.status == 0);
      std::vector<std::string> first;
      for (const auto& e : std::filesystem::directory_iterator(frames)) first.push_back(read_file(e.path()));
      CHECK(first.size() == 4u);  // 0.5 s at 6 fps: 3 steps, 4 frames
      REQUIRE(run_cli(args).status == 0);
      std::vector<std::string> second;
      for (const auto& e : std::filesystem::directory_iterator(frames)) second.push_back(read_file(e.path()));
      std::sort(first.begin(), first.end());
      std::sort(second.begin(), second.end());
      CHECK(first == second);
      CHECK(first.front() != first.back());  // the frames differ: the players and the camera move
      const CliResult bad = run_cli({"animate", k_examples + "ellipsoid-3d.yaml", "--view", "tube", "--orbit",
                                     "-o", (dir / "bad.mp4").string()});
      CHECK(bad.status == 2);
      CHECK(bad.error_lines() == 1);
      CHECK(bad.err.find("--view tube applies to 2-D scenarios") != std::string::npos);
      CHECK_FALSE(std::filesystem::exists(dir / "bad.mp4"));
    }
    SUBCASE("a figure manifest lists a 3-D scenario: built, then --check finds it fresh") {
      std::filesystem::copy_file(k_examples + "sphere-3d.yaml", dir / "sphere-3d.yaml");
      std::ofstream(dir / "m.yaml") << "output_dir: out\nfigures:\n"
                                       "  - {name: space, scenario: sphere-3d.yaml, title: \"(a) In space\", width: 480, "
                                       "outputs: [space.png, space.pdf]}\n";
      const CliResult r = run_cli({"build", (dir / "m.yaml").string()});
      INFO(r.out, r.err);
      REQUIRE(r.status == 0);
      const render::Image image = render::read_png((dir / "out" / "space.png").string());
      CHECK(image.width == 480);
      CHECK(image.height == 360);
      CHECK(read_file(dir / "out" / "space.pdf").rfind("%PDF", 0) == 0);
      const CliResult check = run_cli({"build", (dir / "m.yaml").string(), "--check"});
      INFO(check.out, check.err);
      CHECK(check.status == 0);
      std::ofstream(dir / "two.yaml") << "figures:\n  - name: two\n    panels: [{scenario: sphere-3d.yaml}, {scenario: sphere-3d.yaml}]\n"
                                         "    outputs: [two.png]\n";
      const CliResult two = run_cli({"build", (dir / "two.yaml").string()});
      CHECK(two.status == 2);
      CHECK(two.err.find("give it one panel") != std::string::npos);
    }
    SUBCASE("2-D-only options and bad angles: one line, exit 2, nothing written") {
      const std::string out = (dir / "bad.png").string();
      auto bad = [&](std::vector<std::string> more, const std::string& message) {
        std::vector<std::string> args{"render", k_examples + "ellipsoid-3d.yaml", "-o", out};
        args.insert(args.end(), more.begin(), more.end());
        const CliResult r = run_cli(args);
        CAPTURE(message);
        CHECK(r.status == 2);
        CHECK(r.out.empty());
        CHECK(r.error_lines() == 1);
        CHECK(r.err.find(message) != std::string::npos);
        CHECK_FALSE(std::filesystem::exists(out));
      };
      bad({"--view", "landscape"}, "--view landscape applies to 2-D scenarios");
      bad({"--view", "plane"}, "--view plane applies to 2-D scenarios");
      bad({"--grid", "40"}, "--grid applies to 2-D scenarios");
      bad({"--what", "target"}, "--what applies to 2-D scenarios");
      bad({"--bounds", "0,0,1,1"}, "--bounds applies to 2-D scenarios");
      bad({"--pursuer-strategy", "straight:1,2"}, "two coordinates in a 3-D scenario; use straight:X,Y,Z");
      bad({"--capture-radius", "0.1"}, "capture radius");
      bad({"--elevation", "95"}, "--elevation must be a number of degrees from -90 to 90");
      bad({"--azimuth", "east"}, "--azimuth");
      bad({"-o", (dir / "bad.tikz").string()}, "PGF and TikZ");
      CHECK_FALSE(std::filesystem::exists(dir / "bad.tikz"));
    }
  }
}
