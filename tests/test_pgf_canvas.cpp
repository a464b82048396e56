// The PGF/TikZ canvas: thinning within its bound, LaTeX labels, determinism, bad styles, and the
// paper's figures compiled by pdflatex and compared, rasterised, with the Cairo render.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "cli_runner.hpp"
#include "figure_build.hpp"
#include "figure_job.hpp"
#include "game_panel.hpp"
#include "grey_image.hpp"
#include "paper_figures.hpp"
#include "test_support.hpp"
#include "tptdg/error.hpp"
#include "tptdg/render/latex_text.hpp"
#include "tptdg/render/pgf_canvas.hpp"

using namespace tptdg;
using namespace tptdg::render;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) { return scratch_dir("pgf_canvas", name); }

void write(const fs::path& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// Brute force: the distance from `p` to the nearest segment of `line`.
double distance_to_polyline(const Vec2& p, const std::vector<Vec2>& line) {
  double best = (p - line.front()).norm();
  for (std::size_t i = 1; i < line.size(); ++i) {
    const Vec2 a = line[i - 1], d = line[i] - a;
    const double t = d.squaredNorm() > 0 ? std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (a + t * d)).norm());
  }
  return best;
}

// A 20,000-point trajectory in points: a slow spiral with a small wobble, as a simulation writes.
std::vector<Vec2> long_trajectory() {
  std::vector<Vec2> pts;
  for (int i = 0; i < 20000; ++i) {
    const double t = i * 0.001;
    const double r = 20.0 + 8.0 * t + 0.3 * std::sin(40.0 * t);
    pts.emplace_back(120.0 + r * std::cos(t), 100.0 + r * std::sin(t));
  }
  return pts;
}

// The paper style's text up to its latex: section, for tests that append one of their own.
std::string paper_style_without_latex() {
  const std::string text = read_file(fs::path(TPTDG_SOURCE_DIR) / "templates/styles/paper.yaml");
  return text.substr(0, text.find("\nlatex:")) + "\n";
}

struct PaperFigure {
  std::string name;
  Style style;
  Figure figure;
};

std::vector<PaperFigure> paper_figures() {
  figures::PlayCache cache;
  std::vector<PaperFigure> out;
  for (const figures::FigureJob& job : figures::paper_figure_jobs("paper", {"pgf"})) {
    Style style = find_style(job.style, figures::game_roles());
    Figure figure = figures::make_figure(job, style, cache);
    out.push_back({job.name, std::move(style), std::move(figure)});
  }
  return out;
}

// The one tool this file needs from TeX Live; a missing one fails (names the packages), never skips.
bool have(const std::string& tool) { return std::system(("command -v " + tool + " > /dev/null 2>&1").c_str()) == 0; }

void require_tex() {
  const bool ok = have("pdflatex") && have("pdftotext") && have("pdftoppm");
  if (!ok) FAIL("pdflatex, pdftotext or pdftoppm is missing: install texlive-latex-base texlive-pictures "
                "texlive-latex-recommended and poppler-utils (scripts/install-deps.sh)");
}

// A document whose page is exactly the figure (so a raster of it lines up with the Cairo one),
// with \textwidth the figure's width: a figure any wider is an overfull box.
std::string document_for(const std::string& file, const RenderSize& size) {
  char dims[256];
  std::snprintf(dims, sizeof dims,
                "\\paperwidth=%.3fbp \\paperheight=%.3fbp \\textwidth=%.3fbp \\textheight=%.3fbp\n",
                size.width_pt, size.height_pt, size.width_pt, size.height_pt + 20.0);
  return std::string("\\documentclass{article}\n\\usepackage{pgf}\n\\pagestyle{empty}\n") + dims +
         "\\hoffset=-1in \\voffset=-1in \\oddsidemargin=0pt \\evensidemargin=0pt \\topmargin=0pt\n"
         "\\headheight=0pt \\headsep=0pt \\footskip=0pt \\topskip=0pt \\parindent=0pt\n"
         "\\begin{document}\n\\input{" + file + "}\n\\end{document}\n";
}

// Runs pdflatex on DIR/NAME.tex; its status (0: a PDF was written without errors).
int pdflatex(const fs::path& dir, const std::string& name) {
  return std::system(("cd '" + dir.string() + "' && pdflatex -interaction=nonstopmode -halt-on-error " + name +
                      ".tex > /dev/null 2>&1").c_str());
}

std::string plain_text(const std::string& markup) {
  return std::regex_replace(markup, std::regex("<[^>]*>"), "");
}

struct TileComparison {
  double worst = 0.0;  // largest difference of tile means
  int compared = 0;    // tiles outside the text
  int inked = 0;       // of those, tiles with drawing in them
};

// Compares mean grey per `tile` x `tile` px, leaving out tiles that touch `mask` (px).
TileComparison compare_tiles(const Grey& a, const Grey& b, const std::vector<Rect>& mask, int tile) {
  TileComparison c;
  const int w = std::min(a.width, b.width), h = std::min(a.height, b.height);
  for (int ty = 0; ty + tile <= h; ty += tile) {
    for (int tx = 0; tx + tile <= w; tx += tile) {
      const Rect r{Vec2(tx, ty), Vec2(tx + tile, ty + tile)};
      if (std::any_of(mask.begin(), mask.end(), [&](const Rect& m) { return m.intersects(r); })) continue;
      double sa = 0, sb = 0;
      for (int y = ty; y < ty + tile; ++y) {
        for (int x = tx; x < tx + tile; ++x) {
          sa += a.at(x, y);
          sb += b.at(x, y);
        }
      }
      const double n = tile * tile;
      ++c.compared;
      if (sa / n < 0.97) ++c.inked;
      c.worst = std::max(c.worst, std::abs(sa - sb) / n);
    }
  }
  return c;
}

}  // namespace

TEST_SUITE("pgf_canvas") {
  TEST_CASE("thin_polyline: every point of a 20,000-point trajectory lies within the tolerance of the result") {
    const std::vector<Vec2> pts = long_trajectory();
    const std::vector<Vec2> thin = thin_polyline(pts, k_pgf_thinning_pt);
    CHECK(thin.front() == pts.front());
    CHECK(thin.back() == pts.back());
    CHECK(thin.size() < pts.size() / 10);  // it does thin
    double worst = 0.0;
    for (const Vec2& p : pts) worst = std::max(worst, distance_to_polyline(p, thin));
    CHECK(worst <= k_pgf_thinning_pt);
    // Kept points are original points, in order.
    std::size_t k = 0;
    for (const Vec2& p : pts) k += k < thin.size() && p == thin[k];
    CHECK(k == thin.size());
    // A straight line keeps its ends only; two points stay two.
    CHECK(thin_polyline({Vec2(0, 0), Vec2(1, 1), Vec2(2, 2), Vec2(3, 3)}, 0.01).size() == 2);
    CHECK(thin_polyline({Vec2(0, 0), Vec2(1, 0)}, 0.01).size() == 2);
  }

  TEST_CASE("render_pgf: a long trajectory is written thinned, its points within the bound after rounding") {
    const Style style = find_style("paper", figures::game_roles());
    Figure f;
    Panel p;
    const std::vector<Vec2> pts = long_trajectory();
    p.scene.add_path(pts, false, style.role("pursuer_path"), {"Pursuer", 1});
    p.bounds = Rect{Vec2(60, 40), Vec2(180, 160)};
    f.panels.push_back(std::move(p));
    const std::string pgf = render_pgf(f, style, OutputFormat::pgf);
    // Read the written path back (page points, y up) and map the original points the same way.
    const auto [layout, size] = resolve_render(f, style);
    const std::regex point(R"(\\pgfpath(moveto|lineto)\{\\pgfqpoint\{(-?[0-9.]+)bp\}\{(-?[0-9.]+)bp\}\})");
    std::vector<std::vector<Vec2>> paths;
    for (auto it = std::sregex_iterator(pgf.begin(), pgf.end(), point); it != std::sregex_iterator(); ++it) {
      if ((*it)[1] == "moveto") paths.emplace_back();
      paths.back().emplace_back(std::stod((*it)[2]), std::stod((*it)[3]));
    }
    REQUIRE(!paths.empty());
    const std::vector<Vec2> written = *std::max_element(
        paths.begin(), paths.end(), [](const auto& a, const auto& b) { return a.size() < b.size(); });
    REQUIRE(written.size() > 10);
    CHECK(written.size() < pts.size() / 10);
    double worst = 0.0;
    for (const Vec2& w : pts) {
      const Vec2 page = layout.panels[0].to_page(w);
      worst = std::max(worst, distance_to_polyline(Vec2(page.x(), size.height_pt - page.y()), written));
    }
    CHECK(worst <= k_pgf_thinning_pt + 0.001);
    CHECK(pgf.size() < 100000);
  }

  TEST_CASE("markup_to_latex: the paper's labels become LaTeX math and escaped text") {
    CHECK(markup_to_latex("<i>x</i><sub>P</sub>(0)") == "$x_{\\mathrm{P}}(0)$");
    CHECK(markup_to_latex("<i>x</i>*(<i>t</i><sub>0</sub>)") == "$x^{*}(t_{0})$");
    CHECK(markup_to_latex("<i>x</i><sup>†</sup>(<i>t</i><sub>0</sub>)") == "$x^{\\dagger}(t_{0})$");
    CHECK(markup_to_latex("Barrier at <i>t</i><sub>0</sub>") == "Barrier at $t_{0}$");
    CHECK(markup_to_latex("<b><i>x</i></b><sub>0</sub> ∈ ℛ<sub>c</sub>") ==
          "$\\mbox{\\boldmath$x$}_{0}$ $\\in$ $\\mathcal{R}_{\\mathrm{c}}$");
    CHECK(markup_to_latex("(γ = 0.7)") == "($\\gamma$ = 0.7)");
    CHECK(markup_to_latex("−2") == "$-2$");
    CHECK(markup_to_latex("50% of #1 &amp; a_b {c}") == "50\\% of \\#1 \\& a\\_b \\{c\\}");
    CHECK(markup_to_latex("<b>Bold</b> text") == "\\textbf{Bold} text");
    CHECK_THROWS_WITH_AS(markup_to_latex("snow ☃"), doctest::Contains("U+2603"), Error);
    CHECK_THROWS_WITH_AS(markup_to_latex("snow ☃"), doctest::Contains("latex: labels:"), Error);
    CHECK(markup_to_latex("&#947;&#x3b3;") == "$\\gamma \\gamma$");
    CHECK_THROWS_AS(markup_to_latex("&#xzz;"), Error);
    // Everything it writes has balanced braces and math.
    for (const char* m : {"<i>x</i><sub>P</sub>(0)", "Proj(<i>C</i>(<b><i>x</i></b><sub>0</sub>))", "{a} }{"}) {
      CHECK_NOTHROW(check_latex_text(markup_to_latex(m), m));
    }
  }

  TEST_CASE("load_style: latex labels override the conversion, unbalanced braces are an error naming the line") {
    const std::string base = paper_style_without_latex();
    // The paper style's font directories are absolute, so its text loads from anywhere.
    const std::string good = base + "\nlatex:\n  labels:\n    \"<i>y</i>\": '$\\eta$'\n  preamble: ['\\usepackage{amsmath}']\n";
    const Style s = load_style_text(good, "good.yaml", figures::game_roles());
    CHECK(s.latex_of("<i>y</i>") == "$\\eta$");
    CHECK(s.latex_of("<i>x</i>") == "$x$");
    CHECK(latex_preamble(s).find("\\usepackage{pgf}") != std::string::npos);
    CHECK(latex_preamble(s).find("\\usepackage{amsmath}") != std::string::npos);
    for (const char* bad : {"'$x_{\\mathrm{P}(0)$'", "'$x}$'", "'$x'"}) {
      CAPTURE(bad);
      const std::string text = base + "\nlatex:\n  labels:\n    \"<i>y</i>\": " + bad + "\n";
      const auto lines = std::count(base.begin(), base.end(), '\n') + 4;
      const std::string where = "bad.yaml:" + std::to_string(lines) + ":";
      CHECK_THROWS_WITH_AS(load_style_text(text, "bad.yaml", figures::game_roles()), doctest::Contains(where.c_str()), Error);
    }
    CHECK_THROWS_WITH_AS(load_style_text(base + "\nlatex:\n  labels:\n    a: '{'\n", "b.yaml", figures::game_roles()),
                         doctest::Contains("balance its braces"), Error);
  }

  TEST_CASE("render_pgf: the paper's figures as PGF and TikZ are deterministic and carry the style's looks") {
    const std::vector<PaperFigure> figs = paper_figures();
    REQUIRE(figs.size() == 6);
    const PaperFigure& fig1a = figs.front();
    REQUIRE(fig1a.name == "fig1a");
    for (const OutputFormat format : {OutputFormat::pgf, OutputFormat::tikz}) {
      const std::string first = render_bytes(fig1a.figure, fig1a.style, format);
      render_bytes(figs.back().figure, figs.back().style, format);  // other drawing in between
      CHECK(render_bytes(fig1a.figure, fig1a.style, format) == first);
      CHECK(first.size() < 300000);
    }
    const std::string pgf = render_bytes(fig1a.figure, fig1a.style, OutputFormat::pgf);
    CHECK(pgf.find("\\begin{pgfpicture}") != std::string::npos);
    CHECK(pgf.find("\\pgfsetdash{{2.5bp}{1.5bp}}{0bp}") != std::string::npos);  // the Apollonius circle
    CHECK(pgf.find("\\pgfsetfillopacity{0.12}") != std::string::npos);          // the dominance disk
    CHECK(pgf.find("\\pgfusepath{clip}") != std::string::npos);                 // the axes clip
    CHECK(pgf.find("$x_{\\mathrm{P}}(0)$") != std::string::npos);               // a point label
    const std::string tikz = render_bytes(fig1a.figure, fig1a.style, OutputFormat::tikz);
    CHECK(tikz.find("\\begin{tikzpicture}[x=1bp,y=1bp]") != std::string::npos);
    CHECK(tikz.find("dash pattern=on 2.5bp off 1.5bp") != std::string::npos);
    CHECK(tikz.find("fill opacity=0.12") != std::string::npos);
  }

  TEST_CASE("render: .pgf output from the command line, --latex-preamble, a bad LaTeX label is exit 2 with nothing written") {
    const fs::path dir = scratch("cli");
    const std::string scenario = std::string(TPTDG_SOURCE_DIR) + "/examples/paper-capture.yaml";
    REQUIRE(fs::exists(scenario));
    const CliResult ok = run_cli({"render", scenario, "-o", (dir / "f.pgf").string()});
    CHECK(ok.status == 0);
    CHECK(read_file(dir / "f.pgf").find("\\end{pgfpicture}") != std::string::npos);
    const CliResult pre = run_cli({"render", "--latex-preamble"});
    CHECK(pre.status == 0);
    CHECK(pre.out.find("\\usepackage{pgf}") != std::string::npos);
    const std::string base = paper_style_without_latex();
    write(dir / "bad.yaml", base + "\nlatex:\n  labels:\n    \"<i>x</i>\": '$x_{1$'\n");
    const CliResult bad = run_cli({"render", scenario, "--style", (dir / "bad.yaml").string(), "-o", (dir / "g.pgf").string()});
    CHECK(bad.status == 2);
    CHECK(bad.error_lines() == 1);
    CHECK(bad.err.find("balance its braces") != std::string::npos);
    CHECK_FALSE(fs::exists(dir / "g.pgf"));
    // A 3-D view is a raster layer: refused before any work.
    check_bad_input({"render", scenario, "--view", "tube", "-o", (dir / "t.pgf").string()}, "cannot hold");
    CHECK_FALSE(fs::exists(dir / "t.pgf"));
  }

  TEST_CASE("build --check: a .pgf output is compared byte for byte") {
    const fs::path dir = scratch("check");
    figures::BuildOptions o;
    o.output_dir = dir.string();
    auto jobs = figures::paper_figure_jobs("paper", {"pgf"});
    jobs.resize(1);
    figures::build_figures(jobs, o);
    o.check = true;
    CHECK(figures::build_figures(jobs, o).stale == 0);
    std::string pgf = read_file(dir / "fig1a.pgf");
    pgf[pgf.size() / 2] = pgf[pgf.size() / 2] == '1' ? '2' : '1';
    write(dir / "fig1a.pgf", pgf);
    const figures::BuildReport r = figures::build_figures(jobs, o);
    CHECK(r.stale == 1);
    CHECK(r.lines.at(0).find("fig1a.pgf differs from line") != std::string::npos);
  }

  TEST_CASE("pdflatex: each paper figure's PGF compiles with only pgf loaded, no overfull box, its texts in the PDF") {
    require_tex();
    const fs::path dir = scratch("latex");
    // One document, one figure a page, each in a minipage of its own width (a figure any wider
    // is an overfull box): one pdflatex run for all six.
    const std::vector<PaperFigure> figs = paper_figures();
    std::string doc = "\\documentclass{article}\n\\usepackage{pgf}\n\\pagestyle{empty}\n"
                      "\\textwidth=7.5in \\hoffset=-0.5in \\oddsidemargin=0pt \\parindent=0pt\n\\begin{document}\n";
    for (const PaperFigure& f : figs) {
      const auto [layout, size] = resolve_render(f.figure, f.style);
      write(dir / (f.name + ".pgf"), render_bytes(f.figure, f.style, OutputFormat::pgf));
      doc += "\\begin{minipage}{" + std::to_string(size.width_pt) + "bp}\\input{" + f.name +
             ".pgf}\\end{minipage}\n\\newpage\n";
    }
    write(dir / "all.tex", doc + "\\end{document}\n");
    REQUIRE(pdflatex(dir, "all") == 0);
    CHECK(read_file(dir / "all.log").find("Overfull") == std::string::npos);
    for (std::size_t page = 1; page <= figs.size(); ++page) {
      const PaperFigure& f = figs[page - 1];
      CAPTURE(f.name);
      const FigureLayout layout = resolve_render(f.figure, f.style).first;
      const std::string n = std::to_string(page);
      REQUIRE(std::system(("pdftotext -f " + n + " -l " + n + " '" + (dir / "all.pdf").string() + "' '" +
                           (dir / (f.name + ".txt")).string() + "'").c_str()) == 0);
      const std::string text = read_file(dir / (f.name + ".txt"));
      // Every word of the legend, axis labels, titles and point labels (LaTeX sets the sub- and
      // superscripts apart, so words are checked, not whole labels), and every tick label.
      std::vector<std::string> labels;
      const auto add_panel = [&](const PanelLayout& pl) {
        for (const auto* t : {&pl.x_label, &pl.y_label, &pl.title}) if (*t) labels.push_back((*t)->markup);
        for (const TextBlock& b : pl.scene_texts) labels.push_back(b.markup);
        if (pl.legend) for (const auto& row : pl.legend->rows) labels.push_back(row.label.markup);
        for (const Tick& t : pl.x_ticks) CHECK(text.find(plain_text(t.label.markup)) != std::string::npos);
        for (const Tick& t : pl.y_ticks) CHECK(text.find(plain_text(t.label.markup)) != std::string::npos);
      };
      for (const PanelLayout& pl : layout.panels) add_panel(pl);
      if (layout.legend) for (const auto& row : layout.legend->rows) labels.push_back(row.label.markup);
      int words = 0;
      for (const std::string& label : labels) {
        const std::string plain = plain_text(label);
        const std::regex word("[A-Za-z]{2,}");
        for (auto it = std::sregex_iterator(plain.begin(), plain.end(), word); it != std::sregex_iterator(); ++it) {
          CAPTURE(label);
          CHECK(text.find(it->str()) != std::string::npos);
          ++words;
        }
      }
      CHECK(words >= 10);
    }
    // The TikZ dialect of one figure compiles too (tikz instead of pgf).
    const PaperFigure& f = figs.front();
    const auto [layout, size] = resolve_render(f.figure, f.style);
    write(dir / "fig.tikz", render_bytes(f.figure, f.style, OutputFormat::tikz));
    std::string tikz_doc = document_for("fig.tikz", size);
    tikz_doc.replace(tikz_doc.find("{pgf}"), 5, "{tikz}");
    write(dir / "tikz-doc.tex", tikz_doc);
    REQUIRE(pdflatex(dir, "tikz-doc") == 0);
    CHECK(read_file(dir / "tikz-doc.log").find("Overfull") == std::string::npos);
  }

  TEST_CASE("pdflatex: Figure 1(a)'s PGF, rasterised, matches its Cairo render outside the text") {
    require_tex();
    const fs::path dir = scratch("raster");
    const PaperFigure f = paper_figures().front();
    REQUIRE(f.name == "fig1a");
    const auto [layout, size] = resolve_render(f.figure, f.style);
    write(dir / "fig.pgf", render_bytes(f.figure, f.style, OutputFormat::pgf));
    write(dir / "doc.tex", document_for("fig.pgf", size));
    REQUIRE(pdflatex(dir, "doc") == 0);
    constexpr double k_dpi = 100.0;
    REQUIRE(std::system(("cd '" + dir.string() + "' && pdftoppm -r 100 -gray doc.pdf page").c_str()) == 0);
    const Grey tex = read_pgm(dir / "page-1.pgm");
    const Image cairo = render_image(f.figure, f.style, {std::nullopt, std::nullopt, k_dpi});
    CHECK(std::abs(tex.width - cairo.width) <= 1);
    CHECK(std::abs(tex.height - cairo.height) <= 1);
    // The texts are set in other fonts (the document's), so their boxes are left out, widened
    // by a quarter of their width each side and 3 pt: Computer Modern runs wider than Times.
    std::vector<Rect> mask;
    std::vector<Rect> boxes = layout.text_boxes();
    for (const PanelLayout& pl : layout.panels) for (const TextBlock& b : pl.scene_texts) boxes.push_back(b.box);
    const double px = k_dpi / 72.0;
    for (const Rect& b : boxes) {
      const double dx = b.width() / 4 + 3.0, dy = 3.0;
      mask.push_back(Rect{Vec2((b.min.x() - dx) * px, (b.min.y() - dy) * px), Vec2((b.max.x() + dx) * px, (b.max.y() + dy) * px)});
    }
    // Mean grey per 4 x 4 px tile (2.9 pt): two rasterisers anti-alias a 1 pt line differently
    // (poppler snaps thin strokes to the pixel grid, moving up to half a pixel of ink into the next
    // tile), which a tile mean absorbs; 0.2 of the tile's range is what that can move, while a
    // curve 2 px out of place moves a whole line width of ink and fails it (checked below).
    constexpr int k_tile = 4;
    constexpr double k_tolerance = 0.2;
    const TileComparison same = compare_tiles(grey_of(cairo), tex, mask, k_tile);
    CHECK(same.compared > 1000);
    CHECK(same.inked > 100);  // the curves, markers and frame are compared, not only blank paper
    CHECK(same.worst <= k_tolerance);
    const TileComparison shifted = compare_tiles(grey_of(cairo, 2), tex, mask, k_tile);
    CHECK(shifted.worst > k_tolerance);
    MESSAGE("tiles compared " << same.compared << " (" << same.inked << " inked), worst difference "
                              << same.worst << ", shifted by 2 px " << shifted.worst);
  }

  TEST_CASE("paper --latex: figures.tex inputs every figure with its caption and label, compiles, is deterministic") {
    require_tex();
    const fs::path dir = scratch("figures_tex");
    const CliResult r = run_cli({"paper", "-o", (dir / "figs").string(), "--formats", "pgf,png", "--latex"});
    REQUIRE(r.status == 0);
    CHECK(r.out.find("figures.tex") != std::string::npos);
    const std::string tex = read_file(dir / "figs/figures.tex");
    const std::vector<figures::FigureJob> jobs = figures::paper_figure_jobs("paper", {"pgf"});
    for (const figures::FigureJob& job : jobs) {
      CAPTURE(job.name);
      CHECK(tex.find("\\input{\\tptdgfigures " + job.name + ".pgf}") != std::string::npos);  // PGF before PNG
      CHECK(tex.find("\\label{fig:" + job.name + "}") != std::string::npos);
      // The figure itself carries no caption: it is the document's.
      const std::string pgf = read_file(dir / "figs" / (job.name + ".pgf"));
      CHECK(pgf.find("capture set") == std::string::npos);
      CHECK(pgf.find("Two different outcomes") == std::string::npos);
    }
    CHECK(std::count(tex.begin(), tex.end(), '\n') > 0);
    CHECK(tex.find("\\caption{Fig.") == std::string::npos);  // LaTeX numbers the figures itself
    // A document in another directory inputs it, the figures' directory set by \tptdgfigures.
    write(dir / "doc.tex",
          "\\documentclass{article}\n\\usepackage{pgf}\n\\newcommand{\\tptdgfigures}{figs/}\n\\begin{document}\n"
          "Figure~\\ref{fig:fig1} and Figure~\\ref{fig:fig2b}.\n\\input{figs/figures.tex}\n\\end{document}\n");
    REQUIRE(pdflatex(dir, "doc") == 0);
    REQUIRE(pdflatex(dir, "doc") == 0);  // the references resolve on the second run
    REQUIRE(std::system(("pdftotext '" + (dir / "doc.pdf").string() + "' '" + (dir / "doc.txt").string() + "'").c_str()) == 0);
    const std::string text = std::regex_replace(read_file(dir / "doc.txt"), std::regex("\\s+"), " ");
    CHECK(text.find("Figure 5 and Figure 4.") != std::string::npos);
    for (int n = 1; n <= 6; ++n) CHECK(text.find("Figure " + std::to_string(n) + ":") != std::string::npos);
    CHECK(text.find("Two different outcomes of TPTDGs") != std::string::npos);  // Figure 1's caption
    CHECK(text.find("pursuer pure pursuit, evader optimal") != std::string::npos);  // 1(b)'s scenario line
    CHECK(text.find("(capture set)") != std::string::npos);
    // Again, elsewhere: the same bytes.
    REQUIRE(run_cli({"paper", "-o", (dir / "again").string(), "--formats", "pgf", "--latex"}).status == 0);
    CHECK(read_file(dir / "again/figures.tex") == tex);
    // Only SVG: nothing a document can include, refused before any work.
    check_bad_input({"paper", "-o", (dir / "svg").string(), "--formats", "svg", "--latex"}, "add a .pgf, .tikz, .pdf, .eps or .png");
    CHECK_FALSE(fs::exists(dir / "svg"));
  }

  TEST_CASE("build --latex: a manifest's captions and names become figures.tex, its figures drawn without them") {
    const fs::path dir = scratch("build_latex");
    const std::string examples = std::string(TPTDG_SOURCE_DIR) + "/examples/";
    write(dir / "m.yaml", "output_dir: out\nfigures:\n"
                          "  - {name: circle, scenario: " + examples + "circle.yaml, caption: \"Fig. 3. A <i>circle</i> &amp; its barrier\", outputs: [c.svg, c.pdf]}\n"
                          "  - {name: ellipse, scenario: " + examples + "ellipse.yaml, preset: aiaa-column, outputs: [e.tikz]}\n");
    const CliResult r = run_cli({"build", (dir / "m.yaml").string(), "--latex"});
    REQUIRE(r.status == 0);
    const std::string tex = read_file(dir / "out/figures.tex");
    CHECK(tex.find("\\includegraphics{\\tptdgfigures c.pdf}\n  \\caption{A $circle$ \\& its barrier}\n  \\label{fig:circle}") !=
          std::string::npos);
    CHECK(tex.find("\\input{\\tptdgfigures e.tikz}") != std::string::npos);
    CHECK(tex.find("(attack set)") != std::string::npos);  // the ellipse's scenario line
    CHECK(tex.find("\\usepackage{tikz} \\usepackage{graphicx}") != std::string::npos);
    CHECK(read_file(dir / "out/e.tikz").find("capture set") == std::string::npos);
    CHECK(read_file(dir / "out/e.tikz").find("% tptdg figure, 234 x ") != std::string::npos);  // AIAA's 3.25 in
    REQUIRE(std::system(("pdftotext '" + (dir / "out/c.pdf").string() + "' '" + (dir / "c.txt").string() + "'").c_str()) == 0);
    CHECK(read_file(dir / "c.txt").find("barrier") == std::string::npos);
    check_bad_input({"build", (dir / "m.yaml").string(), "--latex", "--check"}, "without --check");
  }
}

