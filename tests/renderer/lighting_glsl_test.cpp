// The GLSL lighting path against the double-precision CPU evaluation of the
// same equation (api/lighting.h), on thousands of random cases: random
// normals (any length, any direction), light sets (0-8 lights of every kind),
// materials and light models, evaluated per vertex (flat) and per fragment
// (phong), rendered into a float (EXR) target and read back unquantized.
//
// Set-up: an orthographic camera at the origin looking down -z, so eye space
// is object space and every pixel centre has a known eye position. Each case
// is one small triangle inside its own pixel with one normal on all three
// vertices; flat shading takes the colour lit at the last vertex, phong lights
// the pixel centre.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "api/lighting.h"
#include "renderer/renderer.h"

namespace glint {
namespace {

constexpr int kGrid = 16;  // cases per image: kGrid x kGrid pixels
constexpr double kPixel = 2.0 / kGrid;

// Deterministic on every machine: uniform reals from the raw 64-bit stream
// (std::uniform_real_distribution's algorithm is implementation-defined).
struct Random {
  std::mt19937_64 engine;
  explicit Random(std::uint64_t seed) : engine(seed) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * (engine() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return uniform(0, 1) < p; }
  glm::dvec3 direction() {
    for (;;) {
      glm::dvec3 v(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1));
      double len = glm::length(v);
      if (len > 0.1 && len <= 1) return v / len;
    }
  }
  Color color(double lo, double hi) { return {uniform(lo, hi), uniform(lo, hi), uniform(lo, hi), uniform(0, 1)}; }
};

Light random_light(Random& rng, int index) {
  Light light = default_light(index);
  const double kind = rng.uniform(0, 3);
  if (kind < 1) {
    light.position = glm::dvec4(rng.direction(), 0);  // directional
  } else {
    // A point (w != 0, not always 1) around the scene, in front of and behind it.
    const double w = rng.chance(0.5) ? 1.0 : rng.uniform(0.25, 4);
    light.position = glm::dvec4(glm::dvec3(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-6, 3)) * w, w);
    if (rng.chance(0.5)) {
      light.constant_attenuation = rng.uniform(0.2, 2);
      light.linear_attenuation = rng.uniform(0, 0.5);
      light.quadratic_attenuation = rng.uniform(0, 0.3);
    }
    if (kind >= 2) {  // spot, aimed roughly at the scene
      const glm::dvec3 at(rng.uniform(-1, 1), rng.uniform(-1, 1), -3);
      light.spot_direction = at - glm::dvec3(light.position) / light.position.w + rng.direction() * 0.3;
      light.spot_cutoff_deg = rng.uniform(5, 90);
      light.spot_exponent = rng.chance(0.2) ? 0 : rng.uniform(0, 128);
    }
  }
  light.ambient = rng.color(-0.1, 0.4);
  light.diffuse = rng.color(-0.2, 1.5);
  light.specular = rng.color(-0.2, 1.5);
  light.space = rng.chance(0.5) ? LightSpace::world : LightSpace::eye;
  light.enabled = rng.chance(0.9);
  return light;
}

Material random_material(Random& rng) {
  Material m;
  m.ambient = rng.color(0, 1);
  m.diffuse = rng.color(0, 1);
  m.specular = rng.color(0, 1);
  m.emission = rng.color(0, 0.3);
  m.shininess = rng.chance(0.15) ? 0 : rng.uniform(0, 128);
  return m;
}

struct Case {
  glm::dvec3 normal;     // object = eye space, any length
  glm::dvec3 lit_flat;   // where flat shading lights (the provoking vertex)
  glm::dvec3 lit_phong;  // where phong lights (the pixel centre)
  bool back = false;     // wound clockwise: a back face
};

// A triangle inside pixel (i, j) at depth z; CCW for a front face. Its last
// vertex (the provoking one) is returned in lit_flat.
Object case_object(const Case& c, int i, int j, double z, const Material& front, const Material& back) {
  const double x = -1 + (i + 0.5) * kPixel, y = 1 - (j + 0.5) * kPixel, r = 0.4 * kPixel;
  glm::dvec3 v[3] = {{x - r, y - r, z}, {x + r, y - r, z}, {x, y + r, z}};
  if (c.back) std::swap(v[1], v[2]);
  Object object;
  object.shape.kind = ShapeKind::mesh;
  for (const glm::dvec3& p : v) {
    object.shape.positions.insert(object.shape.positions.end(), {p.x, p.y, p.z});
    object.shape.normals.insert(object.shape.normals.end(), {c.normal.x, c.normal.y, c.normal.z});
  }
  object.material = front;
  object.back_material = back;
  return object;
}

// A case is near a discontinuity of the equation when float rounding may put
// it on the other side: the specular gate (n.L = 0) or a spot's edge (c =
// cos cutoff). Those are compared with a tolerance of their own elsewhere
// (the conformance test), not here.
bool near_edge(const std::vector<EyeLight>& lights, const glm::dvec3& position, glm::dvec3 n) {
  constexpr double kMargin = 1e-4;
  n = glm::normalize(n);
  for (const EyeLight& light : lights) {
    glm::dvec3 l = light.positional ? glm::normalize(light.position - position) : light.direction;
    if (std::abs(glm::dot(n, l)) < kMargin) return true;
    if (light.spot && std::abs(glm::dot(-l, light.spot_direction) - light.spot_cos_cutoff) < kMargin) return true;
  }
  return false;
}

struct Measured {
  double max_error = 0;
  double sum_error = 0;
  long compared = 0, skipped = 0;
};

void run_batch(Renderer& renderer, std::uint64_t seed, ShadeModel shade, Measured& out) {
  Random rng(seed);
  Scene scene;
  scene.width = scene.height = kGrid;
  scene.format = ImageFormat::exr;
  scene.background = {0, 0, 0, 0};
  scene.camera.eye = {0, 0, 0};
  scene.camera.center = {0, 0, -1};
  scene.camera.projection = Projection::ortho;
  scene.camera.near_plane = 0.5;
  scene.camera.far_plane = 10;
  scene.light_model.ambient = rng.color(0, 0.4);
  scene.light_model.local_viewer = rng.chance(0.5);
  scene.light_model.two_side = rng.chance(0.5);
  scene.light_model.color_control = rng.chance(0.5) ? ColorControl::separate_specular : ColorControl::single;
  scene.light_model.specular_term = rng.chance(0.3) ? SpecularTerm::reflection : SpecularTerm::half_vector;
  scene.lights.clear();
  const int light_count = static_cast<int>(rng.uniform(0, 9));
  for (int i = 0; i < light_count; ++i) scene.lights.push_back(random_light(rng, i));
  scene.shade_model = shade;

  std::vector<Case> cases;
  for (int j = 0; j < kGrid; ++j) {
    for (int i = 0; i < kGrid; ++i) {
      Case c;
      c.normal = rng.direction() * (rng.chance(0.3) ? rng.uniform(0.01, 100) : 1.0);
      c.back = scene.light_model.two_side && rng.chance(0.5);
      const double z = rng.uniform(-5, -1);
      Object object = case_object(c, i, j, z, random_material(rng), random_material(rng));
      object.shade_model = shade;
      const auto& p = object.shape.positions;
      c.lit_flat = {p[6], p[7], p[8]};
      c.lit_phong = {-1 + (i + 0.5) * kPixel, 1 - (j + 0.5) * kPixel, z};
      scene.objects.push_back(std::move(object));
      cases.push_back(c);
    }
  }
  const Image image = renderer.render(scene);
  ASSERT_EQ(image.rgba32f.size(), std::size_t(kGrid * kGrid * 4));
  const std::vector<EyeLight> lights = eye_lights(scene);
  for (int k = 0; k < kGrid * kGrid; ++k) {
    const Case& c = cases[k];
    const Object& object = scene.objects[k];
    const glm::dvec3 position = shade == ShadeModel::flat ? c.lit_flat : c.lit_phong;
    const glm::dvec3 n = c.back ? -c.normal : c.normal;
    if (near_edge(lights, position, n)) {
      ++out.skipped;
      continue;
    }
    const glm::dvec4 expected =
        light_point(scene.light_model, lights, c.back ? object.back_material : object.material, position, n).sum();
    for (int ch = 0; ch < 4; ++ch) {
      const double error = std::abs(image.rgba32f[k * 4 + ch] - expected[ch]);
      if (error > out.max_error) out.max_error = error;
      out.sum_error += error;
    }
    ++out.compared;
  }
}

class LightingGlsl : public ::testing::TestWithParam<ShadeModel> {};

// Measured on llvmpipe (Mesa 22.3.6, LLVM 15): max 1.1e-5 per vertex and
// 1.0e-5 per fragment over 12,789 and 12,790 cases, mean 4e-8 (the printed
// "[ measured ]" line; 10-11 cases near a discontinuity skipped). The bound, 2e-4, is a
// twentieth of one 8-bit level: float32 arithmetic with pow up to exponent
// 128 amplifies a relative error of 6e-8 by up to ~128, and the driver's pow
// (exp2/log2) adds its own; anything past it is a real difference.
constexpr double kTolerance = 2e-4;

TEST_P(LightingGlsl, MatchesDoublePrecisionEquationOnRandomCases) {
  Renderer renderer;
  Measured measured;
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    run_batch(renderer, seed * 7919, GetParam(), measured);
    if (HasFatalFailure()) return;
  }
  std::printf("[ measured ] %s: %ld cases, %ld near a discontinuity skipped, max |error| %.3g, mean %.3g\n",
              GetParam() == ShadeModel::flat ? "per vertex (flat)" : "per fragment (phong)", measured.compared,
              measured.skipped, measured.max_error, measured.sum_error / (4.0 * measured.compared));
  EXPECT_GT(measured.compared, 12000);
  EXPECT_LT(measured.max_error, kTolerance);
}

INSTANTIATE_TEST_SUITE_P(ShadeModels, LightingGlsl, ::testing::Values(ShadeModel::flat, ShadeModel::phong),
                         [](const auto& info) { return info.param == ShadeModel::flat ? "Flat" : "Phong"; });

}  // namespace
}  // namespace glint
