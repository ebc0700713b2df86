// Internals of renderer/shapes.cpp, shared by the per-family tessellators
// (shapes_glut.cpp, shapes_teapot.cpp, shapes_glu.cpp). Not part of the
// renderer's interface: include renderer/shapes.h instead.
//
// MeshBuilder turns what a GL program sends (vertices, then strips, fans,
// quad strips or independent triangles over them) into the independent,
// indexed GL_TRIANGLES of MeshData, splitting each primitive exactly as Mesa's
// draw module does with GL's default last-vertex provoking convention, so
// that the last index of every triangle is the vertex GL would flat-shade
// it with (GL 2.1 §2.14.7, Table 2.12).
#pragma once

#include <cstdint>
#include <span>

#include "api/scene.h"
#include "renderer/shapes.h"

namespace glint::shapes_detail {

class MeshBuilder {
 public:
  explicit MeshBuilder(MeshData& mesh) : mesh_(mesh) {}

  // Appends one vertex; returns its index.
  std::uint32_t vertex(float x, float y, float z, float nx, float ny, float nz);
  std::uint32_t next_index() const { return static_cast<std::uint32_t>(mesh_.vertex_count()); }

  // One triangle (a, b, c), provoking vertex c. A triangle that names the
  // same vertex twice covers no pixel in GL; it is dropped (freeglut's sphere
  // and cone strips repeat their pole vertex and produce such triangles).
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
  void triangle_strip(std::span<const std::uint32_t> strip);  // GL_TRIANGLE_STRIP
  void triangle_fan(std::span<const std::uint32_t> fan);      // GL_TRIANGLE_FAN
  void quad_strip(std::span<const std::uint32_t> strip);      // GL_QUAD_STRIP

 private:
  MeshData& mesh_;
};

// freeglut 3.4.0 src/fg_geometry.c and src/fg_teapot.c.
void glut_sphere(const Shape& shape, MeshBuilder& out);
void glut_cone(const Shape& shape, MeshBuilder& out);
void glut_torus(const Shape& shape, MeshBuilder& out);
void glut_cube(const Shape& shape, MeshBuilder& out);
void glut_tetrahedron(MeshBuilder& out);
void glut_octahedron(MeshBuilder& out);
void glut_dodecahedron(MeshBuilder& out);
void glut_icosahedron(MeshBuilder& out);
void glut_teapot(const Shape& shape, MeshBuilder& out);

// GLU 9.0 src/libutil/quad.c.
void glu_cylinder_with_caps(const Shape& shape, MeshBuilder& out);
void glu_disk(const Shape& shape, MeshBuilder& out);

}  // namespace glint::shapes_detail
