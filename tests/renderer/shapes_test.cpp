// Tessellation of the contract's shapes (renderer/shapes.h) and the
// validator's triangle_count (api/triangle_count.h).
//
// Every shape, over many parameter sets: the count formula agrees with the
// mesh, indices are in range, normals are finite and non-zero, closed solids
// are watertight with consistent outward winding, and the winding agrees
// with the normals. Then analytic checks per shape, and spot checks of the
// first vertices against values worked out by hand from freeglut's and GLU's
// algorithms (single-precision arithmetic emulated in Python:
// struct.unpack('f', struct.pack('f', x))).
#include "renderer/shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <ostream>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "api/triangle_count.h"
#include "renderer/shapes_internal.h"

namespace glint {
namespace {

using Vec = std::array<double, 3>;

Vec position(const MeshData& mesh, std::uint32_t v) {
  return {mesh.positions[v * 3], mesh.positions[v * 3 + 1], mesh.positions[v * 3 + 2]};
}
Vec normal(const MeshData& mesh, std::uint32_t v) {
  return {mesh.normals[v * 3], mesh.normals[v * 3 + 1], mesh.normals[v * 3 + 2]};
}
Vec sub(const Vec& a, const Vec& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec cross(const Vec& a, const Vec& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec& a, const Vec& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double length(const Vec& a) { return std::sqrt(dot(a, a)); }

struct Case {
  std::string name;
  Shape shape;
  bool closed = false;         // watertight solid
  bool check_winding = false;  // geometry is not degenerate (slices >= 3 etc.)
  // +1: CCW seen from the side the normals point to. -1: freeglut's teapot,
  // whose triangles are clockwise seen from outside (see shapes_teapot.cpp).
  int winding = +1;
  // Triangles with |(b-a)x(c-a)| below this times the shape's extent squared
  // are slivers without a reliable direction (poles, apex, the teapot's lid top).
  double sliver = 1e-10;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

std::string number(double x) {
  std::string text = std::to_string(x);
  text.erase(text.find_last_not_of('0') + 1);
  if (text.back() == '.') text.pop_back();
  std::replace(text.begin(), text.end(), '.', 'p');
  return text;
}

std::vector<Case> all_cases() {
  std::vector<Case> cases;
  for (double radius : {1.0, 0.5, 2.75}) {
    for (int slices : {1, 2, 3, 4, 7, 32, 100}) {
      for (int stacks : {1, 2, 3, 4, 16, 33}) {
        Shape s = default_shape(ShapeKind::sphere);
        s.radius = radius, s.slices = slices, s.stacks = stacks;
        cases.push_back({"sphere_r" + number(radius) + "_sl" + std::to_string(slices) + "_st" +
                             std::to_string(stacks),
                         s, slices >= 3 && stacks >= 2, slices >= 3 && stacks >= 2});
      }
    }
  }
  for (double base : {1.0, 0.3}) {
    for (double height : {1.0, 2.5}) {
      for (int slices : {1, 2, 3, 5, 32}) {
        for (int stacks : {1, 2, 8, 13}) {
          Shape s = default_shape(ShapeKind::cone);
          s.base = base, s.height = height, s.slices = slices, s.stacks = stacks;
          cases.push_back({"cone_b" + number(base) + "_h" + number(height) + "_sl" +
                               std::to_string(slices) + "_st" + std::to_string(stacks),
                           s, slices >= 3, slices >= 3});
        }
      }
    }
  }
  for (double radius : {1.0, 0.4}) {
    for (double height : {1.0, 3.0}) {
      for (int slices : {1, 2, 3, 6, 32, 239, 240, 300}) {
        for (int stacks : {1, 2, 5}) {
          Shape s = default_shape(ShapeKind::cylinder);
          s.radius = radius, s.height = height, s.slices = slices, s.stacks = stacks;
          cases.push_back({"cylinder_r" + number(radius) + "_h" + number(height) + "_sl" +
                               std::to_string(slices) + "_st" + std::to_string(stacks),
                           s, slices >= 3, slices >= 3});
        }
      }
    }
  }
  for (double inner : {0.25, 0.5}) {
    for (double outer : {1.0, 2.0}) {
      for (int sides : {1, 2, 3, 16}) {
        for (int rings : {1, 2, 3, 32}) {
          Shape s = default_shape(ShapeKind::torus);
          s.inner_radius = inner, s.outer_radius = outer, s.sides = sides, s.rings = rings;
          cases.push_back({"torus_i" + number(inner) + "_o" + number(outer) + "_si" +
                               std::to_string(sides) + "_ri" + std::to_string(rings),
                           s, sides >= 3 && rings >= 3, sides >= 3 && rings >= 3});
        }
      }
    }
  }
  for (double inner : {0.0, 0.3}) {
    for (double outer : {1.0, 2.0}) {
      for (int slices : {1, 2, 3, 32, 300}) {
        for (int loops : {1, 2, 4}) {
          Shape s = default_shape(ShapeKind::disk);
          s.inner_radius = inner, s.outer_radius = outer, s.slices = slices, s.loops = loops;
          cases.push_back({"disk_i" + number(inner) + "_o" + number(outer) + "_sl" +
                               std::to_string(slices) + "_lo" + std::to_string(loops),
                           s, false, slices >= 3});
        }
      }
    }
  }
  for (auto [n, m] : std::vector<std::pair<int, int>>{{1, 1}, {2, 3}, {10, 1}, {7, 7}, {64, 32}}) {
    Shape s = default_shape(ShapeKind::square);
    s.subdivisions = {n, m};
    cases.push_back({"square_" + std::to_string(n) + "x" + std::to_string(m), s, false, true});
  }
  for (double size : {1.0, 2.0, 0.3}) {
    Shape cube = default_shape(ShapeKind::cube);
    cube.size = size;
    cases.push_back({"cube_" + number(size), cube, true, true});
    Shape teapot = default_shape(ShapeKind::teapot);
    teapot.size = size;
    cases.push_back({"teapot_" + number(size), teapot, false, true, -1, 1e-4});
  }
  cases.push_back({"tetrahedron", default_shape(ShapeKind::tetrahedron), true, true});
  cases.push_back({"octahedron", default_shape(ShapeKind::octahedron), true, true});
  cases.push_back({"dodecahedron", default_shape(ShapeKind::dodecahedron), true, true});
  cases.push_back({"icosahedron", default_shape(ShapeKind::icosahedron), true, true});

  Shape mesh = default_shape(ShapeKind::mesh);  // an octahedron, indexed, normals computed
  mesh.positions = {1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1};
  mesh.indices = {0, 1, 2, 0, 5, 1, 0, 2, 4, 0, 4, 5, 3, 2, 1, 3, 1, 5, 3, 4, 2, 3, 5, 4};
  cases.push_back({"mesh_indexed", mesh, true, true});
  mesh.indices.clear();  // consecutive triples: two faceted triangles
  cases.push_back({"mesh_triples", mesh, false, true});
  return cases;
}

std::vector<Case> cases_where(bool (*keep)(const Case&)) {
  std::vector<Case> kept;
  for (const Case& c : all_cases()) {
    if (keep(c)) kept.push_back(c);
  }
  return kept;
}

class ShapeTest : public testing::TestWithParam<Case> {};
class ClosedShapeTest : public testing::TestWithParam<Case> {};  // watertight solids
class WoundShapeTest : public testing::TestWithParam<Case> {};   // non-degenerate geometry

TEST_P(ShapeTest, TriangleCountMatchesTessellation) {
  const MeshData mesh = tessellate(GetParam().shape);
  EXPECT_EQ(triangle_count(GetParam().shape), static_cast<std::int64_t>(mesh.triangle_count()));
  EXPECT_EQ(mesh.indices.size() % 3, 0u);
}

TEST_P(ShapeTest, ArraysAreConsistentAndIndicesInRange) {
  const MeshData mesh = tessellate(GetParam().shape);
  ASSERT_EQ(mesh.positions.size() % 3, 0u);
  ASSERT_EQ(mesh.normals.size(), mesh.positions.size());
  for (std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.vertex_count());
}

TEST_P(ShapeTest, PositionsFiniteNormalsFiniteAndNonZero) {
  const MeshData mesh = tessellate(GetParam().shape);
  for (float p : mesh.positions) ASSERT_TRUE(std::isfinite(p));
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec n = normal(mesh, v);
    ASSERT_TRUE(std::isfinite(n[0]) && std::isfinite(n[1]) && std::isfinite(n[2]))
        << "vertex " << v;
    ASSERT_GT(length(n), 1e-3) << "vertex " << v;
  }
}

double extent(const MeshData& mesh) {
  double largest = 0;
  for (float p : mesh.positions) largest = std::max(largest, std::fabs(static_cast<double>(p)));
  return std::max(largest, 1e-6);
}

// Welds vertices closer than `tolerance` into one id (freeglut's and GLU's
// closures use separate vertices, or recompute a ring, at the same place).
std::vector<int> weld(const MeshData& mesh, double tolerance) {
  std::map<std::array<long long, 3>, std::vector<int>> cells;
  std::vector<Vec> representatives;
  std::vector<int> ids(mesh.vertex_count());
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec p = position(mesh, v);
    std::array<long long, 3> cell;
    for (int k = 0; k < 3; ++k) cell[k] = static_cast<long long>(std::floor(p[k] / tolerance));
    int found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx) {
      for (int dy = -1; dy <= 1 && found < 0; ++dy) {
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = cells.find({cell[0] + dx, cell[1] + dy, cell[2] + dz});
          if (it == cells.end()) continue;
          for (int id : it->second) {
            if (length(sub(representatives[id], p)) <= tolerance) {
              found = id;
              break;
            }
          }
        }
      }
    }
    if (found < 0) {
      found = static_cast<int>(representatives.size());
      representatives.push_back(p);
      cells[cell].push_back(found);
    }
    ids[v] = found;
  }
  return ids;
}

// Closed and consistently wound: every edge between welded positions is
// used by exactly two triangles, once in each direction. Triangles that
// collapse to a line or point after welding (the cone's apex ring) have no
// area and are left out.
TEST_P(ClosedShapeTest, WatertightWithConsistentWinding) {
  const MeshData mesh = tessellate(GetParam().shape);
  const std::vector<int> id = weld(mesh, 1e-5 * extent(mesh));
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const int a = id[mesh.indices[t]], b = id[mesh.indices[t + 1]], c = id[mesh.indices[t + 2]];
    if (a == b || b == c || a == c) continue;
    ++directed[{a, b}], ++directed[{b, c}], ++directed[{c, a}];
  }
  ASSERT_FALSE(directed.empty());
  for (const auto& [edge, uses] : directed) {
    ASSERT_EQ(uses, 1) << "edge " << edge.first << "->" << edge.second << " used " << uses
                       << " times";
    const auto reverse = directed.find({edge.second, edge.first});
    ASSERT_NE(reverse, directed.end()) << "edge " << edge.first << "->" << edge.second
                                       << " has no opposite: a hole or a flipped triangle";
  }
}

// CCW front faces and normals on the same side: the geometric normal
// (b-a)x(c-a) has a positive dot product with each vertex's normal. Tiny
// triangles (the pole and apex slivers, the teapot's collapsed lid rows)
// have no reliable direction and are skipped.
TEST_P(WoundShapeTest, WindingAgreesWithNormals) {
  const MeshData mesh = tessellate(GetParam().shape);
  const double tiny = GetParam().sliver * extent(mesh) * extent(mesh);
  int checked = 0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Vec a = position(mesh, mesh.indices[t]);
    const Vec g = cross(sub(position(mesh, mesh.indices[t + 1]), a),
                        sub(position(mesh, mesh.indices[t + 2]), a));
    if (length(g) < tiny) continue;
    ++checked;
    for (int k = 0; k < 3; ++k) {
      const Vec n = normal(mesh, mesh.indices[t + k]);
      ASSERT_GT(GetParam().winding * dot(g, n) / (length(g) * length(n)), 0.0)
          << "triangle " << t / 3 << " vertex " << k << " of " << mesh.triangle_count();
    }
  }
  if (mesh.triangle_count() > 0) {
    EXPECT_GT(checked, 0);
  }
}

std::string case_name(const testing::TestParamInfo<Case>& info) { return info.param.name; }

INSTANTIATE_TEST_SUITE_P(AllShapes, ShapeTest, testing::ValuesIn(all_cases()), case_name);
INSTANTIATE_TEST_SUITE_P(AllShapes, ClosedShapeTest,
                         testing::ValuesIn(cases_where([](const Case& c) { return c.closed; })),
                         case_name);
INSTANTIATE_TEST_SUITE_P(
    AllShapes, WoundShapeTest,
    testing::ValuesIn(cases_where([](const Case& c) { return c.check_winding; })), case_name);

// --- The splitting rules (Mesa's draw_decompose_tmp.h, last vertex provoking) ---

MeshData built(void (*draw)(shapes_detail::MeshBuilder&, std::span<const std::uint32_t>),
               std::vector<std::uint32_t> indices) {
  MeshData mesh;
  shapes_detail::MeshBuilder builder(mesh);
  for (std::size_t i = 0; i < 8; ++i) builder.vertex(static_cast<float>(i), 0, 0, 0, 0, 1);
  draw(builder, indices);
  return mesh;
}

TEST(ShapeSplitTest, TriangleStripAlternatesAndEndsWithTheNewVertex) {
  const MeshData mesh = built([](auto& b, auto s) { b.triangle_strip(s); }, {0, 1, 2, 3, 4, 5});
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 2, 1, 3, 2, 3, 4, 4, 3, 5}));
}

TEST(ShapeSplitTest, TriangleFanKeepsTheHubFirst) {
  const MeshData mesh = built([](auto& b, auto s) { b.triangle_fan(s); }, {0, 1, 2, 3, 4});
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3, 0, 3, 4}));
}

TEST(ShapeSplitTest, QuadStripHalvesBothEndWithTheQuadsLastVertex) {
  const MeshData mesh = built([](auto& b, auto s) { b.quad_strip(s); }, {0, 1, 2, 3, 4, 5});
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{2, 0, 3, 0, 1, 3, 4, 2, 5, 2, 3, 5}));
}

TEST(ShapeSplitTest, TrianglesNamingAVertexTwiceAreDropped) {
  // freeglut's sphere cap: pairs (ring j, pole).
  const MeshData mesh =
      built([](auto& b, auto s) { b.triangle_strip(s); }, {1, 0, 2, 0, 3, 0, 1, 0});
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{1, 0, 2, 2, 0, 3, 3, 0, 1}));
}

// --- Analytic checks ---

TEST(ShapeAnalyticTest, SphereVerticesLieOnTheSphereWithRadialNormals) {
  Shape s = default_shape(ShapeKind::sphere);
  s.radius = 2.5;
  const MeshData mesh = tessellate(s);
  ASSERT_EQ(mesh.vertex_count(), 32u * 15u + 2u);
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec p = position(mesh, v), n = normal(mesh, v);
    EXPECT_NEAR(length(p), 2.5, 2.5e-6);
    EXPECT_NEAR(length(n), 1.0, 1e-6);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k] / 2.5, n[k], 1e-6);
  }
}

TEST(ShapeAnalyticTest, ConeHasItsBaseAtZeroAndItsApexAtHeight) {
  Shape s = default_shape(ShapeKind::cone);
  s.base = 0.75, s.height = 2.0, s.stacks = 5;
  const MeshData mesh = tessellate(s);
  double top = 0;
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec p = position(mesh, v);
    EXPECT_GE(p[2], 0.0);
    EXPECT_LE(p[2], 2.0 + 1e-6);
    top = std::max(top, p[2]);
    // On the cone's surface: the radius shrinks linearly with height.
    EXPECT_LE(std::hypot(p[0], p[1]), 0.75 * (1 - p[2] / 2.0) + 1e-6);
    const Vec n = normal(mesh, v);
    if (n[2] != -1.0) {
      EXPECT_NEAR(std::hypot(p[0], p[1]), 0.75 * (1 - p[2] / 2.0), 1e-6);
    }
  }
  EXPECT_NEAR(top, 2.0, 1e-6);
  // The last ring is the apex (float accumulation: within rounding of 0).
  const Vec apex = position(mesh, static_cast<std::uint32_t>(mesh.vertex_count() - 1));
  EXPECT_NEAR(apex[2], 2.0, 1e-6);
  EXPECT_NEAR(std::hypot(apex[0], apex[1]), 0.0, 1e-6);
}

TEST(ShapeAnalyticTest, TorusVerticesLieAtTheInnerRadiusFromTheRingCircle) {
  Shape s = default_shape(ShapeKind::torus);
  s.inner_radius = 0.3, s.outer_radius = 1.7;
  const MeshData mesh = tessellate(s);
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec p = position(mesh, v), n = normal(mesh, v);
    const double ring = std::hypot(p[0], p[1]);
    EXPECT_NEAR(std::hypot(ring - 1.7, p[2]), 0.3, 1e-6);
    // The normal points from the ring circle to the vertex.
    const Vec centre = {p[0] / ring * 1.7, p[1] / ring * 1.7, 0};
    const Vec out = sub(p, centre);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(out[k] / 0.3, n[k], 1e-5);
  }
}

TEST(ShapeAnalyticTest, DiskLiesInZZeroFacingPlusZ) {
  Shape s = default_shape(ShapeKind::disk);
  s.inner_radius = 0.4, s.outer_radius = 1.5, s.loops = 3;
  const MeshData mesh = tessellate(s);
  ASSERT_GT(mesh.triangle_count(), 0u);
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec p = position(mesh, v);
    EXPECT_EQ(p[2], 0.0);
    EXPECT_EQ(normal(mesh, v), (Vec{0, 0, 1}));
    const double r = std::hypot(p[0], p[1]);
    EXPECT_GE(r, 0.4 - 1e-6);
    EXPECT_LE(r, 1.5 + 1e-6);
  }
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {  // CCW seen from +z
    const Vec a = position(mesh, mesh.indices[t]);
    const Vec g = cross(sub(position(mesh, mesh.indices[t + 1]), a),
                        sub(position(mesh, mesh.indices[t + 2]), a));
    EXPECT_GT(g[2], 0.0);
  }
}

TEST(ShapeAnalyticTest, CylinderCapsFaceOutAndTheSideIsRadial) {
  Shape s = default_shape(ShapeKind::cylinder);
  s.radius = 0.6, s.height = 2.0, s.stacks = 3, s.slices = 12;
  const MeshData mesh = tessellate(s);
  int bottom = 0, top = 0, side = 0;
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
    const Vec p = position(mesh, v), n = normal(mesh, v);
    if (n == Vec{0, 0, -1}) {
      ++bottom;
      EXPECT_EQ(p[2], 0.0);
    } else if (n == Vec{0, 0, 1}) {
      ++top;
      EXPECT_EQ(p[2], 2.0);
    } else {
      ++side;
      EXPECT_NEAR(std::hypot(p[0], p[1]), 0.6, 1e-6);
      EXPECT_EQ(n[2], 0.0);
      EXPECT_NEAR(n[0], p[0] / 0.6, 1e-6);
      EXPECT_NEAR(n[1], p[1] / 0.6, 1e-6);
    }
  }
  EXPECT_EQ(bottom, 1 + 13);  // fan: centre and slices+1 ring vertices
  EXPECT_EQ(top, 1 + 13);
  EXPECT_EQ(side, 3 * 2 * 13);  // a quad strip per stack
}

TEST(ShapeAnalyticTest, GluCutsSlicesAt239) {
  Shape s = default_shape(ShapeKind::disk);
  s.slices = 1000;
  EXPECT_EQ(tessellate(s).triangle_count(), 239u);
  s = default_shape(ShapeKind::cylinder);
  s.slices = 1000;
  EXPECT_EQ(tessellate(s).triangle_count(), 239u * 2 + 239u * 2);
}

TEST(ShapeAnalyticTest, CubeCornersAreAtHalfTheSize) {
  Shape s = default_shape(ShapeKind::cube);
  s.size = 3.0;
  const MeshData mesh = tessellate(s);
  ASSERT_EQ(mesh.vertex_count(), 24u);  // 4 per face: faceted
  for (float p : mesh.positions) EXPECT_EQ(std::fabs(p), 1.5f);
}

// freeglut's tables, as they are: the dodecahedron has circumradius sqrt 3
// (vertices (+-1,+-1,+-1)), and the icosahedron's face normals are the
// unnormalized cross products, 0.9574541 long (GL_NORMALIZE, which glint
// always applies, makes that harmless).
TEST(ShapeAnalyticTest, PlatonicSolidsHaveFreeglutsRadiiAndOneNormalPerFace) {
  struct Solid {
    ShapeKind kind;
    double radius, normal_length;
  };
  for (const Solid& solid :
       {Solid{ShapeKind::tetrahedron, 1.0, 1.0}, Solid{ShapeKind::octahedron, 1.0, 1.0},
        Solid{ShapeKind::icosahedron, 1.0, 0.957454},
        Solid{ShapeKind::dodecahedron, std::sqrt(3.0), 1.0}}) {
    const MeshData mesh = tessellate(default_shape(solid.kind));
    for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v) {
      EXPECT_NEAR(length(position(mesh, v)), solid.radius, 1e-6);
      EXPECT_NEAR(length(normal(mesh, v)), solid.normal_length, 1e-6);
    }
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {  // one normal per face
      EXPECT_EQ(normal(mesh, mesh.indices[t]), normal(mesh, mesh.indices[t + 2]));
      EXPECT_EQ(normal(mesh, mesh.indices[t + 1]), normal(mesh, mesh.indices[t + 2]));
    }
  }
}

TEST(ShapeAnalyticTest, SquareGridAndTrianglesInTheContractsOrder) {
  Shape s = default_shape(ShapeKind::square);
  s.subdivisions = {4, 3};
  const MeshData mesh = tessellate(s);
  ASSERT_EQ(mesh.vertex_count(), 5u * 4u);
  EXPECT_EQ(position(mesh, 5 * 2 + 3), (Vec{0.75f, 2 / 3.0f, 0}));  // vertex (i=3, j=2)
  for (std::uint32_t v = 0; v < mesh.vertex_count(); ++v)
    EXPECT_EQ(normal(mesh, v), (Vec{0, 0, 1}));
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Vec a = position(mesh, mesh.indices[t]), b = position(mesh, mesh.indices[t + 1]);
    const Vec last = position(mesh, mesh.indices[t + 2]);
    EXPECT_GT(cross(sub(b, a), sub(last, a))[2], 0.0);  // CCW
  }
  // Quad (i,j) exactly as docs/SCENE.md names it: (v00, v10, v11), (v00, v11, v01),
  // so the provoking (last) vertices are v11 and v01. Quad (0,0), then quad (3,2).
  EXPECT_EQ(std::vector<std::uint32_t>(mesh.indices.begin(), mesh.indices.begin() + 6),
            (std::vector<std::uint32_t>{0, 1, 6, 0, 6, 5}));
  const std::size_t q = (2 * 4 + 3) * 6;
  EXPECT_EQ(std::vector<std::uint32_t>(mesh.indices.begin() + q, mesh.indices.begin() + q + 6),
            (std::vector<std::uint32_t>{13, 14, 19, 13, 19, 18}));
}

// --- The user's mesh ---

TEST(ShapeMeshTest, GivenNormalsAreKeptAsGiven) {
  Shape s = default_shape(ShapeKind::mesh);
  s.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  s.normals = {0, 0, 2, 0, 1, 1, 1, 0, 0};
  const MeshData mesh = tessellate(s);
  EXPECT_EQ(mesh.normals, (std::vector<float>{0, 0, 2, 0, 1, 1, 1, 0, 0}));
  EXPECT_EQ(mesh.indices, (std::vector<std::uint32_t>{0, 1, 2}));
}

TEST(ShapeMeshTest, ComputedNormalsAreAreaWeightedAndSharedOnlyThroughIndices) {
  Shape s = default_shape(ShapeKind::mesh);
  // Two triangles sharing the edge 0-1: one in z = 0 (area 1/2, normal +z),
  // one in y = 0 (area 2, wound to face +y).
  s.positions = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 4};
  s.indices = {0, 1, 2, 0, 3, 1};
  const MeshData mesh = tessellate(s);
  // Vertex 0 and 1: (0,0,1) + (0,4,0) normalized; 2: +z; 3: +y.
  const double k = 1 / std::sqrt(17.0);
  for (std::uint32_t v : {0u, 1u}) {
    EXPECT_NEAR(mesh.normals[v * 3 + 0], 0.0, 1e-7);
    EXPECT_NEAR(mesh.normals[v * 3 + 1], 4 * k, 1e-7);
    EXPECT_NEAR(mesh.normals[v * 3 + 2], k, 1e-7);
  }
  EXPECT_EQ(normal(mesh, 2), (Vec{0, 0, 1}));
  EXPECT_EQ(normal(mesh, 3), (Vec{0, 1, 0}));
}

TEST(ShapeMeshTest, DegenerateTrianglesGetGlsDefaultNormalNotNaN) {
  Shape s = default_shape(ShapeKind::mesh);
  s.positions = {1, 1, 1, 1, 1, 1, 1, 1, 1, 0, 0, 0, 2, 0, 0, 4, 0, 0};  // a point, a line
  const MeshData mesh = tessellate(s);
  ASSERT_EQ(mesh.triangle_count(), 2u);
  for (std::uint32_t v = 0; v < 6; ++v) EXPECT_EQ(normal(mesh, v), (Vec{0, 0, 1})) << v;
}

// --- Spot checks: the first vertices, worked out by hand ---

constexpr float kCosHalfPiF = -4.371138828673793e-08f;  // cos((double)(float)(pi_f / 2))

TEST(ShapeSpotTest, SphereTopCapFirstTriangle) {
  Shape s = default_shape(ShapeKind::sphere);
  s.slices = 4, s.stacks = 2;
  const MeshData mesh = tessellate(s);
  // Top pole, equator ring clockwise from +x (freeglut's -slices table),
  // bottom pole; the cap strip's first triangle is (ring 0, pole, ring 1).
  ASSERT_EQ(mesh.vertex_count(), 6u);
  EXPECT_EQ(std::vector<std::uint32_t>(mesh.indices.begin(), mesh.indices.begin() + 3),
            (std::vector<std::uint32_t>{1, 0, 2}));
  EXPECT_EQ(position(mesh, 0), (Vec{0, 0, 1}));
  EXPECT_EQ(position(mesh, 1), (Vec{1, 0, kCosHalfPiF}));
  EXPECT_EQ(position(mesh, 2), (Vec{kCosHalfPiF, -1, kCosHalfPiF}));
  EXPECT_EQ(normal(mesh, 2), (Vec{kCosHalfPiF, -1, kCosHalfPiF}));
  EXPECT_EQ(position(mesh, 5), (Vec{0, 0, -1}));
  EXPECT_EQ(mesh.triangle_count(), 8u);
}

TEST(ShapeSpotTest, ConeBaseAndApex) {
  Shape s = default_shape(ShapeKind::cone);
  s.base = 1, s.height = 2, s.slices = 4, s.stacks = 1;
  const MeshData mesh = tessellate(s);
  // Base strip (0, j+1) pairs: its first real triangle is (0, 1, 2).
  EXPECT_EQ(std::vector<std::uint32_t>(mesh.indices.begin(), mesh.indices.begin() + 3),
            (std::vector<std::uint32_t>{0, 1, 2}));
  EXPECT_EQ(position(mesh, 2), (Vec{kCosHalfPiF, -1, 0}));
  EXPECT_EQ(normal(mesh, 2), (Vec{0, 0, -1}));
  // First side ring: normal (cos * 2/sqrt 5, sin * 2/sqrt 5, 1/sqrt 5) in float.
  EXPECT_EQ(normal(mesh, 5), (Vec{0.8944271802902222f, 0, 0.4472135901451111f}));
  EXPECT_EQ(position(mesh, 9), (Vec{0, 0, 2}));  // apex ring: z = 0 + 2, r = 1 - 1
}

TEST(ShapeSpotTest, TorusFirstStrip) {
  Shape s = default_shape(ShapeKind::torus);
  s.inner_radius = 0.25, s.outer_radius = 1, s.sides = 4, s.rings = 4;
  const MeshData mesh = tessellate(s);
  EXPECT_EQ(position(mesh, 0), (Vec{1.25f, 0, 0}));
  EXPECT_EQ(normal(mesh, 0), (Vec{1, 0, 0}));
  EXPECT_EQ(position(mesh, 1), (Vec{1, 0, -0.25f}));  // 1 + cos(-pi/2)_f * 0.25 rounds to 1
  EXPECT_EQ(normal(mesh, 1), (Vec{kCosHalfPiF, 0, -1}));
  // Side 0's strip pairs (ring j side 0, ring j side 1): first triangle (0, 1, 4).
  EXPECT_EQ(std::vector<std::uint32_t>(mesh.indices.begin(), mesh.indices.begin() + 6),
            (std::vector<std::uint32_t>{0, 1, 4, 4, 1, 5}));
}

TEST(ShapeSpotTest, CubeFirstFace) {
  Shape s = default_shape(ShapeKind::cube);
  s.size = 2;
  const MeshData mesh = tessellate(s);
  EXPECT_EQ(std::vector<std::uint32_t>(mesh.indices.begin(), mesh.indices.begin() + 6),
            (std::vector<std::uint32_t>{0, 1, 2, 0, 2, 3}));
  EXPECT_EQ(position(mesh, 0), (Vec{1, 1, 1}));
  EXPECT_EQ(position(mesh, 1), (Vec{-1, 1, 1}));
  EXPECT_EQ(position(mesh, 2), (Vec{-1, -1, 1}));
  EXPECT_EQ(normal(mesh, 0), (Vec{0, 0, 1}));
}

TEST(ShapeSpotTest, TeapotFirstVertexIsTheRimsFirstControlPoint) {
  const MeshData mesh = tessellate(default_shape(ShapeKind::teapot));
  ASSERT_EQ(mesh.vertex_count(), 32u * 64u);
  // cp 0 = (1.4, 0, 2.4) -> (x, z - 1.575, -y) * size/2, in float.
  EXPECT_EQ(position(mesh, 0), (Vec{0.7f, 0.4125000238418579f, 0}));
  EXPECT_EQ(std::vector<std::uint32_t>(mesh.indices.begin(), mesh.indices.begin() + 6),
            (std::vector<std::uint32_t>{0, 8, 9, 0, 9, 1}));
  // The lid's top row (patch 3's first copy: 3 * 4 * 64) gets freeglut's fixed +y normal.
  EXPECT_EQ(normal(mesh, 3 * 4 * 64), (Vec{0, 1, 0}));
}

TEST(ShapeSpotTest, GluCylinderFirstQuad) {
  Shape s = default_shape(ShapeKind::cylinder);
  s.slices = 4;
  const MeshData mesh = tessellate(s);
  // Strip: (low 0, high 0, low 1, high 1, ...), GLU's angle from +y clockwise.
  EXPECT_EQ(position(mesh, 0), (Vec{0, 1, 0}));
  EXPECT_EQ(position(mesh, 1), (Vec{0, 1, 1}));
  EXPECT_EQ(position(mesh, 2), (Vec{1, kCosHalfPiF, 0}));
  EXPECT_EQ(normal(mesh, 2), (Vec{1, kCosHalfPiF, 0}));
  EXPECT_EQ(std::vector<std::uint32_t>(mesh.indices.begin(), mesh.indices.begin() + 6),
            (std::vector<std::uint32_t>{2, 0, 3, 0, 1, 3}));
}

TEST(ShapeSpotTest, GluDiskFanRunsCounterClockwise) {
  Shape s = default_shape(ShapeKind::disk);
  s.slices = 4;
  const MeshData mesh = tessellate(s);
  // Centre, then i = slices .. 0: i = 4 (a copy of i = 0, +y), i = 3 (-x).
  EXPECT_EQ(position(mesh, 0), (Vec{0, 0, 0}));
  EXPECT_EQ(position(mesh, 1), (Vec{0, 1, 0}));
  EXPECT_EQ(position(mesh, 2), (Vec{-1, 1.1924880638503055e-08f, 0}));
  EXPECT_EQ(std::vector<std::uint32_t>(mesh.indices.begin(), mesh.indices.begin() + 3),
            (std::vector<std::uint32_t>{0, 1, 2}));
}

}  // namespace
}  // namespace glint
