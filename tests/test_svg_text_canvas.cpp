// SVG with real text (--svg-text): every text of the layout is one <text> element with its words,
// in the style's fonts, placed in the box the layout gave it; the geometry is well formed; the
// output is deterministic; raster layers and other formats are refused.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <map>
#include <regex>
#include <set>

#include "render_samples.hpp"
#include "test_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/svg_text_canvas.hpp"

using namespace tptdg;
using namespace tptdg::render;
namespace fs = std::filesystem;

namespace {

// The characters a block of Pango markup shows: tags dropped, entities decoded.
std::string shown(const std::string& markup) {
  std::string s = std::regex_replace(markup, std::regex("<[^>]*>"), "");
  for (const auto& [entity, c] : std::vector<std::pair<std::string, std::string>>{{"&lt;", "<"}, {"&gt;", ">"}, {"&amp;", "&"}}) {
    for (std::size_t at = s.find(entity); at != std::string::npos; at = s.find(entity, at + 1)) s.replace(at, entity.size(), c);
  }
  return s;
}

// Every text block of a layout.
std::vector<TextBlock> blocks_of(const FigureLayout& layout) {
  std::vector<TextBlock> out;
  const auto legend = [&](const std::optional<LegendLayout>& l) {
    if (l) for (const auto& row : l->rows) out.push_back(row.label);
  };
  for (const PanelLayout& p : layout.panels) {
    for (const Tick& t : p.x_ticks) out.push_back(t.label);
    for (const Tick& t : p.y_ticks) out.push_back(t.label);
    for (const auto* b : {&p.x_label, &p.y_label, &p.title}) if (*b) out.push_back(**b);
    for (const TextBlock& b : p.scene_texts) out.push_back(b);
    legend(p.legend);
  }
  legend(layout.legend);
  if (layout.caption) out.push_back(*layout.caption);
  return out;
}

struct SvgText {
  std::string text;                   // the tspans' characters, decoded
  double x = 0.0, y = 0.0;            // the first tspan's position
  bool rotated = false;               // inside a rotate(-90) group
  std::set<std::string> families;
};

std::vector<SvgText> texts_of(const std::string& svg) {
  std::vector<SvgText> out;
  const std::regex text(R"re((<g transform="translate\([^)]*\) rotate\(-90\)">\n)?<text[^>]*>(.*?)</text>)re");
  const std::regex span(R"re(<tspan x="([-0-9.]+)" y="([-0-9.]+)" font-family="([^"]*)"[^>]*>([^<]*)</tspan>)re");
  for (auto it = std::sregex_iterator(svg.begin(), svg.end(), text); it != std::sregex_iterator(); ++it) {
    SvgText t;
    t.rotated = (*it)[1].matched;
    const std::string inner = (*it)[2];
    bool first = true;
    for (auto s = std::sregex_iterator(inner.begin(), inner.end(), span); s != std::sregex_iterator(); ++s) {
      if (first) {
        t.x = std::stod((*s)[1]);
        t.y = std::stod((*s)[2]);
        first = false;
      }
      t.families.insert((*s)[3]);
      t.text += shown((*s)[4]);
    }
    out.push_back(t);
  }
  return out;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = s.find(what); at != std::string::npos; at = s.find(what, at + 1)) ++n;
  return n;
}

}  // namespace

TEST_SUITE("svg_text_canvas") {
  TEST_CASE("render_svg_text: each text of the layout is a <text> with its characters, in the style's fonts, in its box") {
    // The paper style, the web one (sans, oblique) and the paper's with its y label turned.
    std::string turned = read_file(fs::path(TPTDG_SOURCE_DIR) / "templates/styles/paper.yaml");
    REQUIRE(turned.find("rotate_y_label: false") != std::string::npos);
    turned.replace(turned.find("rotate_y_label: false"), 21, "rotate_y_label: true");
    for (const std::string name : {"paper", "web", "turned"}) {
      CAPTURE(name);
      const Style s = name == "turned" ? load_style_text(turned, "turned.yaml", samples::k_roles) : samples::style(name);
      const Figure f = samples::two_panels(s);
      const std::string svg = render_svg_text(f, s);
      const FigureLayout layout = resolve_render(f, s).first;
      const std::vector<TextBlock> blocks = blocks_of(layout);
      const std::vector<SvgText> texts = texts_of(svg);
      REQUIRE(blocks.size() > 20);
      CHECK(texts.size() == blocks.size());
      CHECK(count(svg, "<text") == blocks.size());
      CHECK(count(svg, "rotate(-90)") == (name == "turned" ? 2u : 0u));  // each panel's y label
      std::multimap<std::string, const TextBlock*> by_text;
      for (const TextBlock& b : blocks) by_text.emplace(shown(b.markup), &b);
      const std::set<std::string> families(s.page.fonts.families.begin(), s.page.fonts.families.end());
      for (const SvgText& t : texts) {
        CAPTURE(t.text);
        const auto [lo, hi] = by_text.equal_range(t.text);
        REQUIRE(lo != hi);  // the same characters as some block
        for (const std::string& family : t.families) CHECK(families.count(family) == 1);
        // Its first run starts inside the block's box (the baseline is inside it too); a rotated
        // block's position is in its own turned frame, checked against the box's height.
        bool inside = false;
        for (auto it = lo; it != hi; ++it) {
          const Rect& box = it->second->box;
          if (t.rotated != it->second->rotated) continue;
          inside = inside || (t.rotated ? t.x >= -0.5 && t.x <= box.height() && t.y >= 0 && t.y <= box.width() + 0.5
                                        : t.x >= box.min.x() - 0.5 && t.x <= box.max.x() && t.y >= box.min.y() &&
                                              t.y <= box.max.y() + 0.5);
        }
        CHECK(inside);
      }
      // Italics and subscripts keep their look: italic runs, and runs smaller than any text size.
      CHECK((svg.find("font-style=\"italic\"") != std::string::npos || svg.find("font-style=\"oblique\"") != std::string::npos));
      const std::regex size("font-size=\"([0-9.]+)\"");
      double smallest = 1e9;
      for (auto it = std::sregex_iterator(svg.begin(), svg.end(), size); it != std::sregex_iterator(); ++it) {
        smallest = std::min(smallest, std::stod((*it)[1]));
      }
      CHECK(smallest < 0.9 * s.page.tick_font_size_pt);
    }
  }

  TEST_CASE("render_svg_text: the geometry is well formed: a clip for each reference, groups closed, the page's size") {
    const Style s = samples::style("paper");
    const Figure f = samples::two_panels(s);
    const std::string svg = render_svg_text(f, s);
    const RenderSize size = resolve_render(f, s).second;
    CHECK(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0);
    CHECK(svg.find("width=\"252pt\"") != std::string::npos);
    CHECK(std::abs(size.width_pt - 252.0) < 1e-9);
    CHECK(svg.substr(svg.size() - 7) == "</svg>\n");
    CHECK(count(svg, "<g") == count(svg, "</g>"));
    CHECK(count(svg, "<text") == count(svg, "</text>"));
    std::set<std::string> ids;
    const std::regex id("<clipPath id=\"([a-z0-9]+)\"");
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), id); it != std::sregex_iterator(); ++it) {
      CHECK(ids.insert((*it)[1]).second);
    }
    const std::regex ref("url\\(#([a-z0-9]+)\\)");
    int refs = 0;
    for (auto it = std::sregex_iterator(svg.begin(), svg.end(), ref); it != std::sregex_iterator(); ++it, ++refs) {
      CHECK(ids.count((*it)[1]) == 1);
    }
    CHECK(refs >= 2);  // each panel clips its data to the axes
    // The style's looks: the Apollonius circle's dash, the dominance disk's opacity.
    CHECK(svg.find("stroke-dasharray=\"2.5,1.5\"") != std::string::npos);
    CHECK(svg.find("fill-opacity=\"0.12\"") != std::string::npos);
  }

  TEST_CASE("render_svg_text: byte-identical twice, after other drawing, and through render_bytes with svg_text") {
    const Style paper = samples::style("paper");
    const Style web = samples::style("web");
    const Figure f = samples::two_panels(paper);
    const std::string first = render_svg_text(f, paper);
    (void)render_svg_text(samples::one_panel(web), web);
    (void)render_bytes(samples::one_panel(web), web, OutputFormat::svg);
    CHECK(render_svg_text(f, paper) == first);
    RenderOptions o;
    o.svg_text = true;
    CHECK(render_bytes(f, paper, OutputFormat::svg, o) == first);
    CHECK(render_bytes(f, paper, OutputFormat::svg) != first);  // without it: Cairo's outlines
  }

  TEST_CASE("render_svg_text: a raster layer, or svg_text for another format, is an error and nothing is written") {
    const Style s = samples::style("paper");
    Figure f = samples::one_panel(s);
    auto image = std::make_shared<Image>(4, 4, 0xff808080u);
    f.panels[0].scene.add_image(image, Rect{Vec2(0, 0), Vec2(1, 1)});
    CHECK_THROWS_WITH_AS(render_svg_text(f, s), doctest::Contains("raster layer"), Error);
    const Figure plain = samples::one_panel(s);
    RenderOptions o;
    o.svg_text = true;
    CHECK_THROWS_WITH_AS(render_bytes(plain, s, OutputFormat::png, o), doctest::Contains(".svg output only"), Error);
    const fs::path dir = scratch_dir("svg_text_canvas", "bad");
    for (const char* name : {"f.png", "f.pdf", "f.eps", "f.pgf"}) {
      CHECK_THROWS_WITH_AS(render_file(plain, s, (dir / name).string(), o), doctest::Contains("--svg-text"), Error);
    }
    CHECK_THROWS_AS(render_file(f, s, (dir / "r.svg").string(), o), Error);
    CHECK(fs::is_empty(dir));
    render_file(plain, s, (dir / "ok.svg").string(), o);
    CHECK(read_file(dir / "ok.svg").find("<tspan") != std::string::npos);
  }
}
