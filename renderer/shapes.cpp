// tessellate(): the dispatch, the primitive splitting shared by every shape,
// and the two shapes that no library draws for us (TW's unit square and the
// user's mesh). The library shapes live in shapes_glut.cpp, shapes_teapot.cpp
// and shapes_glu.cpp.
#include "renderer/shapes.h"

#include <cassert>
#include <cmath>
#include <cstddef>
#include <vector>

#include "renderer/shapes_internal.h"

namespace glint {
namespace shapes_detail {

std::uint32_t MeshBuilder::vertex(float x, float y, float z, float nx, float ny, float nz) {
  const std::uint32_t index = next_index();
  mesh_.positions.insert(mesh_.positions.end(), {x, y, z});
  mesh_.normals.insert(mesh_.normals.end(), {nx, ny, nz});
  return index;
}

void MeshBuilder::triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  if (a == b || b == c || a == c) return;  // no area, no fragments: GL draws nothing
  mesh_.indices.insert(mesh_.indices.end(), {a, b, c});
}

// The splits below are Mesa's, for GL's default last-vertex provoking
// convention: src/gallium/auxiliary/draw/draw_decompose_tmp.h (the
// `last_vertex_last` branches), which the draw module (and so llvmpipe) uses
// to break every primitive into triangles.

// Strip triangle i is (i, i+1, i+2) for even i and (i+1, i, i+2) for odd i:
// the order keeps every triangle's winding that of the strip's first, and
// i+2, the provoking vertex of Table 2.12, stays last.
void MeshBuilder::triangle_strip(std::span<const std::uint32_t> strip) {
  for (std::size_t i = 0; i + 2 < strip.size(); ++i) {
    if (i % 2 == 0) {
      triangle(strip[i], strip[i + 1], strip[i + 2]);
    } else {
      triangle(strip[i + 1], strip[i], strip[i + 2]);
    }
  }
}

// Fan triangle i is (0, i+1, i+2), provoking vertex i+2.
void MeshBuilder::triangle_fan(std::span<const std::uint32_t> fan) {
  for (std::size_t i = 0; i + 2 < fan.size(); ++i) triangle(fan[0], fan[i + 1], fan[i + 2]);
}

// Quad j of a strip has vertices 2j..2j+3 (GL draws it as the polygon
// 2j, 2j+1, 2j+3, 2j+2) and flat-shades with 2j+3, the last of the four
// (Table 2.12). Mesa cuts it along the diagonal 2j..2j+3 into
// (2j+2, 2j, 2j+3) and (2j, 2j+1, 2j+3), so both halves end with 2j+3 and
// keep the quad's winding.
void MeshBuilder::quad_strip(std::span<const std::uint32_t> strip) {
  for (std::size_t i = 0; i + 3 < strip.size(); i += 2) {
    triangle(strip[i + 2], strip[i], strip[i + 3]);
    triangle(strip[i], strip[i + 1], strip[i + 3]);
  }
}

namespace {

// TW's twDrawUnitSquare as docs/SCENE.md defines it: vertex (i,j) at
// (i/n, j/m, 0), normal +z; quad (i,j) is the triangles (v00, v10, v11) and
// (v00, v11, v01), in that vertex order: the contract fixes it, so flat
// shading lights the first half at v11 and the second at v01 (GL's
// last-vertex rule for independent triangles).
void unit_square(const Shape& shape, MeshBuilder& out) {
  const int n = shape.subdivisions[0];
  const int m = shape.subdivisions[1];
  if (n < 1 || m < 1) return;
  const std::uint32_t base = out.next_index();
  for (int j = 0; j <= m; ++j) {
    for (int i = 0; i <= n; ++i) {
      out.vertex(static_cast<float>(static_cast<double>(i) / n),
                 static_cast<float>(static_cast<double>(j) / m), 0.0f, 0.0f, 0.0f, 1.0f);
    }
  }
  const auto at = [&](int i, int j) { return base + static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < m; ++j) {
    for (int i = 0; i < n; ++i) {
      out.triangle(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      out.triangle(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
}

// GL's initial current normal (GL 2.1 Table 6.5): what a vertex sent with no
// glNormal gets. Used where a mesh vertex's triangles have no area at all, so
// that no normal is ever zero (the shader normalizes: 0/0 would be NaN).
constexpr double kFallbackNormal[3] = {0.0, 0.0, 1.0};

// The user's triangles, as given. Without normals, each vertex gets the
// normalized sum of (b-a)x(c-a) over the triangles (a,b,c) using it: the
// cross product's length is twice the area, so the sum is area-weighted.
// Sums are taken in double from the double positions, then rounded once.
MeshData user_mesh(const Shape& shape) {
  MeshData mesh;
  const std::size_t vertex_count = shape.positions.size() / 3;
  mesh.positions.reserve(vertex_count * 3);
  for (double coordinate : shape.positions)
    mesh.positions.push_back(static_cast<float>(coordinate));

  if (shape.indices.empty()) {
    mesh.indices.reserve(vertex_count / 3 * 3);
    for (std::uint32_t i = 0; i + 2 < vertex_count; i += 3)
      mesh.indices.insert(mesh.indices.end(), {i, i + 1, i + 2});
  } else {
    mesh.indices.assign(shape.indices.begin(), shape.indices.end() - shape.indices.size() % 3);
  }
  for ([[maybe_unused]] std::uint32_t index : mesh.indices) {
    assert(index < vertex_count && "glint::tessellate(): mesh index out of range (validator bug)");
  }

  if (!shape.normals.empty()) {
    assert(shape.normals.size() == shape.positions.size() && "glint::tessellate(): normal count");
    mesh.normals.reserve(shape.normals.size());
    for (double component : shape.normals) mesh.normals.push_back(static_cast<float>(component));
    return mesh;
  }

  std::vector<double> sums(vertex_count * 3, 0.0);
  const auto& p = shape.positions;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::size_t a = mesh.indices[t] * 3, b = mesh.indices[t + 1] * 3,
                      c = mesh.indices[t + 2] * 3;
    const double u[3] = {p[b] - p[a], p[b + 1] - p[a + 1], p[b + 2] - p[a + 2]};
    const double v[3] = {p[c] - p[a], p[c + 1] - p[a + 1], p[c + 2] - p[a + 2]};
    const double cross[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                             u[0] * v[1] - u[1] * v[0]};
    for (std::size_t vertex : {a, b, c}) {
      for (int k = 0; k < 3; ++k) sums[vertex + k] += cross[k];
    }
  }
  mesh.normals.reserve(vertex_count * 3);
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const double* sum = &sums[v * 3];
    const double length = std::sqrt(sum[0] * sum[0] + sum[1] * sum[1] + sum[2] * sum[2]);
    // Degenerate (zero-area or cancelling) triangles only, or unused: no
    // direction to normalize; non-finite positions never pass the validator.
    const bool usable = length > 0 && std::isfinite(length);
    for (int k = 0; k < 3; ++k) {
      mesh.normals.push_back(static_cast<float>(usable ? sum[k] / length : kFallbackNormal[k]));
    }
  }
  return mesh;
}

}  // namespace
}  // namespace shapes_detail

MeshData tessellate(const Shape& shape) {
  using namespace shapes_detail;
  if (shape.kind == ShapeKind::mesh) return user_mesh(shape);

  MeshData mesh;
  MeshBuilder out(mesh);
  switch (shape.kind) {
    case ShapeKind::sphere:
      glut_sphere(shape, out);
      break;
    case ShapeKind::cube:
      glut_cube(shape, out);
      break;
    case ShapeKind::cone:
      glut_cone(shape, out);
      break;
    case ShapeKind::cylinder:
      glu_cylinder_with_caps(shape, out);
      break;
    case ShapeKind::torus:
      glut_torus(shape, out);
      break;
    case ShapeKind::disk:
      glu_disk(shape, out);
      break;
    case ShapeKind::square:
      unit_square(shape, out);
      break;
    case ShapeKind::teapot:
      glut_teapot(shape, out);
      break;
    case ShapeKind::tetrahedron:
      glut_tetrahedron(out);
      break;
    case ShapeKind::octahedron:
      glut_octahedron(out);
      break;
    case ShapeKind::dodecahedron:
      glut_dodecahedron(out);
      break;
    case ShapeKind::icosahedron:
      glut_icosahedron(out);
      break;
    case ShapeKind::mesh:
      break;  // handled above
    case ShapeKind::model:
      assert(!"glint::tessellate(): a model is drawn as the mesh it is (with_model_meshes)");
      break;
  }
  return mesh;
}

}  // namespace glint
