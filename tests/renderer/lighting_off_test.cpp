// "lighting": false (GL_LIGHTING disabled), frontFace and classic materials
// as the renderers draw them: analytic pixel values, GL against the
// reference, and scenes that must give the same bytes.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "api/parse.h"
#include "renderer/reference_renderer.h"
#include "renderer/renderer.h"
#include "tests/renderer/shared_renderer.h"

namespace glint {
namespace {

using test::shared_renderer;

std::array<int, 4> pixel(const Image& image, int x, int y) {
  const std::size_t at = (static_cast<std::size_t>(y) * image.width + x) * 4;
  return {image.rgba8[at], image.rgba8[at + 1], image.rgba8[at + 2], image.rgba8[at + 3]};
}

Scene parsed(const std::string& text) {
  ParseResult result = parse_scene_text(text);
  EXPECT_TRUE(result.ok()) << (result.problems.empty() ? "" : to_string(result.problems[0]));
  return result.ok() ? *result.scene : Scene{};
}

// A lit sphere whose diffuse is exactly representable in 8 bits
// (0.2, 0.6, 0.4 = 51, 153, 102 / 255; alpha 0.6 = 153 / 255), with
// emission, specular and ambient that lighting would add; and, to its right,
// a square showing its back face under twoSide with another back material.
std::string unlit_scene(bool lighting, const char* shade) {
  return std::string(R"({"width": 64, "height": 32, "background": [0, 0, 0, 0],
    "lighting": )") + (lighting ? "true" : "false") + R"(, "shadeModel": ")" + shade + R"(",
    "camera": {"projection": "ortho", "left": -2, "right": 2, "bottom": -1, "top": 1},
    "lightModel": {"twoSide": true, "ambient": [0.3, 0.2, 0.1]},
    "lights": [{"position": [0.3, 0.5, 1, 0]}, {"position": [0, 0, 2, 1], "diffuse": [1, 0, 0]}],
    "objects": [
      {"shape": "sphere", "radius": 0.9, "transform": [{"translate": [-1, 0, 0]}],
       "material": {"ambient": 0.5, "diffuse": [0.2, 0.6, 0.4, 0.6], "specular": 1,
                    "shininess": 10, "emission": [0.5, 0, 0]}},
      {"shape": "square", "transform": [{"translate": [1, 0, 0]}, {"rotate": [180, 0, 1, 0]},
                                          {"translate": [-0.5, -0.5, 0]}],
       "material": {"diffuse": [1.5, -0.5, 0.8]},
       "backMaterial": {"diffuse": [0.1, 0.8, 0.2]}}]})";
}

TEST(LightingOff, EachObjectIsItsFrontDiffuseExactlyIn8Bits) {
  for (const char* shade : {"flat", "smooth", "phong"}) {
    const Scene scene = parsed(unlit_scene(false, shade));
    for (const bool reference : {false, true}) {
      const Image image =
          reference ? render_reference(scene, {.supersample = 1}) : shared_renderer().render(scene);
      const char* what = reference ? "reference" : "gl";
      // Every covered pixel of the sphere, centre and rim alike: one colour.
      for (int y = 4; y < 28; ++y)
        for (int x = 8; x < 24; ++x)
          EXPECT_EQ(pixel(image, x, y), (std::array<int, 4>{51, 153, 102, 153}))
              << what << " " << shade << " at " << x << "," << y;
      // The square's back face: its front diffuse, clamped (1.5 -> 255, -0.5 -> 0).
      EXPECT_EQ(pixel(image, 48, 16), (std::array<int, 4>{255, 0, 204, 255})) << what << " " << shade;
      EXPECT_EQ(pixel(image, 0, 0)[3], 0) << what;  // the background stays
    }
  }
}

TEST(LightingOff, TheSameSceneLitIsNotTheDiffuse) {
  const Image lit = shared_renderer().render(parsed(unlit_scene(true, "smooth")));
  const std::array<int, 4> centre = pixel(lit, 16, 16);
  EXPECT_NE(centre, (std::array<int, 4>{51, 153, 102, 153}));
  EXPECT_EQ(centre[3], 153);  // lit or not, alpha is the diffuse's
  EXPECT_GT(centre[0], 51);   // emission and light add red
  // The square's back, lit two-sided, takes the back material: green.
  const std::array<int, 4> back = pixel(lit, 48, 16);
  EXPECT_GT(back[1], back[0]);
}

// GLUT's teapot under twoSide: ccw lights its outside as back faces (the
// red back material), cw as front faces (the blue material), in GL and the
// reference alike; the centre pixel is the same side in both.
TEST(FrontFace, TeapotOutsideTakesTheFrontMaterialOnlyWithCw) {
  for (const char* front_face : {"ccw", "cw"}) {
    const Scene scene = parsed(std::string(R"({"width": 48, "height": 48,
      "lightModel": {"twoSide": true}, "lights": [{"position": [0, 0, 1, 0]}],
      "objects": [{"shape": "teapot", "frontFace": ")") + front_face + R"(",
        "material": {"color": [0.1, 0.2, 0.9]}, "backMaterial": {"color": [0.9, 0.1, 0.1]}}]})");
    for (const bool reference : {false, true}) {
      const Image image =
          reference ? render_reference(scene, {.supersample = 1}) : shared_renderer().render(scene);
      const std::array<int, 4> p = pixel(image, 24, 26);
      const bool cw = std::string(front_face) == "cw";
      const char* what = reference ? "reference" : "gl";
      EXPECT_EQ(p[3], 255) << what;
      if (cw)
        EXPECT_GT(p[2], 3 * p[0]) << what << " " << front_face;
      else
        EXPECT_GT(p[0], 3 * p[2]) << what << " " << front_face;
    }
  }
}

// frontFace without twoSide changes nothing (glint culls nothing).
TEST(FrontFace, WithoutTwoSideChangesNoPixel) {
  const auto scene = [](const char* front_face) {
    return parsed(std::string(R"({"width": 48, "height": 48, "objects": [{"shape": "teapot",
      "frontFace": ")") + front_face + R"(", "backMaterial": {"color": [1, 0, 0]}}]})");
  };
  EXPECT_EQ(shared_renderer().render(scene("ccw")).rgba8, shared_renderer().render(scene("cw")).rgba8);
}

// "brass" from the classic table and brass's values written inline draw the
// same bytes; a scene's own "brass" wins over the table's.
TEST(ClassicMaterials, ANamedMaterialDrawsAsItsValuesInline) {
  const std::string head = R"({"width": 48, "height": 48, "lights": [{"position": [1, 1, 2, 0]}],)";
  const Scene named = parsed(head + R"("objects": [{"shape": "sphere", "material": "brass"}]})");
  const Scene inline_values = parsed(head + R"("objects": [{"shape": "sphere", "material": {
      "ambient": [0.329412, 0.223529, 0.027451], "diffuse": [0.780392, 0.568627, 0.113725],
      "specular": [0.992157, 0.941176, 0.807843], "shininess": 27.89743616}}]})");
  const Scene own = parsed(head + R"("materials": {"brass": {"color": [0, 0, 1]}},
      "objects": [{"shape": "sphere", "material": "brass"}]})");
  const Image a = shared_renderer().render(named);
  EXPECT_EQ(a.rgba8, shared_renderer().render(inline_values).rgba8);
  const Image b = shared_renderer().render(own);
  EXPECT_NE(a.rgba8, b.rgba8);
  EXPECT_EQ(pixel(b, 24, 24)[0], 0);  // the scene's blue "brass"
}

}  // namespace
}  // namespace glint
