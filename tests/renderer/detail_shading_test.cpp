// detail "auto" on a square lit per vertex (api/detail.h): the subdivisions it
// chooses for maxShadingError, rendered by GL and compared with the exact
// reference renderer. The spotlight scene is the sweep's (bench/sweep).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>

#include "api/detail.h"
#include "api/parse.h"
#include "renderer/compare.h"
#include "renderer/reference_renderer.h"
#include "api/limits.h"
#include "tests/renderer/conformance_scenes.h"
#include "tests/renderer/shared_renderer.h"

namespace glint {
namespace {

Scene spot_square(const char* shade, const char* detail) {
  const std::string text = std::string(R"({"width": 256, "height": 256, "shadeModel": ")") + shade +
                           R"(", "detail": ")" + detail + R"(",
      "camera": {"eye": [0, 0, 6], "fovy": 30}, "lightModel": {"ambient": 0.1},
      "lights": [{"position": [0, 0, 1.5, 1], "spotDirection": [0, 0, -1], "spotCutoff": 25,
                  "spotExponent": 4, "diffuse": 0.9, "specular": 0.3}],
      "objects": [{"shape": "square", "material": {"color": 0.8, "specular": 0.3, "shininess": 20},
                   "transform": [{"translate": [-1.6, -1.6, 0]}, {"scale": [3.2, 3.2, 1]}]}]})";
  ParseResult result = parse_scene_text(text);
  if (!result.ok()) throw std::runtime_error("bad test scene: " + to_string(result.problems[0]));
  return *result.scene;
}

// Mean |GL - reference| over RGB, in 8-bit levels (the square fills the view).
double mean_error(const Image& a, const Image& b) {
  return compare_images(decoded_channels(a, 3), decoded_channels(b, 3)).mean_error;
}

// The default target is a mean of 1 level over the square. The image's mean
// error adds what the estimate leaves out (the square's own edges at one
// sample, the reference's supersampling), so the bound is 1.5 levels; measured
// 0.962 (smooth, 64 x 64) and 0.944 (flat, 128 x 128). Without the shading
// criterion auto gave this square 1 x 1: about 24 levels (asserted too, so the
// scene keeps testing what it should).
TEST(DetailShading, AutoMeetsTheShadingTargetAgainstTheReference) {
  const Image reference = render_reference(spot_square("phong", "fixed"), {.supersample = 4});
  for (const char* shade : {"smooth", "flat"}) {
    const Scene automatic = spot_square(shade, "auto");
    const Image image = test::shared_renderer().render(automatic);
    const double error = mean_error(image, reference);
    const Image unsubdivided = test::shared_renderer().render(spot_square(shade, "fixed"));
    const double before = mean_error(unsubdivided, reference);
    std::printf("[ shading  ] %-6s auto %3d x %-3d mean %.3f levels (1 x 1: %.3f)\n", shade,
                resolve_detail(automatic).objects[0].shape.subdivisions[0],
                resolve_detail(automatic).objects[0].shape.subdivisions[1], error, before);
    EXPECT_LE(error, 1.5) << shade;
    EXPECT_GT(before, 10) << shade;
  }
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

bool power_of_two(int n) { return n >= 1 && (n & (n - 1)) == 0; }

// Over the random conformance scenes (lights of every kind, local viewer,
// two-sided, separate specular, random transforms), switched to auto and to
// flat or smooth: the choice is deterministic, every square's subdivisions
// are a power of two in [1, 128], and a smaller maxShadingError never
// chooses fewer.
TEST(DetailShading, RandomScenesAreDeterministicAndMonotonic) {
  int squares = 0, subdivided = 0;
  for (std::uint32_t seed = 1; seed <= 300; ++seed) {
    Scene s = test::random_scene(seed);
    s.detail = Detail::automatic;
    s.objects.push_back(s.objects.front());
    s.objects.back().shape = default_shape(ShapeKind::square);  // one square at least
    for (Object& o : s.objects) {
      o.detail = ObjectDetail::scene;
      o.shade_model = seed % 2 ? ShadeModel::smooth : ShadeModel::flat;
    }
    const Scene a = resolve_detail(s);
    Scene strict = s;
    strict.max_shading_error = s.max_shading_error / 4;
    const Scene c = resolve_detail(strict);
    // No state carried from one call to the next (another scene came between).
    ASSERT_EQ(resolve_detail(s), a) << "seed " << seed;
    for (std::size_t i = 0; i < a.objects.size(); ++i) {
      if (a.objects[i].shape.kind != ShapeKind::square) continue;
      const auto n = a.objects[i].shape.subdivisions;
      ++squares;
      subdivided += n[0] > 1;
      EXPECT_EQ(n[0], n[1]) << "seed " << seed;
      EXPECT_TRUE(power_of_two(n[0]) && n[0] <= kMaxShadingSubdivisions) << "seed " << seed << ": " << n[0];
      EXPECT_GE(c.objects[i].shape.subdivisions[0], n[0]) << "seed " << seed;
    }
  }
  std::printf("[ shading  ] %d random squares, %d subdivided\n", squares, subdivided);
  EXPECT_GT(subdivided, 0);
  EXPECT_LT(subdivided, squares);  // uniform lighting stays 1 x 1 somewhere
}

}  // namespace
}  // namespace glint
