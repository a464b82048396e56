#include <doctest/doctest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <thread>

#include "grey_image.hpp"
#include "render_samples.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "test_support.hpp"

using namespace tptdg;
using namespace tptdg::render;
namespace fs = std::filesystem;

namespace {

fs::path out_dir(const std::string& name) {
  const fs::path dir = fs::path(TPTDG_BINARY_DIR) / "test_cairo_canvas" / name;
  fs::create_directories(dir);
  return dir;
}

std::string read_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The bounding box of the pixels darker than mid-grey.
struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
};
Box dark_box(const Image& img) {
  Box b;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (((img.at(x, y) >> 8) & 0xff) < 128) {
        b.x0 = std::min(b.x0, x);
        b.y0 = std::min(b.y0, y);
        b.x1 = std::max(b.x1, x);
        b.y1 = std::max(b.y1, y);
      }
    }
  }
  return b;
}

// A figure that is nothing but a filled disk: no axes, no texts.
Figure disk_figure(double width_pt, double height_pt, const Rect& bounds) {
  Figure f;
  Panel p;
  Look look;
  look.stroke.reset();
  look.fill = Color{0, 0, 0, 1};
  p.scene.add_circle(Vec2(0.3, -0.2), 1.0, look);
  p.axes = false;
  p.bounds = bounds;
  f.panels.push_back(p);
  f.width_pt = width_pt;
  f.height_pt = height_pt;
  return f;
}

// Every value between `open` and the next `close` in `text`.
std::vector<std::string> values_after(const std::string& text, const std::string& open,
                                      const std::string& close) {
  std::vector<std::string> out;
  for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
    const std::size_t start = at + open.size();
    out.push_back(text.substr(start, text.find(close, start) - start));
  }
  return out;
}

// Checks a PDF's cross-reference table points at its objects.
void check_pdf_xref(const std::string& pdf) {
  const std::size_t at = pdf.rfind("startxref\n");
  REQUIRE(at != std::string::npos);
  const std::size_t xref = std::stoul(pdf.substr(at + 10));
  REQUIRE(pdf.compare(xref, 5, "xref\n") == 0);
  std::size_t first = 0, count = 0;
  REQUIRE(std::sscanf(pdf.c_str() + xref + 5, "%zu %zu", &first, &count) == 2);
  std::size_t line = pdf.find('\n', xref + 5) + 1;
  for (std::size_t k = 0; k < count; ++k, line += 20) {
    if (pdf[line + 17] != 'n') continue;
    const std::size_t offset = std::stoul(pdf.substr(line, 10));
    CHECK(pdf.compare(offset, std::to_string(first + k).size() + 6,
                      std::to_string(first + k) + " 0 obj") == 0);
  }
}

}  // namespace

TEST_SUITE("cairo_canvas") {
  TEST_CASE("format_from_path: by extension, any case, others throw naming both") {
    CHECK(format_from_path("a/b.png") == OutputFormat::png);
    CHECK(format_from_path("b.SVG") == OutputFormat::svg);
    CHECK(format_from_path("b.pdf") == OutputFormat::pdf);
    CHECK(format_from_path("b.Eps") == OutputFormat::eps);
    CHECK(format_from_path("b.pgf") == OutputFormat::pgf);
    CHECK(format_from_path("b.TikZ") == OutputFormat::tikz);
    const std::string m = error_of([] { format_from_path("fig.jpg"); });
    CHECK(m.find("'.jpg'") != std::string::npos);
    CHECK(m.find(".png, .svg, .pdf, .eps, .pgf or .tikz") != std::string::npos);
    CHECK(error_of([] { format_from_path("fig"); }).find("unsupported extension ''") !=
          std::string::npos);
  }

  TEST_CASE("render_image: a circle renders round (equal aspect) in wide and tall plots") {
    for (const auto& size : {std::pair{400.0, 200.0}, std::pair{150.0, 300.0}}) {
      const double w = size.first, h = size.second;  // not a structured binding: CAPTURE takes it by reference
      CAPTURE(w);
      // Bounds that are far from the plot's aspect: padding, not stretching, must absorb it.
      const Figure f = disk_figure(w, h, Rect{Vec2(-1, -3), Vec2(2, 1)});
      RenderOptions o;
      o.dpi = 144.0;
      const Image img = render_image(f, samples::style("paper"), o);
      CHECK(img.width == static_cast<int>(w * 2));
      CHECK(img.height == static_cast<int>(h * 2));
      const Box b = dark_box(img);
      const int dx = b.x1 - b.x0 + 1;
      const int dy = b.y1 - b.y0 + 1;
      CAPTURE(dx);
      CAPTURE(dy);
      CHECK(std::abs(dx - dy) <= 1);
      CHECK(dx > 20);
    }
  }

  TEST_CASE("render_image: pixel sizes scale the figure, and both fix the aspect") {
    const Style s = samples::style("slides");
    const Figure f = samples::one_panel(s);
    RenderOptions o;
    o.width_px = 640;
    Image img = render_image(f, s, o);
    CHECK(img.width == 640);
    CHECK(img.height == 360);
    o.width_px = 500;
    o.height_px = 500;
    img = render_image(f, s, o);
    CHECK(img.width == 500);
    CHECK(img.height == 500);
    const auto [layout, size] = resolve_render(f, s, o);
    CHECK(layout.width_pt == doctest::Approx(s.size().width_pt));
    CHECK(layout.height_pt == doctest::Approx(s.size().width_pt));
    RenderOptions dpi;
    dpi.dpi = 48.0;
    CHECK(render_image(f, s, dpi).width == 640);
  }

  TEST_CASE("render: bad sizes throw one-line errors") {
    const Style s = samples::style("paper");
    const Figure f = samples::one_panel(s);
    for (const auto& [w, h] : {std::pair{0, 100}, std::pair{100, 0}, std::pair{16385, 100},
                               std::pair{100, -3}}) {
      RenderOptions o;
      o.width_px = w;
      o.height_px = h;
      const std::string m = error_of([&] { render_image(f, s, o); });
      CAPTURE(m);
      CHECK(m.find("out of range; use 1 to 16384 px") != std::string::npos);
      CHECK(m.find('\n') == std::string::npos);
    }
    RenderOptions huge;
    huge.dpi = 9000.0;  // a 3.5 in figure at 9000 dpi is 31500 px wide
    CHECK(error_of([&] { render_image(f, s, huge); }).find("out of range") != std::string::npos);
    RenderOptions zero;
    zero.dpi = 0.0;
    CHECK(error_of([&] { render_image(f, s, zero); }).find("dpi") != std::string::npos);
    // A vector output has no pixels, so a dpi that is too large for a PNG is fine.
    CHECK_NOTHROW(render_bytes(f, s, OutputFormat::svg, huge));
  }

  TEST_CASE("render_file: bad paths throw before drawing and leave no file") {
    const Style s = samples::style("paper");
    const Figure f = samples::one_panel(s);
    const fs::path dir = out_dir("errors");
    CHECK(error_of([&] { render_file(f, s, (dir / "fig.gif").string()); })
              .find("unsupported extension '.gif'") != std::string::npos);
    CHECK(error_of([&] { render_file(f, s, (dir / "missing" / "fig.png").string()); })
              .find("does not exist") != std::string::npos);
    // An unwritable directory: /proc refuses new files even to root, who ignores permissions.
    fs::path unwritable = "/proc";
    if (::geteuid() != 0) {
      unwritable = dir / "readonly";
      fs::create_directories(unwritable);
      ::chmod(unwritable.c_str(), 0555);
    }
    const std::string m = error_of([&] { render_file(f, s, (unwritable / "fig.png").string()); });
    CAPTURE(m);
    CHECK(m.find("cannot write") != std::string::npos);
    CHECK(m.find('\n') == std::string::npos);
    // A failure while drawing (bad markup) leaves neither the file nor a temporary.
    Figure bad = f;
    bad.caption = "<b>unclosed";
    const fs::path clean = out_dir("clean");
    fs::remove_all(clean);
    fs::create_directories(clean);
    for (const char* ext : {".png", ".svg", ".pdf"}) {
      CHECK_THROWS_AS(render_file(bad, s, (clean / (std::string("fig") + ext)).string()), Error);
    }
    CHECK(fs::is_empty(clean));
  }

  TEST_CASE("render_bytes: byte-identical output twice, after other drawing, and across threads") {
    const Style paper = samples::style("paper");
    const Style web = samples::style("web");
    const Figure a = samples::two_panels(paper);
    const Figure other = samples::one_panel(web);
    std::vector<std::string> first;
    for (const OutputFormat fmt : {OutputFormat::png, OutputFormat::svg, OutputFormat::pdf, OutputFormat::eps}) {
      first.push_back(render_bytes(a, paper, fmt));
    }
    // Draw something else (other fonts, glyphs, surfaces) in between.
    for (const OutputFormat fmt : {OutputFormat::svg, OutputFormat::eps, OutputFormat::pdf, OutputFormat::png}) {
      (void)render_bytes(other, web, fmt);
    }
    int k = 0;
    for (const OutputFormat fmt : {OutputFormat::png, OutputFormat::svg, OutputFormat::pdf, OutputFormat::eps}) {
      CAPTURE(k);
      CHECK(render_bytes(a, paper, fmt) == first[k]);
      ++k;
    }
    // Two threads at once, each drawing a different figure, several times.
    const std::string other_svg = render_bytes(other, web, OutputFormat::svg);
    std::vector<std::string> t1(3), t2(3);
    std::thread th1([&] {
      for (int i = 0; i < 3; ++i) t1[i] = render_bytes(a, paper, static_cast<OutputFormat>(i));
    });
    std::thread th2([&] {
      for (int i = 0; i < 3; ++i) t2[i] = render_bytes(other, web, OutputFormat::svg);
    });
    th1.join();
    th2.join();
    for (int i = 0; i < 3; ++i) {
      CHECK(t1[i] == first[i]);
      CHECK(t2[i] == other_svg);
    }
  }

  TEST_CASE("render_bytes: SVG ids are renumbered and every reference resolves") {
    const Style s = samples::style("paper");
    const std::string svg = render_bytes(samples::two_panels(s), s, OutputFormat::svg);
    CHECK(svg.find("version=\"1.1\"") != std::string::npos);
    CHECK(svg.find("width=\"252pt\"") != std::string::npos);
    std::set<std::string> ids;
    for (const std::string& id : values_after(svg, " id=\"", "\"")) {
      CHECK(ids.insert(id).second);  // unique
    }
    CHECK(ids.count("surface1") == 1);
    CHECK(ids.count("glyph1") == 1);
    std::vector<std::string> refs = values_after(svg, "href=\"#", "\"");
    for (const std::string& r : values_after(svg, "url(#", ")")) refs.push_back(r);
    for (const std::string& r : refs) CHECK(ids.count(r) == 1);
    CHECK(refs.size() > 10);
  }

  TEST_CASE("renumber_svg_ids: first appearance order, references follow") {
    const std::string in =
        "<g id=\"surface42\"><clipPath id=\"clip7\"/><use xlink:href=\"#glyph3-9\"/>"
        "<symbol id=\"glyph3-9\"/><g clip-path=\"url(#clip7)\"/><use href=\"#surface42\"/>"
        "<mask id=\"alpha\"/><symbol id=\"glyph0-2\"/></g>";
    CHECK(renumber_svg_ids(in) ==
          "<g id=\"surface1\"><clipPath id=\"clip1\"/><use xlink:href=\"#glyph1\"/>"
          "<symbol id=\"glyph1\"/><g clip-path=\"url(#clip1)\"/><use href=\"#surface1\"/>"
          "<mask id=\"alpha\"/><symbol id=\"glyph2\"/></g>");
  }

  TEST_CASE("render_bytes: PDF has a fixed creation date and a valid cross-reference table") {
    const Style s = samples::style("paper");
    const std::string pdf = render_bytes(samples::two_panels(s), s, OutputFormat::pdf);
    CHECK(pdf.rfind("%PDF-", 0) == 0);
    CHECK(pdf.find("/CreationDate (D:20000101000000Z)") != std::string::npos);
    CHECK(pdf.find("/ModDate") == std::string::npos);
    check_pdf_xref(pdf);
  }

  TEST_CASE("render_bytes: EPS opens in Ghostscript at its bounding box, the figure's size, with its fonts embedded") {
    REQUIRE_MESSAGE(std::system("command -v gs > /dev/null 2>&1") == 0,
                    "Ghostscript (gs) is missing: install ghostscript (scripts/install-deps.sh)");
    const Style s = samples::style("paper");
    const Figure f = samples::two_panels(s);
    const std::string eps = render_bytes(f, s, OutputFormat::eps);
    CHECK(eps.rfind("%!PS-Adobe-3.0 EPSF-3.0\n", 0) == 0);
    CHECK(eps.find("%%CreationDate: 2000-01-01T00:00:00Z\n") != std::string::npos);  // not the clock's
    // Fonts travel with the file: each is a resource of its own, none is left to the printer.
    CHECK(eps.find("%%BeginResource: font") != std::string::npos);
    CHECK(eps.find("%%DocumentNeededResources") == std::string::npos);
    const RenderSize size = resolve_render(f, s).second;
    const std::vector<std::string> bbox = values_after(eps, "%%BoundingBox: ", "\n");
    REQUIRE(bbox.size() == 1);
    int x0 = -1, y0 = -1, x1 = -1, y1 = -1;
    REQUIRE(std::sscanf(bbox[0].c_str(), "%d %d %d %d", &x0, &y0, &x1, &y1) == 4);
    CHECK(x0 == 0);
    CHECK(y0 == 0);
    CHECK(x1 == static_cast<int>(std::ceil(size.width_pt)));
    CHECK(y1 == static_cast<int>(std::ceil(size.height_pt)));
    // Ghostscript reads it and, cropped to the box at 144 dpi, draws what Cairo draws: the same
    // size, and the same ink (mean grey) as the PNG render at that resolution.
    const fs::path dir = out_dir("eps");
    const fs::path file = dir / "two.eps";
    std::ofstream(file, std::ios::binary) << eps;
    const fs::path pgm = dir / "two.pgm";
    fs::remove(pgm);
    REQUIRE(std::system(("gs -q -dSAFER -dBATCH -dNOPAUSE -dEPSCrop -r144 -dTextAlphaBits=4 -dGraphicsAlphaBits=4 "
                         "-sDEVICE=pgmraw -sOutputFile='" + pgm.string() + "' '" + file.string() + "' 2> /dev/null")
                            .c_str()) == 0);
    const Grey ghost = read_pgm(pgm);
    CHECK(ghost.width == 2 * x1);
    CHECK(ghost.height == 2 * y1);
    RenderOptions at144;
    at144.dpi = 144;
    const Grey cairo = grey_of(render_image(f, s, at144));
    const auto mean = [](const Grey& g) {
      double sum = 0;
      for (const double v : g.v) sum += v;
      return sum / static_cast<double>(g.v.size());
    };
    CHECK(mean(ghost) == doctest::Approx(mean(cairo)).epsilon(0.01));
    CHECK(mean(ghost) < 0.97);  // it did draw
  }

  TEST_CASE("render_file: sample figures in every style (look at them: build/test_cairo_canvas)") {
    for (const char* name : {"paper", "slides", "web"}) {
      const Style s = samples::style(name);
      const fs::path dir = out_dir("samples");
      const std::string stem = (dir / name).string();
      render_file(samples::one_panel(s), s, stem + "_one.png");
      render_file(samples::two_panels(s), s, stem + "_two.png");
      render_file(samples::two_panels(s), s, stem + "_two.svg");
      render_file(samples::two_panels(s), s, stem + "_two.pdf");
      const Image png = read_png(stem + "_two.png");
      const auto [layout, size] = resolve_render(samples::two_panels(s), s);
      CHECK(png.width == size.width_px);
      CHECK(png.height == size.height_px);
      CHECK(read_bytes(stem + "_two.svg").rfind("<?xml", 0) == 0);
      CHECK(read_bytes(stem + "_two.pdf").rfind("%PDF-", 0) == 0);
    }
  }
}
