#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "cli_runner.hpp"
#include "game_panel.hpp"
#include "temp_dir.hpp"
#include "game_report.hpp"
#include "team_play.hpp"
#include "paper_figures.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/figure.hpp"
#include "tptdg/render/image.hpp"
#include "tptdg/render/report_check.hpp"

using namespace tptdg;
namespace fs = std::filesystem;

namespace {

const std::string k_examples = std::string(TPTDG_SOURCE_DIR) + "/examples/";

fs::path scratch(const std::string& name) { return scratch_dir("report_command", name); }

Vec2 point(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>()}; }
Vec3 point3(const nlohmann::json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

// How often `what` occurs in `text`.
std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// The field `field` (1-based, after the command name) of /proc/PID/stat, or -1.
long stat_field(const std::string& pid, int field) {
  const std::string stat = read_file("/proc/" + pid + "/stat");
  const std::size_t close = stat.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream rest(stat.substr(close + 2));
  std::string value;
  for (int k = 3; k <= field; ++k) {  // the state is field 3
    if (!(rest >> value)) return -1;
  }
  return std::stol(value);
}

std::vector<std::string> all_pids() {
  std::vector<std::string> pids;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") == std::string::npos) pids.push_back(pid);
  }
  return pids;
}

// The process groups of processes whose command line contains `text`.
std::vector<long> groups_naming(const std::string& text) {
  std::vector<long> groups;
  for (const std::string& pid : all_pids()) {
    if (read_file("/proc/" + pid + "/cmdline").find(text) != std::string::npos) groups.push_back(stat_field(pid, 5));
  }
  return groups;
}

// Live (not zombie) processes in any of `groups`.
std::vector<std::string> live_in(const std::vector<long>& groups) {
  std::vector<std::string> pids;
  for (const std::string& pid : all_pids()) {
    const std::string stat = read_file("/proc/" + pid + "/stat");
    if (stat.empty() || stat.find(") Z ") != std::string::npos) continue;
    if (std::find(groups.begin(), groups.end(), stat_field(pid, 5)) != groups.end()) pids.push_back(pid);
  }
  return pids;
}

}  // namespace

TEST_SUITE("report_command") {
  TEST_CASE("report: the paper's two scenarios, its contents match the solver's JSON, it loads in Chromium") {
    const fs::path dir = scratch("paper");
    const CliResult r = run_cli({"report", k_examples + "paper-capture.yaml", k_examples + "paper-attack.yaml", "-o",
                                 dir.string(), "--grid", "60"});
    REQUIRE(r.status == 0);
    const std::string html = read_file((dir / "report.html").string());
    REQUIRE(!html.empty());
    CHECK(read_file((dir / "report.pdf").string()).rfind("%PDF", 0) == 0);
    for (const char* name : {"paper-capture.yaml", "paper-attack.yaml"}) {
      CAPTURE(name);
      const CliResult s = run_cli({"solve", k_examples + name, "--format", "json"});
      REQUIRE(s.status == 0);
      const auto j = nlohmann::json::parse(s.out);
      const bool capture = j["game"] == "capture";
      for (const std::string& expected :
           {figures::report_number(j["barrier"].get<double>()), figures::report_number(j["value"].get<double>()),
            figures::report_point(point(j[capture ? "capture_point" : "attack_point"])),
            figures::report_point(point(j["projection"])), figures::report_point(point(j["apollonius"]["center"])),
            figures::report_number(j["apollonius"]["radius"].get<double>()),
            figures::report_point(point(j["u_pursuer"])), figures::report_point(point(j["u_evader"])),
            j["winner"].get<std::string>()}) {
        CAPTURE(expected);
        CHECK(html.find(">" + expected + "<") != std::string::npos);
      }
    }
    // One caption per figure and per video, in the HTML.
    const auto count = [&](const std::string& what) {
      std::size_t n = 0;
      for (std::size_t at = html.find(what); at != std::string::npos; at = html.find(what, at + 1)) ++n;
      return n;
    };
    CHECK(count("<figure") == 6);  // per scenario: the plane, the landscape, the video
    CHECK(count("<figcaption") == 6);
    // The first PDF page is not left half empty: the solution table starts on it.
    if (std::system("command -v pdftotext > /dev/null") == 0) {
      const fs::path text = dir / "page1.txt";
      REQUIRE(std::system(("pdftotext -f 1 -l 1 '" + (dir / "report.pdf").string() + "' '" + text.string() + "'").c_str()) == 0);
      const std::string page1 = read_file(text);
      CHECK(page1.find("Parameters") != std::string::npos);
      CHECK(page1.find("Solution") != std::string::npos);
    } else {
      MESSAGE("poppler-utils missing: the first PDF page not checked (apt-get install poppler-utils)");
    }
    // In a real browser: every image and video loads, the console is clean, the page is not blank.
    render::BrowserCheckOptions check;
    check.screenshot_path = (dir / "screenshot.png").string();
    const render::BrowserCheck c = render::check_page_in_browser((dir / "report.html").string(), check);
    INFO(c.summary());
    CHECK(c.ok());
    CHECK(c.elements.size() >= 6);  // per scenario: the landscape, the video and its poster, SVG images
    CHECK(render::ink_fraction(render::read_png(check.screenshot_path)) > 0.02);
  }

  TEST_CASE("report_section: one caption per figure, in the report, images at their physical size") {
    const figures::GamePlay g = figures::play(figures::paper_capture_scenario());
    figures::ReportSettings settings;
    settings.grid = 16;
    settings.video = false;
    const render::ReportSection sec = figures::report_section(g, settings);
    REQUIRE(sec.figures.size() == 2);
    const render::Style style = render::find_style(settings.style, figures::game_roles());
    // The plane figure's SVG is as high as the panel laid out without a caption, not with one.
    render::Figure plain;
    plain.panels.push_back(figures::game_panel(g, style, figures::default_layers()));
    render::Figure captioned = plain;
    captioned.caption = figures::scenario_caption(g);
    const double without = render::layout_figure(plain, style).height_pt;
    const double with = render::layout_figure(captioned, style).height_pt;
    REQUIRE(with > without + 5.0);
    const std::string& svg = sec.figures[0].svg;
    const std::size_t h = svg.find("height=\"", svg.find("<svg"));
    REQUIRE(h != std::string::npos);
    CHECK(std::stod(svg.substr(h + 8)) == doctest::Approx(without).epsilon(0.01));
    // The scenario line is in the report's caption instead, as plain text.
    CHECK(sec.figures[0].caption.find("(1, \u22120.5)") != std::string::npos);
    CHECK(sec.figures[0].caption.find('<') == std::string::npos);
    // The landscape PNG is shown at the style's physical width (CSS px, 96 per inch), so its text
    // is the style's point sizes, as in print: no larger than the body text (10.5 pt in print).
    const render::ReportFigure& land = sec.figures[1];
    REQUIRE(!land.png.empty());
    REQUIRE(land.png.size() > 24);
    const int png_width = (land.png[16] << 24) | (land.png[17] << 16) | (land.png[18] << 8) | land.png[19];  // IHDR
    CHECK(png_width / land.pixel_ratio * 72.0 / 96.0 == doctest::Approx(style.size("").width_pt).epsilon(0.01));
    CHECK(land.pixel_ratio >= 2.0);  // sharp in print
    CHECK(style.page.font_size_pt <= 10.5);
  }

  TEST_CASE("team_report_section and report: a team's players, groups and outcomes, its figure and video") {
    const Scenario sc = load_scenario(k_examples + "team-3v2.yaml");
    const figures::TeamGamePlay g = figures::play_team(sc, sc.target->build(), {});
    figures::ReportSettings settings;
    const render::ReportSection sec = figures::team_report_section(g, settings);
    REQUIRE(sec.figures.size() == 1);  // no landscape: it is one pursuer's
    CHECK(sec.figures[0].svg.find("<svg") != std::string::npos);
    CHECK(sec.figures[0].caption.find("{P1, P3} stop E1") != std::string::npos);
    REQUIRE(sec.video);
    CHECK(sec.video->mp4.size() > 1000);
    std::string rows;
    for (const auto& row : sec.solution.rows) rows += row.label + ": " + row.value + "\n";
    CAPTURE(rows);
    for (std::size_t j = 0; j < 2; ++j) {
      const std::string name = g.game.evaders[j].name;
      CHECK(rows.find("Team barrier B_all of " + name + ": " + figures::report_number(g.solution.team_barrier[j])) !=
            std::string::npos);
      CHECK(rows.find("Simulated outcome of " + name + ": " + to_string(g.result.evaders[j].outcome)) != std::string::npos);
    }
    CHECK(rows.find("Guaranteed captures: 2 of 2") != std::string::npos);
    // Through the command, beside a two-player scenario.
    const fs::path out = scratch("team");
    fs::remove_all(out);
    const CliResult r = run_cli({"report", k_examples + "team-3v2.yaml", k_examples + "circle.yaml", "-o", out.string(),
                                 "--no-pdf", "--no-video", "--grid", "16"});
    REQUIRE_MESSAGE(r.status == 0, r.err);
    const std::string html = read_file(out / "report.html");
    CHECK(html.find("Group stopping E1") != std::string::npos);
    CHECK(html.find("Barrier B") != std::string::npos);  // the two-player section too
  }

  TEST_CASE("report of 3-D scenarios: solve's 3-vectors in the HTML and the PDF, the figure in space, deterministic") {
    const fs::path a = scratch("space-a"), b = scratch("space-b");
    for (const fs::path& dir : {a, b}) {
      fs::remove_all(dir);
      const CliResult r = run_cli({"report", k_examples + "sphere-3d.yaml", k_examples + "ellipsoid-3d.yaml", "-o",
                                   dir.string(), "--no-video"});
      REQUIRE_MESSAGE(r.status == 0, r.err);
    }
    const std::string html = read_file(a / "report.html");
    const std::string pdf = read_file(a / "report.pdf");
    CHECK(html == read_file(b / "report.html"));
    CHECK(pdf.rfind("%PDF", 0) == 0);
    CHECK(pdf == read_file(b / "report.pdf"));
    std::string text;  // the PDF's text, when poppler-utils are there
    if (std::system("command -v pdftotext > /dev/null") == 0) {
      REQUIRE(std::system(("pdftotext -layout '" + (a / "report.pdf").string() + "' '" + (a / "text.txt").string() + "'").c_str()) == 0);
      text = read_file(a / "text.txt");
      CHECK(text.find("Spherical target") != std::string::npos);
    } else {
      MESSAGE("poppler-utils missing: the PDF's text not checked (apt-get install poppler-utils)");
    }
    std::set<std::string> games;
    for (const char* name : {"sphere-3d.yaml", "ellipsoid-3d.yaml"}) {
      CAPTURE(name);
      const CliResult s = run_cli({"solve", k_examples + name, "--format", "json"});
      REQUIRE(s.status == 0);
      const auto j = nlohmann::json::parse(s.out);
      const bool capture = j.at("game") == "capture";
      games.insert(j.at("game").get<std::string>());
      const std::vector<std::string> numbers = {figures::report_number(j.at("barrier").get<double>()),
                                                figures::report_number(j.at("value").get<double>()),
                                                figures::report_number(j.at("apollonius").at("radius").get<double>()),
                                                j.at("winner").get<std::string>()};
      const std::vector<std::string> points = {figures::report_point(point3(j.at(capture ? "capture_point" : "attack_point"))),
                                               figures::report_point(point3(j.at("projection"))),
                                               figures::report_point(point3(j.at("apollonius").at("center"))),
                                               figures::report_point(point3(j.at("u_pursuer"))),
                                               figures::report_point(point3(j.at("u_evader"))),
                                               figures::report_point(point3(j.at("inputs").at("pursuer").at("position")))};
      for (const std::vector<std::string>* list : {&numbers, &points}) {
        for (const std::string& expected : *list) {
          CAPTURE(expected);
          CHECK(html.find(">" + expected + "<") != std::string::npos);
          if (!text.empty()) CHECK(text.find(expected) != std::string::npos);
        }
      }
      for (const std::string& p : points) CHECK(count_of(p, ",") == 2);  // (x, y, z)
    }
    CHECK(games == std::set<std::string>{"capture", "attack"});
    CHECK(count_of(html, "<figure") == 2);  // per scenario: the game in space (no video here)
    CHECK(count_of(html, "data:image/png;base64,") == 2);
    CHECK(html.find("Barrier crossing") == std::string::npos);  // no simulated rows, no landscape
    CHECK(html.find("Value landscape") == std::string::npos);
  }

  TEST_CASE("report_section of a 3-D game: the figure in space shows the game, the animation plays it") {
    const Scenario sc = load_scenario(k_examples + "sphere-3d.yaml");
    const figures::Game3dData g = figures::compute_game3d(sc);
    figures::ReportSettings settings;
    const render::ReportSection sec = figures::report_section(g, settings);
    CHECK(sec.heading == "Spherical target");
    REQUIRE(sec.figures.size() == 1);
    const render::ReportFigure& fig = sec.figures[0];
    REQUIRE(fig.png.size() > 24);
    CHECK(fig.svg.empty());
    CHECK(fig.pixel_ratio >= 2.0);
    CHECK(fig.caption.find("The game in space") != std::string::npos);
    const fs::path png = scratch("space-section") / "figure.png";
    fs::create_directories(png.parent_path());
    std::ofstream(png, std::ios::binary).write(reinterpret_cast<const char*>(fig.png.data()), static_cast<std::streamsize>(fig.png.size()));
    const render::Image image = render::read_png(png.string());
    const render::Style style = render::find_style(settings.style, figures::game_roles());
    CHECK(image.width / fig.pixel_ratio * 72.0 / 96.0 == doctest::Approx(style.size("").width_pt).epsilon(0.01));
    CHECK(render::ink_fraction(image) > 0.05);  // surfaces drawn, not a blank raster
    std::string rows;
    for (const auto* table : {&sec.parameters, &sec.solution}) {
      for (const auto& row : table->rows) rows += row.label + ": " + row.value + "\n";
    }
    CAPTURE(rows);
    CHECK(rows.find("Pursuer start: (0, -2, 0.5)") != std::string::npos);
    CHECK(rows.find("Evader start: (3, 2, 1)") != std::string::npos);
    CHECK(rows.find("Barrier B: " + figures::report_number(g.solution.barrier)) != std::string::npos);
    CHECK(rows.find("Simulated outcome") == std::string::npos);  // optimal play, no simulation
    const HjiCheckOf<3> hji = hji_check(*g.target, g.start, g.speeds);
    CHECK(std::abs(hji.residual) < 1e-5);
    REQUIRE(sec.video);
    CHECK(sec.video->mp4.size() > 1000);
    CHECK(sec.video->poster_png.size() > 1000);
    CHECK(sec.video->caption.find("in space") != std::string::npos);
  }

  TEST_CASE("report: bad input, one line, exit 2, no output") {
    const fs::path dir = scratch("bad");
    const auto bad = [&](const std::vector<std::string>& args, const std::string& message) {
      const CliResult r = run_cli(args);
      CAPTURE(message);
      CHECK(r.status == 2);
      CHECK(r.error_lines() == 1);
      CHECK(r.err.find(message) != std::string::npos);
    };
    // A template that uses a variable the report does not provide: the error names it.
    const fs::path templates = dir / "templates";
    fs::copy(fs::path(TPTDG_SOURCE_DIR) / "templates" / "report", templates);
    std::string section = read_file((templates / "section.mustache").string());
    section.replace(section.find("{{heading}}"), 11, "{{headline}}");
    std::ofstream(templates / "section.mustache") << section;
    bad({"report", k_examples + "circle.yaml", "-o", (dir / "out").string(), "--template", templates.string()},
        "{{headline}}");
    bad({"report", k_examples + "circle.yaml", "-o", "/proc/report"}, "cannot");
    bad({"report", k_examples + "circle.yaml"}, "no output directory");
    bad({"report", "-o", (dir / "out").string()}, "no scenario");
    bad({"render", k_examples + "circle.yaml", "--view", "top", "-o", (dir / "x.png").string()}, "unknown --view 'top'");
    bad({"animate", k_examples + "circle.yaml", "--view", "top", "--orbit", "-o", (dir / "x.mp4").string()},
        "unknown --view 'top'");
    bad({"animate", k_examples + "circle.yaml", "--view", "landscape", "-o", (dir / "x.mp4").string()}, "--orbit");
    // A 3-D scenario with a position in the plane.
    fs::create_directories(dir);
    std::ofstream(dir / "flat.yaml") << "target:\n  sphere: {center: [0, 0, 0], radius: 1}\npursuer: {position: [0, -2], speed: 1}\n"
                                        "evader: {position: [3, 2, 1], speed: 0.6}\n";
    bad({"report", (dir / "flat.yaml").string(), "-o", (dir / "out").string()}, "expected a point [x, y, z]");
    CHECK(!fs::exists(dir / "out"));
    CHECK(!fs::exists(dir / "x.png"));
    CHECK(!fs::exists(dir / "x.mp4"));
  }

  TEST_CASE("report: SIGINT or SIGTERM while Chromium prints ends all of Chromium, leaves no scratch, no output") {
    for (const int sig : {SIGINT, SIGTERM}) {
      CAPTURE(sig);
      const fs::path dir = scratch("interrupt-" + std::to_string(sig));
      const TempDir short_tmp("report-signal");  // Chromium's socket paths must stay under 108 bytes
      const fs::path tmp = short_tmp.path;
      const pid_t pid = fork();
      if (pid == 0) {
        ::setenv("TMPDIR", tmp.c_str(), 1);
        const int null = ::open("/dev/null", O_WRONLY);
        dup2(null, STDOUT_FILENO);
        const int err = ::open((dir / "stderr.txt").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        dup2(err, STDERR_FILENO);
        execl(TPTDG_CLI, TPTDG_CLI, "report", (k_examples + "circle.yaml").c_str(), "--no-video", "--no-landscape",
              "-o", (dir / "out").c_str(), static_cast<char*>(nullptr));
        _exit(127);
      }
      // Mid-print: Chromium (its profile is under our $TMPDIR) has started its helper processes.
      std::vector<long> groups;
      std::vector<std::string> chromium;
      for (int k = 0; k < 3000 && chromium.size() < 3; ++k) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        groups = groups_naming(tmp.string());
        chromium = live_in(groups);
      }
      MESSAGE("Chromium processes when signalled: " << chromium.size());
      CHECK(chromium.size() >= 3);
      ::kill(pid, sig);
      int status = 0;
      ::waitpid(pid, &status, 0);
      REQUIRE(WIFEXITED(status));
      CHECK(WEXITSTATUS(status) == 128 + sig);
      for (int k = 0; k < 200 && !chromium.empty(); ++k) {  // SIGKILLed helpers are reaped by init
        chromium = live_in(groups);
        if (!chromium.empty()) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      CHECK(chromium.empty());
      CHECK(fs::is_empty(tmp));  // no profile, no scratch page
      CHECK(!fs::exists(dir / "out"));
      CHECK(read_file(dir / "stderr.txt").find("interrupted") != std::string::npos);
    }
  }

  TEST_CASE("animate --view landscape --orbit: a turning camera") {
    const fs::path dir = scratch("orbit");
    const CliResult r = run_cli({"animate", k_examples + "circle.yaml", "--view", "landscape", "--orbit", "--duration",
                                 "1", "--fps", "6", "--hold", "0", "--width", "320", "--height", "240", "--grid",
                                 "40", "--quiet", "-o", (dir / "frames/").string()});
    REQUIRE(r.status == 0);
    const render::Image first = render::read_png((dir / "frames" / "frame_000001.png").string());
    const render::Image later = render::read_png((dir / "frames" / "frame_000003.png").string());
    CHECK(first.width == 320);
    CHECK(first.pixels != later.pixels);  // the camera moved
  }
}
