// Programs: the uber-shader (RendererOptions::uber_shader) draws the same
// images as the specialized programs, from the same source; specialization
// really specializes (the prelude's constants, and the uniforms the GLSL
// compiler found dead); and the caches create nothing on a repeated request.
#include "renderer/programs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "api/parse.h"
#include "api/presets.h"
#include "renderer/renderer.h"
#include "tests/renderer/conformance_scenes.h"
#include "tests/renderer/scene_builders.h"

namespace glint {
namespace {

using namespace test::build;

struct Difference {
  int max_channel = 0;       // in 1/255
  std::size_t channels = 0;  // channels that differ at all
};

Difference compare(const Image& a, const Image& b) {
  Difference d;
  EXPECT_EQ(a.rgba8.size(), b.rgba8.size());
  for (std::size_t i = 0; i < std::min(a.rgba8.size(), b.rgba8.size()); ++i) {
    const int delta = std::abs(int(a.rgba8[i]) - int(b.rgba8[i]));
    d.max_channel = std::max(d.max_channel, delta);
    d.channels += delta != 0;
  }
  return d;
}

Scene preset(const std::string& name) {
  ParseResult parsed = parse_scene(*preset_scene(name));
  EXPECT_TRUE(parsed.ok()) << name << ": "
                           << (parsed.ok() ? "" : to_string(parsed.problems.front()));
  return parsed.scene.value_or(Scene{});
}

Scene with_shade_model(Scene scene, ShadeModel shade) {
  for (Object& object : scene.objects) object.shade_model = shade;
  return scene;
}

// The scenes both builds draw: every preset, the conformance test's
// hand-picked scenes, and random ones (every light kind, local viewer, two
// sides, separate specular) in flat, smooth and phong, some with the
// reflection specular term.
std::vector<std::pair<std::string, Scene>> comparison_scenes() {
  std::vector<std::pair<std::string, Scene>> scenes;
  for (const PresetInfo& info : list_presets())
    scenes.emplace_back("preset " + info.name, preset(info.name));
  for (const test::ConformanceCase& c : test::hand_picked_cases())
    scenes.emplace_back(c.name, c.scene);
  for (std::uint32_t seed = 1; seed <= 15; ++seed) {
    Scene scene = test::random_scene(seed);
    const std::string name = "random " + std::to_string(seed);
    scenes.emplace_back(name + " flat", with_shade_model(scene, ShadeModel::flat));
    scenes.emplace_back(name + " smooth", with_shade_model(scene, ShadeModel::smooth));
    if (seed % 3 == 0) scene.light_model.specular_term = SpecularTerm::reflection;
    scenes.emplace_back(name + " phong", with_shade_model(scene, ShadeModel::phong));
  }
  return scenes;
}

TEST(UberShader, DrawsTheImagesOfTheSpecializedPrograms) {
  Renderer specialized;
  Renderer uber(RendererOptions{.uber_shader = true});
  Difference worst;
  std::string worst_scene;
  std::size_t scenes_differing = 0, channels_differing = 0, channels = 0;
  for (const auto& [name, scene] : comparison_scenes()) {
    const Image a = specialized.render(scene);
    const Image b = uber.render(scene);
    const Difference d = compare(a, b);
    // Measured on llvmpipe (Mesa 22.3.6): identical on every scene (see
    // docs/PERFORMANCE.md); 1/255 allowed for a compiler that contracts
    // the two builds' arithmetic differently.
    EXPECT_LE(d.max_channel, 1) << name << ": " << d.channels << " channels differ";
    if (d.max_channel > worst.max_channel) worst = d, worst_scene = name;
    scenes_differing += d.channels > 0;
    channels_differing += d.channels;
    channels += a.rgba8.size();
  }
  std::printf("uber vs specialized: %zu scenes differ, %zu of %zu channels, worst %d/255 (%s)\n",
              scenes_differing, channels_differing, channels, worst.max_channel,
              worst_scene.empty() ? "none" : worst_scene.c_str());
  EXPECT_EQ(uber.cache_stats().programs, 3u) << "one uber program per shade model";
}

ProgramKey directional_key() {
  Scene scene;  // GL_LIGHT0's default: directional
  scene.objects.emplace_back();
  return make_program_key(scene, scene.objects.front());
}

TEST(Specialization, DirectionalOnlyPreludeHasNoAttenuationOrSpotPaths) {
  const std::string prelude = program_prelude(directional_key());
  for (const char* expected :
       {"#define NUM_LIGHTS 1\n", "#define LIGHT_COUNT 1\n",
        "const bool kPositional[1] = bool[](false);\n", "const bool kSpot[1] = bool[](false);\n",
        "const bool kAttenuated[1] = bool[](false);\n",
        "const bool kHoistedHalf[1] = bool[](true);\n", "#define LOCAL_VIEWER false\n",
        "#define TWO_SIDE false\n", "#define SEPARATE_SPECULAR false\n",
        "#define REFLECTION_TERM false\n", "#define BACK_VARYINGS 0\n"})
    EXPECT_NE(prelude.find(expected), std::string::npos) << expected << "\nin:\n" << prelude;
  EXPECT_EQ(prelude.find("uniform"), std::string::npos) << "no feature is a uniform:\n" << prelude;
}

TEST(Specialization, ShininessZeroIsAKeyBitForTheMaterialsTheDrawUses) {
  Scene scene;
  scene.objects.emplace_back();  // GL's default material: shininess 0
  Object& object = scene.objects.front();
  EXPECT_TRUE(make_program_key(scene, object).shininess_zero);
  EXPECT_NE(program_prelude(make_program_key(scene, object)).find("#define SHININESS_ZERO true\n"),
            std::string::npos);
  object.back_material.shininess = 5;  // unused without two-sided lighting
  EXPECT_TRUE(make_program_key(scene, object).shininess_zero);
  scene.light_model.two_side = true;
  EXPECT_FALSE(make_program_key(scene, object).shininess_zero);
  object.material.shininess = 5;
  scene.light_model.two_side = false;
  EXPECT_FALSE(make_program_key(scene, object).shininess_zero);
}

TEST(Specialization, UberPreludeMakesEveryFeatureAUniform) {
  const std::string prelude = program_prelude(uber_program_key(ShadeModel::smooth));
  for (const char* expected :
       {"#define NUM_LIGHTS 8\n", "#define LIGHT_COUNT u_light_count\n",
        "#define LOCAL_VIEWER u_local_viewer\n", "#define SPOT(i) u_spot[i]\n",
        "#define ATTENUATED(i) u_attenuated[i]\n", "#define HOISTED_HALF(i) u_hoisted_half[i]\n",
        "#define BACK_VARYINGS 1\n"})
    EXPECT_NE(prelude.find(expected), std::string::npos) << expected << "\nin:\n" << prelude;
  EXPECT_EQ(prelude.find("const bool"), std::string::npos) << prelude;
}

// The GLSL compiler drops uniforms that no live code reads: a directional
// light's program has no attenuation or spot uniform left, while a spot
// light with attenuation, and the uber program, have them all.
TEST(Specialization, CompilerRemovesTheCodeTheKeyRulesOut) {
  Renderer renderer;  // a current core-profile context
  ProgramCache cache;
  ProgramKey shiny_directional = directional_key();
  shiny_directional.shininess_zero = false;  // a material with a highlight
  const UniformLocations directional = cache.get(shiny_directional).uniforms;
  EXPECT_EQ(directional.light_attenuation, -1);
  EXPECT_EQ(directional.spot_direction, -1);
  EXPECT_EQ(directional.spot_cos_cutoff, -1);
  EXPECT_EQ(directional.spot_exponent, -1);
  EXPECT_GE(directional.half_vector, 0) << "the hoisted half vector is read";
  EXPECT_EQ(directional.light_count, -1) << "no feature uniforms";
  EXPECT_EQ(cache.get(directional_key()).uniforms.half_vector, -1)
      << "shininess 0 everywhere: no half vector at all";

  Scene scene;
  scene.lights = {attenuated(spot({0, 0, 3}, {0, 0, -1}, 30, 2, gray(1)), 1, 0.1, 0)};
  scene.objects.emplace_back();
  ProgramKey spot_key = make_program_key(scene, scene.objects.front());
  ASSERT_EQ(spot_key.spot_mask, 1);
  const UniformLocations spot_light = cache.get(spot_key).uniforms;
  EXPECT_GE(spot_light.light_attenuation, 0);
  EXPECT_GE(spot_light.spot_cos_cutoff, 0);
  EXPECT_EQ(spot_light.half_vector, -1) << "a point light's half vector is computed per vertex";

  const UniformLocations uber = cache.get(uber_program_key(ShadeModel::smooth)).uniforms;
  for (GLint location :
       {uber.light_attenuation, uber.spot_cos_cutoff, uber.half_vector, uber.light_count,
        uber.local_viewer, uber.two_side, uber.spot, uber.attenuated, uber.hoisted_half})
    EXPECT_GE(location, 0);
  EXPECT_EQ(cache.compilations(), 4u);
}

Scene sphere_scene() {
  Scene scene = base_scene(ShadeModel::smooth);
  scene.lights = {directional({1, 1, 1}, gray(1), gray(1))};
  scene.objects.push_back(
      object(sphere(64, 32), {}, shiny(rgb(0.8, 0.2, 0.2), gray(1), 40), ShadeModel::smooth));
  return scene;
}

TEST(Caches, ARepeatedRequestCreatesNothing) {
  for (bool uber : {false, true}) {
    Renderer renderer(RendererOptions{.uber_shader = uber});
    for (const Scene& scene : {sphere_scene(), preset("teddy-bear"), preset("light-types")}) {
      renderer.render(scene);
      const CacheStats before = renderer.cache_stats();
      renderer.render(scene);
      renderer.render(scene);
      const CacheStats after = renderer.cache_stats();
      EXPECT_EQ(after.program_compilations, before.program_compilations) << "uber " << uber;
      EXPECT_EQ(after.mesh_uploads, before.mesh_uploads) << "uber " << uber;
      EXPECT_EQ(after.framebuffer_creations, before.framebuffer_creations) << "uber " << uber;
    }
  }
}

TEST(Caches, ALightsColourIsAUniformNotAKey) {
  Renderer renderer;
  Scene scene = sphere_scene();
  renderer.render(scene);
  const std::uint64_t compiled = renderer.cache_stats().program_compilations;
  scene.lights[0].diffuse = rgb(0.1, 0.9, 0.3);
  scene.lights[0].specular = rgb(0.5, 0.5, 0);
  scene.objects[0].material.diffuse = rgb(0.3, 0.3, 0.9);
  renderer.render(scene);
  EXPECT_EQ(renderer.cache_stats().program_compilations, compiled) << "the same program";
  scene.lights[0].position.w = 1;  // now a point light: another key
  renderer.render(scene);
  EXPECT_EQ(renderer.cache_stats().program_compilations, compiled + 1);
}

TEST(WarmUp, CompilesEveryPresetsProgramsAndTheCommonKeys) {
  Renderer renderer;
  const WarmUpStats warm = renderer.warm_up();
  std::printf("warm_up: %d scenes, %d programs, %.0f ms\n", warm.scenes, warm.programs,
              warm.elapsed_ms);
  EXPECT_GT(warm.programs, 6);
  const CacheStats after_warm_up = renderer.cache_stats();
  std::vector<Scene> scenes;
  for (const PresetInfo& info : list_presets()) {
    const Scene scene = preset(info.name);
    for (ShadeModel shade : {ShadeModel::flat, ShadeModel::smooth, ShadeModel::phong})
      scenes.push_back(with_shade_model(scene, shade));
  }
  Scene point = Scene{};
  point.lights[0].position = glm::dvec4(-1, 3, 2, 1);
  point.objects.emplace_back();
  scenes.push_back(point);
  for (const Scene& scene : scenes) renderer.render(scene);
  EXPECT_EQ(renderer.cache_stats().program_compilations, after_warm_up.program_compilations);
  EXPECT_EQ(renderer.cache_stats().mesh_uploads, after_warm_up.mesh_uploads)
      << "preset meshes uploaded";
}

}  // namespace
}  // namespace glint
