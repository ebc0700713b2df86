// The exact reference renderer: the ground truth that the GL path's error is
// measured against (issue 5). On the CPU, in double precision, it casts rays
// through the GL path's camera at the analytic shapes (and at the triangles
// of the shapes that are triangles), lights every hit with api/lighting.h's
// light_point() (the equation the GLSL is tested against) at the exact
// eye-space position and normal, and supersamples each pixel on a stratified
// grid for its edges.
//
// What "the same as GL" means here:
// - camera: each sub-sample's ray runs from the near to the far plane through
//   its window position, unprojected by projection_matrix() and
//   view_matrix(); pixel (x, y) of the image (top row first) covers window
//   [x, x+1] x [H-1-y, H-y]; with supersample 1 the ray passes through the
//   pixel centre, where GL samples;
// - depth: the nearest hit between the near and far planes wins; on a tie
//   the object drawn first (GL_LESS);
// - facing: a hit is a back face when its surface's front normal points away
//   from the eye: window-space winding as GL decides it, counter-clockwise
//   or (frontFace "cw") clockwise, so the teapot (wound clockwise, see
//   renderer/reference_mesh.cpp) shows its outside as back faces unless its
//   frontFace is "cw"; back faces take back_material and -n under
//   lightModel.twoSide;
// - lighting false: every hit is the front material's diffuse, clamped;
// - colour: LitColor::sum(), clamped per sub-sample; the background where
//   nothing is hit (clamped to [0,1] except for float output, as a clear of
//   a fixed-point buffer clamps); sub-samples averaged in double; output in
//   scene.format (8-bit and 16-bit rounded to nearest, as GL's unorm
//   conversion), so encode_image() takes it unchanged.
// - shade model: ignored. The reference is the exact per-pixel answer, which
//   is what every shade model approximates (phong the most closely).
//
// Deterministic: every pixel is computed alone, so the bytes do not depend
// on the thread count. Thread-safe: no state outside the call.
//
// Bounded: its cost is estimated before any work (estimate_reference_cost(),
// so a server can refuse what would not fit its budget), and it stops at a
// deadline, checked before every pixel.
#pragma once

#include "api/lighting.h"
#include "api/scene.h"
#include "renderer/clock.h"
#include "renderer/error.h"
#include "renderer/renderer.h"

namespace glint {

struct ReferenceOptions {
  int supersample = 8;  // n x n stratified sub-samples per pixel (n >= 1)
  int threads = 0;      // 0: usable_cpus() (renderer/cpus.h)
  Clock::time_point deadline = Clock::time_point::max();
};

// What render_reference() throws when the deadline passes before the last pixel.
class DeadlineExceeded : public Error {
 public:
  using Error::Error;
};

// The work of a reference render, in units of about one ray-sphere test
// (~100 ns on one core of the 2-core development host; measured per term):
//   rays     = width x height x supersample^2
//   per ray  = 2 (the ray and the shading of its hit) + lights / 4
//              + per object: analytic shape 1, torus 4 (a quartic),
//                triangles 1 + log2(T) / 2 (the BVH's descent)
//   setup    = sum over triangle objects of T (1 + log2 T), building their BVHs
//   units    = rays x per ray + setup
struct ReferenceCost {
  double rays = 0, per_ray = 0, setup = 0;
  double units() const { return rays * per_ray + setup; }
};
ReferenceCost estimate_reference_cost(const Scene& scene, int supersample = ReferenceOptions{}.supersample);

// One ray of the reference renderer, with what it hit and the equation's
// terms there (POST /v1/explain, renderer/explain.h): the very code that
// shades the image's rays, asked to report.
struct ReferenceSample {
  glm::dvec3 ray_origin{0}, ray_direction{0};  // eye space, near plane to far plane
  bool hit = false;
  int object = -1;             // index in scene.objects
  bool back = false;           // seen from its back (window-space winding)
  bool back_material = false;  // back and lightModel.twoSide: backMaterial and −n
  glm::dvec3 position_eye{0}, position_object{0};
  LightingReport report;  // report.normal is n as lit
  LitColor lit;
  glm::dvec4 color{0};  // lit.sum(), or the background
};

// The ray through window position (x, y) (window rows run bottom up; pixel
// (px, py) of the image has its centre at (px + 0.5, H - py - 0.5)) of a
// validated scene whose terms are all drawn (select_terms() first).
ReferenceSample trace_reference_sample(const Scene& scene, double window_x, double window_y);

// Renders a validated scene. Throws DeadlineExceeded at options.deadline.
Image render_reference(const Scene& scene, const ReferenceOptions& options = {});

}  // namespace glint
