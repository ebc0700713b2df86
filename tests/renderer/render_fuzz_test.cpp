// Both renderers on mutated scenes (tests/api/mutations.h) that the
// validator accepts: whatever passes validation renders without a crash or a
// GL error, as an image of the size asked, with no NaN or Inf in the float
// (EXR) output of either renderer, and the same PNG bytes twice. Limits keep
// each render small (64 x 64 pixels, 100 000 triangles) so that many run.
// It found an EXR background of 1e300 (now out_of_range) and point lights at
// 1e300 (NaN in the reference, 212 levels off in GL; now the extremes rows
// point_at_1e300 and point_beyond_double_w_1e-300).
#include <gtest/gtest.h>

#include <cmath>

#include "renderer/image_io.h"
#include "renderer/reference_renderer.h"
#include "tests/api/mutations.h"
#include "tests/renderer/shared_renderer.h"

namespace glint {
namespace {

bool all_finite(const Image& image) {
  for (float value : image.rgba32f)
    if (!std::isfinite(value)) return false;
  return true;
}

TEST(RenderFuzz, WhatValidatesRendersFiniteAndTheSameTwice) {
  Limits limits;
  limits.max_pixels = 64 * 64;
  limits.max_triangles = 100'000;
  const std::vector<nlohmann::json> bases = test::mutation_bases();
  constexpr int kSeeds = 3000;
  int rendered = 0;
  for (std::uint32_t seed = 1; seed <= kSeeds; ++seed) {
    test::Mutator mutator(seed);
    nlohmann::json document = test::small_mutated_scene(bases, seed, mutator);
    if (document.is_object()) document["format"] = "exr";  // validated for the EXR drawn below
    const ParseResult parsed = parse_scene(document, limits);
    if (!parsed.ok()) continue;
    SCOPED_TRACE("seed " + std::to_string(seed) + ": " + document.dump().substr(0, 400));
    ++rendered;
    Scene scene = *parsed.scene;  // EXR, and PNG for the bytes
    scene.format = ImageFormat::png;
    const std::vector<std::uint8_t> first = encode_image(test::shared_renderer().render(scene));
    EXPECT_EQ(encode_image(test::shared_renderer().render(scene)), first);
    scene.format = ImageFormat::exr;
    const Image gl = test::shared_renderer().render(scene);
    EXPECT_EQ(gl.rgba32f.size(), static_cast<std::size_t>(scene.width) * scene.height * 4);
    EXPECT_TRUE(all_finite(gl)) << "GL";
    const Image reference = render_reference(scene, {.supersample = 1});
    EXPECT_EQ(reference.rgba32f.size(), gl.rgba32f.size());
    EXPECT_TRUE(all_finite(reference)) << "reference";
    if (HasFailure()) return;  // one seed's report is enough
  }
  std::printf("[ fuzz     ] %d mutated scenes, %d accepted and rendered by both\n", kSeeds, rendered);
  EXPECT_GT(rendered, 900);  // the test tests something (measured: 1219 of 3000)
}

}  // namespace
}  // namespace glint
