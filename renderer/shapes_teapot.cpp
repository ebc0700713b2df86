// glutSolidTeapot as freeglut 3.4.0 draws it (src/fg_teapot.c, fghTeaset),
// written from reading it: each of the ten bicubic Bezier patches of
// renderer/teapot_data.h is evaluated on an 8 x 8 grid (GLUT_SOLID_N_SUBDIV)
// with float Bernstein weights, the normal being the normalized cross
// product of the two partial derivatives; the rim, body, lid and bottom are
// then copied into the other three quadrants by 90-degree rotations about y,
// the handle and spout mirrored in z (rows reversed to keep the winding).
// Each grid cell is two GL_TRIANGLES, (A, B, C) and (A, C, D) with B, C one
// row further. 32 patches x 49 cells x 2 = 3136 triangles.
//
// Winding: like GLUT's teapot before it, freeglut's is wound CLOCKWISE seen
// from outside (the cells run along u then v, while the normal is
// dP/dv x dP/du, which points out). glint keeps that, as the contract asks
// for GLUT's winding: under lightModel.twoSide, GL (and so glint) treats the
// teapot's outside as back faces, exactly as a GLUT program shows it. The
// normals themselves point outwards.
//
// Arithmetic follows freeglut's expression by expression (float throughout,
// the length's square root in double) so that vertices match bit for bit.
// freeglut computes the normals once, at the size of the first call, and
// reuses them; glint computes them at the requested size, as a program's
// first glutSolidTeapot call would.
#include <cmath>
#include <cstdint>
#include <vector>

#include "renderer/shapes_internal.h"
#include "renderer/teapot_data.h"

namespace glint::shapes_detail {
namespace {

constexpr int kGrid = 8;                      // GLUT_SOLID_N_SUBDIV
constexpr int kGridVertices = kGrid * kGrid;  // per patch
constexpr float kZOffset = 1.575f;            // centres the teapot on its height

// bernstein3(): the cubic Bernstein basis B_i(x) and its derivative.
void bernstein3(int i, float x, float& value, float& derivative) {
  const float inv_x = 1.f - x;
  switch (i) {
    case 0: {
      const float t = inv_x * inv_x;
      value = inv_x * t;
      derivative = -3 * t;
      break;
    }
    case 1: {
      const float t = inv_x * inv_x;
      value = 3 * x * t;
      derivative = 3 * t - 6 * x * inv_x;
      break;
    }
    case 2: {
      const float t = x * x;
      value = 3 * t * inv_x;
      derivative = 6 * x * inv_x - 3 * t;
      break;
    }
    default: {
      const float t = x * x;
      value = x * t;
      derivative = 3 * t;
      break;
    }
  }
}

struct BernsteinTable {
  float value[kGrid][4];
  float derivative[kGrid][4];
};

BernsteinTable bernstein_table() {
  BernsteinTable table{};
  for (int s = 0; s < kGrid; ++s) {
    const float x = static_cast<float>(s) / (kGrid - 1.f);
    for (int i = 0; i < 4; ++i) bernstein3(i, x, table.value[s][i], table.derivative[s][i]);
  }
  return table;
}

// The patch's 4 x 4 control points, in freeglut's frame: the data's z becomes
// y (minus the offset), its y becomes -z, all times size/2 -- the original
// glRotate(270, x) glScale(size/2) glTranslate(0, 0, -offset) folded in.
using ControlPoints = float[4][4][3];

void control_points(int patch, float scale, ControlPoints& cp) {
  for (int k = 0; k < 16; ++k) {
    const float* p = teapot::kControlPoints[teapot::kPatches[patch][k]];
    cp[k / 4][k % 4][0] = p[0] * scale / 2.f;
    cp[k / 4][k % 4][1] = (p[2] - kZOffset) * scale / 2.f;
    cp[k / 4][k % 4][2] = -p[1] * scale / 2.f;
  }
}

// evalBezierWithNorm() for one patch: kGridVertices positions and normals,
// row u, column v, accumulated in freeglut's order.
void evaluate_patch(const ControlPoints& cp, const BernsteinTable& b, float* positions,
                    float* normals) {
  for (int u = 0, o = 0; u < kGrid; ++u) {
    for (int v = 0; v < kGrid; ++v, o += 3) {
      float position[3] = {0, 0, 0}, tangent_v[3] = {0, 0, 0}, tangent_u[3] = {0, 0, 0};
      for (int i = 0; i <= 3; ++i) {
        float row[3] = {0, 0, 0}, row_dv[3] = {0, 0, 0};
        for (int j = 0; j <= 3; ++j) {
          for (int k = 0; k < 3; ++k) {
            row[k] += b.value[v][j] * cp[i][j][k];
            row_dv[k] += b.derivative[v][j] * cp[i][j][k];
          }
        }
        for (int k = 0; k < 3; ++k) {
          position[k] += b.value[u][i] * row[k];
          tangent_v[k] += b.value[u][i] * row_dv[k];
          tangent_u[k] += b.derivative[u][i] * row[k];
        }
      }
      float* n = normals + o;
      n[0] = tangent_v[1] * tangent_u[2] - tangent_v[2] * tangent_u[1];
      n[1] = tangent_v[2] * tangent_u[0] - tangent_v[0] * tangent_u[2];
      n[2] = tangent_v[0] * tangent_u[1] - tangent_v[1] * tangent_u[0];
      // May be 0/0 on a collapsed row; those rows are overwritten below.
      const float length = static_cast<float>(
          std::sqrt(static_cast<double>(n[0] * n[0] + n[1] * n[1] + n[2] * n[2])));
      for (int k = 0; k < 3; ++k) {
        n[k] /= length;
        positions[o + k] = position[k];
      }
    }
  }
}

// rotOrReflect(): copies patch 0 of `values` (kGridVertices triples) into
// the following slots: three rotations about y for copies == 4, one mirror in
// z with the rows reversed for copies == 2.
void replicate(int copies, float* values) {
  constexpr int n = kGridVertices * 3;
  if (copies == 4) {
    for (int o = 0; o < n; o += 3) {
      const float x = values[o], y = values[o + 1], z = values[o + 2];
      float* r90 = values + n + o;
      float* r180 = values + 2 * n + o;
      float* r270 = values + 3 * n + o;
      r90[0] = z, r90[1] = y, r90[2] = -x;
      r180[0] = -x, r180[1] = y, r180[2] = -z;
      r270[0] = -z, r270[1] = y, r270[2] = x;
    }
  } else {
    for (int u = 0; u < kGrid; ++u) {
      const float* from = values + (kGrid - u - 1) * kGrid * 3;
      float* to = values + n + u * kGrid * 3;
      for (int i = 0; i < kGrid * 3; i += 3) {
        to[i] = from[i], to[i + 1] = from[i + 1], to[i + 2] = -from[i + 2];
      }
    }
  }
}

}  // namespace

void glut_teapot(const Shape& shape, MeshBuilder& out) {
  const float scale = static_cast<float>(shape.size);
  const BernsteinTable bernstein = bernstein_table();
  constexpr int kPatchCopies =
      teapot::kRotatedPatchCount * 4 + (teapot::kPatchCount - teapot::kRotatedPatchCount) * 2;
  std::vector<float> positions(kPatchCopies * kGridVertices * 3);
  std::vector<float> normals(positions.size());

  int offset = 0;
  for (int patch = 0; patch < teapot::kPatchCount; ++patch) {
    ControlPoints cp;
    control_points(patch, scale, cp);
    float* p = positions.data() + offset;
    float* n = normals.data() + offset;
    evaluate_patch(cp, bernstein, p, n);
    // The lid's top row (patch 3) and the bottom's centre row (patch 5)
    // collapse to a point: freeglut sets their normals to +y and -y.
    if (patch == 3 || patch == 5) {
      for (int o = 0; o < kGrid * 3; o += 3) {
        n[o] = 0.f, n[o + 1] = patch == 3 ? 1.f : -1.f, n[o + 2] = 0.f;
      }
    }
    const int copies = patch < teapot::kRotatedPatchCount ? 4 : 2;
    replicate(copies, p);
    replicate(copies, n);
    offset += copies * kGridVertices * 3;
  }

  const std::uint32_t base = out.next_index();
  for (std::size_t v = 0; v < positions.size(); v += 3) {
    out.vertex(positions[v], positions[v + 1], positions[v + 2], normals[v], normals[v + 1],
               normals[v + 2]);
  }
  for (int patch = 0; patch < kPatchCopies; ++patch) {
    for (int r = 0; r < kGrid - 1; ++r) {
      for (int c = 0; c < kGrid - 1; ++c) {
        const std::uint32_t a =
            base + static_cast<std::uint32_t>(patch * kGridVertices + r * kGrid + c);
        const std::uint32_t below = a + kGrid;
        out.triangle(a, below, below + 1);
        out.triangle(a, below + 1, a + 1);
      }
    }
  }
}

}  // namespace glint::shapes_detail
