#include <doctest/doctest.h>

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>

#include "cli_runner.hpp"
#include "game_panel.hpp"
#include "game_report.hpp"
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

  TEST_CASE("report_section: one caption per figure, in the report; images at their physical size") {
    const figures::GamePlay g = figures::play(figures::paper_capture_scenario());
    figures::ReportSettings settings;
    settings.grid = 16;
    settings.video = false;
    const render::ReportSection sec = figures::report_section(g, settings);
    REQUIRE(sec.figures.size() == 2);
    const render::Style style = render::find_style(settings.style, figures::game_roles());
    // The plane figure's SVG is as high as the panel laid out without a caption, not with one.
    render::Figure plain;
    plain.panels.push_back(figures::game_panel(g, style, figures::all_layers()));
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
    CHECK(!fs::exists(dir / "out" / "report.html"));
    CHECK(!fs::exists(dir / "x.png"));
    CHECK(!fs::exists(dir / "x.mp4"));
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
