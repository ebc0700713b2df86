// Internals of renderer/reference_renderer.cpp: ray-shape intersection in
// object space, in double precision. Not part of the renderer's interface:
// include renderer/reference_renderer.h instead.
//
// A ray is o + t d with t in [t_min, t_max]; d need not be unit (it is the
// eye-space ray carried into object space by the inverse modelview, so t is
// the same parameter in both spaces). Every intersector returns the nearest
// hit with t in that closed range, or nothing.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <vector>

#include "api/scene.h"

namespace glint::reference_detail {

struct Ray {
  glm::dvec3 origin{0};     // object space
  glm::dvec3 direction{0};  // object space, any length
  double t_min = 0, t_max = 1;
};

struct Hit {
  double t = 0;
  glm::dvec3 position{0};  // object space
  glm::dvec3 normal{0};    // object space, shading normal (any length)
  // Object space; decides facing (its side towards the ray is the
  // counter-clockwise side, the front under frontFace "ccw"). For analytic
  // shapes the outward surface normal (GLU and GLUT wind them
  // counter-clockwise from outside), for triangles the winding's
  // (b - a) x (c - a) (see reference_mesh.cpp).
  glm::dvec3 facing_normal{0};
  // Triangle shapes: which triangle of tessellate(shape) (its index in
  // MeshData::indices / 3) and the hit's barycentric weights of its second
  // and third vertices; -1 for analytic shapes.
  std::int64_t triangle = -1;
  double u = 0, v = 0;
};

// The sign that turns a Hit's facing_normal, carried to eye space by the
// normal matrix, into GL's front side: -1 where the modelview mirrors
// (determinant < 0) or the object's frontFace is "cw", not both.
inline double winding_sign(double determinant, FrontFace front_face) {
  return (determinant < 0) != (front_face == FrontFace::cw) ? -1 : 1;
}

// The analytic shapes: sphere, square, disk, cylinder, cone, torus.
bool is_analytic(ShapeKind kind);
std::optional<Hit> intersect_analytic(const Shape& shape, const Ray& ray);

// The roots of a x^2 + b x + c in ascending order, computed without the
// cancellation of the schoolbook formula; a == 0 falls back to the linear
// root. Returns the count (0, 1 or 2).
int solve_quadratic(double a, double b, double c, double roots[2]);

// Every shape drawn as triangles (cube, the GLUT polyhedra, teapot, mesh):
// the triangles of tessellate(shape) in double, under a bounding volume
// hierarchy. Normals are interpolated barycentrically as the GL path
// interpolates them (the vertex normals of the faceted solids are their face
// normals, so that is exact for them): each vertex normal is stored divided
// by the length `normal_matrix` gives it, so that the interpolated normal,
// carried to eye space by normal_matrix, is the interpolation of unit
// eye-space vertex normals (GL_NORMALIZE per vertex, docs/LIGHTING.md).
class TriangleMesh {
 public:
  TriangleMesh(const Shape& shape, const glm::dmat3& normal_matrix);
  std::optional<Hit> intersect(const Ray& ray) const;
  std::size_t triangle_count() const { return triangles_.size(); }

 private:
  struct Triangle {
    glm::dvec3 a, edge1, edge2;  // a, b - a, c - a
    glm::dvec3 normal_a, normal_b, normal_c;
    std::uint32_t index;  // in tessellate(shape)'s triangle list
  };
  struct Node {
    glm::dvec3 lo, hi;    // bounds
    std::uint32_t first;  // leaf: first triangle; inner: right child (left is next)
    std::uint32_t count;  // leaf: triangle count; inner: 0
  };
  std::uint32_t build(std::uint32_t first, std::uint32_t count, int depth);

  std::vector<Triangle> triangles_;
  std::vector<Node> nodes_;
};

}  // namespace glint::reference_detail
