// Analytic probes (pixels whose colour is worked out by hand from the GL 2.1
// equation), invariances (different requests that must give the same image)
// and determinism (the same scene gives the same bytes).
#include <gtest/gtest.h>

#include <cmath>

#include "api/parse.h"
#include "api/presets.h"
#include "renderer/image_io.h"
#include "renderer/renderer.h"
#include "tests/renderer/shared_renderer.h"

namespace glint {
namespace {

using test::shared_renderer;

Image render_json(const char* text) {
  ParseResult parsed = parse_scene_text(text, shared_renderer().gl_limits());
  EXPECT_TRUE(parsed.ok()) << (parsed.ok() ? "" : to_string(parsed.problems.front()));
  if (!parsed.ok()) return {};
  return shared_renderer().render(*parsed.scene);
}

std::array<int, 4> pixel(const Image& image, int x, int y) {
  const std::size_t at = (static_cast<std::size_t>(y) * image.width + x) * 4;
  return {image.rgba8[at], image.rgba8[at + 1], image.rgba8[at + 2], image.rgba8[at + 3]};
}

// 8-bit value GL stores for c in [0,1]: round to nearest.
int level(double c) { return static_cast<int>(std::lround(c * 255)); }

// An ortho view of the unit square filling the image: pixel (x, y) sees the
// square's point ((x+.5)/w, 1-(y+.5)/h, 0), normal +z.
constexpr const char* kSquareCamera =
    R"("camera": {"projection": "ortho", "left": 0, "right": 1, "bottom": 0, "top": 1, "eye": [0, 0, 2], "center": [0, 0, 0]})";

TEST(Probe, DefaultLightOnDefaultMaterial) {
  // emission 0 + a_cm*a_cs = .2*.2, plus light 0 (directional from +z): n.L = 1,
  // d_cm*d_cl = .8; specular black. c = 0.04 + 0.8 = 0.84 -> 214.
  const std::string text = std::string(R"({"width": 8, "height": 8, )") + kSquareCamera +
                           R"(, "objects": [{"shape": "square"}]})";
  const Image image = render_json(text.c_str());
  ASSERT_EQ(image.width, 8);
  EXPECT_EQ(pixel(image, 4, 4), (std::array<int, 4>{level(0.84), level(0.84), level(0.84), 255}));
}

TEST(Probe, AttenuatedSpotlightDirectlyOverhead) {
  // Light at (0.5, 0.5, 1), pointing down, cutoff 30, exponent 7, k2 = 1.
  // Right under it (the centre pixel of 9x9, per fragment): d = 1, n.L = 1,
  // c = 1 so spot = 1, att = 1/(1 + 0 + 1) = 0.5: c = 0.04 + 0.5*0.8 = 0.44.
  const std::string text = std::string(R"({"width": 9, "height": 9, "shadeModel": "phong", )") + kSquareCamera +
                           R"(, "lights": [{"position": [0.5, 0.5, 1, 1], "spotDirection": [0, 0, -1],
                           "spotCutoff": 30, "spotExponent": 7, "quadraticAttenuation": 1}],
                           "objects": [{"shape": "square"}]})";
  const Image image = render_json(text.c_str());
  ASSERT_EQ(image.width, 9);
  EXPECT_EQ(pixel(image, 4, 4)[0], level(0.44));
  // A corner is outside the 30-degree cone (its angle is atan(0.707) = 35
  // degrees): only the global ambient term, 0.04 -> 10.
  EXPECT_EQ(pixel(image, 0, 0)[0], level(0.04));
}

TEST(Probe, LargeSquareMissesSpotlightUnlessSubdivided) {
  // The seed's "shading large areas" lesson: with 1x1 subdivisions all four
  // vertices lie outside the cone, so Gouraud interpolation gives the
  // ambient-only colour everywhere; 64x64 puts vertices inside it.
  const std::string base = std::string(R"({"width": 9, "height": 9, )") + kSquareCamera +
                           R"(, "lights": [{"position": [0.5, 0.5, 1, 1], "spotCutoff": 20}],
                           "objects": [{"shape": "square", "subdivisions": )";
  const Image coarse = render_json((base + "[1, 1]}]}").c_str());
  const Image fine = render_json((base + "[64, 64]}]}").c_str());
  ASSERT_EQ(coarse.width, 9);
  EXPECT_EQ(pixel(coarse, 4, 4)[0], level(0.04));
  EXPECT_GT(pixel(fine, 4, 4)[0], level(0.8));
}

TEST(Probe, FlatShadingUsesTheLastVertex) {
  // A mesh triangle whose vertices carry different normals: flat shading
  // lights the whole triangle with the last vertex's normal (+z: 0.84);
  // the other two normals face away (0.04).
  const std::string text = std::string(R"({"width": 8, "height": 8, "shadeModel": "flat", )") +
                           kSquareCamera + R"(, "objects": [{"shape": "mesh",
      "positions": [-1, -1, 0,  3, -1, 0,  -1, 3, 0],
      "normals":   [ 0,  0, -1, 0,  0, -1,  0, 0, 1]}]})";
  const Image image = render_json(text.c_str());
  ASSERT_EQ(image.width, 8);
  EXPECT_EQ(pixel(image, 1, 6)[0], level(0.84));
  EXPECT_EQ(pixel(image, 6, 1)[0], level(0.84));
}

TEST(Probe, TwoSidedBackFaceUsesBackMaterialAndNegatedNormal) {
  // The square turned around (rotated 180 degrees about y) shows its back.
  // Two-sided: lit with -n = +z in eye space and the back material (diffuse
  // red): (0.04 + 0.8, 0.04, 0.04). One-sided: the front result computed with
  // n = -z, which faces away from the light: 0.04 gray.
  const char* shape = R"("objects": [{"shape": "square", "material": {"diffuse": [0.8, 0.8, 0.8]},
      "backMaterial": {"diffuse": [0.8, 0, 0]}, "transform": [{"translate": [1, 0, 0]}, {"rotate": [180, 0, 1, 0]}]}]})";
  const std::string head = std::string(R"({"width": 8, "height": 8, )") + kSquareCamera;
  const Image two = render_json((head + R"(, "lightModel": {"twoSide": true}, )" + shape).c_str());
  const Image one = render_json((head + ", " + shape).c_str());
  ASSERT_EQ(two.width, 8);
  EXPECT_EQ(pixel(two, 4, 4), (std::array<int, 4>{level(0.84), level(0.04), level(0.04), 255}));
  EXPECT_EQ(pixel(one, 4, 4), (std::array<int, 4>{level(0.04), level(0.04), level(0.04), 255}));
}

TEST(Invariance, EquivalentRequestsGiveTheSameImage) {
  // Shorthands and explicit defaults are the same scene.
  const Image shorthand = render_json(
      R"({"width": 32, "height": 32, "objects": [{"shape": "sphere", "material": {"color": 0.5}, "transform": [{"scale": 2}]}]})");
  const Image explicit_form = render_json(
      R"({"width": 32, "height": 32, "samples": 1, "lights": [{"position": [0, 0, 1, 0], "diffuse": [1, 1, 1, 1]}],
          "objects": [{"shape": "sphere", "slices": 32, "stacks": 16, "radius": 1,
                       "material": {"ambient": [0.5, 0.5, 0.5, 1], "diffuse": [0.5, 0.5, 0.5]},
                       "transform": [{"scale": [2, 2, 2]}]}]})");
  EXPECT_EQ(shorthand.rgba8, explicit_form.rgba8);
}

TEST(Invariance, EyeSpaceLightWithDefaultCameraEqualsWorldSpaceLight) {
  // The default camera's view matrix is a translation, which leaves
  // directions alone: a directional light is the same in either space.
  const Image world = render_json(
      R"({"width": 32, "height": 32, "lights": [{"position": [1, 1, 1, 0]}], "objects": [{"shape": "torus"}]})");
  const Image eye = render_json(
      R"({"width": 32, "height": 32, "lights": [{"position": [1, 1, 1, 0], "space": "eye"}], "objects": [{"shape": "torus"}]})");
  EXPECT_EQ(world.rgba8, eye.rgba8);
}

TEST(Determinism, EveryPresetGivesTheSameBytesTwice) {
  for (const PresetInfo& preset : list_presets()) {
    ParseResult parsed = parse_scene(*preset_scene(preset.name), shared_renderer().gl_limits());
    ASSERT_TRUE(parsed.ok()) << preset.name;
    for (ImageFormat format : {ImageFormat::png, ImageFormat::exr}) {
      Scene scene = *parsed.scene;
      scene.format = format;
      const auto first = encode_image(shared_renderer().render(scene));
      const auto second = encode_image(shared_renderer().render(scene));
      EXPECT_EQ(first, second) << preset.name << (format == ImageFormat::exr ? " (exr)" : " (png)");
    }
  }
}

TEST(Formats, Png16AndExrCarryMoreThanEightBits) {
  // A gray of 0.3 + 0.04 ambient lands between 8-bit levels: the 16-bit and
  // float outputs keep what the 8-bit one rounds away.
  const std::string head = std::string(R"({"width": 4, "height": 4, )") + kSquareCamera +
                           R"(, "objects": [{"shape": "square", "material": {"diffuse": 0.3}}], "format": )";
  const Image exr = render_json((head + R"("exr"})").c_str());
  const Image png16 = render_json((head + R"("png16"})").c_str());
  ASSERT_EQ(exr.rgba32f.size(), 64u);
  EXPECT_NEAR(exr.rgba32f[0], 0.34, 1e-6);
  EXPECT_NEAR(png16.rgba16[0] / 65535.0, 0.34, 1.0 / 65535);
  const DecodedImage decoded = decode_image(encode_image(exr));
  EXPECT_EQ(decoded.width, 4);
  EXPECT_NEAR(decoded.pixels[0], 0.34, 1e-6);
}

TEST(Multisample, SmoothsSilhouettesOnly) {
  // 4x MSAA leaves the interior of a sphere as it is and blends its edge.
  const char* text = R"({"width": 64, "height": 64, "samples": %d, "objects": [{"shape": "sphere", "slices": 64, "stacks": 32}]})";
  char one[256], four[256];
  std::snprintf(one, sizeof one, text, 1);
  std::snprintf(four, sizeof four, text, 4);
  const Image a = render_json(one), b = render_json(four);
  ASSERT_EQ(a.width, 64);
  EXPECT_EQ(pixel(a, 32, 32), pixel(b, 32, 32));
  int blended = 0;
  for (int x = 0; x < 64; ++x) {
    const int v = pixel(b, x, 32)[1];
    if (v > 0 && v < pixel(a, x, 32)[1] && pixel(a, x, 32)[1] > 0) ++blended;
  }
  EXPECT_GE(blended, 1);
}

}  // namespace
}  // namespace glint
