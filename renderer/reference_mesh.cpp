// Ray intersection with triangle shapes: the triangles of tessellate(shape)
// (the same ones the GL path draws), carried to double, under a bounding
// volume hierarchy; Moller-Trumbore per triangle.
//
// Facing: a triangle's counter-clockwise side is the one its winding faces,
// (b - a) x (c - a), as GL decides it in window space (GL 2.1 §2.14.1
// eq. 2.6); the renderer turns it for an object's frontFace "cw". The teapot
// is no exception: freeglut winds it clockwise seen from outside
// (renderer/shapes_teapot.cpp), so under lightModel.twoSide its outside is
// lit as back faces here as in GL, and frontFace "cw" makes it the front.
#include <algorithm>
#include <cmath>
#include <limits>

#include "renderer/reference_shapes.h"
#include "renderer/shapes.h"

namespace glint::reference_detail {
namespace {

constexpr std::uint32_t kLeafSize = 4;

template <typename T>
glm::dvec3 vec3_at(const std::vector<T>& xyz, std::uint32_t index) {
  return {xyz[index * 3], xyz[index * 3 + 1], xyz[index * 3 + 2]};
}

// The slab test: does the ray meet the box within [t_min, t_max]?
struct RaySlabs {
  glm::dvec3 origin, inverse;
  bool parallel[3];

  explicit RaySlabs(const Ray& ray) : origin(ray.origin) {
    for (int axis = 0; axis < 3; ++axis) {
      parallel[axis] = ray.direction[axis] == 0;
      inverse[axis] = parallel[axis] ? 0 : 1 / ray.direction[axis];
    }
  }
  bool meets(const glm::dvec3& lo, const glm::dvec3& hi, double t_min, double t_max) const {
    for (int axis = 0; axis < 3; ++axis) {
      if (parallel[axis]) {
        if (origin[axis] < lo[axis] || origin[axis] > hi[axis]) return false;
        continue;
      }
      double t0 = (lo[axis] - origin[axis]) * inverse[axis];
      double t1 = (hi[axis] - origin[axis]) * inverse[axis];
      if (t0 > t1) std::swap(t0, t1);
      t_min = std::max(t_min, t0);
      t_max = std::min(t_max, t1);
      if (t_min > t_max) return false;
    }
    return true;
  }
};

}  // namespace

// The user's mesh keeps its double positions and normals (tessellate()
// rounds them to float for GL; its triangle list and computed normals are
// used as they are). Every other shape is tessellate()'s, float-exact.
TriangleMesh::TriangleMesh(const Shape& shape, const glm::dmat3& normal_matrix) {
  const MeshData mesh = tessellate(shape);
  const bool user = shape.kind == ShapeKind::mesh;
  const auto position = [&](std::uint32_t i) {
    return user ? vec3_at(shape.positions, i) : vec3_at(mesh.positions, i);
  };
  // n / |normal_matrix n|: unit once in eye space; a zero normal stays zero.
  const auto normal = [&](std::uint32_t i) {
    const glm::dvec3 n = rescaled(user && !shape.normals.empty() ? vec3_at(shape.normals, i)
                                                                 : vec3_at(mesh.normals, i));
    const double eye_length = length_of(normal_matrix * n);
    return eye_length > 0 && std::isfinite(eye_length) ? n / eye_length : n;
  };
  triangles_.reserve(mesh.triangle_count());
  for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
    const std::uint32_t ia = mesh.indices[i], ib = mesh.indices[i + 1], ic = mesh.indices[i + 2];
    const glm::dvec3 a = position(ia);
    const glm::dvec3 edge1 = position(ib) - a;
    const glm::dvec3 edge2 = position(ic) - a;
    const glm::dvec3 area = glm::cross(edge1, edge2);
    // No area, no fragments (GL draws nothing), and no facing to decide.
    if (!(glm::dot(area, area) > 0)) continue;
    triangles_.push_back(
        {a, edge1, edge2, normal(ia), normal(ib), normal(ic), static_cast<std::uint32_t>(i / 3)});
  }
  if (!triangles_.empty()) build(0, static_cast<std::uint32_t>(triangles_.size()), 0);
}

// Median split along the longest axis of the centroids' bounds; nodes in
// depth-first order (an inner node's left child follows it).
std::uint32_t TriangleMesh::build(std::uint32_t first, std::uint32_t count, int depth) {
  const std::uint32_t index = static_cast<std::uint32_t>(nodes_.size());
  nodes_.push_back({});
  glm::dvec3 lo(std::numeric_limits<double>::infinity()), hi(-lo);
  glm::dvec3 c_lo = lo, c_hi = hi;
  const auto centroid = [](const Triangle& t) { return t.a + (t.edge1 + t.edge2) / 3.0; };
  for (std::uint32_t i = first; i < first + count; ++i) {
    const Triangle& t = triangles_[i];
    for (const glm::dvec3& p : {t.a, t.a + t.edge1, t.a + t.edge2}) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    c_lo = glm::min(c_lo, centroid(t));
    c_hi = glm::max(c_hi, centroid(t));
  }
  nodes_[index] = {lo, hi, first, count};
  const glm::dvec3 extent = c_hi - c_lo;
  if (count <= kLeafSize || depth >= 48 || !(std::max({extent.x, extent.y, extent.z}) > 0))
    return index;

  const int axis = extent.x >= extent.y && extent.x >= extent.z ? 0 : extent.y >= extent.z ? 1 : 2;
  const std::uint32_t half = count / 2;
  std::nth_element(triangles_.begin() + first, triangles_.begin() + first + half,
                   triangles_.begin() + first + count, [&](const Triangle& a, const Triangle& b) {
                     return centroid(a)[axis] < centroid(b)[axis];
                   });
  build(first, half, depth + 1);
  const std::uint32_t right = build(first + half, count - half, depth + 1);
  nodes_[index].first = right;
  nodes_[index].count = 0;
  return index;
}

std::optional<Hit> TriangleMesh::intersect(const Ray& ray) const {
  if (nodes_.empty()) return std::nullopt;
  const RaySlabs slabs(ray);
  double best_t = ray.t_max;
  const Triangle* best = nullptr;
  double best_u = 0, best_v = 0;

  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& node = nodes_[stack[--top]];
    if (!slabs.meets(node.lo, node.hi, ray.t_min, best_t)) continue;
    if (node.count == 0) {
      const std::uint32_t self = static_cast<std::uint32_t>(&node - nodes_.data());
      stack[top++] = node.first;  // right
      stack[top++] = self + 1;    // left, visited first
      continue;
    }
    for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
      // Moller-Trumbore, double; edges inclusive so that shared edges leave no crack.
      const Triangle& tri = triangles_[i];
      const glm::dvec3 p = glm::cross(ray.direction, tri.edge2);
      const double det = glm::dot(tri.edge1, p);
      if (det == 0) continue;  // the ray lies in the triangle's plane
      const double inverse = 1 / det;
      const glm::dvec3 s = ray.origin - tri.a;
      const double u = glm::dot(s, p) * inverse;
      if (u < 0 || u > 1) continue;
      const glm::dvec3 q = glm::cross(s, tri.edge1);
      const double v = glm::dot(ray.direction, q) * inverse;
      if (v < 0 || u + v > 1) continue;
      const double t = glm::dot(tri.edge2, q) * inverse;
      // Strictly nearer, or the first of equals (GL_LESS keeps the first drawn).
      if (t < ray.t_min || t > best_t || (best && t == best_t)) continue;
      best_t = t;
      best = &tri;
      best_u = u;
      best_v = v;
    }
  }
  if (!best) return std::nullopt;
  Hit hit;
  hit.t = best_t;
  hit.position = best->a + best_u * best->edge1 + best_v * best->edge2;
  hit.normal =
      (1 - best_u - best_v) * best->normal_a + best_u * best->normal_b + best_v * best->normal_c;
  hit.facing_normal = glm::cross(best->edge1, best->edge2);
  hit.triangle = best->index;
  hit.u = best_u;
  hit.v = best_v;
  return hit;
}

}  // namespace glint::reference_detail
