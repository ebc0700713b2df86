// Limits and defaults that more than one part reads: the validator, `glint
// info`, /v1/info, the OpenAPI document and the web page's sliders. One place,
// so the ranges cannot drift.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

namespace glint {

class ModelCatalog;  // api/model_catalog.h

inline constexpr int kMaxLights = 8;  // GL_MAX_LIGHTS in OpenGL 2.1
inline constexpr double kMaxShininess = 128;
inline constexpr double kMaxSpotExponent = 128;
inline constexpr double kMaxSpotCutoffDeg = 90;  // or exactly 180
inline constexpr int kMaxShadingSubdivisions = 128;  // detail "auto" for a square lit per vertex
// Lattice points and light evaluations detail "auto" spends measuring squares
// lit per vertex, per scene (about 0.1 s); past it a square gets its cap.
inline constexpr std::int64_t kMaxAutoShadingWork = 4'000'000;
inline constexpr int kMaxTessellation = 1024;    // slices, stacks, sides, rings, loops, subdivisions
inline constexpr int kMaxGluSlices = 239;        // gluCylinder, gluDisk: GLU's CACHE_SIZE - 1

// Per-server limits, enforced by the validator before any GL work. The
// renderer reports GL's own limits (GL_MAX_SAMPLES, GL_MAX_RENDERBUFFER_SIZE)
// and the server narrows them with its flags.
inline constexpr std::int64_t kNoTriangleLimit = std::numeric_limits<std::int64_t>::max();
inline constexpr double kMaxIndex = 4294967295.0;  // mesh indices are uint32

// What one request body may make the parser build (api/parse.h): nesting of
// arrays and objects (a scene needs 6, a /v1/compare body 7), the bytes of
// one object key.
inline constexpr std::size_t kMaxJsonDepth = 64;     // deeper: too_deep
inline constexpr std::size_t kMaxKeyBytes = 256;     // longer: key_too_long

struct Limits {
  int max_width = 4096;
  int max_height = 4096;
  std::int64_t max_pixels = 4096LL * 4096LL;
  int max_samples = 8;
  std::int64_t max_triangles = 4'000'000;  // kNoTriangleLimit: not counted at all
  // Each object is a draw with its own state and its own pass through the
  // validator, canonical form and mesh cache, whatever its triangle count.
  std::int64_t max_objects = 10'000;
  int default_png_compression = 1;  // what an absent pngCompression means on this server
  // Where a model shape's id is looked up (its triangle count, for the limit);
  // null: every model is unknown_model. Not owned; outlives the parse.
  const ModelCatalog* models = nullptr;
};

}  // namespace glint
