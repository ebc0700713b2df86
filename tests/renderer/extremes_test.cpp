// Numerical stability at the extremes (issue 5, item 5): one table row per
// edge case. For each, the GL path renders the scene in EXR (float) and
//   1. no channel of any pixel is NaN or Inf (the Image and the decoded EXR);
//   2. agrees with the exact reference renderer (renderer/reference_renderer.h,
//      one sample per pixel, where GL samples) within the row's tolerance, in
//      8-bit levels, over the pixels whose 3x3 neighbourhood is covered in
//      both images and has no jump of more than kEdgeJump levels in the
//      reference (silhouettes, creases and hard spot edges differ by design,
//      as in reference_test.cpp) -- or the row says why it is not compared;
//   3. a second render gives the same EXR bytes.
//
// Robustness fixes found by this suite (before -> after: max / mean error in
// 8-bit levels against the reference over the compared pixels; GL phong,
// Mesa llvmpipe, 64 x 64):
//   - mesh normals of length 1e30 and 1e-30: float32 length() squares the
//     components, 1e60 overflows to Inf and 1e-60 flushes to 0, so
//     safe_normalize() returned zero and the surface was lit by ambient only.
//     lighting.glsl's safe_length() now divides by the largest component
//     first when length() is outside [1e-18, 1e18] (unchanged inside).
//       mesh_huge_normals_1e30:  244.8 / 61.86  ->  0.000 / 0.000
//       mesh_tiny_normals_1e-30: 244.8 / 61.86  ->  0.000 / 0.000
//   - a positional light with w = 1e-30: eye_lights() divides by w in double
//     and the point, ~1e30, is finite in float, but length(to_light)
//     overflowed to Inf, to_light / Inf = 0 and the light lit nothing.
//     light_point() now takes d from safe_length().
//       w_1e-30:                 244.8 / 84.64  ->  0.174 / 0.0162 (as w = 0)
//   - a point light at (1, 2, 3) x 1e300 (found by render_fuzz_test.cpp):
//     NaN in the reference (|to_light|^2 overflowed double; 0 x inf in the
//     attenuation) and 211.8 / 91.20 levels off in GL (the position was Inf
//     as a float). Now lengths in double are taken rescaled (api/scene.h),
//     a zero attenuation coefficient adds nothing (GL's 0 x inf = 0), and GL
//     draws a light beyond 1e30 at 1e30 in its direction: 0.174 / 0.0162.
// Every other row agreed before and after (max <= 0.2 levels but 4096 x 1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "renderer/image_io.h"
#include "renderer/reference_renderer.h"
#include "renderer/renderer.h"
#include "tests/renderer/shared_renderer.h"
#include "tests/renderer/scene_builders.h"

namespace glint {
namespace {

using namespace glint::test::build;

constexpr int kEdgeJump = 32;  // levels: a jump in the reference's 3x3 neighbourhood is an edge

using test::shared_renderer;

// ---------------------------------------------------------------- scenes

constexpr int kExtremeSize = 64;

Scene phong_scene(int width = kExtremeSize, int height = kExtremeSize) {
  Scene s = base_scene(ShadeModel::phong);
  s.width = width;
  s.height = height;
  s.format = ImageFormat::exr;
  s.background = {0, 0, 0, 0};  // alpha is coverage
  return s;
}

Material plain(double shininess = 32) { return shiny(rgb(0.2, 0.4, 0.8), gray(1), shininess); }

Scene sphere_under(std::vector<Light> lights, Material m = plain(),
                   std::vector<TransformStep> transform = {}) {
  Scene s = phong_scene();
  s.objects.push_back(object(sphere(128, 64), std::move(transform), m, ShadeModel::phong));
  s.lights = std::move(lights);
  return s;
}

Light white_point(glm::dvec3 at) { return point(at, gray(1), gray(1)); }

// The sphere under a white light at homogeneous (xyz, w): the far-light rows.
Scene sphere_under_homogeneous(glm::dvec3 xyz, double w) {
  Light l = white_point(xyz);
  l.position.w = w;
  return sphere_under({l});
}

// A 4 x 4 square seen from above-front, under one spotlight pointing down at it.
Scene spot_on_square(double cutoff_deg, double exponent) {
  Scene s = phong_scene();
  s.objects.push_back(
      object(square(16, 16), centred_square(4), plain(20), ShadeModel::phong));
  s.lights = {spot({0.3, 0.2, 1.5}, {0, 0, -1}, cutoff_deg, exponent, gray(1))};
  s.camera.eye = {0, -3, 4};
  return s;
}

// A mesh: a grid of n x n quads over [-1,1]^2 bulged into a dome, with the
// exact dome normal at every vertex times `normal_length` (0: zero normals).
Shape dome_mesh(int n, double normal_length) {
  Shape s = shape(ShapeKind::mesh);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = -1 + 2.0 * i / n, y = -1 + 2.0 * j / n;
      const double z = 0.5 * (2 - x * x - y * y);  // grad: (-x, -y)
      const glm::dvec3 normal = glm::normalize(glm::dvec3(x, y, 1)) * normal_length;
      s.positions.insert(s.positions.end(), {x, y, z});
      s.normals.insert(s.normals.end(), {normal.x, normal.y, normal.z});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      s.indices.insert(s.indices.end(), {a, b, d, a, d, c});
    }
  return s;
}

Scene dome_under_light(Shape mesh) {
  Scene s = phong_scene();
  s.objects.push_back(object(std::move(mesh), {rotate(-20, 1, 0, 0)}, plain(), ShadeModel::phong));
  s.lights = {white_point({2, 3, 4})};
  s.camera.eye = {0, 0, 4.5};
  return s;
}

// A mesh of good triangles with degenerate ones among them: a repeated
// vertex, three collinear vertices, all three the same point; without
// normals (computed from the faces) and drawn together.
Scene degenerate_triangles() {
  Shape s = shape(ShapeKind::mesh);
  const auto push = [&s](glm::dvec3 p) { s.positions.insert(s.positions.end(), {p.x, p.y, p.z}); };
  for (const glm::dvec3 p : {glm::dvec3(-1, -1, 0), {1, -1, 0}, {1, 1, 0},       // good
                             {-1, -1, 0}, {1, 1, 0}, {-1, 1, 0},                   // good
                             {0, 0, 0}, {0, 0, 0}, {0.5, 0.5, 0},                 // repeated vertex
                             {-1, 0, 0}, {0, 0, 0}, {1, 0, 0},                    // collinear
                             {0.2, 0.3, 0}, {0.2, 0.3, 0}, {0.2, 0.3, 0}})        // a point
    push(p);
  Scene scene = phong_scene();
  scene.objects.push_back(object(std::move(s), {rotate(-30, 1, 0, 0)}, plain(), ShadeModel::phong));
  scene.lights = {white_point({1, 2, 3})};
  scene.camera.eye = {0, 0, 3.5};
  return scene;
}

// ---------------------------------------------------------------- the table

struct Case {
  const char* name;
  std::function<Scene()> build;
  int tolerance;     // max 8-bit levels over the compared pixels
  const char* why;   // the reason for the tolerance
  int min_compared;  // pixels that must be compared (a test of something)
  bool skip_centre = false;  // the centre pixel is a singularity (see its row)
};

std::vector<Case> cases() {
  return {
      {"shininess_0", [] { return sphere_under({white_point({2, 3, 4})}, plain(0)); }, 1,
       "pow(0,0): the specular gate and power() give (n.h)^0 = 1 on the lit side only", 200},
      {"shininess_128", [] { return sphere_under({white_point({2, 3, 4})}, plain(128)); }, 1,
       "the tight highlight: float rounding of n.h^128 only", 200},
      {"spot_exponent_0", [] { return spot_on_square(35, 0); }, 1,
       "a uniform cone; its hard rim is an edge", 200},
      {"spot_exponent_128", [] { return spot_on_square(35, 128); }, 1, "float c^128 only", 200},
      {"spot_cutoff_0", [] { return spot_on_square(0, 0); }, 0,
       "cos(0) = 1: only the exact axis is lit, so nothing but ambient", 200},
      {"spot_cutoff_90", [] { return spot_on_square(90, 4); }, 1,
       "a half space: the whole square below the light is inside", 200},
      {"spot_cutoff_180", [] { return spot_on_square(180, 0); }, 1, "no spot at all", 200},
      {"light_on_surface_d0",
       [] {
         // The light exactly on the sphere's pole facing the camera, at the
         // centre pixel of an odd-sized image: d = 0 there, tiny around it.
         Scene s = sphere_under({white_point({0, 0, 1})});
         s.width = s.height = kExtremeSize + 1;
         return s;
       },
       2,
       "d = 0 leaves VP undefined (GL 2.1 §2.14.1): at the exact pole the "
       "reference lights from the normal, GL's interpolated float position is "
       "~1e-7 off the pole and its VP there is rounding noise, so the centre "
       "pixel is only checked finite and deterministic; around it d is tiny",
       500, true},
      {"light_1e6_quadratic",
       [] {
         // k2 = 1 at d ~ 1e6: factor ~1e-12, so a light of 5e11 lights it.
         Light l = attenuated(point({0, 0, 1e6}, gray(5e11), gray(5e11)), 1, 0, 1);
         return sphere_under({l});
       },
       1, "d^2 = 1e12 is far from float's range; the direction is exact to 1e-7", 200},
      {"w_0_directional", [] { return sphere_under({directional({1, 2, 3}, gray(1), gray(1))}); },
       1, "the directional baseline for the tiny w rows", 200},
      {"w_1e-8", [] { return sphere_under_homogeneous({1, 2, 3}, 1e-8); }, 1, "a point at ~1e8: like the directional light", 200},
      {"w_1e-30", [] { return sphere_under_homogeneous({1, 2, 3}, 1e-30); }, 1, "a point at ~1e30, finite in float; |to_light|^2 is not (fixed)", 200},
      {"point_at_1e300",
       [] {
         // A point light at (1, 2, 3) x 1e300 with no attenuation: the
         // directional baseline again. |to_light|^2 overflows double
         // (fixed: the length is taken rescaled), and 0 x inf in the
         // attenuation is GL's 0 (§2.1.1), not NaN (fixed).
         return sphere_under({white_point({1e300, 2e300, 3e300})});
       },
       1,
       "like the directional light (found by tests/renderer/render_fuzz_test.cpp); "
       "GL draws a light beyond 1e30 at 1e30 in its direction, float's range",
       200},
      {"point_at_1e300_linear_1e-300",
       [] {
         // Attenuated at its true distance, |(1, 2, 3)| x 1e300: a factor of
         // 1 / (1 + 3.74) = 0.21. GL works it out in double when it moves the
         // light to 1e30 (at 1e30 it would be 1 / (1 + 3.7e-270) = 1).
         return sphere_under({attenuated(white_point({1e300, 2e300, 3e300}), 1, 1e-300, 0)});
       },
       1, "the directional light at 0.21 of its strength", 200},
      {"point_beyond_double_w_1e-300",
       [] {
         // (1, 2, 3) x 1e10 / 1e-300 is beyond double: eye_lights puts it at
         // 1e300 in its direction, GL at 1e30; still the directional light.
         return sphere_under_homogeneous({1e10, 2e10, 3e10}, 1e-300);
       },
       1, "like the directional light: the position overflows double (fixed)", 200},
      {"mesh_zero_normals", [] { return dome_under_light(dome_mesh(24, 0)); }, 0,
       "a zero normal lights nothing but ambient, in both", 200},
      {"mesh_huge_normals_1e30", [] { return dome_under_light(dome_mesh(24, 1e30)); }, 1,
       "length() of 1e30 overflows in float (fixed)", 200},
      {"mesh_tiny_normals_1e-30", [] { return dome_under_light(dome_mesh(24, 1e-30)); }, 1,
       "length() of 1e-30 underflows to 0 in float (fixed)", 200},
      {"mesh_non_unit_normals_7", [] { return dome_under_light(dome_mesh(24, 7)); }, 1,
       "normalized per fragment as GL_NORMALIZE", 200},
      {"degenerate_triangles", degenerate_triangles, 1,
       "zero-area triangles draw nothing and get no normal", 200},
      {"scale_1e-3",
       [] {
         return sphere_under({white_point({2, 3, 4})}, plain(),
                             {rotate(40, 1, 0, 0), scale(1, 1, 1e-3)});
       },
       2, "a flattened ellipsoid: the normal matrix scales z by 1e3", 300},
      {"scale_1e3",
       [] {
         // A sphere of radius 1e-3 (float vertices ~1e-3) scaled up by 1e3
         // and 300: normal-matrix entries ~1e-3.
         Scene s = sphere_under({white_point({2, 3, 4})}, plain(),
                                {rotate(40, 1, 0, 0), scale(1e3, 1e3, 300)});
         s.objects[0].shape.radius = 1e-3;
         return s;
       },
       2, "an ellipsoid from a 1e-3 sphere scaled by 1e3", 300},
      {"colours_above_1_and_negative",
       [] {
         Material m = shiny(rgb(2.5, 1.5, 0.5), gray(3), 16);
         return sphere_under({white_point({2, 3, 4}), point({-3, 0, 2}, rgb(-0.8, -0.2, -2), gray(-1))},
                             m);
       },
       1, "unclamped sums, clamped once at the end in both", 200},
      {"eight_overdriven_lights",
       [] {
         std::vector<Light> lights;
         for (int i = 0; i < 8; ++i) {
           const double a = i * 0.785398;
           lights.push_back(point({3 * std::cos(a), 3 * std::sin(a), 2}, gray(4), gray(4)));
         }
         return sphere_under(lights);
       },
       1, "saturated everywhere lit", 200},
      {"near_1e-5_far_1e5",
       [] {
         Scene s = sphere_under({white_point({2, 3, 4})});
         s.camera.near_plane = 1e-5;
         s.camera.far_plane = 1e5;
         // A square behind the sphere: depth has 1e10:1 to resolve.
         s.objects.push_back(object(square(4, 4), centred_square(6, {translate(0, 0, -1.5)}),
                                    plain(8), ShadeModel::phong));
         return s;
       },
       1, "the depth buffer still separates 1.5 units at distance 5", 200},
      {"image_1x1",
       [] {
         Scene s = sphere_under({white_point({2, 3, 4})});
         s.width = s.height = 1;
         return s;
       },
       1, "one pixel, the sphere's centre", 1},
      {"image_4096x1",
       [] {
         // Ortho, so the one row crosses the sphere's middle at 2.2/4096 per pixel.
         Scene s = sphere_under({white_point({2, 3, 4})});
         s.width = 4096;
         s.height = 1;
         s.camera.projection = Projection::ortho;
         s.camera.left = -1.1, s.camera.right = 1.1;
         s.camera.bottom = -1.1 / 4096, s.camera.top = 1.1 / 4096;
         return s;
       },
       2, "one row across the sphere's middle; its ends graze the silhouette", 100},
  };
}

// ---------------------------------------------------------------- checks

struct Agreement {
  int compared = 0;
  double max_error = 0;   // levels, over compared pixels and RGB
  double mean_error = 0;  // levels
};

float at(const Image& image, int x, int y, int channel) {
  return image.rgba32f[(static_cast<std::size_t>(y) * image.width + x) * 4 + channel];
}

// Compared: the pixel's 3x3 neighbourhood (clipped to the image) is covered
// (alpha 1) in both and spans at most kEdgeJump levels in the reference.
Agreement agreement(const Image& gl, const Image& reference, int skip_x = -1, int skip_y = -1) {
  Agreement out;
  double total = 0;
  const int w = gl.width, h = gl.height;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (x == skip_x && y == skip_y) continue;
      bool covered = true;
      float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
      for (int v = std::max(y - 1, 0); v <= std::min(y + 1, h - 1); ++v)
        for (int u = std::max(x - 1, 0); u <= std::min(x + 1, w - 1); ++u) {
          covered = covered && at(gl, u, v, 3) == 1 && at(reference, u, v, 3) == 1;
          for (int k = 0; k < 3; ++k)
            lo[k] = std::min(lo[k], at(reference, u, v, k)), hi[k] = std::max(hi[k], at(reference, u, v, k));
        }
      bool edge = false;
      for (int k = 0; k < 3; ++k) edge = edge || (hi[k] - lo[k]) * 255 > kEdgeJump;
      if (!covered || edge) continue;
      ++out.compared;
      for (int k = 0; k < 3; ++k) {
        const double e = std::abs(double(at(gl, x, y, k)) - at(reference, x, y, k)) * 255;
        out.max_error = std::max(out.max_error, e);
        total += e;
      }
    }
  out.mean_error = out.compared ? total / (3.0 * out.compared) : 0;
  return out;
}

int non_finite(const std::vector<float>& values) {
  int n = 0;
  for (float v : values) n += std::isfinite(v) ? 0 : 1;
  return n;
}

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class Extremes : public ::testing::TestWithParam<Case> {};

TEST_P(Extremes, FiniteAgreesAndDeterministic) {
  const Case& c = GetParam();
  const Scene scene = c.build();
  ASSERT_EQ(scene.format, ImageFormat::exr);

  const Image gl = shared_renderer().render(scene);
  ASSERT_EQ(gl.rgba32f.size(), static_cast<std::size_t>(scene.width) * scene.height * 4);
  EXPECT_EQ(non_finite(gl.rgba32f), 0) << "NaN or Inf in the GL image";
  const std::vector<std::uint8_t> bytes = encode_image(gl);
  EXPECT_EQ(non_finite(decode_image(bytes).pixels), 0) << "NaN or Inf in the EXR";

  const Image again = shared_renderer().render(scene);
  EXPECT_TRUE(encode_image(again) == bytes) << "a second render gave other bytes";

  const Image reference = render_reference(scene, {.supersample = 1});
  EXPECT_EQ(non_finite(reference.rgba32f), 0) << "NaN or Inf in the reference";
  const Agreement a = agreement(gl, reference, c.skip_centre ? scene.width / 2 : -1,
                                c.skip_centre ? scene.height / 2 : -1);
  std::printf("[ extremes ] %-30s compared %5d  max %7.3f  mean %.4f levels  (%s)\n", c.name,
              a.compared, a.max_error, a.mean_error, c.why);
  EXPECT_GE(a.compared, c.min_compared);
  EXPECT_LE(a.max_error, c.tolerance + 0.5) << c.why;
}

INSTANTIATE_TEST_SUITE_P(EdgeCases, Extremes, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           std::string name = info.param.name;
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace glint
