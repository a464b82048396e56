// Venue presets: the widths and type sizes the venues ask for, errors that list the presets, and
// curves that stay distinguishable in greyscale (rendered, converted to grey, measured).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "grey_image.hpp"
#include "render_samples.hpp"
#include "test_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/cairo_canvas.hpp"
#include "tptdg/render/preset.hpp"

using namespace tptdg;
using namespace tptdg::render;
namespace fs = std::filesystem;

namespace {

constexpr double k_mm = 72.0 / 25.4;

std::vector<Preset> shipped_presets() {
  return load_presets((fs::path(TPTDG_SOURCE_DIR) / "templates/presets.yaml").string());
}

// The curves the figures draw with lines.
const std::vector<std::string> k_line_roles{"target",      "barrier",     "dispersal",    "apollonius",
                                             "pursuer_path", "evader_path", "team_barrier", "assignment"};

// How a curve looks once printed in grey, measured along its middle row.
struct GreyLook {
  std::string role;
  double grey = 1.0;          // the line's own grey (its darkest pixel), 0 black .. 1 white
  bool solid = true;          // no gap along it
  int dash_kinds = 0;         // distinct dash lengths (a dash-dot has two)
  double longest_dash_pt = 0.0;
};

// Each line role as a horizontal line across its own band, rendered (at a resolution that makes
// the thinnest line 4 px wide) and measured. The figure is small: dashes scale with the lines,
// not with the figure.
std::vector<GreyLook> grey_looks(const Style& style) {
  double thinnest = 1e9;
  for (const std::string& role : k_line_roles) thinnest = std::min(thinnest, style.role(role).width_pt);
  const double dpi = 4.0 * 72.0 / thinnest;
  Figure f;
  f.width_pt = 120;
  f.height_pt = 120;
  Panel p;
  const double n = static_cast<double>(k_line_roles.size());
  for (std::size_t k = 0; k < k_line_roles.size(); ++k) {
    const double y = 2.0 * static_cast<double>(k) + 1.0;
    p.scene.add_path({Vec2(0.5, y), Vec2(2.0 * n - 0.5, y)}, false, style.role(k_line_roles[k]));
  }
  p.axes = false;
  p.legend = LegendPosition::none;
  p.bounds = Rect{Vec2(0, 0), Vec2(2.0 * n, 2.0 * n)};
  f.panels.push_back(std::move(p));
  RenderOptions o;
  o.dpi = dpi;
  const auto [layout, size] = resolve_render(f, style, o);
  const Grey g = grey_of(render_image(f, style, o));
  std::vector<GreyLook> out;
  for (std::size_t k = 0; k < k_line_roles.size(); ++k) {
    const double y = 2.0 * static_cast<double>(k) + 1.0;
    const PanelLayout& pl = layout.panels[0];
    const int row = static_cast<int>(std::lround(pl.to_page(Vec2(0, y)).y() * size.px_per_pt - 0.5));
    const int x0 = static_cast<int>(pl.to_page(Vec2(1.0, y)).x() * size.px_per_pt);
    const int x1 = static_cast<int>(pl.to_page(Vec2(2.0 * n - 1.0, y)).x() * size.px_per_pt);
    GreyLook look;
    look.role = k_line_roles[k];
    for (int x = x0; x < x1; ++x) look.grey = std::min(look.grey, g.at(x, row));
    const double threshold = (1.0 + look.grey) / 2.0;
    // Runs of ink along the row, in pt; the first and last are cut by the window and dropped.
    std::vector<double> dashes;
    int run = 0;
    bool gap = false;
    for (int x = x0; x < x1; ++x) {
      if (g.at(x, row) < threshold) {
        ++run;
      } else {
        gap = true;
        if (run > 0) dashes.push_back(run / size.px_per_pt);
        run = 0;
      }
    }
    look.solid = !gap;
    if (!dashes.empty()) dashes.erase(dashes.begin());
    std::sort(dashes.begin(), dashes.end());
    for (std::size_t i = 0; i < dashes.size(); ++i) {
      if (i == 0 || dashes[i] > 1.5 * dashes[i - 1]) ++look.dash_kinds;
    }
    look.longest_dash_pt = dashes.empty() ? 0.0 : dashes.back();
    out.push_back(look);
  }
  return out;
}

// Two curves a reader tells apart in greyscale: a clearly different grey, or different dashes.
bool distinguishable(const GreyLook& a, const GreyLook& b) {
  if (std::abs(a.grey - b.grey) >= 0.2) return true;
  if (a.solid != b.solid) return true;
  if (a.solid) return false;
  return a.dash_kinds != b.dash_kinds ||
         std::max(a.longest_dash_pt, b.longest_dash_pt) >= 1.5 * std::min(a.longest_dash_pt, b.longest_dash_pt);
}

// The first pair of `looks` that is not distinguishable, as "a/b", or "".
std::string confusable_pair(const std::vector<GreyLook>& looks) {
  for (std::size_t i = 0; i < looks.size(); ++i) {
    for (std::size_t j = i + 1; j < looks.size(); ++j) {
      if (!distinguishable(looks[i], looks[j])) return looks[i].role + "/" + looks[j].role;
    }
  }
  return "";
}

}  // namespace

TEST_SUITE("preset") {
  TEST_CASE("load_presets: the venues' column and frame widths and type sizes") {
    const std::vector<Preset> presets = shipped_presets();
    const std::vector<std::tuple<std::string, double, double, double>> expected{
        {"ieee-column", 3.5 * 72, 0, 8},       {"ieee-double", 7.16 * 72, 0, 8},
        {"elsevier-single", 90 * k_mm, 0, 8},  {"elsevier-double", 190 * k_mm, 0, 8},
        {"aiaa-column", 3.25 * 72, 0, 8},      {"beamer-16x9", 160 * k_mm, 90 * k_mm, 11},
        {"beamer-4x3", 128 * k_mm, 96 * k_mm, 11}};
    REQUIRE(presets.size() == expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i) {
      // Plain locals, not a structured binding: clang 14 cannot capture one in CAPTURE.
      const std::string& name = std::get<0>(expected[i]);
      const double width = std::get<1>(expected[i]), height = std::get<2>(expected[i]), font = std::get<3>(expected[i]);
      CAPTURE(name);
      CHECK(presets[i].name == name);
      CHECK(presets[i].size.width_pt == doctest::Approx(width));
      CHECK(presets[i].size.height_pt == doctest::Approx(height));
      CHECK(presets[i].font_size_pt == font);
      CHECK(presets[i].tick_font_size_pt <= font);
      CHECK(!presets[i].description.empty());
    }
  }

  TEST_CASE("with_preset: a figure at the preset's width and height, its texts at the preset's sizes") {
    const Style paper = samples::style("paper");
    for (const Preset& preset : shipped_presets()) {
      CAPTURE(preset.name);
      const Style s = with_preset(paper, preset);
      const Figure f = samples::one_panel(s);
      const auto [layout, size] = resolve_render(f, s);
      CHECK(size.width_pt == doctest::Approx(preset.size.width_pt));
      if (preset.size.height_pt > 0) CHECK(size.height_pt == doctest::Approx(preset.size.height_pt));
      REQUIRE(!layout.panels[0].x_ticks.empty());
      CHECK(layout.panels[0].x_ticks[0].label.size_pt == preset.tick_font_size_pt);
      REQUIRE(layout.caption);
      CHECK(layout.caption->size_pt == preset.caption_font_size_pt);
      // Dashes in line widths: the pursuer's dash-dot scales with the style's line.
      const Look& pursuer = s.role("pursuer_path");
      REQUIRE(pursuer.dash_pt.size() == 4);
      CHECK(pursuer.dash_pt[0] == doctest::Approx(8 * pursuer.width_pt));
      CHECK(s.role("target").dash_pt.empty());
    }
  }

  TEST_CASE("find_preset: an unknown name is a one-line error listing every preset") {
    try {
      find_preset("ieee");
      FAIL("no error");
    } catch (const Error& e) {
      const std::string m = e.what();
      CHECK(m.find("unknown preset 'ieee'") != std::string::npos);
      for (const Preset& p : shipped_presets()) CHECK(m.find(p.name) != std::string::npos);
      CHECK(m.find('\n') == std::string::npos);
    }
    CHECK(find_preset("beamer-4x3").name == "beamer-4x3");
  }

  TEST_CASE("load_presets: unknown keys and bad dashes name the file, line and key") {
    const fs::path dir = scratch_dir("preset", "bad");
    const std::string good = read_file(fs::path(TPTDG_SOURCE_DIR) / "templates/presets.yaml");
    const auto edited = [&](const std::string& from, const std::string& to) {
      std::string text = good;
      REQUIRE(text.find(from) != std::string::npos);
      text.replace(text.find(from), from.size(), to);
      const fs::path p = dir / "presets.yaml";
      std::ofstream(p) << text;
      return p.string();
    };
    CHECK_THROWS_WITH_AS(load_presets(edited("    font_size: 11", "    font_sise: 11")), doctest::Contains("font_sise"), Error);
    CHECK_THROWS_WITH_AS(load_presets(edited("width: 90mm", "width: 90furlongs")), doctest::Contains("presets.yaml:"), Error);
    CHECK_THROWS_WITH_AS(load_presets(edited("evader_path: [1.5, 1.5]", "evader_path: [1.5]")),
                         doctest::Contains("on/off pairs"), Error);
  }

  TEST_CASE("greyscale: with every preset, every shipped style's curves differ in dashes or in grey") {
    for (const char* name : {"paper", "slides", "web"}) {
      const Style style = samples::style(name);
      for (const Preset& preset : shipped_presets()) {
        CAPTURE(name);
        CAPTURE(preset.name);
        CHECK(confusable_pair(grey_looks(with_preset(style, preset))) == "");
      }
    }
    // The measure tells two solid lines of the same grey apart from nothing: it can fail.
    Style same = with_preset(samples::style("paper"), shipped_presets().front());
    same.roles["pursuer_path"] = same.roles["barrier"];
    CHECK(confusable_pair(grey_looks(same)) == "barrier/pursuer_path");
    // And it sees the dashes it is given: dash-dot is two kinds, dotted one, solid none.
    const std::vector<GreyLook> looks = grey_looks(with_preset(samples::style("paper"), shipped_presets().front()));
    CHECK(looks[0].solid);
    CHECK(looks[4].dash_kinds == 2);                                              // pursuer_path
    CHECK(looks[5].dash_kinds == 1);                                              // evader_path
    CHECK(looks[3].longest_dash_pt == doctest::Approx(4 * 0.6).epsilon(0.15));  // apollonius
    CHECK(looks[2].longest_dash_pt == doctest::Approx(7 * 0.8).epsilon(0.15));  // dispersal
  }
}
