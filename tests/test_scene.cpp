#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <memory>

#include "tptdg/error.hpp"
#include "tptdg/render/scene.hpp"
#include "test_support.hpp"

using namespace tptdg;
using namespace tptdg::render;

namespace {

Look solid() { return Look{}; }

}  // namespace

TEST_SUITE("scene") {
  TEST_CASE("parse_color: names, #rrggbb and #rrggbbaa") {
    CHECK(parse_color("black") == Color{0, 0, 0, 1});
    CHECK(parse_color("white") == Color{1, 1, 1, 1});
    CHECK(parse_color("red") == Color{1, 0, 0, 1});
    const Color c = parse_color("#336699");
    CHECK(c.r == doctest::Approx(0x33 / 255.0));
    CHECK(c.g == doctest::Approx(0x66 / 255.0));
    CHECK(c.b == doctest::Approx(0x99 / 255.0));
    CHECK(c.a == 1.0);
    CHECK(parse_color("#FF000080").a == doctest::Approx(128 / 255.0));
  }

  TEST_CASE("parse_color: bad colours throw naming the forms") {
    for (const char* bad : {"", "blak", "#12345", "#1234567", "#12345g", "rgb(1,2,3)", "none"}) {
      CAPTURE(bad);
      const std::string m = error_of([&] { parse_color(bad); });
      CHECK(m.find("bad colour") != std::string::npos);
      CHECK(m.find("#rrggbb") != std::string::npos);
    }
  }

  TEST_CASE("parse_marker: every shape, and a bad one") {
    CHECK(parse_marker("square") == Marker::square);
    CHECK(parse_marker("circle") == Marker::circle);
    CHECK(parse_marker("triangle") == Marker::triangle);
    CHECK(parse_marker("diamond") == Marker::diamond);
    CHECK(parse_marker("cross") == Marker::cross);
    CHECK(parse_marker("plus") == Marker::plus);
    CHECK(error_of([] { parse_marker("star"); }).find("bad marker 'star'") != std::string::npos);
  }

  TEST_CASE("add: bad input throws tptdg::Error naming the problem") {
    Scene s;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(error_of([&] { s.add_path({Vec2(0, 0)}, false, solid()); }).find("at least 2") !=
          std::string::npos);
    CHECK(error_of([&] { s.add_path({Vec2(0, 0), Vec2(nan, 1)}, false, solid()); })
              .find("point 1") != std::string::npos);
    CHECK(error_of([&] { s.add_circle(Vec2(0, 0), 0.0, solid()); }).find("radius") !=
          std::string::npos);
    CHECK(error_of([&] { s.add_arrow(Vec2(0, 0), Vec2(0, 0), solid()); }).find("zero") !=
          std::string::npos);
    CHECK(error_of([&] { s.add_text({Vec2(0, 0), ""}); }).find("empty text") !=
          std::string::npos);
    CHECK(error_of([&] { s.add_image(std::make_shared<Image>(), Rect{Vec2(0, 0), Vec2(1, 1)}); })
              .find("image is empty") != std::string::npos);
    Look bad;
    bad.width_pt = -1.0;
    CHECK(error_of([&] { s.add_marker(Vec2(0, 0), bad); }).find("width_pt") != std::string::npos);
    Look zero_dash;
    zero_dash.dash_pt = {0.0, 0.0};
    CHECK(error_of([&] { s.add_path({Vec2(0, 0), Vec2(1, 1)}, false, zero_dash); })
              .find("dash") != std::string::npos);
    CHECK(s.empty());
  }

  TEST_CASE("bounds: cover every item") {
    Scene s;
    CHECK(s.bounds().empty());
    s.add_path({Vec2(0, 0), Vec2(1, 2)}, false, solid());
    s.add_circle(Vec2(5, 0), 1.0, solid());
    s.add_marker(Vec2(-3, 1), solid());
    s.add_arrow(Vec2(0, -4), Vec2(1, 0), solid());
    s.add_text({Vec2(2, 7), "<i>x</i>"});
    s.add_image(std::make_shared<Image>(2, 2), Rect{Vec2(-1, -1), Vec2(-0.5, 9)});
    const Rect b = s.bounds();
    CHECK(b.min.x() == -3.0);
    CHECK(b.max.x() == 6.0);
    CHECK(b.min.y() == -4.0);
    CHECK(b.max.y() == 9.0);
  }

  TEST_CASE("draw_order: z ascending, then insertion order") {
    Scene s;
    s.add_marker(Vec2(0, 0), solid(), {"", 2});
    s.add_marker(Vec2(1, 0), solid(), {"", -1});
    s.add_marker(Vec2(2, 0), solid(), {"", 2});
    s.add_marker(Vec2(3, 0), solid(), {"", 0});
    CHECK(s.draw_order() == std::vector<std::size_t>{1, 3, 0, 2});
  }

  TEST_CASE("legend_entries: insertion order, one row per label, samples in the item's look") {
    Scene s;
    Look dashed;
    dashed.dash_pt = {3, 2};
    Look filled;
    filled.fill = Color{0, 0, 1, 0.2};
    s.add_path({Vec2(0, 0), Vec2(1, 1)}, false, solid(), {"Pursuer"});
    s.add_circle(Vec2(0, 0), 1.0, dashed, {"Apollonius"});
    s.add_circle(Vec2(0, 0), 1.0, filled, {"Disk"});
    s.add_marker(Vec2(0, 0), solid(), {"Pursuer"});
    s.add_marker(Vec2(0, 0), solid());  // no label: no entry
    s.add_arrow(Vec2(0, 0), Vec2(1, 0), solid(), 0.0, {"Direction"});
    s.add_path({Vec2(0, 0), Vec2(1, 0), Vec2(0, 1)}, true, filled, {"Region"});
    const auto entries = s.legend_entries();
    REQUIRE(entries.size() == 5);
    CHECK(entries[0].label == "Pursuer");
    REQUIRE(entries[0].samples.size() == 2);
    CHECK(entries[0].samples[0].kind == SampleKind::line);
    CHECK(entries[0].samples[1].kind == SampleKind::marker);
    CHECK(entries[1].label == "Apollonius");
    CHECK(entries[1].samples[0].kind == SampleKind::line);
    CHECK(entries[1].samples[0].look.dash_pt == std::vector<double>{3, 2});
    CHECK(entries[2].samples[0].kind == SampleKind::patch);
    CHECK(entries[3].samples[0].kind == SampleKind::arrow);
    CHECK(entries[4].label == "Region");
    CHECK(entries[4].samples[0].kind == SampleKind::patch);
  }

  TEST_CASE("point_along: arc-length position and tangent") {
    const std::vector<Vec2> l{Vec2(0, 0), Vec2(2, 0), Vec2(2, 2)};
    auto [p, t] = point_along(l, 0.5);
    CHECK(p.x() == doctest::Approx(2.0));
    CHECK(p.y() == doctest::Approx(0.0));
    std::tie(p, t) = point_along(l, 0.75);
    CHECK(p.y() == doctest::Approx(1.0));
    CHECK(t.y() == doctest::Approx(1.0));
    std::tie(p, t) = point_along(l, 2.0);  // clamped to the end
    CHECK(p.y() == doctest::Approx(2.0));
    // Repeated points do not make a zero tangent.
    std::tie(p, t) = point_along({Vec2(0, 0), Vec2(1, 0), Vec2(1, 0)}, 1.0);
    CHECK(t.x() == doctest::Approx(1.0));
    CHECK_THROWS_AS(point_along({Vec2(1, 1), Vec2(1, 1)}, 0.5), Error);
  }

  TEST_CASE("Rect: add, intersects, contains") {
    Rect r;
    CHECK(r.empty());
    r.add(Vec2(1, 1));
    r.add(Vec2(3, 2));
    CHECK(r.width() == 2.0);
    CHECK(r.intersects(Rect{Vec2(3, 2), Vec2(4, 4)}));
    CHECK_FALSE(r.intersects(Rect{Vec2(3.1, 2), Vec2(4, 4)}));
    CHECK(r.contains(Rect{Vec2(1.5, 1.5), Vec2(2, 2)}));
    CHECK_FALSE(r.contains(Vec2(0, 0)));
  }
}
