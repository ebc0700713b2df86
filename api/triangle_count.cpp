// Closed forms for renderer/shapes.cpp's tessellations (see the comments
// there for where each comes from). Counts are of triangles that reach
// MeshData: triangles naming one vertex twice (the pole-repeating strips of
// freeglut's sphere and cone) are dropped there and not counted here.
// tests/renderer/shapes_test.cpp checks every formula against tessellate().
#include "api/triangle_count.h"

#include <algorithm>
#include <cmath>

#include "api/limits.h"

namespace glint {
namespace {

using Count = std::int64_t;

// gluDisk(inner, outer, slices, loops): a fan of `slices` for the innermost
// loop when inner == 0, a quad strip (2 per slice) for every other loop.
Count glu_disk(double inner, double outer, int slices, int loops) {
  slices = std::min(slices, kMaxGluSlices);  // GLU cuts, as renderer/shapes_glu.cpp
  if (slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer) return 0;
  const Count strip_loops = inner == 0.0 ? loops - 1 : loops;
  return (inner == 0.0 ? slices : 0) + strip_loops * 2 * slices;
}

// gluCylinder's side: a quad strip per stack; nothing when GLU rejects it.
Count glu_cylinder_side(double radius, double height, int slices, int stacks) {
  slices = std::min(slices, kMaxGluSlices);
  if (slices < 2 || stacks < 1 || radius < 0.0 || height < 0.0) return 0;
  // quad.c's length test, in its types: sqrt(0f * 0f + height^2) as a float.
  if (static_cast<float>(std::sqrt(0.0f * 0.0f + height * height)) == 0.0f) return 0;
  return Count{2} * slices * stacks;
}

}  // namespace

std::int64_t triangle_count(const Shape& shape) {
  const Count slices = shape.slices, stacks = shape.stacks;
  switch (shape.kind) {
    case ShapeKind::sphere:  // 2 per slice per stack, less the pole strips' degenerate halves
      return shape.slices >= 2 && shape.stacks >= 2 ? 2 * slices * (stacks - 1) : 0;
    case ShapeKind::cone:  // the base's fan-like strip, then 2 per slice per stack
      return shape.slices >= 2 && shape.stacks >= 1 ? slices * (2 * stacks + 1) : 0;
    case ShapeKind::torus:
      return shape.sides >= 2 && shape.rings >= 2 ? Count{2} * shape.sides * shape.rings : 0;
    case ShapeKind::cylinder:
      return glu_cylinder_side(shape.radius, shape.height, shape.slices, shape.stacks) +
             2 * glu_disk(0.0, shape.radius, shape.slices, 1);
    case ShapeKind::disk:
      return glu_disk(shape.inner_radius, shape.outer_radius, shape.slices, shape.loops);
    case ShapeKind::square: {
      const Count n = shape.subdivisions[0], m = shape.subdivisions[1];
      return n >= 1 && m >= 1 ? 2 * n * m : 0;
    }
    case ShapeKind::cube:
      return 6 * 2;
    case ShapeKind::teapot:
      return 32 * 7 * 7 * 2;  // 32 patches, 7 x 7 cells of 2
    case ShapeKind::tetrahedron:
      return 4;
    case ShapeKind::octahedron:
      return 8;
    case ShapeKind::dodecahedron:
      return 12 * 3;  // pentagons cut in three
    case ShapeKind::icosahedron:
      return 20;
    case ShapeKind::mesh:
      return shape.indices.empty() ? static_cast<Count>(shape.positions.size() / 9)
                                   : static_cast<Count>(shape.indices.size() / 3);
    case ShapeKind::model:
      return shape.model_triangles;  // the catalog's count (api/model_catalog.h)
  }
  return 0;
}

}  // namespace glint
