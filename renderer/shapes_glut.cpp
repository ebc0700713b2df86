// The freeglut 3.4.0 solids (src/fg_geometry.c): glutSolidSphere, -Cone,
// -Torus, -Cube, -Tetrahedron, -Octahedron, -Dodecahedron, -Icosahedron.
//
// Written from reading freeglut's source, not copied from it. What matters
// for "the same triangles" is reproduced deliberately:
// - the arithmetic: freeglut works in GLfloat, with sin/cos of a float angle
//   evaluated in double (fghCircleTable), cones and tori accumulate their
//   steps in float; every expression below keeps freeglut's types and order
//   of operations, so positions and normals come out bit-identical (x86-64,
//   SSE float, glibc libm, no FMA contraction under -std=c++20);
// - the vertex arrays and the order of the index strips, one
//   GL_TRIANGLE_STRIP per stack / side (fghDrawGeometrySolid draws
//   numParts > 1 parts as strips, a single part as GL_TRIANGLES);
// - the polyhedra's faceted vertex duplication (fghGenerateGeometryWithIndexArray)
//   and its triangulation of quads {0,1,2, 0,2,3} and pentagons
//   {0,1,2, 0,2,4, 4,2,3}; the tables are freeglut's data, transcribed.
// One difference: freeglut indexes with GLushort and warns that beyond 65535
// vertices "indices will wrap" (garbage); glint uses 32-bit indices and draws
// what freeglut meant to draw.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "renderer/shapes_internal.h"

namespace glint::shapes_detail {
namespace {

// fghCircleTable(n, halfCircle): n+1 samples of a (half) circle, the last a
// copy of the first (or exactly (-1, 0) for a half circle); a negative n runs
// clockwise. The angle step is a float, the product angle*i too.
struct CircleTable {
  std::vector<float> sin, cos;
};

CircleTable circle_table(int n, bool half_circle) {
  const int size = std::abs(n);
  const float angle = static_cast<float>(half_circle ? 1 : 2) *
                      static_cast<float>(std::numbers::pi) / static_cast<float>(n == 0 ? 1 : n);
  CircleTable table;
  table.sin.resize(size + 1);
  table.cos.resize(size + 1);
  table.sin[0] = 0.0f;
  table.cos[0] = 1.0f;
  for (int i = 1; i < size; ++i) {
    const float sample = angle * static_cast<float>(i);
    table.sin[i] = static_cast<float>(std::sin(static_cast<double>(sample)));
    table.cos[i] = static_cast<float>(std::cos(static_cast<double>(sample)));
  }
  table.sin[size] = half_circle ? 0.0f : table.sin[0];
  table.cos[size] = half_circle ? -1.0f : table.cos[0];
  return table;
}

// Index strips are built relative to the shape's first vertex, as freeglut
// builds them relative to its arrays; `base` moves them into the mesh.
void strip_pair(std::vector<std::uint32_t>& strip, std::uint32_t base, std::uint32_t a,
                std::uint32_t b) {
  strip.push_back(base + a);
  strip.push_back(base + b);
}

}  // namespace

// fghGenerateSphere + fghSphere: the top pole, stacks-1 rings of `slices`
// vertices from the top down (clockwise seen from +z), the bottom pole; then
// `stacks` strips, one per stack: the top and bottom ones fan around their
// pole by repeating it (every other strip triangle is degenerate).
void glut_sphere(const Shape& shape, MeshBuilder& out) {
  const float radius = static_cast<float>(shape.radius);
  const int slices = shape.slices, stacks = shape.stacks;
  if (slices < 1 || stacks < 2) return;  // freeglut: "nothing to generate"
  const CircleTable around = circle_table(-slices, false);
  const CircleTable down = circle_table(stacks, true);

  const std::uint32_t base = out.next_index();
  out.vertex(0.0f, 0.0f, radius, 0.0f, 0.0f, 1.0f);
  for (int i = 1; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const float x = around.cos[j] * down.sin[i];
      const float y = around.sin[j] * down.sin[i];
      const float z = down.cos[i];
      out.vertex(x * radius, y * radius, z * radius, x, y, z);
    }
  }
  out.vertex(0.0f, 0.0f, -radius, 0.0f, 0.0f, -1.0f);
  const std::uint32_t n = static_cast<std::uint32_t>(slices);
  const std::uint32_t bottom = n * static_cast<std::uint32_t>(stacks - 1) + 1;

  std::vector<std::uint32_t> strip;
  strip.reserve((n + 1) * 2);
  for (std::uint32_t j = 0; j < n; ++j) strip_pair(strip, base, j + 1, 0);
  strip_pair(strip, base, 1, 0);
  out.triangle_strip(strip);
  for (int i = 0; i < stacks - 2; ++i) {
    const std::uint32_t offset = 1 + static_cast<std::uint32_t>(i) * n;
    strip.clear();
    for (std::uint32_t j = 0; j < n; ++j) strip_pair(strip, base, offset + j + n, offset + j);
    strip_pair(strip, base, offset + n, offset);
    out.triangle_strip(strip);
  }
  const std::uint32_t last_ring = 1 + static_cast<std::uint32_t>(stacks - 2) * n;
  strip.clear();
  for (std::uint32_t j = 0; j < n; ++j) strip_pair(strip, base, bottom, last_ring + j);
  strip_pair(strip, base, bottom, last_ring);
  out.triangle_strip(strip);
}

// fghGenerateCone + fghCone: the base centre and a base ring (normals -z),
// then stacks+1 side rings from z = 0 up, radius and height stepped by float
// accumulation (so the last ring sits at z ~ height, r ~ 0); then the base as
// a strip around its repeated centre and one strip per stack.
void glut_cone(const Shape& shape, MeshBuilder& out) {
  const float base_radius = static_cast<float>(shape.base);
  const float height = static_cast<float>(shape.height);
  const int slices = shape.slices, stacks = shape.stacks;
  if (slices < 1 || stacks < 1) return;
  const float z_step = height / static_cast<float>(stacks);
  const float r_step = base_radius / static_cast<float>(stacks);
  // float squares and sum, double sqrt and quotient, as freeglut writes it.
  const double slant = std::sqrt(static_cast<double>(height * height + base_radius * base_radius));
  const float cosn = static_cast<float>(height / slant);
  const float sinn = static_cast<float>(base_radius / slant);
  const CircleTable around = circle_table(-slices, false);

  const std::uint32_t base = out.next_index();
  float z = 0.0f;
  float r = base_radius;
  out.vertex(0.0f, 0.0f, z, 0.0f, 0.0f, -1.0f);
  for (int j = 0; j < slices; ++j) {
    out.vertex(around.cos[j] * r, around.sin[j] * r, z, 0.0f, 0.0f, -1.0f);
  }
  for (int i = 0; i < stacks + 1; ++i) {
    for (int j = 0; j < slices; ++j) {
      out.vertex(around.cos[j] * r, around.sin[j] * r, z, around.cos[j] * cosn,
                 around.sin[j] * cosn, sinn);
    }
    z += z_step;
    r -= r_step;
  }

  const std::uint32_t n = static_cast<std::uint32_t>(slices);
  std::vector<std::uint32_t> strip;
  strip.reserve((n + 1) * 2);
  for (std::uint32_t j = 0; j < n; ++j) strip_pair(strip, base, 0, j + 1);
  strip_pair(strip, base, 0, 1);
  out.triangle_strip(strip);
  for (int i = 0; i < stacks; ++i) {
    const std::uint32_t offset = 1 + static_cast<std::uint32_t>(i + 1) * n;
    strip.clear();
    for (std::uint32_t j = 0; j < n; ++j) strip_pair(strip, base, offset + j, offset + j + n);
    strip_pair(strip, base, offset, offset + n);
    out.triangle_strip(strip);
  }
}

// fghGenerateTorus + fghTorus: rings j around z (counter-clockwise), sides i
// around the tube (clockwise); vertex j*sides + i. One strip per side i,
// pairing side i with side i+1 (wrapping to 0) along every ring.
void glut_torus(const Shape& shape, MeshBuilder& out) {
  const float inner = static_cast<float>(shape.inner_radius);
  const float outer = static_cast<float>(shape.outer_radius);
  const int sides = shape.sides, rings = shape.rings;
  if (sides < 2 || rings < 2) return;
  const CircleTable psi = circle_table(rings, false);
  const CircleTable phi = circle_table(-sides, false);

  const std::uint32_t base = out.next_index();
  for (int j = 0; j < rings; ++j) {
    for (int i = 0; i < sides; ++i) {
      out.vertex(psi.cos[j] * (outer + phi.cos[i] * inner),
                 psi.sin[j] * (outer + phi.cos[i] * inner), phi.sin[i] * inner,
                 psi.cos[j] * phi.cos[i], psi.sin[j] * phi.cos[i], phi.sin[i]);
    }
  }
  std::vector<std::uint32_t> strip;
  strip.reserve(static_cast<std::size_t>(rings + 1) * 2);
  for (int i = 0; i < sides; ++i) {
    const int next_side_offset = i == sides - 1 ? -i : 1;
    strip.clear();
    for (int j = 0; j < rings; ++j) {
      const int offset = j * sides + i;
      strip_pair(strip, base, static_cast<std::uint32_t>(offset),
                 static_cast<std::uint32_t>(offset + next_side_offset));
    }
    strip_pair(strip, base, static_cast<std::uint32_t>(i),
               static_cast<std::uint32_t>(i + next_side_offset));
    out.triangle_strip(strip);
  }
}

namespace {

// A freeglut polyhedron table: vertices, faces as vertex-index lists of
// `edges_per_face` each, one unit normal per face.
struct Polyhedron {
  const float (*vertices)[3];
  const std::uint8_t* face_vertices;
  const float (*face_normals)[3];
  int face_count;
  int edges_per_face;
};

// fghGenerateGeometryWithIndexArray: each face gets its own copies of its
// vertices, all with the face's normal (faceted), then is cut into triangles
// by freeglut's fixed pattern and drawn as GL_TRIANGLES. `scale` multiplies
// the positions as fghCube does for sizes other than 1 (x*1 == x exactly).
void faceted(const Polyhedron& solid, float scale, MeshBuilder& out) {
  static constexpr std::uint32_t kTriangle[] = {0, 1, 2};
  static constexpr std::uint32_t kQuad[] = {0, 1, 2, 0, 2, 3};
  static constexpr std::uint32_t kPentagon[] = {0, 1, 2, 0, 2, 4, 4, 2, 3};
  using Pattern = std::span<const std::uint32_t>;
  const Pattern pattern = solid.edges_per_face == 3   ? Pattern(kTriangle)
                          : solid.edges_per_face == 4 ? Pattern(kQuad)
                                                      : Pattern(kPentagon);
  for (int face = 0; face < solid.face_count; ++face) {
    const std::uint32_t first = out.next_index();
    const float* normal = solid.face_normals[face];
    for (int corner = 0; corner < solid.edges_per_face; ++corner) {
      const float* p = solid.vertices[solid.face_vertices[face * solid.edges_per_face + corner]];
      out.vertex(scale * p[0], scale * p[1], scale * p[2], normal[0], normal[1], normal[2]);
    }
    for (std::size_t k = 0; k + 2 < pattern.size(); k += 3) {
      out.triangle(first + pattern[k], first + pattern[k + 1], first + pattern[k + 2]);
    }
  }
}

// --- freeglut 3.4.0's tables (fg_geometry.c), transcribed. ---

constexpr float kCubeVertices[8][3] = {{.5f, .5f, .5f},   {-.5f, .5f, .5f},  {-.5f, -.5f, .5f},
                                       {.5f, -.5f, .5f},  {.5f, -.5f, -.5f}, {.5f, .5f, -.5f},
                                       {-.5f, .5f, -.5f}, {-.5f, -.5f, -.5f}};
constexpr float kCubeNormals[6][3] = {{0, 0, 1},  {1, 0, 0},  {0, 1, 0},
                                      {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
constexpr std::uint8_t kCubeFaces[6 * 4] = {0, 1, 2, 3, 0, 3, 4, 5, 0, 5, 6, 1,
                                            1, 6, 7, 2, 7, 4, 3, 2, 4, 7, 6, 5};

// x = (sqrt 5 - 1)/2, z = (sqrt 5 + 1)/2: two pentagons on each cube face.
constexpr float kDodecaX = 0.61803398875f, kDodecaZ = 1.61803398875f;
constexpr float kDodecahedronVertices[20][3] = {
    {0.0f, kDodecaZ, kDodecaX},  {-1.0f, 1.0f, 1.0f},          {-kDodecaX, 0.0f, kDodecaZ},
    {kDodecaX, 0.0f, kDodecaZ},  {1.0f, 1.0f, 1.0f},           {0.0f, kDodecaZ, -kDodecaX},
    {1.0f, 1.0f, -1.0f},         {kDodecaX, 0.0f, -kDodecaZ},  {-kDodecaX, 0.0f, -kDodecaZ},
    {-1.0f, 1.0f, -1.0f},        {0.0f, -kDodecaZ, kDodecaX},  {1.0f, -1.0f, 1.0f},
    {-1.0f, -1.0f, 1.0f},        {0.0f, -kDodecaZ, -kDodecaX}, {-1.0f, -1.0f, -1.0f},
    {1.0f, -1.0f, -1.0f},        {kDodecaZ, -kDodecaX, 0.0f},  {kDodecaZ, kDodecaX, 0.0f},
    {-kDodecaZ, kDodecaX, 0.0f}, {-kDodecaZ, -kDodecaX, 0.0f}};
constexpr float kDodecaA = 0.525731112119f, kDodecaB = 0.850650808354f;
constexpr float kDodecahedronNormals[12][3] = {
    {0.0f, kDodecaA, kDodecaB},   {0.0f, kDodecaA, -kDodecaB},  {0.0f, -kDodecaA, kDodecaB},
    {0.0f, -kDodecaA, -kDodecaB}, {kDodecaB, 0.0f, kDodecaA},   {-kDodecaB, 0.0f, kDodecaA},
    {kDodecaB, 0.0f, -kDodecaA},  {-kDodecaB, 0.0f, -kDodecaA}, {kDodecaA, kDodecaB, 0.0f},
    {kDodecaA, -kDodecaB, 0.0f},  {-kDodecaA, kDodecaB, 0.0f},  {-kDodecaA, -kDodecaB, 0.0f}};
// clang-format off
constexpr std::uint8_t kDodecahedronFaces[12 * 5] = {
    0, 1, 2, 3, 4,        5, 6, 7, 8, 9,        10, 11, 3, 2, 12,     13, 14, 8, 7, 15,
    3, 11, 16, 17, 4,     2, 1, 18, 19, 12,     7, 6, 17, 16, 15,     8, 14, 19, 18, 9,
    17, 6, 5, 0, 4,       16, 11, 10, 13, 15,   18, 1, 0, 5, 9,       19, 14, 13, 10, 12};
// clang-format on

constexpr float kIcosahedronVertices[12][3] = {
    {1.0f, 0.0f, 0.0f},
    {0.447213595500f, 0.894427191000f, 0.0f},
    {0.447213595500f, 0.276393202252f, 0.850650808354f},
    {0.447213595500f, -0.723606797748f, 0.525731112119f},
    {0.447213595500f, -0.723606797748f, -0.525731112119f},
    {0.447213595500f, 0.276393202252f, -0.850650808354f},
    {-0.447213595500f, -0.894427191000f, 0.0f},
    {-0.447213595500f, -0.276393202252f, 0.850650808354f},
    {-0.447213595500f, 0.723606797748f, 0.525731112119f},
    {-0.447213595500f, 0.723606797748f, -0.525731112119f},
    {-0.447213595500f, -0.276393202252f, -0.850650808354f},
    {-1.0f, 0.0f, 0.0f}};
constexpr float kIcosahedronNormals[20][3] = {
    {0.760845213037948f, 0.470228201835026f, 0.341640786498800f},
    {0.760845213036861f, -0.179611190632978f, 0.552786404500000f},
    {0.760845213033849f, -0.581234022404097f, 0.0f},
    {0.760845213036861f, -0.179611190632978f, -0.552786404500000f},
    {0.760845213037948f, 0.470228201835026f, -0.341640786498800f},
    {0.179611190628666f, 0.760845213037948f, 0.552786404498399f},
    {0.179611190634277f, -0.290617011204044f, 0.894427191000000f},
    {0.179611190633958f, -0.940456403667806f, 0.0f},
    {0.179611190634278f, -0.290617011204044f, -0.894427191000000f},
    {0.179611190628666f, 0.760845213037948f, -0.552786404498399f},
    {-0.179611190633958f, 0.940456403667806f, 0.0f},
    {-0.179611190634277f, 0.290617011204044f, 0.894427191000000f},
    {-0.179611190628666f, -0.760845213037948f, 0.552786404498399f},
    {-0.179611190628666f, -0.760845213037948f, -0.552786404498399f},
    {-0.179611190634277f, 0.290617011204044f, -0.894427191000000f},
    {-0.760845213036861f, 0.179611190632978f, -0.552786404500000f},
    {-0.760845213033849f, 0.581234022404097f, 0.0f},
    {-0.760845213036861f, 0.179611190632978f, 0.552786404500000f},
    {-0.760845213037948f, -0.470228201835026f, 0.341640786498800f},
    {-0.760845213037948f, -0.470228201835026f, -0.341640786498800f}};
// clang-format off
constexpr std::uint8_t kIcosahedronFaces[20 * 3] = {
    0, 1, 2,     0, 2, 3,     0, 3, 4,     0, 4, 5,     0, 5, 1,
    1, 8, 2,     2, 7, 3,     3, 6, 4,     4, 10, 5,    5, 9, 1,
    1, 9, 8,     2, 8, 7,     3, 7, 6,     4, 6, 10,    5, 10, 9,
    11, 9, 10,   11, 8, 9,    11, 7, 8,    11, 6, 7,    11, 10, 6};
// clang-format on

constexpr float kOctahedronVertices[6][3] = {{1, 0, 0},  {0, 1, 0},  {0, 0, 1},
                                             {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
constexpr float kOctaN = 0.577350269189f;  // sqrt(1/3)
constexpr float kOctahedronNormals[8][3] = {
    {kOctaN, kOctaN, kOctaN},   {kOctaN, kOctaN, -kOctaN},  {kOctaN, -kOctaN, kOctaN},
    {kOctaN, -kOctaN, -kOctaN}, {-kOctaN, kOctaN, kOctaN},  {-kOctaN, kOctaN, -kOctaN},
    {-kOctaN, -kOctaN, kOctaN}, {-kOctaN, -kOctaN, -kOctaN}};
constexpr std::uint8_t kOctahedronFaces[8 * 3] = {0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5,
                                                  3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4};

// r0 = (1,0,0), r1 = (-1/3, 2 sqrt 2/3, 0), r2,3 = (-1/3, -sqrt 2/3, +-sqrt 6/3);
// each face's normal is minus the vertex it lacks.
constexpr float kTetrahedronVertices[4][3] = {
    {1.0f, 0.0f, 0.0f},
    {-0.333333333333f, 0.942809041582f, 0.0f},
    {-0.333333333333f, -0.471404520791f, 0.816496580928f},
    {-0.333333333333f, -0.471404520791f, -0.816496580928f}};
constexpr float kTetrahedronNormals[4][3] = {{-1.0f, 0.0f, 0.0f},
                                             {0.333333333333f, -0.942809041582f, 0.0f},
                                             {0.333333333333f, 0.471404520791f, -0.816496580928f},
                                             {0.333333333333f, 0.471404520791f, 0.816496580928f}};
constexpr std::uint8_t kTetrahedronFaces[4 * 3] = {1, 3, 2, 0, 2, 3, 0, 3, 1, 0, 1, 2};

}  // namespace

// fghCube: glutSolidCube(size) is freeglut's unit cube scaled, centred at the
// origin; size is a GLfloat there.
void glut_cube(const Shape& shape, MeshBuilder& out) {
  faceted({kCubeVertices, kCubeFaces, kCubeNormals, 6, 4}, static_cast<float>(shape.size), out);
}
void glut_tetrahedron(MeshBuilder& out) {
  faceted({kTetrahedronVertices, kTetrahedronFaces, kTetrahedronNormals, 4, 3}, 1.0f, out);
}
void glut_octahedron(MeshBuilder& out) {
  faceted({kOctahedronVertices, kOctahedronFaces, kOctahedronNormals, 8, 3}, 1.0f, out);
}
// Note: freeglut's dodecahedron has circumradius sqrt 3 (vertices (+-1,+-1,+-1)),
// not 1; glint draws GLUT's.
void glut_dodecahedron(MeshBuilder& out) {
  faceted({kDodecahedronVertices, kDodecahedronFaces, kDodecahedronNormals, 12, 5}, 1.0f, out);
}
void glut_icosahedron(MeshBuilder& out) {
  faceted({kIcosahedronVertices, kIcosahedronFaces, kIcosahedronNormals, 20, 3}, 1.0f, out);
}

}  // namespace glint::shapes_detail
