// The detail fields (renderer/detail.h): "detail" at scene and object level,
// "maxPixelError" at scene level; additive, with defaults that change nothing.
#include <gtest/gtest.h>

#include "tests/api/api_test_helpers.h"

namespace glint {
namespace {

using test::parse;
using test::parse_ok;

TEST(Detail, DefaultsAreFixedAndHalfAPixel) {
  const Scene s = parse_ok(R"({"objects": [{"shape": "sphere"}]})");
  EXPECT_EQ(s.detail, Detail::fixed);
  EXPECT_EQ(s.max_pixel_error, 0.5);
  EXPECT_EQ(s.objects[0].detail, ObjectDetail::scene);
}

TEST(Detail, SceneAndObjectLevels) {
  const Scene s = parse_ok(R"({"detail": "auto", "maxPixelError": 0.25, "objects": [
      {"shape": "sphere"}, {"shape": "torus", "detail": "fixed"}, {"shape": "cone", "detail": "auto"}]})");
  EXPECT_EQ(s.detail, Detail::automatic);
  EXPECT_EQ(s.max_pixel_error, 0.25);
  EXPECT_EQ(s.objects[0].detail, ObjectDetail::scene);
  EXPECT_EQ(s.objects[1].detail, ObjectDetail::fixed);
  EXPECT_EQ(s.objects[2].detail, ObjectDetail::automatic);
}

TEST(Detail, RejectsBadValues) {
  for (const char* text : {R"({"detail": "high"})", R"({"maxPixelError": 0})",
                           R"({"maxPixelError": -1})", R"({"maxPixelError": "1"})",
                           R"({"objects": [{"shape": "sphere", "detail": "automatic"}]})"}) {
    const ParseResult r = parse(text);
    EXPECT_FALSE(r.ok()) << text;
  }
}

}  // namespace
}  // namespace glint
