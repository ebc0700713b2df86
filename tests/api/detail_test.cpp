// The detail fields (api/detail.h): "detail" at scene and object level,
// "maxPixelError" at scene level; additive, with defaults that change nothing.
#include <gtest/gtest.h>

#include "api/detail.h"
#include "api/triangle_count.h"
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
                           R"({"maxShadingError": 0})", R"({"maxShadingError": -2})",
                           R"({"objects": [{"shape": "sphere", "detail": "automatic"}]})"}) {
    const ParseResult r = parse(text);
    EXPECT_FALSE(r.ok()) << text;
  }
}

// An object that asks for auto itself may not also give what auto chooses:
// each such parameter is named, and the message says how to resolve it.
TEST(Detail, ObjectAutoRejectsTheParametersItChooses) {
  const ParseResult r = parse(R"({"objects": [
      {"shape": "sphere", "detail": "auto", "slices": 20, "stacks": 10},
      {"shape": "square", "detail": "auto", "subdivisions": [4, 4]},
      {"shape": "cylinder", "detail": "auto", "slices": 12}]})");
  ASSERT_FALSE(r.ok());
  std::vector<std::string> pointers;
  for (const Problem& p : r.problems) {
    EXPECT_EQ(p.code, "conflicts_with_detail") << p.pointer;
    pointers.push_back(p.pointer);
  }
  EXPECT_EQ(pointers, (std::vector<std::string>{"/objects/0/slices", "/objects/0/stacks",
                                                "/objects/1/subdivisions", "/objects/2/slices"}));
  EXPECT_NE(r.problems[0].message.find("got number 20"), std::string::npos) << r.problems[0].message;
  EXPECT_NE(r.problems[0].message.find("/objects/0/detail to \"fixed\""), std::string::npos)
      << r.problems[0].message;
}

// What auto does not choose is the object's: cone and cylinder stacks, disk
// loops. And a scene-wide auto chooses over given counts (a preset can be
// switched to auto as it is); "fixed" exempts an object.
TEST(Detail, WhatAutoLeavesAndTheSceneWideSwitch) {
  EXPECT_TRUE(parse(R"({"objects": [{"shape": "cylinder", "detail": "auto", "stacks": 9},
                                    {"shape": "disk", "detail": "auto", "loops": 5}]})").ok());
  const Scene s = parse_ok(R"({"detail": "auto", "objects": [
      {"shape": "sphere", "slices": 7, "stacks": 5},
      {"shape": "sphere", "slices": 7, "stacks": 5, "detail": "fixed"},
      {"shape": "cone", "stacks": 9}]})");
  const Scene r = resolve_detail(s);
  EXPECT_NE(r.objects[0].shape.slices, 7);
  EXPECT_EQ(r.objects[1].shape.slices, 7);
  EXPECT_EQ(r.objects[1].shape.stacks, 5);
  EXPECT_EQ(r.objects[2].shape.stacks, 9);
}

// The validator counts the triangles auto will draw, not the fixed counts:
// five unit spheres 0.05 from a 4096-pixel camera at 0.01 px get the capped
// 1024 slices x 1024 stacks (2 095 104 triangles each), over the 4 M limit;
// the same five at their fixed 32 x 16 are 4 800.
TEST(Detail, TriangleLimitCountsWhatAutoChooses) {
  std::string objects;
  for (int i = 0; i < 5; ++i) objects += std::string(i ? "," : "") + R"({"shape": "sphere"})";
  const std::string scene = R"({"width": 4096, "height": 4096, "maxPixelError": 0.01,
      "camera": {"eye": [0, 0, 1.05], "near": 0.01}, "objects": [)" + objects + "]";
  EXPECT_TRUE(parse(scene + "}").ok());
  const ParseResult r = parse(scene + R"(, "detail": "auto"})");
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].pointer, "/objects");
  EXPECT_EQ(r.problems[0].code, "too_many_triangles");
  EXPECT_NE(r.problems[0].message.find("got 10475520"), std::string::npos) << r.problems[0].message;
}

// drawn_triangles() counts what resolve_detail() would give, object by
// object, fixed and automatic mixed (the validator's count, without the copy).
TEST(Detail, DrawnTrianglesAreTheResolvedScenesTriangles) {
  for (const std::string& text : test::example_scenes()) {
    const Scene s = parse_ok(text);
    std::int64_t resolved = 0;
    for (const Object& o : resolve_detail(s).objects) resolved += triangle_count(o.shape);
    EXPECT_EQ(drawn_triangles(s), resolved) << text;
  }
  const Scene s = parse_ok(R"({"detail": "auto", "objects": [{"shape": "sphere"},
      {"shape": "sphere", "detail": "fixed"}, {"shape": "mesh", "positions": [0,0,0, 1,0,0, 0,1,0]}]})");
  const std::int64_t fixed_sphere = triangle_count(default_shape(ShapeKind::sphere));
  EXPECT_NE(drawn_triangles(s), 2 * fixed_sphere + 1);  // auto chose other counts
  EXPECT_EQ(drawn_triangles(s),
            triangle_count(resolve_detail(s).objects[0].shape) + fixed_sphere + 1);
}

// A worker parses with no triangle limit (its server checked); that it then
// skips the count is for speed and not observable: what is, is that any count passes.
TEST(Detail, NoTriangleLimitAcceptsAnyCount) {
  std::string objects;
  for (int i = 0; i < 3; ++i)
    objects += std::string(i ? "," : "") + R"({"shape": "sphere", "slices": 1000, "stacks": 1000})";
  const std::string text = R"({"objects": [)" + objects + "]}";  // 5 994 000 triangles
  EXPECT_FALSE(parse_scene_text(text).ok());
  Limits unlimited;
  unlimited.max_triangles = kNoTriangleLimit;
  EXPECT_TRUE(parse_scene_text(text, unlimited).ok());
}

// A square lit per vertex under auto: subdivided where the lighting changes
// across it (a spotlight inside it), not where it does not.
std::string spot_square(const std::string& extra, int size = 256) {
  return R"({"width": )" + std::to_string(size) + R"(, "height": )" + std::to_string(size) + R"(, "detail": "auto",
      "camera": {"eye": [0, 0, 6], "fovy": 30}, "lightModel": {"ambient": 0.1},
      "lights": [{"position": [0, 0, 1.5, 1], "spotDirection": [0, 0, -1], "spotCutoff": 25,
                  "spotExponent": 4, "diffuse": 0.9, "specular": 0.3}],
      "objects": [{"shape": "square", "material": {"color": 0.8, "specular": 0.3, "shininess": 20},
                   "transform": [{"translate": [-1.6, -1.6, 0]}, {"scale": [3.2, 3.2, 1]}]}])" +
         extra + "}";
}

int subdivisions(const std::string& text) {
  const Scene resolved = resolve_detail(parse_ok(text));  // held: the shape is a reference into it
  const Shape& s = resolved.objects[0].shape;
  EXPECT_EQ(s.subdivisions[0], s.subdivisions[1]);
  return s.subdivisions[0];
}

TEST(DetailShading, SpotOnASquareLitPerVertex) {
  const int smooth = subdivisions(spot_square(R"(, "shadeModel": "smooth")"));
  const int flat = subdivisions(spot_square(R"(, "shadeModel": "flat")"));
  // The choice is a pure function of the scene (doubles, fixed iteration):
  // exact counts. For the default mean of 1 level, 64 smooth and 128 flat
  // (constant per triangle: a worse predictor); a 4-level budget needs 16.
  // tests/renderer/detail_shading_test.cpp renders them against the reference.
  EXPECT_EQ(smooth, 64);
  EXPECT_EQ(flat, 128);
  EXPECT_EQ(subdivisions(spot_square(R"(, "shadeModel": "smooth", "maxShadingError": 4)")), 16);
  EXPECT_EQ(subdivisions(spot_square(R"(, "shadeModel": "phong")")), 1);  // lit per pixel
}

TEST(DetailShading, NothingToSeeNoSubdivisions) {
  // A directional light with an infinite viewer lights a plane uniformly.
  EXPECT_EQ(subdivisions(R"({"detail": "auto", "lights": [{"position": [0.3, 0.2, 1, 0]}],
      "objects": [{"shape": "square", "transform": [{"translate": [-0.5, -0.5, 0]}]}]})"), 1);
  EXPECT_EQ(subdivisions(R"({"detail": "auto", "lights": [],
      "objects": [{"shape": "square"}]})"), 1);
  // The same spot scene 16 pixels wide: no cells much under a pixel (the
  // cap uses the bounding sphere at its nearest point, 36 px across here).
  EXPECT_LE(subdivisions(spot_square(R"(, "shadeModel": "smooth")", 16)), 16);
  EXPECT_LE(subdivisions(spot_square(R"(, "shadeModel": "smooth")", 4)), 4);
}

// The side the viewer sees decides the material judged: the square turned
// away (rotated 180° about y, so its back faces the eye) with a black front
// and a lit back subdivides only when lightModel.twoSide lights the back.
TEST(DetailShading, JudgesTheMaterialOfTheSideInView) {
  const auto scene = [](bool two_side) {
    return std::string(R"({"width": 256, "height": 256, "detail": "auto", "shadeModel": "smooth",
      "camera": {"eye": [0, 0, 6], "fovy": 30},
      "lightModel": {"ambient": 0, "twoSide": )") + (two_side ? "true" : "false") + R"(},
      "lights": [{"position": [0, 0, 1.5, 1], "spotDirection": [0, 0, -1], "spotCutoff": 25,
                  "spotExponent": 4, "diffuse": 0.9, "specular": 0.3}],
      "objects": [{"shape": "square",
                   "material": {"ambient": 0, "diffuse": 0, "specular": 0},
                   "backMaterial": {"color": 0.8, "specular": 0.3, "shininess": 20},
                   "transform": [{"rotate": [180, 0, 1, 0]}, {"translate": [-1.6, -1.6, 0]},
                                 {"scale": [3.2, 3.2, 1]}]}]})";
  };
  EXPECT_GE(subdivisions(scene(true)), 32);
  EXPECT_EQ(subdivisions(scene(false)), 1);  // one-sided: the black front's lighting, everywhere 0
}

}  // namespace
}  // namespace glint
