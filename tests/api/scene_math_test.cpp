// The model's matrices against hand-computed ones (GL 2.1 §2.11.2, GLU 9.0
// gluLookAt/gluPerspective) and its defaults against Table 2.10.
#include <gtest/gtest.h>

#include <cmath>

#include "api/scene.h"

namespace glint {
namespace {

constexpr double kEps = 1e-12;

TransformStep step(TransformStep::Kind kind, std::initializer_list<double> values) {
  TransformStep s;
  s.kind = kind;
  std::copy(values.begin(), values.end(), s.values.begin());
  return s;
}
using K = TransformStep::Kind;

void expect_near(const glm::dvec4& actual, const glm::dvec4& expected) {
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(actual[i], expected[i], kEps) << "component " << i;
}

void expect_near(const glm::dmat4& actual, const glm::dmat4& expected) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(actual[c][r], expected[c][r], kEps) << c << "," << r;
}

TEST(ModelMatrix, NoStepsIsIdentity) { EXPECT_EQ(model_matrix({}), glm::dmat4(1.0)); }

TEST(ModelMatrix, TranslateThenScaleScalesFirst) {
  // glTranslate(1,2,3); glScale(2,3,4): a point is scaled, then translated.
  const glm::dmat4 m = model_matrix({step(K::translate, {1, 2, 3}), step(K::scale, {2, 3, 4})});
  glm::dmat4 expected(1.0);
  expected[0][0] = 2, expected[1][1] = 3, expected[2][2] = 4;
  expected[3] = {1, 2, 3, 1};
  expect_near(m, expected);
  expect_near(m * glm::dvec4(1, 1, 1, 1), {3, 5, 7, 1});
}

TEST(ModelMatrix, RotateAboutZByNinetyMapsXToY) {
  const glm::dmat4 m = model_matrix({step(K::rotate, {90, 0, 0, 1})});
  expect_near(m * glm::dvec4(1, 0, 0, 1), {0, 1, 0, 1});
  expect_near(m * glm::dvec4(0, 1, 0, 1), {-1, 0, 0, 1});
}

TEST(ModelMatrix, RotateNormalizesItsAxis) {
  expect_near(model_matrix({step(K::rotate, {33, 0, 0, 5})}),
              model_matrix({step(K::rotate, {33, 0, 0, 1})}));
  // 120 degrees about (1,1,1) cycles the axes: x -> y -> z.
  const glm::dmat4 m = model_matrix({step(K::rotate, {120, 3, 3, 3})});
  expect_near(m * glm::dvec4(1, 0, 0, 0), {0, 1, 0, 0});
  expect_near(m * glm::dvec4(0, 1, 0, 0), {0, 0, 1, 0});
}

TEST(ModelMatrix, RotateMatchesTheSpecFormula) {
  const double angle = 0.7, c = std::cos(angle), s = std::sin(angle);
  const glm::dvec3 u = glm::normalize(glm::dvec3(1, 2, 3));
  const glm::dmat4 m = model_matrix({step(K::rotate, {angle * 180 / M_PI, 1, 2, 3})});
  // GL 2.1 §2.11.2: R = uu^T + cos(a)(I - uu^T) + sin(a) S
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) {
      const double skew[3][3] = {{0, -u.z, u.y}, {u.z, 0, -u.x}, {-u.y, u.x, 0}};
      const double expected = u[row] * u[col] * (1 - c) + (row == col ? c : 0) + s * skew[row][col];
      EXPECT_NEAR(m[col][row], expected, kEps) << row << "," << col;
    }
}

TEST(ModelMatrix, StepsPostMultiplyInOrder) {
  // glTranslate(1,0,0); glRotate(90, z): the point is rotated first.
  const glm::dmat4 a =
      model_matrix({step(K::translate, {1, 0, 0}), step(K::rotate, {90, 0, 0, 1})});
  expect_near(a * glm::dvec4(1, 0, 0, 1), {1, 1, 0, 1});
  const glm::dmat4 b =
      model_matrix({step(K::rotate, {90, 0, 0, 1}), step(K::translate, {1, 0, 0})});
  expect_near(b * glm::dvec4(1, 0, 0, 1), {0, 2, 0, 1});
}

TEST(ModelMatrix, MatrixStepIsColumnMajor) {
  const glm::dmat4 m =
      model_matrix({step(K::matrix, {1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 4, 5, 6, 1})});
  expect_near(m * glm::dvec4(1, 1, 1, 1), {5, 7, 9, 1});
  EXPECT_EQ(m[3][0], 4);  // element 12 is column 3, row 0
}

TEST(ViewMatrix, DefaultCameraLooksDownMinusZFromFive) {
  const glm::dmat4 v = view_matrix(Camera{});
  expect_near(v * glm::dvec4(0, 0, 0, 1), {0, 0, -5, 1});
  expect_near(v * glm::dvec4(1, 1, 0, 1), {1, 1, -5, 1});
}

TEST(ViewMatrix, LookingAlongMinusXFromPlusX) {
  Camera camera;
  camera.eye = {5, 0, 0};
  const glm::dmat4 v = view_matrix(camera);
  // forward (-1,0,0); side = forward x up = (0,0,-1); up' = (0,1,0).
  expect_near(v * glm::dvec4(4, 0, 0, 1), {0, 0, -1, 1});
  expect_near(v * glm::dvec4(5, 0, 1, 1), {-1, 0, 0, 1});
  expect_near(v * glm::dvec4(5, 1, 0, 1), {0, 1, 0, 1});
}

TEST(ViewMatrix, UpIsOrthogonalizedLikeGlu) {
  Camera tilted;
  tilted.up = {0, 2, 0.5};  // has a component along the view direction
  expect_near(view_matrix(tilted), view_matrix(Camera{}));
}

TEST(ViewMatrix, MatchesTheGluFormula) {
  Camera camera;
  camera.eye = {1, 2, 3};
  camera.center = {-1, 0.5, 0};
  camera.up = {0.2, 1, 0};
  const glm::dvec3 f = glm::normalize(camera.center - camera.eye);
  const glm::dvec3 s = glm::normalize(glm::cross(f, camera.up));
  const glm::dvec3 u = glm::cross(s, f);
  const glm::dmat4 v = view_matrix(camera);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(v[i][0], s[i], kEps);
    EXPECT_NEAR(v[i][1], u[i], kEps);
    EXPECT_NEAR(v[i][2], -f[i], kEps);
  }
  EXPECT_NEAR(v[3][0], -glm::dot(s, camera.eye), kEps);
  EXPECT_NEAR(v[3][1], -glm::dot(u, camera.eye), kEps);
  EXPECT_NEAR(v[3][2], glm::dot(f, camera.eye), kEps);
}

TEST(ProjectionMatrix, PerspectiveIsGluPerspectiveWithAspectWidthOverHeight) {
  Camera camera;
  camera.fovy_deg = 90;
  camera.near_plane = 1;
  camera.far_plane = 3;
  const glm::dmat4 p = projection_matrix(camera, 200, 100);
  glm::dmat4 expected(0.0);
  expected[0][0] = 0.5;  // cot(45°) / aspect 2
  expected[1][1] = 1;
  expected[2][2] = -2;  // -(3 + 1) / (3 - 1)
  expected[2][3] = -1;
  expected[3][2] = -3;  // -2 * 1 * 3 / (3 - 1)
  expect_near(p, expected);
  const glm::dvec4 near_point = p * glm::dvec4(0, 0, -1, 1);
  const glm::dvec4 far_point = p * glm::dvec4(0, 0, -3, 1);
  EXPECT_NEAR(near_point.z / near_point.w, -1, kEps);
  EXPECT_NEAR(far_point.z / far_point.w, 1, kEps);
}

TEST(ProjectionMatrix, PerspectiveFovyIsVertical) {
  Camera camera;
  camera.fovy_deg = 60;
  const glm::dmat4 p = projection_matrix(camera, 512, 512);
  EXPECT_NEAR(p[1][1], 1 / std::tan(M_PI / 6), kEps);
  EXPECT_NEAR(p[0][0], p[1][1], kEps);
}

TEST(ProjectionMatrix, OrthoIsGlOrtho) {
  Camera camera;
  camera.projection = Projection::ortho;
  camera.left = 0, camera.right = 4, camera.bottom = -1, camera.top = 3;
  camera.near_plane = -1, camera.far_plane = 3;
  const glm::dmat4 p = projection_matrix(camera, 10, 99);  // aspect does not matter
  glm::dmat4 expected(1.0);
  expected[0][0] = 0.5, expected[1][1] = 0.5, expected[2][2] = -0.5;
  expected[3] = {-1, -0.5, -0.5, 1};
  expect_near(p, expected);
}

TEST(Defaults, LightZeroIsWhiteTheOthersBlack) {
  EXPECT_EQ(default_light(0).diffuse, Color(1, 1, 1, 1));
  EXPECT_EQ(default_light(0).specular, Color(1, 1, 1, 1));
  for (int i = 1; i < 8; ++i) {
    EXPECT_EQ(default_light(i).diffuse, Color(0, 0, 0, 1)) << i;
    EXPECT_EQ(default_light(i).specular, Color(0, 0, 0, 1)) << i;
    EXPECT_EQ(default_light(i).ambient, Color(0, 0, 0, 1)) << i;
  }
  const Light light = default_light(3);
  EXPECT_EQ(light.position, glm::dvec4(0, 0, 1, 0));
  EXPECT_EQ(light.spot_direction, glm::dvec3(0, 0, -1));
  EXPECT_EQ(light.spot_cutoff_deg, 180);
  EXPECT_FALSE(light.attenuated());
}

TEST(Defaults, ShapesPerKind) {
  EXPECT_EQ(default_shape(ShapeKind::sphere).stacks, 16);
  EXPECT_EQ(default_shape(ShapeKind::cone).stacks, 8);
  EXPECT_EQ(default_shape(ShapeKind::cylinder).stacks, 1);
  EXPECT_EQ(default_shape(ShapeKind::torus).inner_radius, 0.25);
  EXPECT_EQ(default_shape(ShapeKind::torus).sides, 16);
  EXPECT_EQ(default_shape(ShapeKind::torus).rings, 32);
  EXPECT_EQ(default_shape(ShapeKind::disk).inner_radius, 0);
  EXPECT_EQ(default_shape(ShapeKind::disk).loops, 1);
  EXPECT_EQ(default_shape(ShapeKind::square).subdivisions, (std::array<int, 2>{1, 1}));
  EXPECT_EQ(default_shape(ShapeKind::teapot).kind, ShapeKind::teapot);
}

}  // namespace
}  // namespace glint
