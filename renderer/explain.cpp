#include "renderer/explain.h"

#include <algorithm>
#include <cmath>

#include "api/detail.h"
#include "api/terms.h"
#include "renderer/reference_shapes.h"
#include "renderer/shapes.h"

namespace glint {
namespace {

using reference_detail::Ray;
using reference_detail::TriangleMesh;
using reference_detail::winding_sign;

template <typename T>
glm::dvec3 vec3_at(const std::vector<T>& xyz, std::uint32_t index) {
  return {xyz[index * 3], xyz[index * 3 + 1], xyz[index * 3 + 2]};
}

glm::dvec3 dehomogenize(const glm::dvec4& p) { return glm::dvec3(p) / p.w; }

// The GL triangle under the eye ray, its vertices lit with light_point(), and
// what the shade model makes of them.
std::optional<ExplainedTriangle> explain_triangle(const Scene& drawn, const Object& object,
                                                  const ReferenceSample& sample) {
  const glm::dmat4 modelview = view_matrix(drawn.camera) * model_matrix(object.transform);
  const glm::dmat3 linear(modelview);
  const double determinant = glm::determinant(linear);
  if (!(determinant != 0) || !std::isfinite(determinant)) return std::nullopt;
  const glm::dmat4 inverse = glm::inverse(modelview);
  const glm::dmat3 normal_matrix = glm::transpose(glm::inverse(linear));
  // The segment's end points in object space (right for projective steps too;
  // only the triangle and its weights are wanted, not t).
  const glm::dvec4 start = inverse * glm::dvec4(sample.ray_origin, 1);
  const glm::dvec4 end = inverse * glm::dvec4(sample.ray_origin + sample.ray_direction, 1);
  if (!(start.w * end.w > 0)) return std::nullopt;
  Ray ray;
  ray.origin = dehomogenize(start);
  ray.direction = dehomogenize(end) - ray.origin;
  const TriangleMesh mesh(object.shape, normal_matrix);
  const auto hit = mesh.intersect(ray);
  if (!hit || hit->triangle < 0) return std::nullopt;

  const MeshData data = tessellate(object.shape);
  const Shape& shape = object.shape;
  const bool user = shape.kind == ShapeKind::mesh;
  ExplainedTriangle out;
  out.triangle = hit->triangle;
  out.weights = {1 - hit->u - hit->v, hit->u, hit->v};
  // GL's facing: the winding in window space (a mirroring modelview and
  // glFrontFace(GL_CW) each reverse it), as the reference renderer decides it.
  const glm::dvec3 winding_eye =
      winding_sign(determinant, object.front_face) * (normal_matrix * rescaled(hit->facing_normal));
  const glm::dvec3 position_eye = dehomogenize(modelview * glm::dvec4(hit->position, 1));
  out.back = seen_from_back(drawn.camera, winding_eye, position_eye);
  const bool two_sided_back = out.back && drawn.light_model.two_side;
  const Material& material = two_sided_back ? object.back_material : object.material;
  const std::vector<EyeLight> lights = eye_lights(drawn);
  const auto first = static_cast<std::size_t>(hit->triangle) * 3;
  glm::dvec3 blended_position(0), blended_normal(0);
  glm::dvec4 primary(0);
  glm::dvec3 secondary(0);
  for (int k = 0; k < 3; ++k) {
    ExplainedVertex& vertex = out.vertices[k];
    vertex.index = data.indices[first + k];
    const glm::dvec3 p = user ? vec3_at(shape.positions, vertex.index) : vec3_at(data.positions, vertex.index);
    const glm::dvec3 n = user && !shape.normals.empty() ? vec3_at(shape.normals, vertex.index)
                                                         : vec3_at(data.normals, vertex.index);
    vertex.position_eye = dehomogenize(modelview * glm::dvec4(p, 1));
    vertex.normal_eye = normalized(normal_matrix * rescaled(n));
    vertex.lit = light_point(drawn.light_model, lights, material, vertex.position_eye,
                             two_sided_back ? -vertex.normal_eye : vertex.normal_eye);
    blended_position += out.weights[k] * vertex.position_eye;
    blended_normal += out.weights[k] * vertex.normal_eye;
    primary += out.weights[k] * vertex.lit.primary;
    secondary += out.weights[k] * vertex.lit.secondary;
  }
  out.normal_eye = normalized(blended_normal);
  switch (object.shade_model) {
    case ShadeModel::flat:  // the provoking vertex: the last (§2.14.7)
      out.predicted = out.vertices[2].lit.sum();
      break;
    case ShadeModel::smooth:  // the colours interpolated, then summed (§3.9)
      out.predicted = LitColor{primary, secondary}.sum();
      break;
    case ShadeModel::phong:  // the position and unit normals interpolated, lit per fragment
      out.predicted = light_point(drawn.light_model, lights, material, blended_position,
                                  two_sided_back ? -out.normal_eye : out.normal_eye)
                          .sum();
      break;
  }
  return out;
}

}  // namespace

int to_8bit(double c) { return static_cast<int>(std::lround(std::clamp(c, 0.0, 1.0) * 255)); }

PixelExplanation explain_pixel(const Scene& scene, int x, int y) {
  const Scene selected = select_terms(scene);
  PixelExplanation out;
  out.x = x;
  out.y = y;
  out.shade_model = scene.shade_model;
  out.sample = trace_reference_sample(selected, x + 0.5, scene.height - 1 - y + 0.5);
  if (!out.sample.hit) return out;
  const auto index = static_cast<std::size_t>(out.sample.object);
  out.shade_model = selected.objects[index].shade_model;
  // What GL draws: detail "auto" resolved to its counts.
  if (any_automatic(selected)) {
    const Scene drawn = resolve_detail(selected);
    out.gl = explain_triangle(drawn, drawn.objects[index], out.sample);
  } else {
    out.gl = explain_triangle(selected, selected.objects[index], out.sample);
  }
  return out;
}

}  // namespace glint
