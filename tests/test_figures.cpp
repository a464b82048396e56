#include <doctest/doctest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "figure_build.hpp"
#include "test_support.hpp"
#include "game_panel.hpp"
#include "manifest.hpp"
#include "paper_figures.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/image.hpp"
#include "tptdg/render/image_compare.hpp"

using namespace tptdg;
using namespace tptdg::figures;
namespace fs = std::filesystem;

namespace {

const fs::path k_source(TPTDG_SOURCE_DIR);

fs::path scratch(const std::string& name) { return scratch_dir("figures", name); }

// The markers of a scene at a position, by look.
bool has_marker_at(const render::Scene& scene, const render::Look& look, const Vec2& at) {
  for (const auto& item : scene.items()) {
    if (const auto* m = std::get_if<render::MarkerShape>(&item.shape); m && item.look == look && (m->at - at).norm() < 1e-12) {
      return true;
    }
  }
  return false;
}

// The golden figures are compared as `build --check` compares them; a difference writes the
// fresh image with the differing tiles tinted red.
void check_against_golden(const render::Image& fresh, const render::Image& golden, const fs::path& diff_path) {
  REQUIRE(fresh.width == golden.width);
  REQUIRE(fresh.height == golden.height);
  const render::ImageDifference d = render::compare_images(fresh, golden, BuildOptions{}.png_channel_tolerance);
  if (!d.same()) {
    render::Image diff = fresh;
    for (const auto& t : d.tiles) {
      for (int y = t.y; y < std::min(diff.height, t.y + d.tile); ++y) {
        for (int x = t.x; x < std::min(diff.width, t.x + d.tile); ++x) diff.at(x, y) |= 0xFFFF0000u;
      }
    }
    render::write_png(diff, diff_path.string());
  }
  INFO("difference image: " << diff_path.string());
  CHECK_MESSAGE(d.same(), d.describe());
}

// Paints a w x h rectangle of `argb` with its top-left corner at (x, y) into a PNG file.
void paint(const fs::path& png, int x, int y, int w, int h, std::uint32_t argb) {
  render::Image image = render::read_png(png.string());
  for (int j = y; j < y + h; ++j) for (int i = x; i < x + w; ++i) image.at(i, j) = argb;
  render::write_png(image, png.string());
}

}  // namespace

TEST_SUITE("figures") {
  TEST_CASE("play: the trajectory figures draw is thinned within its tolerance of every step") {
    Scenario scenario = load_scenario((k_source / "examples/paper-capture.yaml").string());
    scenario.pursuer.strategy = "pure-pursuit";  // curved paths: the thinning has work to do
    scenario.simulation.dt = 1e-4;
    const GamePlay g = play(scenario);
    const auto target = scenario.target->build();
    const SimulationResult whole =
        simulate(*target, scenario.state(), scenario.speeds(), *make_strategy(Role::pursuer, "pure-pursuit"),
                 *make_strategy(Role::evader, scenario.evader.strategy), [&] {
                   SimulationOptions o = scenario.simulation;
                   o.attack_solver = AttackSolver::newton;
                   return o;
                 }());
    const double tolerance =
        k_trajectory_tolerance * std::max(target->size(), (g.start.evader - g.start.pursuer).norm());
    MESSAGE(whole.trajectory.size() << " steps drawn from " << g.simulation.trajectory.size() << " samples");
    CHECK(g.simulation.trajectory.size() * 20 < whole.trajectory.size());
    CHECK(g.simulation.t_final == whole.t_final);
    CHECK(g.dt == 1e-4);
    double worst = 0.0;
    for (const auto& row : whole.trajectory) {
      const GameState at = state_at(g.simulation, row.t);
      worst = std::max({worst, (at.pursuer - row.state.pursuer).cwiseAbs().maxCoeff(),
                        (at.evader - row.state.evader).cwiseAbs().maxCoeff()});
    }
    CHECK(worst <= tolerance * (1 + 1e-9));
  }

  TEST_CASE("game_panel: markers are where the solver says") {
    const render::Style style = render::find_style("paper", game_roles());
    for (const Scenario& s : {paper_capture_scenario(), paper_attack_scenario()}) {
      const GamePlay g = play(s);
      const render::Panel p = game_panel(g, style, default_layers());
      CHECK(has_marker_at(p.scene, style.role("projection"), g.solution.projection.point));
      CHECK(has_marker_at(p.scene, style.role(g.solution.game == GameKind::capture ? "capture_point" : "attack_point"),
                          g.solution.point));
      CHECK(has_marker_at(p.scene, style.role("pursuer_start"), g.start.pursuer));
      CHECK(has_marker_at(p.scene, style.role("evader_start"), g.start.evader));
      CHECK(has_marker_at(p.scene, style.role("pursuer_final"), g.simulation.final_state.pursuer));
    }
    // The crossing marker appears only when the state crosses the barrier.
    Scenario pure = paper_capture_scenario();
    pure.pursuer.strategy = "pure-pursuit";
    const GamePlay g = play(pure);
    REQUIRE(g.simulation.t_switch);
    CHECK(has_marker_at(game_panel(g, style, default_layers()).scene, style.role("crossing"),
                        state_at(g.simulation, *g.simulation.t_switch).evader));
  }

  TEST_CASE("game_panel: the dispersal curve is drawn when asked for, on the solver's curve") {
    const render::Style style = render::find_style("paper", game_roles());
    const auto dispersal_paths = [&](const render::Scene& scene) {
      std::vector<const render::PathShape*> out;
      for (const auto& item : scene.items()) {
        if (const auto* p = std::get_if<render::PathShape>(&item.shape); p && item.look == style.role("dispersal")) out.push_back(p);
      }
      return out;
    };
    Scenario discs = paper_capture_scenario();
    discs.target = TargetSpec{};
    discs.target->expression = "min((x - 1.5)^2 + y^2 - 1, (x + 1.5)^2 + y^2 - 1)";
    discs.pursuer.position = {0.5, -3};
    discs.evader.position = {-1, 4};
    const GamePlay g = play(discs);
    CHECK(dispersal_paths(game_panel(g, style, default_layers()).scene).empty());
    const render::Panel p = game_panel(g, style, parse_layers("all,dispersal"));
    const auto paths = dispersal_paths(p.scene);
    REQUIRE(!paths.empty());
    // Between the discs: C on the y axis, so xE on the vertical line x = gamma^2 xP.
    const double gamma = g.speeds.gamma();
    for (const auto* path : paths) {
      for (const Vec2& e : path->points) CHECK(e.x() == doctest::Approx(gamma * gamma * 0.5).epsilon(1e-9));
    }
    // The paper's target has one (from the corner where its parts meet); a convex target none.
    CHECK(!dispersal_paths(game_panel(play(paper_capture_scenario()), style, parse_layers("all,dispersal")).scene).empty());
    const GamePlay circle = play(load_scenario((k_source / "examples/circle.yaml").string()));
    CHECK(dispersal_paths(game_panel(circle, style, parse_layers("all,dispersal")).scene).empty());
  }

  TEST_CASE("paper figures: every marker stays visible and no start label sits on a marker") {
    // Markers on one point (the pursuer's final position on x*, the projection under x-dagger) are
    // drawn nested: a later one whose centre lies inside an earlier one is smaller, so the
    // earlier one shows round it.
    PlayCache cache;
    for (const FigureJob& job : paper_figure_jobs("paper", {"png"})) {
      CAPTURE(job.name);
      const render::Style style = render::find_style(job.style, game_roles());
      const render::Figure figure = make_figure(job, style, cache);
      const render::FigureLayout layout = render::layout_figure(figure, style);
      for (std::size_t p = 0; p < figure.panels.size(); ++p) {
        const auto& items = figure.panels[p].scene.items();
        const render::PanelLayout& pl = layout.panels[p];
        const auto order = figure.panels[p].scene.draw_order();
        std::vector<std::size_t> markers;
        for (const std::size_t i : order) {
          if (std::holds_alternative<render::MarkerShape>(items[i].shape)) markers.push_back(i);
        }
        for (std::size_t a = 0; a < markers.size(); ++a) {
          const std::size_t lower = markers[a];
          render::Look drawn = items[lower].look;
          drawn.marker_size_pt = pl.marker_sizes_pt.at(lower);
          const double reach = render::marker_half_extent(drawn);
          const Vec2 at = pl.to_page(std::get<render::MarkerShape>(items[lower].shape).at);
          for (std::size_t b = a + 1; b < markers.size(); ++b) {
            const std::size_t upper = markers[b];
            const Vec2 d = pl.to_page(std::get<render::MarkerShape>(items[upper].shape).at) - at;
            if (std::max(std::abs(d.x()), std::abs(d.y())) < reach) {
              CHECK(pl.marker_sizes_pt.at(upper) <= 0.6 * pl.marker_sizes_pt.at(lower) + 1e-12);
            }
          }
          // No start label on a marker.
          const render::Rect box = render::Rect{at, at}.expanded(reach);
          for (const auto& text : pl.scene_texts) CHECK_FALSE(text.box.intersects(box));
        }
      }
    }
  }

  TEST_CASE("parse_layers: lists, removals and errors") {
    CHECK(parse_layers("all") == default_layers());
    const Layers no_disk = parse_layers("-dominance");
    CHECK(!has(no_disk, Layer::dominance));
    CHECK(has(no_disk, Layer::barrier));
    const Layers two = parse_layers("target,barrier");
    CHECK(two.count() == 2);
    CHECK_THROWS_WITH_AS(parse_layers("target,bariers"), doctest::Contains("unknown figure layer 'bariers'"), Error);
  }

  TEST_CASE("paper figures: match the committed golden images, tile by tile") {
    // figures/ holds the committed renders; a failing comparison writes the difference image.
    const fs::path out = scratch("golden");
    BuildOptions o;
    o.output_dir = out.string();
    o.jobs = 2;
    build_figures(paper_figure_jobs("paper", {"png"}), o);
    for (const char* name : {"fig1a", "fig1b", "fig2a", "fig2b", "fig1", "fig2"}) {
      CAPTURE(name);
      const render::Image fresh = render::read_png((out / (std::string(name) + ".png")).string());
      const render::Image golden = render::read_png((k_source / "figures" / (std::string(name) + ".png")).string());
      check_against_golden(fresh, golden, out / (std::string(name) + ".diff.png"));
    }
  }

  TEST_CASE("paper figures: the drawn barrier curve passes through the zeros of B on a grid") {
    const GamePlay g = play(paper_capture_scenario());
    const render::Style style = render::find_style("paper", game_roles());
    render::Figure fig;
    fig.panels.push_back(game_panel(g, style, parse_layers("barrier")));
    fig.panels.back().legend = render::LegendPosition::none;
    const auto [layout, size] = render::resolve_render(fig, style, {std::nullopt, std::nullopt, 300.0});
    const render::Image image = render::render_image(fig, style, {std::nullopt, std::nullopt, 300.0});
    const auto& panel = layout.panels.front();
    int checked = 0, red = 0;
    // Zeros of B along grid lines of the evader's plane, located by bisection.
    for (double y = -0.5; y <= 4.0; y += 0.25) {
      for (double x = -1.75; x < 3.0; x += 0.05) {
        const auto b = [&](double xe) { return barrier(*g.target, {g.start.pursuer, {xe, y}}, g.speeds.gamma()); };
        double lo = x, hi = x + 0.05;
        if ((b(lo) > 0) == (b(hi) > 0)) continue;
        for (int k = 0; k < 40; ++k) ((b(0.5 * (lo + hi)) > 0) == (b(lo) > 0) ? lo : hi) = 0.5 * (lo + hi);
        const Vec2 page = panel.to_page({0.5 * (lo + hi), y}) * size.px_per_pt;
        ++checked;
        bool found = false;
        for (int dy = -2; dy <= 2 && !found; ++dy) {
          for (int dx = -2; dx <= 2 && !found; ++dx) {
            const std::uint32_t p = image.at(int(page.x()) + dx, int(page.y()) + dy);
            found = ((p >> 16) & 0xFF) > 150 && ((p >> 8) & 0xFF) < 100 && (p & 0xFF) < 100;
          }
        }
        red += found;
      }
    }
    CHECK(checked > 20);
    CHECK(red == checked);
  }

  TEST_CASE("build_figures: byte-identical across runs and across -j 1 and -j 2") {
    const auto jobs = paper_figure_jobs("paper", {"png", "svg", "pdf"});
    std::vector<fs::path> dirs;
    for (const int j : {1, 2, 2}) {
      BuildOptions o;
      o.output_dir = scratch("j" + std::to_string(j) + "-" + std::to_string(dirs.size())).string();
      o.jobs = j;
      build_figures(jobs, o);
      dirs.emplace_back(o.output_dir);
    }
    for (const auto& job : jobs) {
      for (const auto& file : job.outputs) {
        CAPTURE(file);
        const std::string first = read_file(dirs[0] / file);
        CHECK(!first.empty());
        CHECK(read_file(dirs[1] / file) == first);
        CHECK(read_file(dirs[2] / file) == first);
      }
    }
  }

  TEST_CASE("build_figures: skips unchanged figures, --check passes unchanged, fails changed, names them") {
    const fs::path dir = scratch("check");
    BuildOptions o;
    o.output_dir = dir.string();
    const auto jobs = paper_figure_jobs("paper", {"png", "svg"});
    const std::vector<FigureJob> two(jobs.begin(), jobs.begin() + 2);
    CHECK(build_figures(two, o).written == 2);
    CHECK(build_figures(two, o).unchanged == 2);
    o.check = true;
    CHECK(build_figures(two, o).stale == 0);
    // Change the SVG of fig1a by one byte and blank a block of fig1b's PNG.
    std::string svg = read_file(dir / "fig1a.svg");
    svg[svg.size() / 2] = svg[svg.size() / 2] == ' ' ? '\t' : ' ';
    std::ofstream(dir / "fig1a.svg", std::ios::binary) << svg;
    render::Image png = render::read_png((dir / "fig1b.png").string());
    for (int y = 100; y < 200; ++y) for (int x = 100; x < 200; ++x) png.at(x, y) = 0xFF00FF00u;
    render::write_png(png, (dir / "fig1b.png").string());
    const BuildReport r = build_figures(two, o);
    CHECK(r.stale == 2);
    const auto changed_line = 1 + std::count(svg.begin(), svg.begin() + svg.size() / 2, '\n');
    CHECK(r.lines[0].find("stale: fig1a (fig1a.svg differs from line " +
                          std::to_string(changed_line) + " on)") != std::string::npos);
    CHECK(r.lines[1].find("stale: fig1b (fig1b.png: ") != std::string::npos);
    // A small change below the PNG tolerance is not stale.
    o.check = false;
    o.force = true;
    build_figures(two, o);
    png = render::read_png((dir / "fig1b.png").string());
    png.at(5, 5) ^= 0x00000003u;
    render::write_png(png, (dir / "fig1b.png").string());
    o.check = true;
    CHECK(build_figures(two, o).stale == 0);
  }

  TEST_CASE("build_figures: --check fails on a 40x40 red square anywhere on fig2, naming where") {
    const fs::path dir = scratch("check_square");
    BuildOptions o;
    o.output_dir = dir.string();
    std::vector<FigureJob> fig2;
    for (const auto& job : paper_figure_jobs("paper", {"png"})) {
      if (job.name == "fig2") fig2.push_back(job);
    }
    REQUIRE(fig2.size() == 1);
    build_figures(fig2, o);
    const fs::path png = dir / "fig2.png";
    const std::string built = read_file(png);
    const render::Image image = render::read_png(png.string());
    // 40 px is under 0.1% of this figure's pixels, which the old whole-image budget let through.
    REQUIRE(40.0 * 40.0 < 1e-3 * static_cast<double>(image.pixels.size()));
    o.check = true;
    // Near the middle and in the bottom-right corner (a partial tile).
    for (const auto& pixel : {std::pair{image.width / 2 + 3, image.height / 3 + 5}, std::pair{image.width - 40, image.height - 40}}) {
      const int x = pixel.first, y = pixel.second;  // not a structured binding: CAPTURE takes it by reference
      CAPTURE(x);
      CAPTURE(y);
      std::ofstream(png, std::ios::binary) << built;
      paint(png, x, y, 40, 40, 0xFFFF0000u);
      const BuildReport r = build_figures(fig2, o);
      CHECK(r.stale == 1);
      REQUIRE(r.lines.size() == 1);
      INFO(r.lines[0]);
      const int x0 = x / 16 * 16, y0 = y / 16 * 16;
      const int x1 = std::min(image.width, (x + 39) / 16 * 16 + 16) - 1, y1 = std::min(image.height, (y + 39) / 16 * 16 + 16) - 1;
      const int tiles = ((x + 39) / 16 - x / 16 + 1) * ((y + 39) / 16 - y / 16 + 1);
      CHECK(r.lines[0].find("stale: fig2 (fig2.png: " + std::to_string(tiles) + " of ") != std::string::npos);
      CHECK(r.lines[0].find(" 16x16 px tiles differ, in x " + std::to_string(x0) + "-" + std::to_string(x1) + ", y " +
                            std::to_string(y0) + "-" + std::to_string(y1) + " px") != std::string::npos);
    }
    // One pixel changed by 255 in one channel is stale too.
    std::ofstream(png, std::ios::binary) << built;
    paint(png, 7, image.height - 1, 1, 1, render::read_png(png.string()).at(7, image.height - 1) ^ 0x000000FFu);
    CHECK(build_figures(fig2, o).stale == 1);
    // Noise within the tolerance on a third of the pixels (as anti-aliasing on another machine
    // would give) passes.
    render::Image noisy = image;
    std::uint32_t seed = 12345;
    for (auto& p : noisy.pixels) {
      seed = seed * 1664525u + 1013904223u;
      if (seed % 3 != 0) continue;
      const int shift = 8 * static_cast<int>((seed >> 8) % 3);
      const int v = static_cast<int>((p >> shift) & 0xFFu), step = 1 + static_cast<int>((seed >> 12) % o.png_channel_tolerance);
      const int moved = v + step <= 255 ? v + step : v - step;
      p = (p & ~(0xFFu << shift)) | (static_cast<std::uint32_t>(moved) << shift);
    }
    render::write_png(noisy, png.string());
    CHECK(read_file(png) != built);
    CHECK(build_figures(fig2, o).stale == 0);
  }

  TEST_CASE("load_manifest: the paper manifest gives the paper command's figures, then the team and 3-D figures") {
    const Manifest m = load_manifest((k_source / "examples" / "paper.manifest.yaml").string());
    CHECK(fs::path(m.output_dir).filename() == "figures");
    const auto paper = paper_figure_jobs("paper", {"png", "svg", "pdf"});
    REQUIRE(m.figures.size() == paper.size() + 2);
    const FigureJob& team = m.figures[paper.size()];
    CHECK(team.name == "team-3v2");
    REQUIRE(team.panels.size() == 1);
    CHECK(team.panels.front().scenario.is_team());
    CHECK(m.figures.back().name == "ellipsoid-3d");
    REQUIRE(m.figures.back().panels.size() == 1);
    CHECK(m.figures.back().panels.front().scenario.dimension() == 3);
    for (std::size_t i = 0; i < paper.size(); ++i) {
      CAPTURE(paper[i].name);
      CHECK(m.figures[i].name == paper[i].name);
      CHECK(job_fingerprint(m.figures[i]) == job_fingerprint(paper[i]));
    }
  }

  TEST_CASE("load_manifest: bad manifests name the problem with line and column") {
    const fs::path dir = scratch("manifests");
    fs::copy_file(k_source / "examples" / "circle.yaml", dir / "circle.yaml");
    const auto error_of = [&](const std::string& text) -> std::string {
      std::ofstream(dir / "m.yaml") << text;
      try {
        (void)load_manifest((dir / "m.yaml").string());
      } catch (const Error& e) {
        return e.what();
      }
      return "";
    };
    CHECK(error_of("figures:\n  - {name: a, scenario: missing.yaml, outputs: [a.png]}\n").find(":2:25: figures[0].scenario: scenario file") != std::string::npos);
    CHECK(error_of("figures:\n  - {name: a, scenario: circle.yaml, outputs: [a.gif]}\n").find("unsupported extension") != std::string::npos);
    CHECK(error_of("figures:\n  - {name: a, scenario: circle.yaml, outputs: [a.png], colour: red}\n").find("unknown key 'colour'") != std::string::npos);
    CHECK(error_of("figures:\n  - {name: a, scenario: circle.yaml, outputs: [a.png]}\n  - {name: a, scenario: circle.yaml, outputs: [b.png]}\n").find("used twice") != std::string::npos);
    CHECK(error_of("figures: []\n").find("non-empty list") != std::string::npos);
  }

  TEST_CASE("parse_shard and parse_jobs: malformed values are errors") {
    CHECK(parse_shard("1/2") == std::pair{0, 2});
    CHECK(parse_shard("3/3") == std::pair{2, 3});
    for (const char* bad : {"0/2", "3/2", "1", "a/b", "1/0", "1.5/2", "/2", "1/"}) {
      CAPTURE(bad);
      CHECK_THROWS_WITH_AS(parse_shard(bad), doctest::Contains("expected K/N"), Error);
    }
    CHECK_THROWS_AS(parse_jobs("0"), Error);
    CHECK_THROWS_AS(parse_jobs("x"), Error);
  }

  TEST_CASE("build_figures: shards split the list and together cover it") {
    const auto jobs = paper_figure_jobs("paper", {"svg"});
    std::size_t total = 0;
    for (int k = 0; k < 3; ++k) {
      BuildOptions o;
      o.output_dir = scratch("shard" + std::to_string(k)).string();
      o.shard_index = k;
      o.shard_count = 3;
      total += build_figures(jobs, o).lines.size();
      CHECK(fs::exists(fs::path(o.output_dir) / (jobs[k].name + ".svg")));
    }
    CHECK(total == jobs.size());
  }
}
