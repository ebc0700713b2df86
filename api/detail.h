// `"detail": "auto"` (issue 5, item 4): tessellation chosen from an object's
// projected size, so that the geometric error -- the largest distance between
// the tessellated surface and the exact one -- stays under the scene's
// maxPixelError pixels.
//
// For a curve of radius r cut into n chords the error is the sagitta
// r (1 - cos(pi / n)); a surface curved two ways (sphere, torus) gets half the
// budget for each direction, since the deviations at a quad's centre add.
// The bound is taken where the object is nearest the eye (its bounding
// sphere's nearest point, or the near plane), with the modelling matrix's
// largest stretch (its spectral norm), so it holds over the whole object.
// Parameters along straight generators (cone and cylinder stacks, disk loops)
// carry no geometric error: auto leaves them as given. A flat square has none
// either: it gets 1 x 1. Cube, teapot, the solids and meshes are as given.
// Counts are capped at kMaxTessellation (kMaxGluSlices for cylinder and disk
// slices), so the error may exceed the target for an object filling a huge
// image. The validator counts the triangles of the resolved scene. The cost
// per object is bounded (a power iteration, one transform product; a square
// lit per vertex at most 33 x 33 lattice points), and a scene's squares
// share one budget, kMaxAutoShadingWork (api/limits.h): past it a square is
// not measured but given the finest subdivisions its size allows.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "api/scene.h"

namespace glint {

// The shape parameters detail "auto" chooses for a kind (empty: none). An
// object whose own detail is "auto" may not give them (the validator says so).
std::span<const std::string_view> auto_parameters(ShapeKind kind);

// Whether the object's detail, with the scene's as its default, is "auto".
bool is_automatic(const Scene& scene, const Object& object);
// Whether any object's is (only then is resolve_detail() worth its copy).
bool any_automatic(const Scene& scene);

// The scene with every object of effective detail "auto" given its counts,
// and every object's detail made explicit (fixed or automatic). Pure.
Scene resolve_detail(const Scene& scene);

// The triangles the scene draws: triangle_count() of every object's shape as
// resolve_detail() would give it, without copying the scene.
std::int64_t drawn_triangles(const Scene& scene);

// Pixels per unit of eye-space length at the nearest point of a sphere of
// eye-space centre `centre` and radius `radius` (the largest of x and y).
double pixels_per_unit(const Scene& scene, const glm::dvec3& centre, double radius);

// The fewest chords n >= minimum with r (1 - cos(pi / n)) <= error, capped.
int chords_for(double radius, double error, int minimum, int cap);

}  // namespace glint
