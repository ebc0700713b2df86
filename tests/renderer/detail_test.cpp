// `"detail": "auto"` (api/detail.h): the chosen tessellation's measured
// geometric error, projected to pixels, stays under maxPixelError at several
// sizes and distances, and a farther object gets fewer triangles.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "api/limits.h"
#include "api/detail.h"
#include "renderer/shapes.h"
#include "tests/renderer/scene_builders.h"

namespace glint {
namespace {

using namespace glint::test::build;

// The exact surface point that a tessellated point p stands for: radially
// onto the sphere; onto the tube of the torus from its centre circle.
glm::dvec3 onto_surface(const Shape& s, const glm::dvec3& p) {
  if (s.kind == ShapeKind::sphere) return p * (s.radius / glm::length(p));
  const glm::dvec2 xy(p.x, p.y);
  const glm::dvec3 c = glm::dvec3(xy * (s.outer_radius / glm::length(xy)), 0);
  return c + (p - c) * (s.inner_radius / glm::length(p - c));
}

glm::dvec2 window(const glm::dmat4& mvp, const Scene& scene, const glm::dvec3& p) {
  const glm::dvec4 clip = mvp * glm::dvec4(p, 1);
  return {(clip.x / clip.w + 1) * scene.width / 2, (clip.y / clip.w + 1) * scene.height / 2};
}

// The largest window-space distance between a point on a tessellated
// triangle (a 6 x 6 barycentric grid on each) and the exact surface point
// it stands for.
double measured_pixel_error(const Scene& scene, const Object& o) {
  const MeshData mesh = tessellate(o.shape);
  const glm::dmat4 mvp = projection_matrix(scene.camera, scene.width, scene.height) *
                         view_matrix(scene.camera) * model_matrix(o.transform);
  const auto vertex = [&](std::uint32_t i) {
    return glm::dvec3(mesh.positions[3 * i], mesh.positions[3 * i + 1], mesh.positions[3 * i + 2]);
  };
  double worst = 0;
  constexpr int kGrid = 6;
  for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
    const glm::dvec3 a = vertex(mesh.indices[3 * t]), b = vertex(mesh.indices[3 * t + 1]),
                     c = vertex(mesh.indices[3 * t + 2]);
    for (int i = 0; i <= kGrid; ++i)
      for (int j = 0; i + j <= kGrid; ++j) {
        const glm::dvec3 p = a + (b - a) * (double(i) / kGrid) + (c - a) * (double(j) / kGrid);
        worst = std::max(worst, glm::length(window(mvp, scene, p) -
                                            window(mvp, scene, onto_surface(o.shape, p))));
      }
  }
  return worst;
}

Scene auto_scene(Shape shape, double distance, int size, double max_pixel_error,
                 std::vector<TransformStep> transform = {}) {
  Scene s = base_scene(ShadeModel::phong);
  s.width = s.height = size;
  s.detail = Detail::automatic;
  s.max_pixel_error = max_pixel_error;
  s.camera.eye = {0, 0, distance};
  s.camera.far_plane = 1000;
  s.objects.push_back(object(std::move(shape), std::move(transform), material(gray(1), gray(1)),
                             ShadeModel::phong));
  return s;
}

Shape torus(double tube, double radius) {
  Shape s = shape(ShapeKind::torus);
  s.inner_radius = tube;
  s.outer_radius = radius;
  return s;
}

struct Setting {
  const char* name;
  Shape shape;
  std::vector<TransformStep> transform;
};

TEST(DetailAuto, MeasuredErrorUnderTarget) {
  const Setting settings[] = {
      {"sphere", sphere(32, 16), {}},
      {"sphere_stretched", sphere(32, 16), {rotate(30, 1, 1, 0), scale(1.5, 0.6, 1)}},
      {"torus", torus(0.3, 1), {rotate(60, 1, 0, 0)}},
  };
  for (const Setting& setting : settings)
    for (double distance : {3.0, 8.0, 40.0})
      for (int size : {64, 256, 1024})
        for (double target : {0.5, 0.1}) {
          const Scene resolved =
              resolve_detail(auto_scene(setting.shape, distance, size, target, setting.transform));
          const Object& o = resolved.objects[0];
          const double error = measured_pixel_error(resolved, o);
          const bool capped = o.shape.slices == kMaxTessellation ||
                              o.shape.rings == kMaxTessellation;
          std::printf("[ detail ] %-16s d %4.0f  %4d px  target %.2f  -> %4d x %4d  %7zu tris  "
                      "measured %.3f px%s\n",
                      setting.name, distance, size, target,
                      setting.shape.kind == ShapeKind::sphere ? o.shape.slices : o.shape.rings,
                      setting.shape.kind == ShapeKind::sphere ? o.shape.stacks : o.shape.sides,
                      tessellate(o.shape).triangle_count(), error, capped ? " (capped)" : "");
          if (!capped) {
            EXPECT_LE(error, target) << setting.name << " at " << distance;
          }
          EXPECT_EQ(o.detail, ObjectDetail::automatic);
        }
}

TEST(DetailAuto, FartherGetsFewerTriangles) {
  std::size_t previous = SIZE_MAX;
  for (double distance : {2.5, 5.0, 20.0, 80.0}) {
    const Scene s = resolve_detail(auto_scene(sphere(32, 16), distance, 512, 0.5));
    const std::size_t triangles = tessellate(s.objects[0].shape).triangle_count();
    EXPECT_LT(triangles, previous) << distance;
    previous = triangles;
  }
}

TEST(DetailAuto, FixedAndExplicitCountsAreKept) {
  Scene s = auto_scene(sphere(7, 5), 5, 512, 0.5);
  s.detail = Detail::fixed;
  s.objects.push_back(s.objects[0]);
  s.objects[1].detail = ObjectDetail::automatic;
  const Scene r = resolve_detail(s);
  EXPECT_EQ(r.objects[0].shape.slices, 7);
  EXPECT_EQ(r.objects[0].detail, ObjectDetail::fixed);
  EXPECT_GT(r.objects[1].shape.slices, 7);  // auto ignores the given counts
}

TEST(DetailAuto, CapsAndGluLimits) {
  const Scene near = resolve_detail(auto_scene(sphere(32, 16), 1.05, 4096, 0.01));
  EXPECT_EQ(near.objects[0].shape.slices, kMaxTessellation);
  Shape cylinder = shape(ShapeKind::cylinder);
  const Scene c = resolve_detail(auto_scene(cylinder, 1.5, 4096, 0.01));
  EXPECT_EQ(c.objects[0].shape.slices, kMaxGluSlices);
  EXPECT_EQ(c.objects[0].shape.stacks, default_shape(ShapeKind::cylinder).stacks);
  const Scene sq = resolve_detail(auto_scene(square(50, 50), 5, 512, 0.5));
  EXPECT_EQ(sq.objects[0].shape.subdivisions, (std::array<int, 2>{1, 1}));
}

TEST(DetailAuto, Chords) {
  EXPECT_EQ(chords_for(1, 2, 3, 100), 3);
  EXPECT_EQ(chords_for(1, 1e-12, 3, 100), 100);
  const int n = chords_for(1, 1e-3, 3, 1024);
  EXPECT_LE(1 - std::cos(M_PI / n), 1e-3);
  EXPECT_GT(1 - std::cos(M_PI / (n - 1)), 1e-3);
}

}  // namespace
}  // namespace glint
