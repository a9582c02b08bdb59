#include "erythro/config/rest_start.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "support/input_error.hpp"

namespace erythro {
namespace {

using test::input_error_message;
using ::testing::HasSubstr;

TEST(RestStart, ParsesSpherePresetAndFileForms) {
  EXPECT_EQ(parse_start("sphere", "--start").kind, StartSpec::Kind::Sphere);
  EXPECT_EQ(parse_start("circle", "--start").kind, StartSpec::Kind::Sphere);  // the 2D word, read the same
  const StartSpec p = parse_start("preset:T3.3", "--start");
  EXPECT_EQ(p.kind, StartSpec::Kind::Preset);
  EXPECT_EQ(p.value, "T3.3");
  EXPECT_EQ(p.label(), "preset:T3.3");
  const StartSpec f = parse_start("out/rest/shape.vtp", "--start");
  EXPECT_EQ(f.kind, StartSpec::Kind::File);
  EXPECT_EQ(f.label(), "out/rest/shape.vtp");
  EXPECT_EQ(parse_start("MESH.OFF", "--start").kind, StartSpec::Kind::File);
  EXPECT_EQ(StartSpec{}.label(), "sphere");
}

TEST(RestStart, RefusesTextThatIsNeither) {
  for (const char* bad : {"T3.3", "preset:", "spheres", "shape.stl", ""}) {
    const std::string msg = input_error_message([&] { parse_start(bad, "--start"); });
    EXPECT_THAT(msg, HasSubstr("invalid --start = ")) << bad;
    EXPECT_THAT(msg, HasSubstr("sphere")) << bad;
    EXPECT_THAT(msg, HasSubstr("preset:NAME")) << bad;
    EXPECT_THAT(msg, HasSubstr(".vtp or .off")) << bad;
  }
  EXPECT_THAT(input_error_message([] { parse_start("T3.3", "case.toml: run.start"); }), HasSubstr("invalid case.toml: run.start = T3.3"));
}

TEST(RestStart, ShapeClassTakesTheWordsOfItsDimension) {
  const ShapeClass c = parse_shape_class("biconcave oblate-axisymmetric", 3, "expected_shape");
  EXPECT_EQ(c.concavity, "biconcave");
  EXPECT_EQ(c.branch, "oblate-axisymmetric");
  EXPECT_EQ(c.text(), "biconcave oblate-axisymmetric");
  EXPECT_EQ(parse_shape_class("cup circular", 2, "x").branch, "circular");
  EXPECT_THAT(input_error_message([] { parse_shape_class("biconcave oblate", 3, "expected_shape"); }),
              HasSubstr("invalid expected_shape = biconcave oblate: \"CONCAVITY BRANCH\""));  // "oblate" is 2D's word
  EXPECT_THAT(input_error_message([] { parse_shape_class("biconcave oblate-axisymmetric", 2, "e"); }), HasSubstr("circular"));
  EXPECT_THAT(input_error_message([] { parse_shape_class("dimpled oblate", 2, "e"); }), HasSubstr("biconcave, convex, cup"));
  EXPECT_THAT(input_error_message([] { parse_shape_class("biconcave", 3, "e"); }), HasSubstr("invalid e = biconcave"));
}

}  // namespace
}  // namespace erythro
