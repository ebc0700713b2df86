// The explanation of a pixel (renderer/explain.h): hand-computed cases (a
// point light at a known distance with attenuation, a spot exactly at its
// cutoff, shininess 0), and on random scenes and pixels: its terms add up to
// the colour it reports, that colour is the reference renderer's pixel, and
// the GL path's value predicted from the lit vertices is the GL image's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>
#include <vector>

#include "renderer/explain.h"
#include "renderer/reference_renderer.h"
#include "tests/renderer/conformance_scenes.h"
#include "tests/renderer/scene_builders.h"
#include "tests/renderer/shared_renderer.h"

namespace glint {
namespace {

using namespace test::build;

// A unit sphere at the origin seen from (0,0,5) in a 33x33 image: pixel
// (16, 16)'s centre is on the axis and sees (0,0,1), eye (0,0,-4), n = +z.
Scene axis_scene() {
  Scene s = base_scene(ShadeModel::phong);
  s.width = s.height = 33;
  s.objects.push_back(object(sphere(32, 16), {}, material(gray(0.2), gray(0.6), gray(0.5), 10), ShadeModel::phong));
  return s;
}

glm::dvec3 sum_of_terms(const LightingReport& r) {
  glm::dvec3 sum = r.emission + r.global_ambient;
  for (const LightTermReport& l : r.lights) sum += l.ambient + l.diffuse + l.specular;
  return sum;
}

void expect_near(const glm::dvec3& a, const glm::dvec3& b, double tolerance, const char* what) {
  EXPECT_LT(glm::length(a - b), tolerance) << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") vs ("
                                           << b.x << ", " << b.y << ", " << b.z << ")";
}

TEST(Explain, PointLightAtAKnownDistanceWithAttenuation) {
  Scene s = axis_scene();
  // At world (0,0,3): eye (0,0,-2), d = 2 from the point. 1 / (1 + 0.5·2 + 0.25·4) = 1/3.
  s.lights.push_back(attenuated(point({0, 0, 3}, gray(1), gray(1), gray(0.3)), 1, 0.5, 0.25));
  const PixelExplanation e = explain_pixel(s, 16, 16);
  ASSERT_TRUE(e.sample.hit);
  EXPECT_EQ(e.sample.object, 0);
  EXPECT_FALSE(e.sample.back);
  expect_near(e.sample.position_eye, {0, 0, -4}, 1e-9, "point");
  expect_near(e.sample.report.normal, {0, 0, 1}, 1e-9, "normal");
  ASSERT_EQ(e.sample.report.lights.size(), 1u);
  const LightTermReport& l = e.sample.report.lights[0];
  EXPECT_NEAR(l.distance, 2, 1e-9);
  EXPECT_NEAR(l.attenuation, 1.0 / 3, 1e-9);
  EXPECT_NEAR(l.n_dot_l, 1, 1e-9);
  EXPECT_TRUE(l.gate);
  expect_near(l.half_vector, {0, 0, 1}, 1e-9, "h");
  EXPECT_NEAR(l.specular_power, 1, 1e-9);
  expect_near(e.sample.report.global_ambient, glm::dvec3(0.2 * 0.2), 1e-15, "global ambient");
  expect_near(l.ambient, glm::dvec3(0.2 * 0.3 / 3), 1e-9, "ambient");
  expect_near(l.diffuse, glm::dvec3(0.6 / 3), 1e-9, "diffuse");
  expect_near(l.specular, glm::dvec3(0.5 / 3), 1e-9, "specular");
  const double total = 0.04 + 0.02 + 0.2 + 0.5 / 3;
  expect_near(glm::dvec3(e.sample.color), glm::dvec3(total), 1e-9, "colour");
  ASSERT_TRUE(e.gl);
  EXPECT_EQ(to_8bit(e.gl->predicted.r), to_8bit(total));  // phong on the tessellation, on the axis
}

TEST(Explain, SpotExactlyAtItsCutoff) {
  Scene s = axis_scene();
  // Cutoff 0: lit only where c = cos 0 = 1 exactly, the axis itself.
  s.lights.push_back(spot({0, 0, 3}, {0, 0, -1}, 0, 7, gray(1)));
  const LightTermReport on = explain_pixel(s, 16, 16).sample.report.lights.at(0);
  EXPECT_DOUBLE_EQ(on.spot_cos, 1);
  EXPECT_FALSE(on.spot_excluded);
  EXPECT_DOUBLE_EQ(on.spot_factor, 1);  // 1^7
  EXPECT_GT(on.diffuse.r, 0);
  // Turned by a millionth of a radian: outside the cone, nothing at all (ambient included).
  s.lights[0].spot_direction = {1e-6, 0, -1};
  s.lights[0].ambient = gray(1);
  const LightTermReport off = explain_pixel(s, 16, 16).sample.report.lights.at(0);
  EXPECT_LT(off.spot_cos, 1);
  EXPECT_TRUE(off.spot_excluded);
  EXPECT_EQ(off.spot_factor, 0);
  EXPECT_EQ(off.ambient + off.diffuse + off.specular, glm::dvec3(0));
  // A cone of 30°: the pixel on the axis is well inside, and c^e is the factor.
  s.lights[0].spot_direction = {0, 0, -1};
  s.lights[0].spot_cutoff_deg = 30;
  s.lights[0].spot_exponent = 2;
  const LightTermReport inside = explain_pixel(s, 16, 16).sample.report.lights.at(0);
  EXPECT_FALSE(inside.spot_excluded);
  EXPECT_NEAR(inside.spot_factor, inside.spot_cos * inside.spot_cos, 1e-15);
}

TEST(Explain, ShininessZeroGivesTheFullSpecularWhereTheGateIsOpen) {
  Scene s = axis_scene();
  s.objects[0].material.shininess = 0;
  s.lights.push_back(directional({1, 0, 0.2}, gray(0.5), rgb(1, 0.5, 0.25)));  // grazing: n·L > 0
  s.lights.push_back(directional({0, 0, -1}, gray(0.5), gray(1)));               // from behind: gate shut
  const LightingReport r = explain_pixel(s, 16, 16).sample.report;
  ASSERT_EQ(r.lights.size(), 2u);
  EXPECT_GT(r.lights[0].n_dot_l, 0);
  EXPECT_TRUE(r.lights[0].gate);
  EXPECT_EQ(r.lights[0].specular_power, 1);  // (n·h)^0 = 1
  expect_near(r.lights[0].specular, glm::dvec3(0.5, 0.25, 0.125), 1e-15, "s_cm·s_cl");
  EXPECT_LT(r.lights[1].n_dot_l, 0);
  EXPECT_FALSE(r.lights[1].gate);
  EXPECT_EQ(r.lights[1].specular, glm::dvec3(0));
  EXPECT_EQ(r.lights[1].diffuse, glm::dvec3(0));
}

TEST(Explain, APixelThatHitsNothingIsTheBackground) {
  Scene s = axis_scene();
  s.background = rgb(0.1, 0.2, 0.3);
  const PixelExplanation e = explain_pixel(s, 0, 0);
  EXPECT_FALSE(e.sample.hit);
  EXPECT_FALSE(e.gl);
  EXPECT_EQ(e.sample.color, rgb(0.1, 0.2, 0.3));
}

// Random scenes (conformance_random.cpp's: every light kind, local viewer,
// two-sided, separate specular) in each shade model, 12 random pixels each.
// Per pixel:
//  (ten of the twelve among the pixels GL drew something at)
//  - the reported terms add up to c_pri + c_sec before the clamps (1e-12),
//    and the clamped sum is the reported colour;
//  - that colour is the reference renderer's pixel at supersample 1 (the
//    same ray, the same code): equal bytes;
//  - the colour predicted from the GL triangle's lit vertices is the GL
//    image's within 1 level where the pixel is inside one object (float32
//    against double, then rounding), for at least 97% of those pixels (the
//    rest: a triangle edge or a silhouette, where GL covers the pixel centre
//    with another triangle than the ray meets).
TEST(Explain, TermsAddUpAndPredictTheImageOnRandomScenes) {
  int checked = 0, predicted = 0, within_1 = 0, worst = 0;
  std::mt19937 rng(1515);
  for (std::uint32_t seed = 1; seed <= 24; ++seed) {
    Scene scene = test::random_scene(seed);
    scene.width = 48;
    scene.height = 40;
    const ShadeModel shade = static_cast<ShadeModel>(seed % 3);
    for (Object& object : scene.objects) object.shade_model = shade;
    Scene gl = scene;
    gl.format = ImageFormat::png;
    const Image image = test::shared_renderer().render(gl);
    const Image reference = render_reference(scene, {.supersample = 1, .threads = 1});
    // Mostly pixels GL drew something at (the objects are small), and two anywhere.
    std::vector<std::pair<int, int>> covered;
    const glm::dvec4 background = glm::clamp(scene.background, 0.0, 1.0);
    for (int y = 0; y < scene.height; ++y)
      for (int x = 0; x < scene.width; ++x)
        for (int c = 0; c < 3; ++c)
          if (image.rgba8[(static_cast<std::size_t>(y) * scene.width + x) * 4 + c] != to_8bit(background[c])) {
            covered.emplace_back(x, y);
            break;
          }
    for (int k = 0; k < 12; ++k) {
      int x = static_cast<int>(rng() % static_cast<unsigned>(scene.width));
      int y = static_cast<int>(rng() % static_cast<unsigned>(scene.height));
      if (k >= 2 && !covered.empty()) std::tie(x, y) = covered[rng() % covered.size()];
      const PixelExplanation e = explain_pixel(scene, x, y);
      const std::size_t at = (static_cast<std::size_t>(y) * scene.width + x) * 4;
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(to_8bit(e.sample.color[c]), reference.rgba8[at + c]) << "seed " << seed << " pixel " << x << "," << y;
      if (!e.sample.hit) continue;
      ++checked;
      const LightingReport& r = e.sample.report;
      ASSERT_LT(glm::length(sum_of_terms(r) - (r.primary + r.secondary)), 1e-12) << "seed " << seed;
      ASSERT_EQ(glm::dvec3(e.sample.lit.primary), glm::clamp(r.primary, 0.0, 1.0));
      ASSERT_EQ(e.sample.lit.secondary, glm::clamp(r.secondary, 0.0, 1.0));
      if (!e.gl) continue;
      ++predicted;
      int difference = 0;
      for (int c = 0; c < 3; ++c)
        difference = std::max(difference, std::abs(to_8bit(e.gl->predicted[c]) - int{image.rgba8[at + c]}));
      worst = std::max(worst, difference);
      within_1 += difference <= 1;
    }
  }
  EXPECT_GT(checked, 60);
  EXPECT_GT(predicted, 50);
  EXPECT_GE(within_1, predicted * 97 / 100) << "of " << predicted << " predicted pixels, worst " << worst;
  std::printf("explain: %d pixels hit, %d predicted, %d within 1 level, worst %d\n", checked, predicted, within_1,
              worst);
}

}  // namespace
}  // namespace glint
