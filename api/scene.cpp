// The scene model's defaults and the matrices of its transforms, computed as
// the GL 2.1 fixed-function pipeline and GLU 9.0 compute them, in double.
#include "api/scene.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <numbers>

namespace glint {
namespace {

double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

glm::dmat4 translate_matrix(const std::array<double, 16>& v) {
  glm::dmat4 m(1.0);
  m[3] = glm::dvec4(v[0], v[1], v[2], 1.0);
  return m;
}

glm::dmat4 scale_matrix(const std::array<double, 16>& v) {
  glm::dmat4 m(1.0);
  m[0][0] = v[0];
  m[1][1] = v[1];
  m[2][2] = v[2];
  return m;
}

// A length whose squares neither overflowed nor underflowed: glm::length is
// then exact enough, and the plain forms keep their bits.
bool plain_length_safe(double length) { return length > 1e-150 && length < 1e150; }
bool squares_safe(const glm::dvec3& v) { return plain_length_safe(glm::length(v)); }

// glm::normalize as before where its squares are safe (the same bits), the
// rescaled form beyond (an axis or a view of 1e300 or 1e-300).
glm::dvec3 normalize_any(const glm::dvec3& v) { return squares_safe(v) ? glm::normalize(v) : normalized(v); }

// glRotate (GL 2.1 spec §2.11.2): the axis is normalized first, as GL does.
glm::dmat4 rotate_matrix(const std::array<double, 16>& v) {
  const glm::dvec3 axis = normalize_any(glm::dvec3(v[1], v[2], v[3]));
  const double c = std::cos(radians(v[0]));
  const double s = std::sin(radians(v[0]));
  const double x = axis.x, y = axis.y, z = axis.z;
  glm::dmat4 m(1.0);  // m[column][row]
  m[0] = {x * x * (1 - c) + c, y * x * (1 - c) + z * s, x * z * (1 - c) - y * s, 0};
  m[1] = {x * y * (1 - c) - z * s, y * y * (1 - c) + c, y * z * (1 - c) + x * s, 0};
  m[2] = {x * z * (1 - c) + y * s, y * z * (1 - c) - x * s, z * z * (1 - c) + c, 0};
  return m;
}

glm::dmat4 step_matrix(const TransformStep& step) {
  switch (step.kind) {
    case TransformStep::Kind::translate:
      return translate_matrix(step.values);
    case TransformStep::Kind::rotate:
      return rotate_matrix(step.values);
    case TransformStep::Kind::scale:
      return scale_matrix(step.values);
    case TransformStep::Kind::matrix:
      return glm::make_mat4(step.values.data());  // column-major, as glMultMatrixd
  }
  assert(!"glint::step_matrix(): unknown step kind");
  return glm::dmat4(1.0);
}

}  // namespace

Light default_light(int index) {
  assert(index >= 0 && index < 8 && "glint::default_light(): index out of range");
  Light light;
  if (index == 0) {
    light.diffuse = {1, 1, 1, 1};
    light.specular = {1, 1, 1, 1};
  }
  return light;
}

Shape default_shape(ShapeKind kind) {
  Shape shape;
  shape.kind = kind;
  switch (kind) {
    case ShapeKind::cone:
      shape.stacks = 8;
      break;
    case ShapeKind::cylinder:
      shape.stacks = 1;
      break;
    case ShapeKind::torus:
      shape.inner_radius = 0.25;
      break;
    default:  // the struct's own defaults are the sphere's, the disk's, ...
      break;
  }
  return shape;
}

glm::dmat4 model_matrix(const std::vector<TransformStep>& steps) {
  glm::dmat4 m(1.0);
  for (const TransformStep& step : steps) m = m * step_matrix(step);  // post-multiply, as GL
  return m;
}

glm::dvec3 rescaled(const glm::dvec3& v) {
  const double largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  return largest > 0 && std::isfinite(largest) ? v / largest : v;
}

double length_of(const glm::dvec3& v) {
  const double plain = glm::length(v);
  if (plain_length_safe(plain)) return plain;
  const double largest = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  return largest > 0 && std::isfinite(largest) ? largest * glm::length(v / largest) : plain;
}

glm::dvec3 normalized(const glm::dvec3& v) {
  const double plain = glm::length(v);
  if (plain_length_safe(plain)) return v / plain;
  const glm::dvec3 r = rescaled(v);  // |r| in [1, sqrt 3] unless v is zero or not finite
  const double length = glm::length(r);
  return length > 0 && std::isfinite(length) ? r / length : glm::dvec3(0);
}

// gluLookAt as GLU 9.0's libutil/project.c computes it: side = f × up and
// up' = side × f, with only f and side normalized. An eye at 1e300 is still
// a direction (the validator accepts any finite number): rescaled there.
glm::dmat4 view_matrix(const Camera& camera) {
  const glm::dvec3 forward = normalize_any(camera.center - camera.eye);
  const glm::dvec3 up = squares_safe(camera.up) ? camera.up : rescaled(camera.up);
  const glm::dvec3 side = normalize_any(glm::cross(forward, up));
  const glm::dvec3 true_up = glm::cross(side, forward);
  glm::dmat4 m(1.0);  // rows: side, up, -forward
  for (int i = 0; i < 3; ++i) {
    m[i][0] = side[i];
    m[i][1] = true_up[i];
    m[i][2] = -forward[i];
  }
  glm::dmat4 translate(1.0);
  translate[3] = glm::dvec4(-camera.eye, 1.0);
  return m * translate;
}

// gluPerspective (GLU 9.0 project.c) with aspect = width / height, or glOrtho
// (GL 2.1 spec §2.11.2).
glm::dmat4 projection_matrix(const Camera& camera, int width, int height) {
  const double n = camera.near_plane, f = camera.far_plane;
  glm::dmat4 m(1.0);
  if (camera.projection == Projection::perspective) {
    const double aspect = static_cast<double>(width) / height;
    const double half = radians(camera.fovy_deg / 2);
    const double cotangent = std::cos(half) / std::sin(half);
    m[0][0] = cotangent / aspect;
    m[1][1] = cotangent;
    m[2][2] = -(f + n) / (f - n);
    m[2][3] = -1;
    m[3][2] = -2 * n * f / (f - n);
    m[3][3] = 0;
    return m;
  }
  const double l = camera.left, r = camera.right, b = camera.bottom, t = camera.top;
  m[0][0] = 2 / (r - l);
  m[1][1] = 2 / (t - b);
  m[2][2] = -2 / (f - n);
  m[3] = {-(r + l) / (r - l), -(t + b) / (t - b), -(f + n) / (f - n), 1};
  return m;
}

}  // namespace glint
