// Phong's normals are renormalized as GL_NORMALIZE does, per vertex
// (docs/LIGHTING.md, "Normals"): each vertex normal is carried to eye space
// by the normal matrix and normalized, the unit normals are interpolated,
// and the result is normalized per fragment. The length of a vertex normal
// (a mesh's non-unit normals, or what a non-uniform scale does to them)
// never weights the interpolation.
//
// The scene: a quad filling an orthographic view, its left vertices' normal
// tilted one way and its right vertices' the other, under one directional
// light with an infinite viewer, so the colour depends on the normal alone
// and the normal on x alone. The expected image is worked out here, per
// pixel centre, in double: n(t) = normalize((1 - t) u_L + t u_R) with u the
// unit eye-space vertex normals and t the pixel centre's place between the
// left and right edges, lit by api/'s light_point(). Both renderers (GL
// phong and the reference) are held to it, and to each other.
//
// Tolerance: at most 1 level in any channel, and a mean under 0.05 levels.
// One level is float32 GLSL (and rasterization at llvmpipe's 1/256-pixel
// grid) against double rounding to opposite sides of a half level, as in
// reference_test.cpp's PhongAtHighTessellation; any real disagreement in the
// interpolated normal shows as 2 or more levels over whole columns.
//
// Measured (Mesa 22.3.6 llvmpipe, 160 x 96; max / mean levels, share of
// pixels off by more than 1 level), GL phong and the reference alike against
// the expected image:
//   before (u_normal_matrix * a_normal interpolated unnormalized; the
//   reference interpolating object-space normals the same way):
//     non-unit normals (4 : 1)            157 / 66.1, 100 %
//     non-uniform scale (1.5, 1, 0.25)     56 / 22.0, 100 %
//     both (lengths 0.3 : 2.5, (0.8, 1.2, 3))  193 / 70.2, 100 %
//     unit normals, no scale (control)      0 / 0.000,  0 %
//   after: 0 / 0.000, 0 % in every case, in both renderers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "api/lighting.h"
#include "renderer/compare.h"
#include "renderer/image_io.h"
#include "renderer/reference_renderer.h"
#include "renderer/renderer.h"
#include "tests/renderer/scene_builders.h"
#include "tests/renderer/shared_renderer.h"

namespace glint {
namespace {

using namespace glint::test::build;
using test::shared_renderer;

constexpr int kWidth = 160, kHeight = 96;
constexpr double kHalfX = 1.25;  // the scaled quad spans eye x in [-kHalfX, kHalfX]

struct NormalsCase {
  const char* name;
  glm::dvec3 left_normal, right_normal;  // object space, any length
  glm::dvec3 scale;                      // the object's only transform step
};

// The view is x in [-1, 1] (y in [-0.6, 0.6]); the quad, scaled, overhangs
// it on every side so every pixel is covered.
Scene quad_scene(const NormalsCase& c) {
  Shape quad = shape(ShapeKind::mesh);
  const double x = kHalfX / c.scale.x, y = 1.0 / c.scale.y;  // past the view after scaling
  quad.positions = {-x, -y, 0, x, -y, 0, x, y, 0, -x, y, 0};
  const glm::dvec3 l = c.left_normal, r = c.right_normal;
  quad.normals = {l.x, l.y, l.z, r.x, r.y, r.z, r.x, r.y, r.z, l.x, l.y, l.z};
  quad.indices = {0, 1, 2, 0, 2, 3};
  Scene s;
  s.width = kWidth;
  s.height = kHeight;
  s.shade_model = ShadeModel::phong;
  s.camera.projection = Projection::ortho;
  s.camera.left = -1, s.camera.right = 1, s.camera.bottom = -0.6, s.camera.top = 0.6;
  Light light = default_light(0);
  light.position = {0.35, 0.25, 1, 0};
  s.lights = {light};
  Object o;
  o.shape = quad;
  o.transform = {scale(c.scale.x, c.scale.y, c.scale.z)};
  o.material = o.back_material = shiny(rgb(0.2, 0.5, 0.9), gray(0.8), 12);
  o.shade_model = ShadeModel::phong;
  s.objects = {o};
  return s;
}

// The contract's image, pixel centre by pixel centre.
Image expected_image(const Scene& scene, const NormalsCase& c) {
  const glm::dmat3 normal_matrix =
      glm::transpose(glm::inverse(glm::dmat3(model_matrix(scene.objects[0].transform))));
  const glm::dvec3 unit_left = glm::normalize(normal_matrix * c.left_normal);
  const glm::dvec3 unit_right = glm::normalize(normal_matrix * c.right_normal);
  const std::vector<EyeLight> lights = eye_lights(scene);
  Image image;
  image.width = kWidth;
  image.height = kHeight;
  image.rgba8.resize(std::size_t{4} * kWidth * kHeight);
  for (int x = 0; x < kWidth; ++x) {
    const double eye_x = -1 + 2 * (x + 0.5) / kWidth;
    const double t = (eye_x + kHalfX) / (2 * kHalfX);
    const glm::dvec3 n = glm::normalize((1 - t) * unit_left + t * unit_right);
    const glm::dvec4 colour = light_point(scene.light_model, lights, scene.objects[0].material,
                                          glm::dvec3(eye_x, 0, -5), n)
                                  .sum();
    for (int y = 0; y < kHeight; ++y)
      for (int k = 0; k < 4; ++k)
        image.rgba8[(std::size_t{4} * (y * kWidth + x)) + k] =
            static_cast<std::uint8_t>(std::lround(std::clamp(colour[k], 0.0, 1.0) * 255));
  }
  return image;
}

ImageComparison compare_rgb(const Image& a, const Image& b) {
  return compare_images(decoded_channels(a, 3), decoded_channels(b, 3));
}

void report(const char* what, const std::string& name, const ImageComparison& m) {
  std::printf("[ normals  ] %-24s %-22s max %3.0f  mean %.3f  >1: %.1f %%\n", name.c_str(), what,
              m.max_error, m.mean_error, 100 * m.fraction_over_1);
}

constexpr double kMaxLevels = 1;
constexpr double kMaxMean = 0.05;

void expect_within(const ImageComparison& m, const std::string& what) {
  EXPECT_LE(m.max_error, kMaxLevels) << what;
  EXPECT_LT(m.mean_error, kMaxMean) << what;
}

const glm::dvec3 kTiltedLeft = glm::normalize(glm::dvec3(-0.95, 0.1, 0.31));
const glm::dvec3 kTiltedRight = glm::normalize(glm::dvec3(0.2, -0.05, 0.98));

const NormalsCase kCases[] = {
    {"non-unit-normals", 4.0 * kTiltedLeft, kTiltedRight, {1, 1, 1}},
    {"non-uniform-scale", kTiltedLeft, kTiltedRight, {1.5, 1, 0.25}},
    {"both", 0.3 * kTiltedLeft, 2.5 * kTiltedRight, {0.8, 1.2, 3}},
    {"unit-uniform-control", kTiltedLeft, kTiltedRight, {1, 1, 1}},
};

TEST(PhongNormals, GlInterpolatesUnitNormalsNotLengths) {
  for (const NormalsCase& c : kCases) {
    const Scene scene = quad_scene(c);
    const ImageComparison m = compare_rgb(shared_renderer().render(scene), expected_image(scene, c));
    report("gl phong vs expected", c.name, m);
    expect_within(m, std::string(c.name) + ": GL phong against the expected image");
  }
}

TEST(PhongNormals, ReferenceInterpolatesUnitNormalsNotLengths) {
  for (const NormalsCase& c : kCases) {
    const Scene scene = quad_scene(c);
    const ImageComparison m =
        compare_rgb(render_reference(scene, {.supersample = 1}), expected_image(scene, c));
    report("reference vs expected", c.name, m);
    expect_within(m, std::string(c.name) + ": the reference against the expected image");
  }
}

// Curved shapes drawn as triangles under non-uniform scales, and a mesh
// whose normals have lengths from 0.2 to 5: GL phong against the reference,
// which interpolates the same triangles' vertex normals in double. Bounds as
// above, over the pixels whose 3x3 neighbourhood both images cover (the two
// renderers' silhouettes are one ulp apart, not a shading matter).
Shape bumpy_mesh(int n) {
  Shape s = shape(ShapeKind::mesh);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = -1 + 2.0 * i / n, y = -1 + 2.0 * j / n;
      const double z = 0.3 * std::sin(2.5 * x) * std::cos(2 * y);
      const glm::dvec3 normal = glm::normalize(glm::dvec3(-0.75 * std::cos(2.5 * x) * std::cos(2 * y),
                                                          0.6 * std::sin(2.5 * x) * std::sin(2 * y), 1));
      const double length = 0.2 + 4.8 * ((i * 7 + j * 13) % 11) / 10.0;  // 0.2 .. 5, scattered
      s.positions.insert(s.positions.end(), {x, y, z});
      s.normals.insert(s.normals.end(), {normal.x * length, normal.y * length, normal.z * length});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const std::uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      s.indices.insert(s.indices.end(), {a, b, d, a, d, c});
    }
  return s;
}

// Into the build tree, for looking at: gl.png, reference.png.
void write_images(const std::string& name, const Image& gl, const Image& reference) {
  const std::filesystem::path dir = std::filesystem::path(GLINT_BINARY_DIR) / "normals-test" / name;
  std::filesystem::create_directories(dir);
  for (const auto& [file, image] : {std::pair{"gl.png", &gl}, std::pair{"reference.png", &reference}}) {
    const std::vector<std::uint8_t> bytes = encode_image(*image);
    std::ofstream(dir / file, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  std::printf("[ normals  ] wrote %s\n", dir.c_str());
}

// Pixels covered in both images with their whole 3x3 neighbourhood.
ImageComparison compare_interior(const Image& a, const Image& b) {
  Image a_in = a, b_in = b;
  const auto covered = [&](int x, int y) {
    for (int v = y - 1; v <= y + 1; ++v)
      for (int u = x - 1; u <= x + 1; ++u) {
        if (u < 0 || v < 0 || u >= a.width || v >= a.height) return false;
        const std::size_t at = (std::size_t{4} * (v * a.width + u)) + 3;
        if (a.rgba8[at] != 255 || b.rgba8[at] != 255) return false;
      }
    return true;
  };
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      if (!covered(x, y))
        for (int k = 0; k < 4; ++k) {
          const std::size_t at = (std::size_t{4} * (y * a.width + x)) + k;
          a_in.rgba8[at] = b_in.rgba8[at] = 0;
        }
  return compare_rgb(a_in, b_in);
}

TEST(PhongNormals, GlAgreesWithReferenceUnderNonUniformScale) {
  struct Case {
    const char* name;
    Shape shape;
    std::vector<TransformStep> transform;
  };
  const Case cases[] = {
      {"bumpy-mesh-lengths-0.2-5", bumpy_mesh(24), {rotate(-35, 1, 0, 0), scale(1.2, 1, 1.6)}},
      {"teapot-scaled-2-0.5-1", shape(ShapeKind::teapot), {rotate(20, 1, 1, 0), scale(2, 0.5, 1)}},
  };
  for (const Case& c : cases) {
    Scene s;
    s.width = s.height = 160;
    s.shade_model = ShadeModel::phong;
    s.background = {0, 0, 0, 0};
    Light light = default_light(0);
    light.position = {-1, 2, 3, 1};
    s.lights = {light};
    Object o;
    o.shape = c.shape;
    o.transform = c.transform;
    o.material = o.back_material = shiny(rgb(0.7, 0.4, 0.3), gray(0.9), 30);
    o.shade_model = ShadeModel::phong;
    s.objects = {o};
    const Image gl = shared_renderer().render(s), reference = render_reference(s, {.supersample = 1});
    const ImageComparison m = compare_interior(gl, reference);
    report("gl phong vs reference", c.name, m);
    if (m.max_error > kMaxLevels) write_images(c.name, gl, reference);
    expect_within(m, std::string(c.name) + ": GL phong against the reference");
  }
}

}  // namespace
}  // namespace glint
