#include <doctest/doctest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <cctype>
#include <sstream>

#include "render_samples.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/style.hpp"

using namespace tptdg;
using namespace tptdg::render;
namespace fs = std::filesystem;

namespace {

const std::string k_styles = std::string(TPTDG_SOURCE_DIR) + "/templates/styles/";

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A copy of a shipped style with `from` replaced by `to` (which must occur once).
std::string edited_copy(const std::string& style, const std::string& from, const std::string& to) {
  std::string text = read_text(k_styles + style + ".yaml");
  const std::size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  text.replace(at, from.size(), to);
  const fs::path dir = fs::path(TPTDG_BINARY_DIR) / "test_style";
  fs::create_directories(dir);
  const std::string path = (dir / ("edited_" + style + ".yaml")).string();
  std::ofstream(path) << text;
  return path;
}

// 1-based line of the first occurrence of `needle` in `path`.
int line_of(const std::string& path, const std::string& needle) {
  std::ifstream in(path);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find(needle) != std::string::npos) return n;
  }
  return -1;
}

std::string load_error(const std::string& path) {
  try {
    load_style(path, samples::k_roles);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

bool reddish(const Color& c) { return c.r > 0.7 && c.g < 0.2 && c.b < 0.2; }

}  // namespace

TEST_SUITE("style") {
  TEST_CASE("load_style: every shipped style loads and defines every role") {
    for (const char* name : {"paper", "slides", "web"}) {
      CAPTURE(name);
      const Style s = load_style(k_styles + name + ".yaml", samples::k_roles);
      CHECK(s.name == name);
      CHECK(s.roles.size() == samples::k_roles.size());
      for (const auto& role : samples::k_roles) CHECK(s.roles.count(role) == 1);
      CHECK(s.sizes.count(s.default_size) == 1);
      // The paper's conventions hold in every style.
      CHECK(s.role("target").stroke->r < 0.1);
      CHECK(reddish(*s.role("barrier").stroke));
      CHECK_FALSE(s.role("apollonius").dash_pt.empty());
      CHECK(s.role("dominance").fill);
      CHECK(s.role("dominance").fill->a < 0.3);
      CHECK(s.role("capture_point").marker == Marker::square);
      CHECK(s.role("capture_point").fill->b > 0.8);
      CHECK(s.role("capture_point").fill->r < 0.3);
      CHECK(s.role("projection").marker == Marker::square);
      const Color orange = *s.role("projection").fill;
      CHECK(orange.r > 0.9);
      CHECK(orange.g > 0.4);
      CHECK(orange.g < 0.7);
      CHECK(orange.b < 0.2);
      CHECK(s.role("attack_point").marker == Marker::square);
      CHECK(reddish(*s.role("attack_point").fill));
    }
  }

  TEST_CASE("load_style: paper is an IEEE column with a Times-like font") {
    const Style s = samples::style("paper");
    CHECK(s.page.fonts.families == std::vector<std::string>{"TeX Gyre Termes", "STIXGeneral"});
    CHECK(s.page.font_size_pt == 8.0);
    CHECK(s.page.tick_font_size_pt == 7.0);
    CHECK(s.size("subfigure").width_pt == doctest::Approx(4.25 / 2.54 * 72.0));
    CHECK(s.size("column").width_pt == doctest::Approx(3.5 * 72.0));
    CHECK(s.size("column").height_pt == 0.0);  // automatic
    CHECK(s.size().width_pt == s.size("column").width_pt);
    CHECK_THROWS_WITH_AS(s.size("poster"), doctest::Contains("no figure size 'poster'"), Error);
    CHECK_THROWS_WITH_AS(s.role("legend"), doctest::Contains("no role 'legend'"), Error);
  }

  TEST_CASE("load_style: slides are 16:9 at 1280x720 px, web sizes are screen pixels") {
    const Style slides = samples::style("slides");
    const FigureSize frame = slides.size();
    CHECK(frame.width_pt / frame.height_pt == doctest::Approx(16.0 / 9.0).epsilon(1e-4));
    CHECK(frame.width_pt * slides.page.dpi / 72.0 == doctest::Approx(1280.0).epsilon(1e-4));
    CHECK(slides.page.font_size_pt >= 18.0);
    const Style web = samples::style("web");
    CHECK(web.size().width_pt * web.page.dpi / 72.0 == doctest::Approx(800.0));
    CHECK(web.size().height_pt * web.page.dpi / 72.0 == doctest::Approx(500.0));
  }

  TEST_CASE("parse_length: units") {
    CHECK(parse_length("8") == 8.0);
    CHECK(parse_length("8pt") == 8.0);
    CHECK(parse_length("96px") == doctest::Approx(72.0));
    CHECK(parse_length("1in") == 72.0);
    CHECK(parse_length("2.54cm") == doctest::Approx(72.0));
    CHECK(parse_length("25.4mm") == doctest::Approx(72.0));
    CHECK_THROWS_WITH_AS(parse_length("3 furlongs"), doctest::Contains("bad length"), Error);
    CHECK_THROWS_AS(parse_length("-1pt"), Error);
    CHECK_THROWS_AS(parse_length("pt"), Error);
  }

  TEST_CASE("style_path: names resolve under the templates directory, paths stay paths") {
    CHECK(fs::equivalent(style_path("paper"), k_styles + "paper.yaml"));
    CHECK(style_path("my/style.yaml") == "my/style.yaml");
    CHECK(style_path("copy.yaml") == "copy.yaml");
    CHECK_THROWS_WITH_AS(style_path("poster"),
                         doctest::Contains("unknown style 'poster'; use one of: paper, slides, web"),
                         Error);
  }

  TEST_CASE("style_path: TPTDG_TEMPLATES overrides the built-in templates directory") {
    const fs::path dir = fs::path(TPTDG_BINARY_DIR) / "test_style" / "templates";
    fs::create_directories(dir / "styles");
    fs::copy_file(k_styles + "paper.yaml", dir / "styles" / "house.yaml",
                  fs::copy_options::overwrite_existing);
    ::setenv("TPTDG_TEMPLATES", dir.c_str(), 1);
    CHECK(templates_dir() == dir.string());
    CHECK(style_path("house") == (dir / "styles" / "house.yaml").string());
    CHECK(find_style("house", samples::k_roles).name == "paper");
    CHECK_THROWS_AS(style_path("paper"), Error);  // not in the overriding directory
    ::unsetenv("TPTDG_TEMPLATES");
    CHECK(fs::equivalent(style_path("paper"), k_styles + "paper.yaml"));
  }

  TEST_CASE("load_style: an edited copy with a mistake fails with FILE:LINE:COLUMN") {
    struct Case {
      const char* from;
      const char* to;
      const char* line_text;  // identifies the line the message must name
      const char* message;
    };
    const Case cases[] = {
        {"  dpi: 600", "  dpi: 600\n  fnot_size: 9", "fnot_size", "unknown key 'fnot_size'"},
        {"barrier:       {stroke: \"#d00000\", width: 1.0}",
         "barrier:       {stroke: \"#d00000\", widht: 1.0}", "barrier:", "unknown key 'widht'"},
        {"barrier:       {stroke: \"#d00000\"", "barrier:       {stroke: \"#d0000g\"", "barrier:",
         "bad colour '#d0000g'"},
        {"  text_color: black", "  text_color: blak", "text_color", "bad colour 'blak'"},
        {"  crossing:", "  crossings:", "crossings:", "unknown role 'crossings'"},
        {"  tick_length: 2.5", "  tick_length: 2.5 furlongs", "tick_length", "bad length"},
        {"capture_point: {marker: square", "capture_point: {marker: star", "capture_point",
         "bad marker 'star'"},
        {"  title_position: below", "  title_position: left", "title_position",
         "unknown value 'left'"},
        {"files: [texgyretermes-regular.otf", "files: [texgyretermes-regulr.otf", "texgyretermes-regulr.otf",
         "tex-gyre/texgyretermes-regulr.otf is not installed; install the Debian package fonts-texgyre"},
        {"family: STIXGeneral", "family: STIX Two Math", "STIXGeneral-Regular.otf",
         "STIXGeneral-Regular.otf is a font of family 'STIXGeneral', not 'STIX Two Math'"},
        {"      package: fonts-stix\n", "", "family: STIXGeneral", "page.fonts[1]: missing key 'package'"},
        {"  fonts:\n", "  fonts: []\n  fnots:\n", "fonts: []", "expected a list of {family, package, dir, files}"},
        {"dominance:     {stroke: none, fill: black, fill_alpha: 0.12}",
         "dominance:     {stroke: none, fill: black, fill_alpha: 1.5}", "dominance",
         "fill_alpha: must be between 0 and 1"},
    };
    for (const Case& c : cases) {
      CAPTURE(c.to);
      const std::string path = edited_copy("paper", c.from, c.to);
      const std::string message = load_error(path);
      CAPTURE(message);
      const int line = line_of(path, c.line_text);
      REQUIRE(line > 0);
      // "FILE:LINE:COLUMN: ..." (built with append(): GCC 12 warns falsely on chained +).
      std::string prefix = path;
      prefix.append(":").append(std::to_string(line)).append(":");
      REQUIRE(message.rfind(prefix, 0) == 0);
      std::size_t column_end = prefix.size();
      while (column_end < message.size() && std::isdigit(static_cast<unsigned char>(message[column_end]))) {
        ++column_end;
      }
      CHECK(column_end > prefix.size());
      CHECK(message.compare(column_end, 2, ": ") == 0);
      CHECK(message.find(c.message) != std::string::npos);
      CHECK(message.find('\n') == std::string::npos);
    }
  }

  TEST_CASE("load_style: a missing role names it") {
    const std::string path = edited_copy(
        "web", "  crossing:      {marker: diamond, size: 10px, stroke: \"#111111\", width: 1px, "
               "fill: \"#ffd700\"}\n",
        "");
    const std::string message = load_error(path);
    CHECK(message.find("missing role 'crossing'") != std::string::npos);
    CHECK(message.rfind(path + ":", 0) == 0);
  }

  TEST_CASE("load_style: the fonts are the style's files only, text family first, in every style") {
    for (const char* name : {"paper", "slides", "web"}) {
      CAPTURE(name);
      const FontSet fonts = samples::style(name).page.fonts;
      CHECK(fonts.families.size() >= 2);  // a text family and a fallback for symbols and math
      CHECK(fonts.families.back() == "STIXGeneral");
      CHECK(fonts.files.size() == 4 * fonts.families.size());  // regular, italic, bold, bold italic
      for (const auto& file : fonts.files) CHECK(fs::is_regular_file(file));
    }
    CHECK(samples::style("slides").page.fonts.families ==
          std::vector<std::string>{"TeX Gyre Heros", "DejaVu Sans", "STIXGeneral"});
    // dir is relative to the style file: a font shipped next to a copied style.
    const fs::path dir = fs::path(TPTDG_BINARY_DIR) / "test_style" / "own_fonts";
    fs::create_directories(dir);
    fs::copy_file("/usr/share/fonts/truetype/dejavu/DejaVuSerif.ttf", dir / "DejaVuSerif.ttf",
                  fs::copy_options::overwrite_existing);
    std::string text = read_text(k_styles + "web.yaml");
    const std::size_t from = text.find("  fonts:\n"), to = text.find("  font_size:");
    REQUIRE(from != std::string::npos);
    REQUIRE(to != std::string::npos);
    text.replace(from, to - from, "  fonts: [{family: DejaVu Serif, package: mine, dir: own_fonts, files: [DejaVuSerif.ttf]}]\n");
    const std::string path = (dir.parent_path() / "own.yaml").string();
    std::ofstream(path) << text;
    const FontSet own = load_style(path, samples::k_roles).page.fonts;
    CHECK(own.families == std::vector<std::string>{"DejaVu Serif"});
    CHECK(own.files == std::vector<std::string>{(dir / "DejaVuSerif.ttf").string()});
  }

  TEST_CASE("load_style: a missing file or bad YAML fails with a one-line message") {
    CHECK_THROWS_WITH_AS(load_style("/nonexistent/x.yaml", samples::k_roles),
                         doctest::Contains("cannot open file"), Error);
    const std::string path = edited_copy("paper", "roles:", "roles: [");
    CHECK(load_error(path).find("YAML syntax error") != std::string::npos);
  }
}
