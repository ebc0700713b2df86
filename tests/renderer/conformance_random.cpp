// The random conformance scenes: lights, materials, shapes, transforms and
// cameras drawn from fixed seeds, inside docs/SCENE.md's ranges.
#include <cmath>
#include <random>
#include <utility>

#include "tests/renderer/conformance_scenes.h"
#include "tests/renderer/scene_builders.h"

namespace glint::test {
namespace {

using namespace build;

// Distributions from std::mt19937's 32-bit words (fixed by [rand.predef]),
// so the scenes are the same with any standard library.
class Random {
 public:
  explicit Random(std::uint32_t seed) : engine_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(engine_()) / 4294967296.0);
  }
  int integer(int lo, int hi) {  // inclusive; the modulo bias is irrelevant here
    return lo + static_cast<int>(engine_() % static_cast<std::uint32_t>(hi - lo + 1));
  }
  bool chance(double p) { return uniform(0, 1) < p; }
  // Each component drawn in its own statement: the order in which function
  // arguments are evaluated is unspecified.
  glm::dvec3 vector(double lo, double hi) {
    const double x = uniform(lo, hi);
    const double y = uniform(lo, hi);
    const double z = uniform(lo, hi);
    return {x, y, z};
  }
  glm::dvec3 unit_vector() {
    for (;;) {
      const glm::dvec3 v = vector(-1, 1);
      const double len2 = glm::dot(v, v);
      if (len2 > 0.01 && len2 <= 1) return v / std::sqrt(len2);
    }
  }
  Color color(double lo, double hi, double alpha = 1) { return Color(vector(lo, hi), alpha); }

 private:
  std::mt19937 engine_;
};

Light random_light(Random& r, int index, const glm::dmat4& view) {
  Light l = default_light(index);
  l.enabled = r.chance(0.9);
  const int kind = r.integer(0, 2);  // directional, point, spot
  const glm::dvec3 from = r.unit_vector();
  if (kind == 0 && !r.chance(0.3)) {
    l.position = glm::dvec4(from, 0);
  } else {
    const double w =
        std::vector<double>{1, 1, 1, 0.5, 2}[static_cast<std::size_t>(r.integer(0, 4))];
    const glm::dvec3 at = from * r.uniform(1.8, 6);
    l.position = glm::dvec4(at * w, w);
    if (kind == 0) l.position.w = 0;  // a directional spotlight
  }
  if (kind == 2 || (kind == 0 && l.position.w == 0 && r.chance(0.2))) {
    const glm::dvec3 target = r.vector(-1, 1);
    const glm::dvec3 at = l.position.w != 0 ? glm::dvec3(l.position) / l.position.w : from * 4.0;
    l.spot_direction =
        glm::normalize(target - at) * r.uniform(0.5, 2);  // any length: GL normalizes
    l.spot_cutoff_deg = r.chance(0.1) ? 90 : r.uniform(8, 90);
    l.spot_exponent = r.chance(0.3) ? 0 : r.chance(0.1) ? 128 : r.uniform(0, 64);
  }
  if (r.chance(0.5)) {  // attenuation; set on directional lights too, where GL ignores it
    l.constant_attenuation = r.uniform(0.3, 1.5);
    l.linear_attenuation = r.uniform(0, 0.4);
    l.quadratic_attenuation = r.uniform(0, 0.15);
  }
  l.ambient = r.chance(0.5) ? r.color(0, 0.2) : gray(0);
  l.diffuse = r.color(0, 1);
  l.specular = r.color(0, 1);
  if (r.chance(0.15)) l.diffuse *= glm::dvec4(2.5, 2.5, 2.5, 1);  // overdriven
  if (r.chance(0.1)) {                                            // negative light
    const int channel = r.integer(0, 2);
    l.diffuse[channel] = r.uniform(-0.6, 0);
  }
  if (r.chance(0.25)) {
    // The same light stated in eye space: carried there by the view matrix.
    l.space = LightSpace::eye;
    l.position = view * l.position;
    l.spot_direction = glm::dmat3(view) * l.spot_direction;
  }
  return l;
}

// allow_zero_shininess: false in scenes with a spot or attenuated light,
// where Mesa's shininess-0 lighting is defective (see legacy_gl.cpp): the
// workaround there is exact only where n.h > 0, which a random scene does
// not guarantee. The hand-picked *-shininess-0 cases cover those lights.
Material random_material(Random& r, bool allow_zero_shininess) {
  Material m;
  m.ambient = r.color(0, 0.5);
  m.diffuse = r.color(0, 1, r.chance(0.2) ? r.uniform(0.2, 1) : 1);
  m.specular = r.chance(0.7) ? r.color(0, 1) : gray(0);
  m.emission = r.chance(0.15) ? r.color(0, 0.3) : gray(0);
  m.shininess = r.chance(0.15)  ? (allow_zero_shininess ? 0 : 1)
                : r.chance(0.1) ? 128
                                : r.uniform(1, 128);
  return m;
}

Shape random_shape(Random& r, std::vector<TransformStep>& centre) {
  const auto kind = static_cast<ShapeKind>(r.integer(0, static_cast<int>(ShapeKind::mesh)));
  Shape s = shape(kind);
  switch (kind) {
    case ShapeKind::sphere:
      s.slices = r.integer(5, 32);
      s.stacks = r.integer(3, 16);
      break;
    case ShapeKind::cube:
      s.size = r.uniform(0.7, 1.5);
      break;
    case ShapeKind::cone:
    case ShapeKind::cylinder: {  // along +z from z = 0: moved back to straddle the origin
      const bool cone = kind == ShapeKind::cone;
      s.slices = r.integer(5, 32);
      s.stacks = r.integer(1, cone ? 8 : 4);
      (cone ? s.base : s.radius) = cone ? r.uniform(0.5, 1) : r.uniform(0.4, 0.9);
      s.height = r.uniform(0.8, 1.6);
      centre.push_back(translate(0, 0, -0.5));
      break;
    }
    case ShapeKind::torus:
      s.sides = r.integer(5, 16);
      s.rings = r.integer(6, 32);
      s.inner_radius = r.uniform(0.1, 0.4);
      s.outer_radius = r.uniform(0.6, 1);
      break;
    case ShapeKind::disk:
      s.slices = r.integer(5, 32);
      s.loops = r.integer(1, 4);
      s.inner_radius = r.chance(0.5) ? 0 : r.uniform(0.1, 0.5);
      break;
    case ShapeKind::square:
      s.subdivisions[0] = r.integer(1, 16);
      s.subdivisions[1] = r.integer(1, 16);
      centre.push_back(scale(2));
      centre.push_back(translate(-0.5, -0.5, 0));
      break;
    case ShapeKind::teapot:
      s.size = r.uniform(0.5, 0.8);
      break;
    case ShapeKind::dodecahedron:  // radius sqrt(3): brought down to the others' size
      centre.push_back(scale(0.55));
      break;
    case ShapeKind::mesh: {
      const int sides = r.integer(3, 9);
      const double radius = r.uniform(0.6, 1);
      const double top = r.uniform(0.4, 1.2);
      const double bottom = r.uniform(0.4, 1.2);
      s = jewel(sides, radius, top, bottom);
      break;
    }
    default:  // tetrahedron, octahedron, icosahedron: radius 1
      break;
  }
  return s;
}

Object random_object(Random& r, const Scene& scene) {
  const glm::dvec3 offset = r.vector(-1.3, 1.3);
  std::vector<TransformStep> transform = {translate(offset.x, offset.y, offset.z)};
  const glm::dvec3 axis = r.unit_vector();
  transform.push_back(rotate(r.uniform(0, 360), axis.x, axis.y, axis.z));
  if (r.chance(0.3)) {
    const glm::dvec3 factors = r.vector(0.4, 1.2);
    transform.push_back(scale(factors.x, factors.y, factors.z));
  } else {
    transform.push_back(scale(r.uniform(0.5, 1)));
  }
  if (r.chance(0.1)) {
    glm::dmat4 shear(1.0);
    const int column = r.integer(0, 2);
    const int row = r.integer(0, 2);
    shear[column][row] += r.uniform(-0.5, 0.5);
    transform.push_back(matrix(shear));
  }
  std::vector<TransformStep> centre;
  Shape s = random_shape(r, centre);
  transform.insert(transform.end(), centre.begin(), centre.end());
  const ShadeModel shade = r.chance(0.5) ? ShadeModel::flat : ShadeModel::smooth;
  bool allow_zero_shininess = true;
  for (const Light& l : scene.lights)
    if (l.enabled && (l.spot() || (!l.directional() && l.attenuated())))
      allow_zero_shininess = false;
  Object o =
      object(std::move(s), std::move(transform), random_material(r, allow_zero_shininess), shade);
  if (scene.light_model.two_side && r.chance(0.6)) {
    o.back_material = random_material(r, allow_zero_shininess);
    // Shininess 0 on exactly one side puts Mesa on its general LIT path with
    // an exponent of 0, where llvmpipe's pow(0, 0) is 0 (its degenerate
    // path and docs/LIGHTING.md: 1) wherever n.h <= 0 < n.l: not glint's
    // to match. Both sides 0 or neither.
    double& front = o.material.shininess;
    double& back = o.back_material.shininess;
    if ((front == 0) != (back == 0)) (front == 0 ? front : back) = r.uniform(1, 128);
  }
  return o;
}

Camera random_camera(Random& r, double aspect) {
  Camera c;
  c.center = r.vector(-0.3, 0.3);
  const glm::dvec3 dir = r.unit_vector();
  c.eye = c.center + dir * r.uniform(4.5, 8);
  c.up = std::abs(dir.y) > 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0);
  c.near_plane = r.uniform(0.5, 1.5);
  c.far_plane = 30;
  if (r.chance(0.3)) {
    c.projection = Projection::ortho;
    const double half = r.uniform(2, 3);
    c.left = -half * aspect, c.right = half * aspect, c.bottom = -half, c.top = half;
  } else {
    c.fovy_deg = r.uniform(35, 60);
  }
  return c;
}

}  // namespace

Scene random_scene(std::uint32_t seed) {
  Random r(seed);
  Scene scene = base_scene(ShadeModel::smooth);
  if (r.chance(0.25)) scene.height = 96;
  if (r.chance(0.3)) scene.background = r.color(0, 0.3);
  scene.camera = random_camera(r, static_cast<double>(scene.width) / scene.height);
  scene.light_model.ambient = r.color(0, 0.3);
  scene.light_model.local_viewer = r.chance(0.5);
  scene.light_model.two_side = r.chance(0.4);
  scene.light_model.color_control =
      r.chance(0.4) ? ColorControl::separate_specular : ColorControl::single;
  const glm::dmat4 view = view_matrix(scene.camera);
  const int light_count = r.chance(0.05) ? 0 : r.integer(1, 8);
  for (int i = 0; i < light_count; ++i) scene.lights.push_back(random_light(r, i, view));
  const int object_count = r.integer(1, 4);
  for (int i = 0; i < object_count; ++i) scene.objects.push_back(random_object(r, scene));
  return scene;
}

std::vector<ConformanceCase> random_cases(int count, std::uint32_t first_seed) {
  std::vector<ConformanceCase> cases;
  for (int i = 0; i < count; ++i) {
    const std::uint32_t seed = first_seed + static_cast<std::uint32_t>(i);
    cases.push_back({"random-" + std::to_string(seed), "random", random_scene(seed)});
  }
  return cases;
}

}  // namespace glint::test
