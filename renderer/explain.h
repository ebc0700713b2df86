// Why a pixel has its colour (issue 15, docs/EXPLAIN.md): every term of the
// lighting equation at the point a pixel's centre sees, from the reference
// renderer's own ray and light_point() (renderer/reference_renderer.h,
// api/lighting.h: the code that shades the images, asked to report), and
// what the GL path does differently there: the tessellated triangle it
// rasterizes, its three vertices lit by the same light_point() (what smooth
// interpolates and flat's provoking vertex gives), and the colour the shade
// model then predicts, in double.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "api/lighting.h"
#include "api/scene.h"
#include "renderer/reference_renderer.h"

namespace glint {

// One vertex of the GL triangle, lit as the vertex shader lights it.
struct ExplainedVertex {
  std::uint32_t index = 0;    // in the tessellation's vertex list
  glm::dvec3 position_eye{0};
  glm::dvec3 normal_eye{0};   // normalize(N·n): GL_NORMALIZE, before the two-sided negation
  LitColor lit;               // its primary and secondary colours (clamped)
};

// The GL path's view of the pixel: the triangle of the object's tessellation
// (detail "auto" resolved) under the pixel centre.
struct ExplainedTriangle {
  std::int64_t triangle = -1;      // in tessellate(shape)'s triangle list
  std::array<double, 3> weights{};  // barycentric (perspective-correct) weights of the vertices
  std::array<ExplainedVertex, 3> vertices;  // in drawing order; the last is the provoking vertex
  bool back = false;               // GL's facing: the triangle's window-space winding
  glm::dvec3 normal_eye{0};        // the weights' blend of the unit vertex normals (phong's, renormalized)
  glm::dvec4 predicted{0};         // the colour the object's shade model gives, in double
};

struct PixelExplanation {
  int x = 0, y = 0;  // top-left origin
  ShadeModel shade_model = ShadeModel::smooth;  // the object's (the scene's where nothing is hit)
  ReferenceSample sample;                       // the exact point and every term there
  std::optional<ExplainedTriangle> gl;          // none: the ray misses the tessellation
};

// Pixel (x, y) of a validated scene (0 <= x < width, 0 <= y < height), with
// only the terms scene.terms names (select_terms()). Cost: one ray, and the
// hit object's tessellation (bounded by the scene's triangle limit).
PixelExplanation explain_pixel(const Scene& scene, int x, int y);

// The 8-bit value GL's unorm conversion gives a colour component.
int to_8bit(double c);

}  // namespace glint
