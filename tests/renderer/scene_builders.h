// Small builders for the conformance scenes (conformance_scenes.cpp,
// conformance_random.cpp): api/scene.h structs stated the way a GL program
// states them (glTranslate, glLightfv, twColor ...), with docs/SCENE.md's
// defaults where nothing is said.
#pragma once

#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <initializer_list>
#include <utility>
#include <vector>

#include "api/scene.h"

namespace glint::test::build {

// Small images keep the suite fast; every feature still covers hundreds of pixels.
inline constexpr int kSize = 128;

// ---------------------------------------------------------------- builders

inline TransformStep step(TransformStep::Kind kind, std::initializer_list<double> values) {
  TransformStep s;
  s.kind = kind;
  std::size_t i = 0;
  for (double v : values) s.values[i++] = v;
  return s;
}
inline TransformStep translate(double x, double y, double z) {
  return step(TransformStep::Kind::translate, {x, y, z});
}
inline TransformStep rotate(double angle_deg, double x, double y, double z) {
  return step(TransformStep::Kind::rotate, {angle_deg, x, y, z});
}
inline TransformStep scale(double x, double y, double z) {
  return step(TransformStep::Kind::scale, {x, y, z});
}
inline TransformStep scale(double s) { return scale(s, s, s); }
inline TransformStep matrix(const glm::dmat4& m) {
  TransformStep s;
  s.kind = TransformStep::Kind::matrix;
  const double* v = glm::value_ptr(m);
  for (std::size_t i = 0; i < 16; ++i) s.values[i] = v[i];
  return s;
}

inline Color rgb(double r, double g, double b, double a = 1) { return {r, g, b, a}; }
inline Color gray(double g) { return {g, g, g, 1}; }

inline Material material(Color ambient, Color diffuse, Color specular = gray(0),
                         double shininess = 0, Color emission = gray(0)) {
  Material m;
  m.ambient = ambient;
  m.diffuse = diffuse;
  m.specular = specular;
  m.shininess = shininess;
  m.emission = emission;
  return m;
}
// TW's twColor: ambient and diffuse alike, with a specular highlight.
inline Material shiny(Color color, Color specular, double shininess) {
  return material(color, color, specular, shininess);
}

inline Shape shape(ShapeKind kind) { return default_shape(kind); }
inline Shape sphere(int slices, int stacks, double radius = 1) {
  Shape s = shape(ShapeKind::sphere);
  s.slices = slices;
  s.stacks = stacks;
  s.radius = radius;
  return s;
}
inline Shape square(int n, int m) {
  Shape s = shape(ShapeKind::square);
  s.subdivisions = {n, m};
  return s;
}
// A faceted bipyramid ("jewel") as a mesh without normals: no vertex is
// shared between triangles, so each gets its face's normal.
inline Shape jewel(int sides, double radius, double top, double bottom) {
  Shape s = shape(ShapeKind::mesh);
  const double pi = std::acos(-1.0);
  auto rim = [&](int i) {
    const double a = 2 * pi * i / sides;
    return glm::dvec3(radius * std::cos(a), radius * std::sin(a), 0);
  };
  auto push = [&s](const glm::dvec3& p) { s.positions.insert(s.positions.end(), {p.x, p.y, p.z}); };
  for (int i = 0; i < sides; ++i) {
    const glm::dvec3 a = rim(i), b = rim(i + 1);
    push(a), push(b), push({0, 0, top});      // CCW seen from outside (+z half)
    push(b), push(a), push({0, 0, -bottom});  // CCW seen from outside (-z half)
  }
  return s;
}

inline Object object(Shape shape, std::vector<TransformStep> transform, const Material& m,
                     ShadeModel shade) {
  Object o;
  o.shape = std::move(shape);
  o.transform = std::move(transform);
  o.material = m;
  o.back_material = m;  // docs/SCENE.md: backMaterial defaults to material
  o.shade_model = shade;
  return o;
}

inline Light directional(glm::dvec3 from, Color diffuse, Color specular, Color ambient = gray(0)) {
  Light l;
  l.position = glm::dvec4(from, 0);
  l.diffuse = diffuse;
  l.specular = specular;
  l.ambient = ambient;
  return l;
}
inline Light point(glm::dvec3 at, Color diffuse, Color specular, Color ambient = gray(0)) {
  Light l = directional(at, diffuse, specular, ambient);
  l.position.w = 1;
  return l;
}
inline Light spot(glm::dvec3 at, glm::dvec3 direction, double cutoff_deg, double exponent,
                  Color color) {
  Light l = point(at, color, color);
  l.spot_direction = direction;
  l.spot_cutoff_deg = cutoff_deg;
  l.spot_exponent = exponent;
  return l;
}
inline Light attenuated(Light l, double k0, double k1, double k2) {
  l.constant_attenuation = k0;
  l.linear_attenuation = k1;
  l.quadratic_attenuation = k2;
  return l;
}

inline Scene base_scene(ShadeModel shade) {
  Scene s;
  s.width = kSize;
  s.height = kSize;
  s.shade_model = shade;
  s.lights.clear();
  return s;
}

// A square of side `side` centred on the origin in the xy plane, after `pre`.
inline std::vector<TransformStep> centred_square(double side, std::vector<TransformStep> pre = {}) {
  pre.push_back(scale(side));
  pre.push_back(translate(-0.5, -0.5, 0));
  return pre;
}

}  // namespace glint::test::build
