// "terms" in the images (issue 15): the five disjoint terms' images add up
// to the full image where nothing clamps, in every shade model, on the GL
// path and the reference renderer; listing every term changes no byte.
//
// Tolerances: in EXR (float32) the five images' sum differs from the full
// image only by float rounding of the same operations in another order:
// 1e-5. In 8-bit PNG each image is rounded on its own: five roundings of at
// most half a level each, against the full image's one, can differ by at
// most 3 levels.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "api/terms.h"
#include "renderer/reference_renderer.h"
#include "tests/renderer/scene_builders.h"
#include "tests/renderer/shared_renderer.h"

namespace glint {
namespace {

using namespace test::build;

constexpr const char* kDisjoint[] = {"emission", "globalAmbient", "ambient", "diffuse", "specular"};

// Small positive colours everywhere: no sum reaches 1, nothing clamps.
Scene dim_scene(ShadeModel shade, bool separate_specular, bool two_side) {
  Scene s = base_scene(shade);
  s.width = 64;
  s.height = 48;
  s.light_model.ambient = rgb(0.1, 0.08, 0.05);
  s.light_model.two_side = two_side;
  s.light_model.local_viewer = two_side;
  s.light_model.color_control = separate_specular ? ColorControl::separate_specular : ColorControl::single;
  s.lights.push_back(directional({1, 2, 3}, rgb(0.3, 0.25, 0.2), gray(0.2), gray(0.1)));
  s.lights.push_back(attenuated(point({-2, 1, 2}, rgb(0.1, 0.2, 0.3), gray(0.25), gray(0.05)), 1, 0.1, 0.02));
  s.lights.push_back(spot({0, 3, 3}, {0, -1, -1}, 40, 4, gray(0.2)));
  const Material m = material(rgb(0.3, 0.3, 0.4), rgb(0.4, 0.3, 0.3), gray(0.5), 20, rgb(0.05, 0.02, 0));
  s.objects.push_back(object(sphere(24, 12, 0.8), {translate(-0.9, 0, 0)}, m, shade));
  s.objects.push_back(object(shape(ShapeKind::torus), {translate(0.9, 0.2, 0), rotate(60, 1, 0, 0)}, m, shade));
  s.objects.push_back(object(shape(ShapeKind::cube), {translate(0, -0.9, 0), scale(0.6)}, m, shade));
  return s;
}

Scene with(Scene scene, std::vector<std::string> terms, ImageFormat format) {
  scene.terms = std::move(terms);
  scene.format = format;
  return scene;
}

struct SumError {
  double max = 0;
  double full_max = 0;  // the brightest channel of the full image (must stay below 1: no clamp)
};

SumError sum_error(const Scene& scene, ImageFormat format, const std::function<Image(const Scene&)>& render) {
  const Image full = render(with(scene, {}, format));
  std::vector<double> sum(static_cast<std::size_t>(full.width) * full.height * 4, 0.0);
  for (const char* term : kDisjoint) {
    const Image part = render(with(scene, {term}, format));
    for (std::size_t i = 0; i < sum.size(); ++i)
      sum[i] += format == ImageFormat::exr ? part.rgba32f[i] : part.rgba8[i];
  }
  SumError error;
  for (std::size_t i = 0; i < sum.size(); ++i) {
    if (i % 4 == 3) continue;  // alpha: each image has the material's
    const double whole = format == ImageFormat::exr ? full.rgba32f[i] : full.rgba8[i];
    error.max = std::max(error.max, std::abs(sum[i] - whole));
    error.full_max = std::max(error.full_max, format == ImageFormat::exr ? whole : whole / 255);
  }
  return error;
}

Image gl_render(const Scene& scene) { return test::shared_renderer().render(scene); }

TEST(TermsRender, DisjointTermImagesAddUpToTheFullImageOnGl) {
  for (ShadeModel shade : {ShadeModel::flat, ShadeModel::smooth, ShadeModel::phong})
    for (bool separate : {false, true})
      for (bool two_side : {false, true}) {
        const Scene scene = dim_scene(shade, separate, two_side);
        const SumError exr = sum_error(scene, ImageFormat::exr, gl_render);
        EXPECT_LT(exr.full_max, 1.0) << "the test scene clamps";
        EXPECT_GT(exr.full_max, 0.2) << "the test scene is black";
        EXPECT_LE(exr.max, 1e-5) << "shade " << static_cast<int>(shade) << " separate " << separate;
        const SumError png = sum_error(scene, ImageFormat::png, gl_render);
        EXPECT_LE(png.max, 3) << "shade " << static_cast<int>(shade) << " separate " << separate;
        std::printf("terms: shade %d separate %d twoSide %d: EXR max %.3g, PNG max %g levels\n",
                    static_cast<int>(shade), separate, two_side, exr.max, png.max);
      }
}

TEST(TermsRender, DisjointTermImagesAddUpOnTheReferenceRenderer) {
  Scene scene = dim_scene(ShadeModel::phong, true, true);
  scene.width = 24;
  scene.height = 18;
  scene.renderer = RendererKind::reference;
  const SumError exr = sum_error(scene, ImageFormat::exr, gl_render);
  EXPECT_LT(exr.full_max, 1.0);
  EXPECT_LE(exr.max, 1e-6);  // double, averaged, then stored as float
}

// Each light's image plus emission and global ambient: the full image too.
TEST(TermsRender, LightImagesAddUpToTheFullImage) {
  const Scene scene = dim_scene(ShadeModel::smooth, false, false);
  const Image full = gl_render(with(scene, {}, ImageFormat::exr));
  std::vector<double> sum(full.rgba32f.size(), 0.0);
  for (std::vector<std::string> terms : {std::vector<std::string>{"emission", "globalAmbient"},
                                         {"light:0"}, {"light:1"}, {"light:2"}}) {
    const Image part = gl_render(with(scene, terms, ImageFormat::exr));
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += part.rgba32f[i];
  }
  double max = 0;
  for (std::size_t i = 0; i < sum.size(); ++i)
    if (i % 4 != 3) max = std::max(max, std::abs(sum[i] - full.rgba32f[i]));
  EXPECT_LE(max, 1e-5);
}

TEST(TermsRender, EveryTermListedIsTheFullImageByteForByte) {
  for (ShadeModel shade : {ShadeModel::flat, ShadeModel::smooth, ShadeModel::phong}) {
    const Scene scene = dim_scene(shade, false, true);
    const Image full = gl_render(with(scene, {}, ImageFormat::png));
    const Image all = gl_render(with(scene, {"emission", "globalAmbient", "ambient", "diffuse", "specular"},
                                     ImageFormat::png));
    EXPECT_EQ(full.rgba8, all.rgba8);
    // And a single term is not the full image (the selection does something).
    EXPECT_NE(full.rgba8, gl_render(with(scene, {"specular"}, ImageFormat::png)).rgba8);
  }
}

// A term image clamps its own sum, as the full image does: a light brighter
// than 1 alone saturates its diffuse image.
TEST(TermsRender, ATermImageIsClampedAfterItsOwnSum) {
  Scene scene = dim_scene(ShadeModel::phong, false, false);
  for (Light& light : scene.lights) light.diffuse = gray(40);
  const Image diffuse = gl_render(with(scene, {"diffuse"}, ImageFormat::exr));
  const float brightest = *std::max_element(diffuse.rgba32f.begin(), diffuse.rgba32f.end());
  EXPECT_EQ(brightest, 1.0f);
}

}  // namespace
}  // namespace glint
