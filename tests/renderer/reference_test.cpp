// The reference renderer (renderer/reference_renderer.h): agreement with the
// GL path's phong mode at high tessellation, analytic probes, determinism,
// every shape kind, and the lesson that flat and smooth shading are farther
// from the truth than per-fragment shading.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "renderer/image_io.h"
#include "renderer/reference_renderer.h"
#include "renderer/renderer.h"
#include "tests/renderer/shared_renderer.h"

namespace glint {
namespace {

using test::shared_renderer;

// ------------------------------------------------------------ scene helpers

TransformStep step(TransformStep::Kind kind, std::array<double, 4> v) {
  TransformStep s;
  s.kind = kind;
  for (std::size_t i = 0; i < v.size(); ++i) s.values[i] = v[i];
  return s;
}
TransformStep translate(double x, double y, double z) {
  return step(TransformStep::Kind::translate, {x, y, z, 0});
}
TransformStep rotate(double angle_deg, double x, double y, double z) {
  return step(TransformStep::Kind::rotate, {angle_deg, x, y, z});
}
TransformStep scale(double x, double y, double z) {
  return step(TransformStep::Kind::scale, {x, y, z, 0});
}

Material shiny(Color color, double specular, double shininess) {
  Material m;
  m.ambient = m.diffuse = color;
  m.specular = {specular, specular, specular, 1};
  m.shininess = shininess;
  return m;
}

Object object(Shape shape, std::vector<TransformStep> transform, const Material& material) {
  Object o;
  o.shape = std::move(shape);
  o.transform = std::move(transform);
  o.material = o.back_material = material;
  return o;
}

Light light_at(glm::dvec4 position, Color color) {
  Light l;
  l.position = position;
  l.diffuse = l.specular = color;
  return l;
}

// Background alpha 0, objects alpha 1: alpha is coverage.
Scene base_scene(int size, ShadeModel shade) {
  Scene s;
  s.width = s.height = size;
  s.shade_model = shade;
  s.background = {0, 0, 0, 0};
  s.lights.clear();
  return s;
}

Scene with_shade(Scene scene, ShadeModel shade) {
  scene.shade_model = shade;
  for (Object& o : scene.objects) o.shade_model = shade;
  return scene;
}

// An ortho view of [left, right] x [bottom, top] from +z.
Camera ortho(double left, double right, double bottom, double top) {
  Camera c;
  c.projection = Projection::ortho;
  c.left = left, c.right = right, c.bottom = bottom, c.top = top;
  c.eye = {0, 0, 5};
  return c;
}

// ------------------------------------------------------------ image helpers

std::array<int, 4> pixel(const Image& image, int x, int y) {
  const std::size_t at = (static_cast<std::size_t>(y) * image.width + x) * 4;
  return {image.rgba8[at], image.rgba8[at + 1], image.rgba8[at + 2], image.rgba8[at + 3]};
}

int level(double c) { return static_cast<int>(std::lround(c * 255)); }

// 8-bit differences over the pixels whose 3x3 neighbourhood is fully covered
// (alpha 255) in both images: away from silhouettes, where the tessellated
// outline and the exact one differ by design. Creases inside the image (a
// cylinder's or cone's rim, where a cap meets the side; two faces of a
// faceted solid) are edges too: the tessellated rim is a polygon within
// ~0.01 pixel of the circle, and llvmpipe snaps vertices to a 1/256-pixel
// grid, so a pixel centre that close to a crease may land on the other face
// in GL. Such pixels are recognized in the reference itself (a jump of more
// than kEdgeJump levels in their 3x3 neighbourhood) and counted apart.
constexpr int kEdgeJump = 32;
constexpr int kOutlier = 2;  // levels

struct Agreement {
  int compared = 0;       // covered pixels
  int max_error = 0;      // over all compared pixels, RGB
  int max_off_edges = 0;  // over compared pixels that are not at a jump
  double mean_error = 0;  // over compared pixels and RGB channels
  int outliers = 0;       // pixels off by more than kOutlier levels
  int outliers_off_edges = 0;
};

Agreement interior_agreement(const Image& gl, const Image& reference) {
  Agreement out;
  long long total = 0;
  const int w = gl.width, h = gl.height;
  const auto neighbourhood = [&](int x, int y, auto&& visit) {
    for (int v = std::max(y - 1, 0); v <= std::min(y + 1, h - 1); ++v)
      for (int u = std::max(x - 1, 0); u <= std::min(x + 1, w - 1); ++u) visit(u, v);
  };
  for (int y = 1; y < h - 1; ++y)
    for (int x = 1; x < w - 1; ++x) {
      bool covered = true;
      std::array<int, 3> lo{255, 255, 255}, hi{0, 0, 0};
      neighbourhood(x, y, [&](int u, int v) {
        const auto r = pixel(reference, u, v);
        covered = covered && r[3] == 255 && pixel(gl, u, v)[3] == 255;
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], r[k]), hi[k] = std::max(hi[k], r[k]);
      });
      if (!covered) continue;
      const bool at_edge =
          hi[0] - lo[0] > kEdgeJump || hi[1] - lo[1] > kEdgeJump || hi[2] - lo[2] > kEdgeJump;
      ++out.compared;
      const auto p = pixel(gl, x, y), q = pixel(reference, x, y);
      int worst = 0;
      for (int k = 0; k < 3; ++k) {
        worst = std::max(worst, std::abs(p[k] - q[k]));
        total += std::abs(p[k] - q[k]);
      }
      out.max_error = std::max(out.max_error, worst);
      if (!at_edge) out.max_off_edges = std::max(out.max_off_edges, worst);
      if (worst > kOutlier) ++out.outliers, out.outliers_off_edges += at_edge ? 0 : 1;
    }
  out.mean_error = out.compared ? static_cast<double>(total) / (3.0 * out.compared) : 0;
  return out;
}

const char* shade_name(ShadeModel shade) {
  return shade == ShadeModel::phong ? "phong" : shade == ShadeModel::smooth ? "smooth" : "flat";
}

// The absolute difference, RGB scaled by 8 (alpha 255), for looking at.
Image difference_image(const Image& a, const Image& b) {
  Image d = a;
  for (std::size_t i = 0; i < d.rgba8.size(); ++i)
    d.rgba8[i] =
        i % 4 == 3
            ? 255
            : static_cast<std::uint8_t>(std::min(255, 8 * std::abs(a.rgba8[i] - b.rgba8[i])));
  return d;
}

// Into the build tree, never the source tree: gl.png, reference.png, diff.png.
void write_images(const std::string& name, const Image& gl, const Image& reference) {
  const std::filesystem::path dir =
      std::filesystem::path(GLINT_BINARY_DIR) / "reference-test" / name;
  std::filesystem::create_directories(dir);
  const std::pair<const char*, Image> files[] = {
      {"gl.png", gl}, {"reference.png", reference}, {"diff.png", difference_image(gl, reference)}};
  for (const auto& [file, image] : files) {
    const std::vector<std::uint8_t> bytes = encode_image(image);
    std::ofstream(dir / file, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
  }
  std::printf("[ reference ] wrote %s\n", dir.c_str());
}

Agreement gl_vs_reference(const Scene& scene, ShadeModel shade, const std::string& name) {
  const Image gl = shared_renderer().render(with_shade(scene, shade));
  const Image reference = render_reference(scene, {.supersample = 1});
  const Agreement a = interior_agreement(gl, reference);
  std::printf(
      "[ reference ] %-18s %-6s compared %6d  max %3d (off edges %3d)  mean %.4f  "
      ">%d: %d (off edges %d)\n",
      name.c_str(), shade_name(shade), a.compared, a.max_error, a.max_off_edges, a.mean_error,
      kOutlier, a.outliers, a.outliers_off_edges);
  if (std::getenv("GLINT_REFERENCE_WRITE") || (shade == ShadeModel::phong && a.max_off_edges > 1))
    write_images(name + "-" + shade_name(shade), gl, reference);
  return a;
}

// ------------------------------------------------------------ agreement scenes

// A 256 x 256 phong scene of one object under the given lights.
Scene one_object(Shape shape, std::vector<TransformStep> transform, const Material& material,
                 std::vector<Light> lights) {
  Scene s = base_scene(256, ShadeModel::phong);
  s.objects.push_back(object(std::move(shape), std::move(transform), material));
  s.lights = std::move(lights);
  return s;
}

Shape shape(ShapeKind kind, void (*set)(Shape&)) {
  Shape out = default_shape(kind);
  set(out);
  return out;
}

Scene tight_highlight_sphere() {
  const Shape sphere = shape(ShapeKind::sphere, [](Shape& s) { s.slices = 256, s.stacks = 128; });
  return one_object(sphere, {rotate(30, 1, 0, 0)}, shiny({0.2, 0.4, 0.8, 1}, 1, 128),
                    {light_at({2, 3, 4, 1}, {1, 1, 1, 1})});
}

Scene torus_two_lights() {
  const Shape torus = shape(ShapeKind::torus, [](Shape& s) {
    s.inner_radius = 0.4, s.outer_radius = 1.2, s.sides = 128, s.rings = 256;
  });
  Scene s = one_object(
      torus, {rotate(55, 1, 0.3, 0)}, shiny({0.8, 0.5, 0.2, 1}, 0.8, 40),
      {light_at({1, 1, 1, 0}, {0.8, 0.8, 0.8, 1}), light_at({-3, -1, 2, 1}, {0.3, 0.3, 0.6, 1})});
  s.camera.eye = {0, 0, 6};
  return s;
}

Scene spotlight_square(int subdivisions) {
  Shape square = default_shape(ShapeKind::square);
  square.subdivisions = {subdivisions, subdivisions};
  Light spot = light_at({0.3, 0.2, 1.5, 1}, {1, 1, 1, 1});
  spot.spot_direction = {0, 0, -1};
  spot.spot_cutoff_deg = 35;
  spot.spot_exponent = 8;
  Scene s = one_object(square, {scale(4, 4, 1), translate(-0.5, -0.5, 0)},
                       shiny({0.7, 0.7, 0.7, 1}, 0.5, 20), {spot});
  s.camera.eye = {0, -3, 4};
  return s;
}

Scene cylinder_scene() {
  // 239 slices: GLU's most (quad.c's CACHE_SIZE - 1).
  const Shape cylinder =
      shape(ShapeKind::cylinder, [](Shape& s) { s.slices = 239, s.stacks = 32, s.height = 1.5; });
  return one_object(cylinder, {rotate(-60, 1, 0, 0), translate(0, 0, -0.75)},
                    shiny({0.3, 0.8, 0.3, 1}, 0.6, 30), {light_at({2, 4, 3, 1}, {1, 1, 1, 1})});
}

Scene cone_scene() {
  const Shape cone =
      shape(ShapeKind::cone, [](Shape& s) { s.slices = 256, s.stacks = 64, s.height = 1.6; });
  return one_object(cone, {rotate(-110, 1, 0, 0), rotate(20, 0, 1, 0), translate(0, 0, -0.8)},
                    shiny({0.8, 0.3, 0.3, 1}, 0.6, 30), {light_at({-1, 2, 3, 0}, {1, 1, 1, 1})});
}

// The triangle shapes are the GL path's own triangles: what differs is only
// the arithmetic (double rays vs float rasterization and GLSL).
Scene triangle_shapes() {
  Scene s = base_scene(256, ShadeModel::phong);
  s.camera.eye = {0, 1, 6};
  s.objects.push_back(object(default_shape(ShapeKind::teapot),
                             {translate(-0.9, 0.4, 0), rotate(30, 0, 1, 0)},
                             shiny({0.7, 0.6, 0.2, 1}, 0.7, 50)));
  s.objects.push_back(object(default_shape(ShapeKind::dodecahedron),
                             {translate(1.1, -0.8, 0), scale(0.6, 0.6, 0.6), rotate(25, 1, 1, 0)},
                             shiny({0.3, 0.5, 0.8, 1}, 0.5, 20)));
  s.lights.push_back(light_at({-2, 3, 4, 1}, {1, 1, 1, 1}));
  return s;
}

// The torus edge-on, where rays cross the quartic's four roots.
Scene torus_edge_on() {
  Scene s = torus_two_lights();
  s.camera.eye = {0, -6, 0.6};
  s.camera.up = {0, 0, 1};
  s.objects[0].transform = {};
  return s;
}

// GLUT's clockwise teapot under twoSide, with a red back material: with
// frontFace "ccw" its outside is back faces in both renderers, with "cw" front.
Scene two_sided_teapot(FrontFace front_face) {
  Scene s = triangle_shapes();
  s.objects.resize(1);
  s.light_model.two_side = true;
  s.objects[0].front_face = front_face;
  s.objects[0].back_material = shiny({0.9, 0.1, 0.1, 1}, 0.3, 10);
  return s;
}

TEST(ReferenceAgreement, PhongAtHighTessellation) {
  struct Case {
    const char* name;
    Scene scene;
  };
  const Case cases[] = {{"sphere-256x128", tight_highlight_sphere()},
                        {"torus-128x256", torus_two_lights()},
                        {"spot-square-256", spotlight_square(256)},
                        {"cylinder-239x32", cylinder_scene()},
                        {"cone-256x64", cone_scene()},
                        {"torus-edge-on", torus_edge_on()},
                        {"teapot-dodecahedron", triangle_shapes()},
                        {"teapot-two-side-ccw", two_sided_teapot(FrontFace::ccw)},
                        {"teapot-two-side-cw", two_sided_teapot(FrontFace::cw)}};
  // Measured on llvmpipe (Mesa 22.3.6, Debian 12): max 1 level off edges in
  // every case (float32 GLSL and the double reference rounding to opposite
  // sides of a half level), mean 0.000 (the square) to 0.016 levels (the
  // torus); on creases 2 cylinder pixels, 1 cone pixel and 1 dodecahedron
  // pixel show the other face (up to 186 levels). Bounds: max 1 off edges
  // (the measurement itself: any real disagreement shows as 2 or more), mean
  // 0.05 (3x the worst measured), no outlier off edges, and at most 8 crease
  // pixels per image (a few pixel centres within ~0.01 pixel of a crease).
  constexpr int kMaxOffEdges = 1;
  constexpr double kMaxMean = 0.05;
  constexpr int kMaxCreasePixels = 8;
  for (const Case& c : cases) {
    const Agreement a = gl_vs_reference(c.scene, ShadeModel::phong, c.name);
    EXPECT_GT(a.compared, 5000) << c.name;
    EXPECT_LE(a.max_off_edges, kMaxOffEdges) << c.name;
    EXPECT_LT(a.mean_error, kMaxMean) << c.name;
    EXPECT_EQ(a.outliers_off_edges, 0) << c.name;
    EXPECT_LE(a.outliers, kMaxCreasePixels) << c.name;
  }
}

// The lesson of the seed's "shading large areas": lighting per vertex misses
// what happens between vertices, here a spotlight's cone and its hard edge.
// Measured (max / mean levels): 16 x 16 quads: phong 0 / 0.000, smooth
// 49 / 1.65, flat 104 / 5.74; 256 x 256 quads: phong 0 / 0.000, smooth
// 36 / 0.071, flat 55 / 0.34. Even at 256 x 256 smooth shading's mean looks
// harmless while its worst pixel (on the cone's edge) is 36 levels off.
// Asserted: the order phong < smooth < flat in the mean, and worst pixels
// of flat and smooth far outside phong's tolerance (more than 8 levels).
TEST(ReferenceAgreement, FlatAndSmoothAreFartherThanPhong) {
  constexpr int kVisible = 8;
  for (int subdivisions : {16, 256}) {
    const Scene scene = spotlight_square(subdivisions);
    const std::string name = "spot-square-" + std::to_string(subdivisions);
    const Agreement phong = gl_vs_reference(scene, ShadeModel::phong, name);
    const Agreement smooth = gl_vs_reference(scene, ShadeModel::smooth, name);
    const Agreement flat = gl_vs_reference(scene, ShadeModel::flat, name);
    EXPECT_GT(smooth.mean_error, phong.mean_error) << name;
    EXPECT_GT(flat.mean_error, smooth.mean_error) << name;
    EXPECT_LE(phong.max_off_edges, 1) << name;
    EXPECT_GT(smooth.max_error, kVisible) << name;
    EXPECT_GT(flat.max_error, kVisible) << name;
  }
}

// ------------------------------------------------------------ analytic probes

// Pixel (x, y) of a w x h ortho image of [l, r] x [b, t] sees the point
// (l + (x + .5) (r - l) / w, t - (y + .5) (t - b) / h) with supersample 1.
TEST(ReferenceProbe, SphereUnderHeadOnLightIsCosineShaded) {
  // Default material and light 0 (directional from +z, white): c = 0.04 +
  // 0.8 n_z with n = (X, Y, sqrt(1 - X^2 - Y^2)) on the unit sphere.
  Scene s = base_scene(16, ShadeModel::smooth);
  s.camera = ortho(-1, 1, -1, 1);
  s.lights.push_back(default_light(0));
  s.objects.push_back(object(default_shape(ShapeKind::sphere), {}, Material{}));
  const Image image = render_reference(s, {.supersample = 1});
  for (auto [x, y] : {std::pair{8, 8}, std::pair{3, 8}, std::pair{10, 4}, std::pair{1, 7}}) {
    const double X = -1 + (x + 0.5) / 8, Y = 1 - (y + 0.5) / 8;
    const int expected = level(0.04 + 0.8 * std::sqrt(1 - X * X - Y * Y));
    EXPECT_EQ(pixel(image, x, y), (std::array<int, 4>{expected, expected, expected, 255}))
        << x << "," << y;
  }
  EXPECT_EQ(pixel(image, 0, 0), (std::array<int, 4>{0, 0, 0, 0}));  // the background
}

TEST(ReferenceProbe, ConeSideAndTorusCrestFromAbove) {
  // Seen from +z with light 0 (c = 0.04 + 0.8 n_z): the cone's side normal
  // has n_z = base / slant = 1/sqrt(2) everywhere (base 1, height 1); the
  // torus's normal is the unit vector from the tube's centre line; its hole
  // shows the background.
  Scene s = base_scene(20, ShadeModel::smooth);
  s.camera = ortho(-2.5, 2.5, -2.5, 2.5);  // 0.25 units per pixel
  s.lights.push_back(default_light(0));
  s.objects.push_back(
      object(default_shape(ShapeKind::cone), {translate(-1.25, 1.25, 0)}, Material{}));
  s.objects.push_back(
      object(default_shape(ShapeKind::torus), {translate(1.25, -1.25, 0)}, Material{}));
  const Image image = render_reference(s, {.supersample = 1});
  const int side = level(0.04 + 0.8 / std::sqrt(2.0));
  // Pixel (4, 4) sees (-1.375, 1.375): 0.18 from the cone's axis, inside its base circle.
  EXPECT_EQ(pixel(image, 4, 4), (std::array<int, 4>{side, side, side, 255}));
  // Pixel (14, 14) sees (1.125, -1.125): (-0.125, 0.125) from the torus's
  // centre, in its hole.
  EXPECT_EQ(pixel(image, 14, 14)[3], 0);
  // Pixel (19, 14) sees (2.375, -1.125): (1.125, 0.125) from the centre,
  // rho = 1.132 from the axis, 0.132 out from the tube's centre line (tube
  // radius 0.25): n_z = sqrt(0.25^2 - 0.132^2) / 0.25.
  const double rho = std::hypot(1.125, 0.125), off = rho - 1,
               nz = std::sqrt(0.0625 - off * off) / 0.25;
  const int crest = level(0.04 + 0.8 * nz);
  EXPECT_EQ(pixel(image, 19, 14), (std::array<int, 4>{crest, crest, crest, 255}));
}

TEST(ReferenceProbe, TwoSidedBackFaceOfDiskTakesBackMaterialAndNegatedNormal) {
  // The camera below the disk looks at its back (normal +z points away).
  // The light is in eye space, from the viewer. Two-sided: back material,
  // -n = towards the viewer: c = diffuse_back = (0.5, 0.25, 0). One-sided:
  // the front material with n facing away: only the global ambient 0.04.
  Scene s = base_scene(8, ShadeModel::smooth);
  s.camera = ortho(-1, 1, -1, 1);
  s.camera.eye = {0, 0, -5};
  Light light = default_light(0);
  light.space = LightSpace::eye;
  s.lights.push_back(light);
  Object disk = object(default_shape(ShapeKind::disk), {}, Material{});
  disk.back_material.ambient = {0, 0, 0, 1};
  disk.back_material.diffuse = {0.5, 0.25, 0, 1};
  s.objects.push_back(disk);
  const Image one = render_reference(s, {.supersample = 1});
  s.light_model.two_side = true;
  const Image two = render_reference(s, {.supersample = 1});
  EXPECT_EQ(pixel(two, 4, 4), (std::array<int, 4>{level(0.5), level(0.25), 0, 255}));
  EXPECT_EQ(pixel(one, 4, 4), (std::array<int, 4>{level(0.04), level(0.04), level(0.04), 255}));
}

TEST(ReferenceProbe, AttenuatedSpotlightAndHalfCoveredPixel) {
  // probe_test.cpp's spotlight, exactly: right under the light d = 1,
  // att = 1/2, spot = 1: c = 0.04 + 0.4 = 0.44; the corner is outside the
  // 30-degree cone: 0.04.
  Scene s = base_scene(9, ShadeModel::smooth);
  s.camera = ortho(0, 1, 0, 1);
  Light spot = light_at({0.5, 0.5, 1, 1}, {1, 1, 1, 1});
  spot.spot_cutoff_deg = 30;
  spot.spot_exponent = 7;
  spot.quadratic_attenuation = 1;
  s.lights.push_back(spot);
  s.objects.push_back(object(default_shape(ShapeKind::square), {}, Material{}));
  const Image image = render_reference(s, {.supersample = 1});
  EXPECT_EQ(pixel(image, 4, 4)[0], level(0.44));
  EXPECT_EQ(pixel(image, 0, 0)[0], level(0.04));

  // A pixel that the square's edge x = 0 cuts in half: 32 of its 8 x 8
  // sub-samples see the square (0.84 under light 0), 32 the background
  // (0, alpha 0): the mean is exactly half of each.
  Scene edge = base_scene(3, ShadeModel::smooth);
  edge.camera = ortho(-0.25, 1.25, -0.25, 1.25);  // pixel 0 spans x in [-0.25, 0.25]
  edge.lights.push_back(default_light(0));
  edge.objects.push_back(object(default_shape(ShapeKind::square), {}, Material{}));
  const Image half = render_reference(edge);
  EXPECT_EQ(pixel(half, 0, 1),
            (std::array<int, 4>{level(0.42), level(0.42), level(0.42), level(0.5)}));
  EXPECT_EQ(pixel(half, 1, 1), (std::array<int, 4>{level(0.84), level(0.84), level(0.84), 255}));
  edge.format = ImageFormat::png16;  // rounded to nearest at 16 bits
  const Image half16 = render_reference(edge);
  EXPECT_EQ(half16.rgba16[(1 * 3 + 0) * 4], std::lround(0.42 * 65535));
  EXPECT_EQ(half16.rgba16[(1 * 3 + 0) * 4 + 3], std::lround(0.5 * 65535));
}

TEST(ReferenceProbe, NearAndFarPlanesClipLikeGl) {
  // A sphere of radius 1 at the origin seen from z = 5 (perspective). With
  // near = 4.5 the front cap is clipped away and the centre ray meets the
  // sphere's inside (a back face) at z = -1: lit with n = -z away from the
  // light, 0.04. With far = 5.5 everything behind z = -0.5 is gone: the
  // centre still sees the front at z = 1; with far = 3.9 nothing is left.
  Scene s = base_scene(9, ShadeModel::smooth);
  s.lights.push_back(default_light(0));
  s.objects.push_back(object(default_shape(ShapeKind::sphere), {}, Material{}));
  s.camera.near_plane = 4.5;
  EXPECT_EQ(pixel(render_reference(s, {.supersample = 1}), 4, 4)[0], level(0.04));
  s.camera.near_plane = 0.1;
  s.camera.far_plane = 5.5;
  EXPECT_EQ(pixel(render_reference(s, {.supersample = 1}), 4, 4)[0], level(0.84));
  s.camera.far_plane = 3.9;
  EXPECT_EQ(pixel(render_reference(s, {.supersample = 1}), 4, 4)[3], 0);
}

TEST(ReferenceProbe, MirroringTransformTurnsFacingLikeGl) {
  // scale(-1, 1, 1) mirrors the square: its +z normal stays +z, but its
  // winding turns clockwise in window space, so GL draws it as a back face;
  // two-sided, that means the back material and -n (facing away: 0.04 +
  // nothing). The GL path agrees.
  Scene s = base_scene(8, ShadeModel::phong);
  s.camera = ortho(-1, 1, -1, 1);
  s.light_model.two_side = true;
  s.lights.push_back(default_light(0));
  Object square = object(default_shape(ShapeKind::square),
                         {scale(-1, 1, 1), translate(-0.5, -0.5, 0)}, Material{});
  square.back_material.diffuse = {0.8, 0, 0, 1};
  s.objects.push_back(square);
  const Image reference = render_reference(s, {.supersample = 1});
  EXPECT_EQ(pixel(reference, 4, 4),
            (std::array<int, 4>{level(0.04), level(0.04), level(0.04), 255}));
  EXPECT_EQ(pixel(shared_renderer().render(s), 4, 4), pixel(reference, 4, 4));
}

// ------------------------------------------------------------ determinism, shapes, speed

TEST(ReferenceDeterminism, SameBytesTwiceAndForAnyThreadCount) {
  Scene s = torus_two_lights();
  s.width = s.height = 64;
  s.objects.push_back(
      object(default_shape(ShapeKind::teapot), {translate(0.5, 0.5, 1)}, Material{}));
  const auto bytes = [&](int threads) {
    return encode_image(render_reference(s, {.supersample = 4, .threads = threads}));
  };
  const auto first = bytes(1);
  EXPECT_EQ(first, bytes(1));
  EXPECT_EQ(first, bytes(2));
  EXPECT_EQ(first, bytes(3));
}

Shape small_mesh() {
  Shape mesh = default_shape(ShapeKind::mesh);
  mesh.positions = {-1, -1, 0, 1, -1, 0, 0, 1, 0.5, 0, 1, 0.5, 1, -1, 0, 0.5, 0.5, -1};
  return mesh;
}

TEST(ReferenceShapes, EveryKindRendersSomethingWithoutNan) {
  const ShapeKind kinds[] = {ShapeKind::sphere,     ShapeKind::cube,         ShapeKind::cone,
                             ShapeKind::cylinder,   ShapeKind::torus,        ShapeKind::disk,
                             ShapeKind::square,     ShapeKind::teapot,       ShapeKind::tetrahedron,
                             ShapeKind::octahedron, ShapeKind::dodecahedron, ShapeKind::icosahedron,
                             ShapeKind::mesh};
  for (ShapeKind kind : kinds) {
    Scene s = base_scene(32, ShadeModel::smooth);
    s.format = ImageFormat::exr;
    s.camera.eye = {2, 3, 6};
    s.light_model.two_side = true;
    s.lights.push_back(light_at({1, 2, 3, 1}, {1, 1, 1, 1}));
    const Shape shape = kind == ShapeKind::mesh ? small_mesh() : default_shape(kind);
    s.objects.push_back(object(shape, {rotate(20, 1, 1, 0)}, shiny({0.6, 0.5, 0.4, 1}, 1, 0)));
    const Image image = render_reference(s, {.supersample = 2});
    int covered = 0;
    for (std::size_t i = 0; i < image.rgba32f.size(); ++i) {
      ASSERT_TRUE(std::isfinite(image.rgba32f[i])) << static_cast<int>(kind) << " at " << i;
      if (i % 4 == 3 && image.rgba32f[i] > 0) ++covered;
    }
    EXPECT_GT(covered, 0) << static_cast<int>(kind);
    const DecodedImage decoded = decode_image(encode_image(image));  // EXR round trip
    EXPECT_EQ(decoded.width, 32);
  }
}

// freeglut winds the teapot clockwise: under twoSide its outside is back
// faces (red) as in GL, unless its frontFace is "cw" (the grey front material).
// Both renderers, the same verdict on every covered pixel's side.
TEST(ReferenceShapes, TeapotOutsideIsItsBackUnlessFrontFaceIsCw) {
  for (const FrontFace front_face : {FrontFace::ccw, FrontFace::cw}) {
    Scene s = base_scene(48, ShadeModel::smooth);
    s.light_model.two_side = true;
    s.lights.push_back(default_light(0));
    Object teapot = object(default_shape(ShapeKind::teapot), {rotate(20, 1, 0, 0)}, Material{});
    teapot.back_material.diffuse = {1, 0, 0, 1};
    teapot.back_material.ambient = {1, 0, 0, 1};
    teapot.front_face = front_face;
    s.objects.push_back(teapot);
    for (const bool reference : {false, true}) {
      const Image image =
          reference ? render_reference(s, {.supersample = 1}) : shared_renderer().render(s);
      int covered = 0, red = 0;
      for (int y = 0; y < 48; ++y)
        for (int x = 0; x < 48; ++x) {
          const auto p = pixel(image, x, y);
          if (p[3] == 0) continue;
          ++covered;
          if (p[0] > p[1]) ++red;
        }
      const char* what = reference ? "reference" : "gl";
      EXPECT_GT(covered, 200) << what;
      if (front_face == FrontFace::cw)
        EXPECT_EQ(red, 0) << what << ": the outside must show the front material";
      else
        EXPECT_GT(red, covered * 9 / 10) << what << ": the outside must show the back material";
    }
  }
}

TEST(ReferenceSpeed, SphereAt256SquaredWith8x8Samples) {
  // "Seconds, not minutes" on 2 cores: 256 x 256 x 64 = 4.2 million rays.
  Scene s = tight_highlight_sphere();
  const auto start = std::chrono::steady_clock::now();
  const Image image = render_reference(s);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ reference ] 256x256 sphere, 8x8 samples, %u threads: %.0f ms\n",
              std::thread::hardware_concurrency(), ms);
  EXPECT_EQ(image.width, 256);
  EXPECT_LT(ms, 30000);
}

}  // namespace
}  // namespace glint
