// Tessellation of the contract's shapes, exactly as freeglut 3.4 (glutSolid*)
// and GLU 9.0 (gluCylinder, gluDisk) cut them: the same vertices, normals,
// winding and strip order, with strips, fans and quad strips split into
// independent triangles the way GL splits them, so that the provoking vertex
// (GL's last-vertex rule, GL 2.1 spec §2.14.7 Table 2.12) of each triangle is
// the vertex GL would have used for flat shading.
#pragma once

#include <cstdint>
#include <vector>

#include "api/scene.h"

namespace glint {

struct MeshData {
  std::vector<float> positions;        // x,y,z per vertex, object space
  std::vector<float> normals;          // x,y,z per vertex, object space (not necessarily unit)
  std::vector<std::uint32_t> indices;  // GL_TRIANGLES; CCW front; provoking vertex last
  std::size_t vertex_count() const { return positions.size() / 3; }
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// Builds the shape's triangles. The shape has been validated (api/parse.h).
MeshData tessellate(const Shape& shape);

}  // namespace glint
