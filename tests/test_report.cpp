// Tests of the report generator: escaping and SVG inlining, the template checker, the HTML page
// (contents, escaping, unique ids, self-containment, determinism), the PDF (Chromium), the
// browser check (positive and negative), bad inputs and atomic outputs.
#include <arpa/inet.h>
#include <doctest/doctest.h>
#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <string>

#include "report_fixtures.hpp"
#include "test_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/report.hpp"
#include "tptdg/render/report_check.hpp"
#include "tptdg/render/report_chromium.hpp"
#include "tptdg/render/report_html.hpp"

using namespace tptdg::render;
using namespace report_fixtures;
namespace fs = std::filesystem;

namespace {

const std::string k_templates = std::string(TPTDG_SOURCE_DIR) + "/templates/report";

// The values of every `name="..."` attribute in `html` (by hand: std::regex recurses per
// character and overflows the stack on megabytes of base64).
std::vector<std::string> attribute_values(const std::string& html, const std::string& name) {
  std::vector<std::string> values;
  const std::string key = name + "=\"";
  for (std::size_t at = html.find(key); at != std::string::npos; at = html.find(key, at + 1)) {
    const char before = at == 0 ? ' ' : html[at - 1];
    if (before != ' ' && before != '\n' && before != '\t') continue;
    const std::size_t start = at + key.size();
    values.push_back(html.substr(start, html.find('"', start) - start));
  }
  return values;
}

std::vector<std::string> ids_in(const std::string& html) {
  return attribute_values(html, "id");
}

// Every local reference: href="#x", xlink:href="#x", url(#x).
std::vector<std::string> references_in(const std::string& html) {
  std::vector<std::string> refs;
  for (const char* key : {"href=\"#", "url(#"}) {
    const std::string k = key;
    for (std::size_t at = html.find(k); at != std::string::npos; at = html.find(k, at + 1)) {
      const std::size_t start = at + k.size();
      refs.push_back(
          html.substr(start, html.find_first_of(k[0] == 'u' ? ")" : "\"", start) - start));
    }
  }
  return refs;
}

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// A copy of the default templates in `dir`, with `file` replaced by `text` (or removed if empty).
void write_templates(const std::string& dir, const std::string& file, const std::string& text) {
  fs::create_directories(dir);
  for (const auto& e : fs::directory_iterator(k_templates)) {
    if (e.path().extension() == ".md") continue;
    fs::copy_file(e.path(), fs::path(dir) / e.path().filename(),
                  fs::copy_options::overwrite_existing);
  }
  if (text.empty()) {
    fs::remove(fs::path(dir) / file);
  } else {
    std::ofstream(fs::path(dir) / file) << text;
  }
}

// Runs `f` in a child process as the unprivileged user "nobody" (root ignores permissions);
// returns the tptdg::Error message the child saw, or a note that there was none.
// What `f` returns when run as the user nobody, in a child process.
std::string output_as_nobody(const std::function<std::string()>& f) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::close(fds[0]);
    if (::setgid(65534) != 0 || ::setuid(65534) != 0) ::_exit(3);
    const std::string message = f();
    ssize_t ignored = ::write(fds[1], message.data(), message.size());
    (void)ignored;
    ::_exit(0);
  }
  ::close(fds[1]);
  std::string message;
  char buffer[512];
  for (ssize_t n; (n = ::read(fds[0], buffer, sizeof buffer)) > 0;)
    message.append(buffer, static_cast<std::size_t>(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  return message;
}

std::string error_as_nobody(const std::function<void()>& f) {
  return output_as_nobody([&] { return error_of(f, "(no tptdg::Error)"); });
}

bool have_tool(const std::string& name) {
  return shell("command -v " + name + " > /dev/null 2>&1") == 0;
}

}  // namespace

TEST_SUITE("report") {
  TEST_CASE("html_escape: replaces the five special characters and nothing else") {
    CHECK(html_escape("a<b>&\"c\"'d' é") == "a&lt;b&gt;&amp;&quot;c&quot;&#39;d&#39; é");
    CHECK(html_escape("") == "");
  }

  TEST_CASE("base64_encode: matches the RFC 4648 test vectors") {
    CHECK(base64_encode("") == "");
    CHECK(base64_encode("f") == "Zg==");
    CHECK(base64_encode("fo") == "Zm8=");
    CHECK(base64_encode("foo") == "Zm9v");
    CHECK(base64_encode("foob") == "Zm9vYg==");
    CHECK(base64_encode("fooba") == "Zm9vYmE=");
    CHECK(base64_encode("foobar") == "Zm9vYmFy");
    CHECK(base64_encode(std::string("\xff\x00\x80", 3)) == "/wCA");
    CHECK(data_uri("image/png", "foo") == "data:image/png;base64,Zm9v");
  }

  TEST_CASE("inline_svg: drops the prolog and prefixes every id and reference") {
    const std::string svg =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!DOCTYPE svg PUBLIC \"-//W3C//DTD SVG "
        "1.1//EN\" "
        "\"http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd\" [ <!ENTITY x \"y\"> ]>\n<!-- c -->\n"
        "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
        "width=\"10pt\" height=\"10pt\" viewBox=\"0 0 10 10\">"
        "<defs><g id=\"glyph0-1\"><path d=\"M 0 0\"/></g><clipPath id='clip1'><rect/></clipPath>"
        "<style>.a { fill: url(#grad) }</style></defs>"
        "<use xlink:href=\"#glyph0-1\" x=\"1\"/><g clip-path=\"url(#clip1)\" "
        "style=\"fill:url('#grad')\">"
        "<image href=\"data:image/png;base64,AAAA\"/></g><g aria-labelledby=\"t1 t2\"/></svg>\n";
    const std::string out = inline_svg(svg, "f7-", "figure 1");
    CHECK(out.rfind("<svg ", 0) == 0);
    CHECK(out.find("<?xml") == std::string::npos);
    CHECK(out.find("DOCTYPE") == std::string::npos);
    CHECK(out.find("id=\"f7-glyph0-1\"") != std::string::npos);
    CHECK(out.find("id='f7-clip1'") != std::string::npos);
    CHECK(out.find("xlink:href=\"#f7-glyph0-1\"") != std::string::npos);
    CHECK(out.find("url(#f7-clip1)") != std::string::npos);
    CHECK(out.find("url(#f7-grad)") != std::string::npos);
    CHECK(out.find("url('#f7-grad')") != std::string::npos);
    CHECK(out.find("aria-labelledby=\"f7-t1 f7-t2\"") != std::string::npos);
    CHECK(out.find("href=\"data:image/png;base64,AAAA\"") != std::string::npos);
    CHECK(out.find("xmlns=\"http://www.w3.org/2000/svg\"") !=
          std::string::npos);  // not a reference

    SUBCASE("a real Cairo SVG keeps its structure") {
      const std::string cairo = cairo_svg(0.3, "Label", true);
      const std::string inlined = inline_svg(cairo, "f1-", "figure 1");
      CHECK(count_of(inlined, "<") == count_of(cairo.substr(cairo.find("<svg")), "<"));
      for (const auto& id : ids_in(inlined)) CHECK(id.rfind("f1-", 0) == 0);
      for (const auto& ref : references_in(inlined)) CHECK(ref.rfind("f1-", 0) == 0);
      CHECK(!ids_in(inlined).empty());
    }
    SUBCASE("bad documents are errors naming the figure") {
      CHECK(error_of([] {
              inline_svg("<html></html>", "p", "figure 2 of section 1");
            }).find("figure 2 of section 1 is not an SVG document") != std::string::npos);
      CHECK(error_of([] {
              inline_svg("<svg><image href=\"http://x/y.png\"/></svg>", "p", "fig");
            }).find("refers to 'http://x/y.png'") != std::string::npos);
      CHECK(error_of([] {
              inline_svg("<svg><g fill=\"url(other.svg#a)\"/></svg>", "p", "fig");
            }).find("refers to 'url(other.svg#a)'") != std::string::npos);
      CHECK(error_of([] { inline_svg("<svg><g fill=\"red", "p", "fig"); }).find("unterminated") !=
            std::string::npos);
    }
  }

  TEST_CASE("png_size: reads IHDR, check_mp4: wants an ftyp box") {
    const Bytes png = cairo_png(37, 21, 0.5, "x");
    const PixelSize size = png_size(as_chars(png), "p");
    CHECK(size.width == 37);
    CHECK(size.height == 21);
    CHECK(error_of([] {
            png_size("GIF89a....................", "the poster");
          }).find("the poster is not a PNG file") != std::string::npos);
    check_mp4(as_chars(test_mp4()), "v");
    CHECK(error_of([] {
            check_mp4("not a video at all", "the video");
          }).find("is not an MP4 file") != std::string::npos);
  }

  TEST_CASE("render_report_html: every table value appears and text is escaped") {
    const ReportModel model = two_section_model();
    const std::string html = render_report_html(model, builtin_report_templates());
    for (const auto& section : model.sections) {
      CHECK(html.find(html_escape(section.heading)) != std::string::npos);
      for (const ReportTable* table : {&section.parameters, &section.solution}) {
        for (const auto& row : table->rows) {
          INFO("row: " << row.label);
          CHECK(html.find("<th scope=\"row\">" + html_escape(row.label) +
                          "</th><td class=\"value\">" + html_escape(row.value) +
                          "</td><td class=\"unit\">" + html_escape(row.unit) + "</td>") !=
                std::string::npos);
        }
      }
      for (const auto& figure : section.figures)
        CHECK(html.find(html_escape(figure.caption)) != std::string::npos);
    }
    // Text is escaped (mstch writes '/' as &#x2F; too), never inserted raw.
    CHECK(html.find("<b>") == std::string::npos);
    CHECK(html.find("Ellipse target &lt;b&gt;") != std::string::npos);
    CHECK(html.find("two scenarios &amp; &lt;checks&gt;") != std::string::npos);
    CHECK(html.find("x &lt; y &amp;&amp; y &gt; z") != std::string::npos);
    CHECK(count_of(html, "<section class=\"scenario\"") == 2);
    CHECK(count_of(html, "<figure class=\"figure\"") == 6);
    CHECK(count_of(html, "<svg ") == 4);
    CHECK(count_of(html, "<table class=\"values\">") == 4);
    CHECK(count_of(html, "src=\"data:image/png;base64,") == 2);
    CHECK(count_of(html, "<source src=\"data:video/mp4;base64,") == 2);
    CHECK(count_of(html, "poster=\"data:image/png;base64,") == 2);
    CHECK(html.find("<?xml") == std::string::npos);
    CHECK(html.find("Figure 6.") != std::string::npos);
    CHECK(html.find("Video 2.") != std::string::npos);
  }

  TEST_CASE("render_report_html: one caption per figure and video, a PNG shown at pixels / pixel_ratio") {
    ReportModel model = two_section_model();
    model.sections[0].figures[2].pixel_ratio = 2.0;  // 480 x 300 px
    const std::string html = render_report_html(model, builtin_report_templates());
    CHECK(count_of(html, "<figure") == 8);
    CHECK(count_of(html, "<figcaption") == 8);
    CHECK(count_of(html, "width=\"240\" height=\"150\"") == 1);
    CHECK(count_of(html, "width=\"480\" height=\"300\"") == 1);  // the other section's, ratio 1
    for (const double bad : {0.0, -1.0, std::nan("")}) {
      model.sections[0].figures[2].pixel_ratio = bad;
      CHECK(error_of([&] { render_report_html(model, builtin_report_templates()); }).find("pixel_ratio") !=
            std::string::npos);
    }
  }

  TEST_CASE("report.css: table cells left-aligned, the video's controls below its frame") {
    const std::string css = builtin_report_templates().files.at("report.css");
    // No cell is right-aligned or centred; the value and unit cells say left.
    CHECK(css.find("text-align: right") == std::string::npos);
    const std::string value_rule = css.substr(css.find("table.values .value {"));
    CHECK(value_rule.substr(0, value_rule.find('}')).find("text-align: left") != std::string::npos);
    // The player adds a strip under the frame for the controls (not in print, where none show).
    const std::string player = css.substr(css.find(".player {"));
    CHECK(player.substr(0, player.find('}')).find("padding-bottom: 3.25rem") != std::string::npos);
    const std::string html = render_report_html(two_section_model(), builtin_report_templates());
    CHECK(count_of(html, "<div class=\"player\" style=\"width: 320px; aspect-ratio: 320 / 240\">\n<video") == 2);
  }

  TEST_CASE("render_report_html: ids are unique across the page and every reference resolves") {
    const std::string html = render_report_html(two_section_model(), builtin_report_templates());
    const std::vector<std::string> ids = ids_in(html);
    std::set<std::string> unique(ids.begin(), ids.end());
    CHECK(ids.size() > 20);
    CHECK(unique.size() == ids.size());
    // The two Cairo SVGs of a section both define glyph0-1 and clip1: now per-figure ids.
    CHECK(unique.count("f1-glyph0-1") == 1);
    CHECK(unique.count("f2-glyph0-1") == 1);
    CHECK(unique.count("glyph0-1") == 0);
    for (const auto& ref : references_in(html)) {
      INFO("reference #" << ref);
      CHECK(unique.count(ref) == 1);
    }
  }

  TEST_CASE("render_report_html: the page is self-contained") {
    const std::string html = render_report_html(two_section_model(), builtin_report_templates());
    for (const char* name : {"src", "href", "poster", "xlink:href"}) {
      for (const auto& url : attribute_values(html, name)) {
        INFO(name << "=" << url.substr(0, 60));
        CHECK((url.rfind("data:", 0) == 0 || url.rfind("#", 0) == 0));
      }
    }
    CHECK(html.find("<link") == std::string::npos);
    CHECK(html.find("@import") == std::string::npos);
    CHECK(html.find("Content-Security-Policy") != std::string::npos);
  }

  TEST_CASE("render_report_html: the same model gives byte-identical HTML") {
    const ReportModel model = two_section_model();
    CHECK(render_report_html(model, builtin_report_templates()) ==
          render_report_html(model, builtin_report_templates()));
    // The built-in templates are the files in templates/report/.
    CHECK(render_report_html(model, builtin_report_templates()) ==
          render_report_html(model, load_report_templates(k_templates)));
  }

  TEST_CASE("render_report_html: an invalid model is a one-line error naming the part") {
    ReportModel model = two_section_model();
    SUBCASE("no title") {
      model.title.clear();
      CHECK(error_of([&] {
              render_report_html(model, builtin_report_templates());
            }).find("no title") != std::string::npos);
    }
    SUBCASE("a figure with both kinds of content") {
      model.sections[1].figures[0].png = cairo_png(4, 4, 0, "");
      CHECK(error_of([&] {
              render_report_html(model, builtin_report_templates());
            }).find("figure 1 of section 2 ('Ellipse target <b>') has both SVG and PNG content") !=
            std::string::npos);
    }
    SUBCASE("a figure without alt text") {
      model.sections[0].figures[2].alt.clear();
      CHECK(error_of([&] {
              render_report_html(model, builtin_report_templates());
            }).find("figure 3 of section 1 ('Circle target') has no alt text") !=
            std::string::npos);
    }
    SUBCASE("a video that is not an MP4") {
      model.sections[0].video->mp4 = cairo_png(4, 4, 0, "");
      const std::string message =
          error_of([&] { render_report_html(model, builtin_report_templates()); });
      CHECK(message.find("the video of section 1 ('Circle target') is not an MP4 file") !=
            std::string::npos);
      CHECK(message.find('\n') == std::string::npos);
    }
  }

  TEST_CASE("check_report_templates: a variable the report does not provide is named") {
    ScratchDir dir;
    const std::string templates = dir / "templates";
    write_templates(templates, "section.mustache",
                    "<section>\n{{#figures}}{{>figure}}{{/figures}}\n<p>{{foo}}</p>\n</section>\n");
    const std::string message =
        error_of([&] { check_report_templates(load_report_templates(templates)); });
    CHECK(message.find(
              "template 'section.mustache' line 3 uses {{foo}}, which the report does not provide; "
              "the available names are ") == 0);
    CHECK(message.find("heading") != std::string::npos);  // names of the section context
    CHECK(message.find("title") != std::string::npos);    // and of the page around it
    CHECK(message.find('\n') == std::string::npos);
    // write_report stops before writing anything.
    const std::string out = dir / "out";
    fs::create_directory(out);
    CHECK(error_of([&] {
            write_report(two_section_model(), templates, out, {false, {}});
          }) == message);
    CHECK(dir.entries() == std::vector<std::string>{"out", "templates"});
    CHECK(fs::is_empty(out));
  }

  TEST_CASE("check_report_templates: misuse of a name is an error that says the fix") {
    auto error_for = [](const std::string& page) {
      ReportTemplates t = builtin_report_templates();
      t.files["report.html.mustache"] = page;
      return error_of([&] { check_report_templates(t); }, "(no tptdg::Error)");
    };
    CHECK(error_for("{{{title}}}").find("inserts {{{title}}} unescaped, but it is text") !=
          std::string::npos);
    CHECK(error_for("{{stylesheet}}")
              .find("escapes {{stylesheet}}, but it is markup; write {{{stylesheet}}}") !=
          std::string::npos);
    CHECK(error_for("{{sections}}").find("prints {{sections}}, but it is a list") !=
          std::string::npos);
    CHECK(error_for("{{#sections}}\n{{heading}}")
              .find("line 1 opens {{#sections}} but never closes it") != std::string::npos);
    CHECK(error_for("{{#sections}}{{/section}}")
              .find("closes {{/section}}, but the open section is {{#sections}}") !=
          std::string::npos);
    CHECK(error_for("{{heading}}").find("uses {{heading}}, which the report does not provide") !=
          std::string::npos);
    CHECK(
        error_for("{{>nothing}}")
            .find("includes {{>nothing}}, but the built-in templates has no 'nothing.mustache'") !=
        std::string::npos);
    CHECK(error_for("{{title").find("never closed") != std::string::npos);
    // Valid uses: dotted names, {{.}} in a section over text, comments, delimiter changes.
    CHECK(error_for("{{#sections}}{{parameters.caption}}{{#heading}}{{.}}{{/heading}}{{/"
                    "sections}}{{! {{foo}} }}"
                    "{{=<% %>=}}<%title%>") == "(no tptdg::Error)");
  }

  TEST_CASE("load_report_templates: a missing template file is named") {
    ScratchDir dir;
    SUBCASE("a partial") {
      write_templates(dir / "t", "figure.mustache", "");
      const std::string message = error_of([&] { load_report_templates(dir / "t"); });
      CHECK(message.find("template 'section.mustache' line ") == 0);
      CHECK(message.find("includes {{>figure}}, but '" + dir.path +
                         "/t/figure.mustache' does not exist") != std::string::npos);
    }
    SUBCASE("the stylesheet") {
      write_templates(dir / "t", "report.css", "");
      CHECK(error_of([&] { load_report_templates(dir / "t"); }).find("has no 'report.css'") !=
            std::string::npos);
    }
    SUBCASE("the directory") {
      CHECK(error_of([&] { load_report_templates(dir / "nothing"); }).find("does not exist") !=
            std::string::npos);
    }
    SUBCASE("write_report leaves an earlier report alone") {
      write_templates(dir / "t", "table.mustache", "");
      fs::create_directory(dir / "out");
      std::ofstream(dir / "out/report.html") << "old";
      CHECK(error_of([&] {
              write_report(two_section_model(), dir / "t", dir / "out", {false, {}});
            }).find("table.mustache") != std::string::npos);
      CHECK(read_text(dir / "out/report.html") == "old");
      CHECK(std::distance(fs::directory_iterator(dir / "out"), fs::directory_iterator()) == 1);
    }
  }

  TEST_CASE(
      "write_report: a missing or unwritable output directory is an error, nothing is written") {
    ScratchDir dir;
    const ReportModel model = two_section_model();
    CHECK(error_of([&] {
            write_report(model, "", dir / "missing", {false, {}});
          }) == "output directory '" + (dir / "missing") +
                    "' does not exist; create it or choose another -o");
    CHECK(!fs::exists(dir / "missing"));
    const std::string locked = dir / "locked";
    fs::create_directory(locked);
    ::chmod(dir.path.c_str(), 0755);
    ::chmod(locked.c_str(), 0555);
    const auto attempt = [&] { write_report(model, "", locked, {false, {}}); };
    const std::string message = ::geteuid() == 0 ? error_as_nobody(attempt) : error_of(attempt);
    CHECK(message == "output directory '" + locked + "' is not writable; choose another -o");
    CHECK(fs::is_empty(locked));
  }

  TEST_CASE("write_report: without Chromium the PDF is a one-line error, or skipped") {
    ScratchDir dir;
    ReportOptions options;
    options.chromium.executable = dir / "no-such-chromium";
    const std::string message =
        error_of([&] { write_report(two_section_model(), "", dir.path, options); });
    CHECK(message.find("install it with 'apt-get install chromium'") != std::string::npos);
    CHECK(message.find('\n') == std::string::npos);
    CHECK(dir.entries().empty());
    options.pdf = false;
    const ReportOutputs outputs = write_report(two_section_model(), "", dir.path, options);
    CHECK(outputs.pdf_path.empty());
    CHECK(dir.entries() == std::vector<std::string>{"report.html"});
  }

  TEST_CASE("write_report: a failing or hung Chromium is a ChromiumFailure and leaves no output") {
    ScratchDir dir;
    fs::create_directory(dir / "out");
    const auto fake = [&](const std::string& name, const std::string& body) {
      const std::string path = dir / name;
      std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
      fs::permissions(path, fs::perms::owner_all);
      return path;
    };
    ReportOptions options;
    SUBCASE("exits with an error") {
      options.chromium.executable = fake("failing", "echo 'ERROR: no display' >&2; exit 3");
      try {
        write_report(two_section_model(), "", dir / "out", options);
        FAIL("no ChromiumFailure");
      } catch (const ChromiumFailure& e) {
        CHECK(std::string(e.what()) == "Chromium exited with status 3: ERROR: no display");
      }
    }
    SUBCASE("hangs, with a helper process") {
      // The helper runs in Chromium's process group; the time-out must end it too.
      options.chromium.executable =
          fake("hanging", "sleep 30 & echo $! > '" + (dir / "helper.pid") + "'; wait");
      options.chromium.timeout_seconds = 0.5;
      const auto start = std::chrono::steady_clock::now();
      CHECK_THROWS_WITH_AS(write_report(two_section_model(), "", dir / "out", options),
                           doctest::Contains("did not finish within 0.5 s and was killed"),
                           ChromiumFailure);
      CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(5));
      const std::string pid = read_text(dir / "helper.pid");
      REQUIRE(!pid.empty());
      bool gone = false;
      for (int k = 0; k < 200 && !gone; ++k) {
        const std::string stat = read_text("/proc/" + pid.substr(0, pid.find('\n')) + "/stat");
        gone = stat.empty() || stat.find(") Z ") != std::string::npos;  // reaped, or a zombie
        if (!gone) ::usleep(10000);
      }
      CHECK(gone);
    }
    CHECK(fs::is_empty(dir / "out"));
  }

  TEST_CASE("normalize_pdf: fixes the dates and renumbers node ids in place, same length") {
    std::string pdf =
        "%PDF-1.4\n<</CreationDate (D:20261212065218+01'30') /ModDate (D:20261212065219Z)>>\n"
        "<</S /TH /ID (node00000319)>> <</S /TD /ID (node00000342)>> <</Names [(node00000319) 1 0 "
        "R "
        "(node00000342) 2 0 R]>> (node7)";
    const std::size_t size = pdf.size();
    ::unsetenv("SOURCE_DATE_EPOCH");
    const PdfNormalization n = normalize_pdf(pdf);
    CHECK(n.dates == 2);
    CHECK(n.node_ids == 5);
    CHECK(pdf.size() == size);
    CHECK(pdf.find("/CreationDate (D:19700101000000+00'00')") != std::string::npos);
    CHECK(pdf.find("/ModDate (D:19700101000000Z)") != std::string::npos);
    // Ranks, order kept: 7 -> 1, 319 -> 2, 342 -> 3.
    CHECK(pdf.find("/ID (node00000002)>> <</S /TD /ID (node00000003)") != std::string::npos);
    CHECK(pdf.find("[(node00000002) 1 0 R (node00000003) 2 0 R]") != std::string::npos);
    CHECK(pdf.find("(node1)") != std::string::npos);
    ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1);
    CHECK(normalize_pdf(pdf).dates == 2);
    CHECK(pdf.find("(D:20231114221320+00'00')") != std::string::npos);
    ::unsetenv("SOURCE_DATE_EPOCH");
  }

  TEST_CASE("run_chromium: a time-out kills the browser and is a ChromiumFailure") {
    REQUIRE_MESSAGE(chromium_available(), "install Chromium: apt-get install chromium");
    ScratchDir dir;
    std::ofstream(dir / "slow.html") << "<!doctype html><title>slow</title><p>x</p>";
    ChromiumOptions options;
    options.timeout_seconds = 0.4;
    const auto start = std::chrono::steady_clock::now();
    CHECK_THROWS_AS(run_chromium({"--dump-dom", "file://" + (dir / "slow.html")}, options),
                    ChromiumFailure);
    CHECK(std::chrono::steady_clock::now() - start < std::chrono::seconds(5));
    options.timeout_seconds = -1;
    CHECK(error_of([&] { run_chromium({}, options); }).find("is not positive") !=
          std::string::npos);
  }

  TEST_CASE("run_chromium: with its sandbox for any user but root") {
    REQUIRE_MESSAGE(chromium_available(), "install Chromium: apt-get install chromium");
    ScratchDir dir;
    ::chmod(dir.path.c_str(), 0755);
    std::ofstream(dir / "page.html") << "<!doctype html><title>t</title><p>printed in a sandbox</p>";
    ::chmod((dir / "page.html").c_str(), 0644);
    const auto sandbox_state = []() -> std::string {
      const std::vector<std::string> flags = chromium_base_flags();
      const bool sandbox = std::find(flags.begin(), flags.end(), "--no-sandbox") == flags.end();
      return sandbox ? "sandbox" : "no sandbox";
    };
    const auto dump = [&]() -> std::string {
      try {
        const ChromiumRun run = run_chromium({"--dump-dom", "file://" + (dir / "page.html")}, {});
        return sandbox_state() + (run.out.find("printed in a sandbox") != std::string::npos ? ", ran" : ", no page");
      } catch (const std::exception& e) {
        return sandbox_state() + ", failed: " + e.what();
      }
    };
    if (::geteuid() == 0) {
      CHECK(dump() == "no sandbox, ran");  // Chromium cannot start as root with its sandbox
      CHECK(output_as_nobody(dump) == "sandbox, ran");
    } else {
      CHECK(dump() == "sandbox, ran");
    }
  }

  TEST_CASE("write_report: HTML and PDF of the same content, deterministic") {
    REQUIRE_MESSAGE(chromium_available(), "install Chromium: apt-get install chromium");
    ScratchDir dir;
    ::unsetenv("SOURCE_DATE_EPOCH");  // the PDF dates become 1970-01-01
    const ReportModel model = two_section_model();
    fs::create_directory(dir / "a");
    fs::create_directory(dir / "b");
    const ReportOutputs a = write_report(model, k_templates, dir / "a");
    const ReportOutputs b = write_report(model, "", dir / "b");
    CHECK(fs::path(dir / "a").string() + "/report.pdf" == a.pdf_path);
    CHECK(fs::path(a.html_path).filename() == "report.html");
    // Only the two outputs: temporaries were renamed away.
    CHECK(std::vector<std::string>{"report.html", "report.pdf"} == [&] {
      std::vector<std::string> n;
      for (auto& e : fs::directory_iterator(dir / "a")) n.push_back(e.path().filename());
      std::sort(n.begin(), n.end());
      return n;
    }());

    const std::string pdf = read_text(a.pdf_path);
    REQUIRE(pdf.size() > 10000);
    CHECK(pdf.rfind("%PDF-", 0) == 0);
    CHECK(pdf.find("/CreationDate (D:19700101000000") != std::string::npos);
    CHECK(pdf.find("(node00000001)") != std::string::npos);  // tagged; structure ids renumbered
    CHECK(read_text(a.html_path) == read_text(b.html_path));
    CHECK(pdf == read_text(b.pdf_path));  // byte-identical once the dates are fixed

    if (have_tool("pdfinfo") && have_tool("pdftotext")) {
      REQUIRE(shell("pdfinfo '" + a.pdf_path + "' > '" + (dir / "info.txt") + "'") == 0);
      const std::string info = read_text(dir / "info.txt");
      const std::size_t pages = info.find("Pages:");
      REQUIRE(pages != std::string::npos);
      const int n = std::stoi(info.substr(pages + 6));
      CHECK(n >= 2);  // a page at least per section
      CHECK(n <= 8);
      CHECK(info.find("A4") != std::string::npos);
      REQUIRE(shell("pdftotext -layout '" + a.pdf_path + "' '" + (dir / "text.txt") + "'") == 0);
      const std::string text = read_text(dir / "text.txt");
      for (const auto& section : model.sections) {
        CHECK(text.find(section.heading) != std::string::npos);
        for (const auto& row : section.solution.rows) {
          INFO("value " << row.value);
          CHECK(text.find(row.value) != std::string::npos);
        }
      }
      CHECK(text.find("Figure 6.") != std::string::npos);
    } else {
      MESSAGE("poppler-utils missing: PDF text not checked (apt-get install poppler-utils)");
    }
  }

  TEST_CASE("check_page_in_browser: the report loads every image and video without errors") {
    REQUIRE_MESSAGE(chromium_available(), "install Chromium: apt-get install chromium");
    ScratchDir dir;
    write_report(two_section_model(), "", dir.path, {false, {}});
    BrowserCheckOptions options;
    options.screenshot_path = dir / "screenshot.png";
    const BrowserCheck check = check_page_in_browser(dir / "report.html", options);
    INFO(check.summary());
    for (const auto& e : check.errors) INFO(e);
    CHECK(check.completed);
    CHECK(check.errors.empty());
    std::map<std::string, int> loaded;
    for (const auto& e : check.elements) {
      INFO(e.kind << " " << e.label << ": " << e.detail);
      CHECK(e.loaded);
      loaded[e.kind] += e.loaded;
    }
    CHECK(loaded["img"] == 2);        // one PNG figure per section
    CHECK(loaded["svg image"] == 2);  // the raster inside one Cairo SVG per section
    CHECK(loaded["video"] == 2);
    CHECK(loaded["poster"] == 2);
    CHECK(check.ok());
    const Image shot = read_png(options.screenshot_path);
    CHECK(shot.width == options.window_width);
    CHECK(shot.height == options.window_height);
    CHECK(ink_fraction(shot) > 0.02);  // text, tables and a figure, not a blank page
    if (const char* keep = std::getenv("TPTDG_KEEP_SCREENSHOT"); keep != nullptr && *keep != '\0') {
      fs::copy_file(options.screenshot_path, keep, fs::copy_options::overwrite_existing);
    }
  }

  TEST_CASE(
      "check_page_in_browser: a broken image, video, script error or console error is caught") {
    REQUIRE_MESSAGE(chromium_available(), "install Chromium: apt-get install chromium");
    ScratchDir dir;
    const std::string png = data_uri("image/png", as_chars(cairo_png(20, 20, 0.5, "")));
    std::ofstream(dir / "bad.html")
        << "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>bad</title></head><body>"
        << "<img alt=\"good\" src=\"" << png << "\">"
        << "<img alt=\"broken\" src=\"data:image/png;base64,iVBORw0KGgoAAAA\">"
        << "<svg width=\"10\" height=\"10\"><image href=\"data:image/png;base64,AAAA\" "
           "width=\"10\" height=\"10\"/></svg>"
        << "<video aria-label=\"broken video\"><source "
           "src=\"data:video/mp4;base64,AAAAIGZ0eXBpc29t\" type=\"video/mp4\"></video>"
        << "<script>console.error('something went wrong'); undefined_function();</script>"
        << "</body></html>";
    const BrowserCheck check = check_page_in_browser(dir / "bad.html");
    INFO(check.summary());
    CHECK(check.completed);
    CHECK(!check.ok());
    std::map<std::string, bool> by_label;
    for (const auto& e : check.elements) by_label[e.label] = e.loaded;
    CHECK(by_label.at("good"));
    CHECK(!by_label.at("broken"));
    CHECK(!by_label.at("broken video"));
    CHECK(std::count_if(check.elements.begin(), check.elements.end(),
                        [](const auto& e) { return e.kind == "svg image" && !e.loaded; }) == 1);
    const auto has_error = [&](const std::string& text) {
      return std::any_of(check.errors.begin(), check.errors.end(),
                         [&](const std::string& e) { return e.find(text) != std::string::npos; });
    };
    CHECK(has_error("console.error: something went wrong"));
    CHECK(has_error("undefined_function is not defined"));
    // Reported once, although both the page and DevTools see it.
    CHECK(std::count_if(check.errors.begin(), check.errors.end(), [](const std::string& e) {
            return e.find("undefined_function") != std::string::npos;
          }) == 1);
    CHECK(check.summary().find("failed") != std::string::npos);
  }

  TEST_CASE("write_report: Chromium reaches no network while printing, even without the page's CSP") {
    REQUIRE_MESSAGE(chromium_available(), "install Chromium: apt-get install chromium");
    ScratchDir dir;
    // A listener on loopback that the page asks for in every way it can.
    const int listener = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    REQUIRE(listener >= 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    REQUIRE(::bind(listener, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0);
    REQUIRE(::listen(listener, 16) == 0);
    socklen_t length = sizeof address;
    REQUIRE(::getsockname(listener, reinterpret_cast<sockaddr*>(&address), &length) == 0);
    const std::string port = std::to_string(ntohs(address.sin_port));
    const fs::path templates = dir / "templates";
    fs::copy(k_templates, templates);
    std::string page = read_text(templates / "report.html.mustache");
    const std::size_t csp = page.find("<meta http-equiv=\"Content-Security-Policy\"");
    REQUIRE(csp != std::string::npos);
    page.erase(csp, page.find('\n', csp) + 1 - csp);
    const std::string here = "http://127.0.0.1:" + port, named = "http://localhost:" + port;
    page.replace(page.find("<body>"), 6,
                 "<body><img alt=\"a\" src=\"" + here + "/img.png\"><img alt=\"b\" src=\"" + named +
                     "/img.png\"><link rel=\"stylesheet\" href=\"" + here + "/style.css\"><script>fetch('" + here +
                     "/fetch'); new WebSocket('ws://127.0.0.1:" + port + "/ws');</script>");
    std::ofstream(templates / "report.html.mustache") << page;
    fs::create_directory(dir / "out");
    const ReportOutputs outputs = write_report(two_section_model(), templates, dir / "out");
    CHECK(read_text(outputs.pdf_path).rfind("%PDF-", 0) == 0);
    CHECK(read_text(outputs.html_path).find(here + "/fetch") != std::string::npos);  // the page did ask
    const int accepted = ::accept(listener, nullptr, nullptr);
    CHECK(accepted < 0);
    CHECK(errno == EAGAIN);
    // The listener would have seen a connection: one of our own is there to accept.
    const int own = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    REQUIRE(::connect(own, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0);
    const int seen = ::accept(listener, nullptr, nullptr);
    CHECK(seen >= 0);
    for (const int fd : {accepted, own, seen, listener}) {
      if (fd >= 0) ::close(fd);
    }
  }

  TEST_CASE("check_page_in_browser: a request leaving the page is caught") {
    REQUIRE_MESSAGE(chromium_available(), "install Chromium: apt-get install chromium");
    ScratchDir dir;
    const auto has_error = [](const BrowserCheck& check, const std::string& text) {
      return std::any_of(check.errors.begin(), check.errors.end(),
                         [&](const std::string& e) { return e.find(text) != std::string::npos; });
    };
    SUBCASE("blocked by the page's Content-Security-Policy") {
      std::ofstream(dir / "csp.html") << "<!DOCTYPE html><html><head><title>x</title>"
                                      << "<meta http-equiv=\"Content-Security-Policy\" "
                                         "content=\"default-src 'none'; img-src data:\">"
                                      << "</head><body><p>text</p><img alt=\"remote\" "
                                         "src=\"http://127.0.0.1:9/x.png\"></body></html>";
      const BrowserCheck check = check_page_in_browser(dir / "csp.html");
      INFO(check.summary());
      CHECK(check.completed);
      CHECK(!check.ok());
      CHECK(has_error(check, "Content-Security-Policy"));
    }
    SUBCASE("sent (to a closed port on loopback)") {
      std::ofstream(dir / "open.html")
          << "<!DOCTYPE html><html><head><title>x</title></head><body><p>text</p>"
          << "<img alt=\"remote\" src=\"http://127.0.0.1:9/x.png\"></body></html>";
      const BrowserCheck check = check_page_in_browser(dir / "open.html");
      INFO(check.summary());
      CHECK(check.completed);
      CHECK(!check.ok());
      CHECK(has_error(check, "request: the page requested http://127.0.0.1:9/x.png"));
    }
  }
}
