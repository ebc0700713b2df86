#include "api/detail.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "api/lighting.h"
#include "api/limits.h"
#include "api/triangle_count.h"

namespace glint {
namespace {

// The largest singular value of the upper 3x3: sqrt of the largest
// eigenvalue of M^T M, by power iteration (a bound, not an estimate, once
// converged; 64 steps are plenty for a 3x3 and deterministic).
double spectral_norm(const glm::dmat4& m) {
  const glm::dmat3 a(m);
  const glm::dmat3 ata = glm::transpose(a) * a;
  glm::dvec3 v(1, 0.7, 0.3);
  double lambda = 0;
  for (int i = 0; i < 64; ++i) {
    const glm::dvec3 w = ata * v;
    const double len = glm::length(w);
    if (!(len > 0)) return 0;
    lambda = len / glm::length(v);
    v = w / len;
  }
  // The Frobenius norm bounds it from above: never report more.
  const double frobenius = std::sqrt(ata[0][0] + ata[1][1] + ata[2][2]);
  return std::min(std::sqrt(lambda) * (1 + 1e-9), frobenius);
}

struct Bounds {
  glm::dvec3 centre{0};
  double radius = 0;
};

// The shape's bounding sphere in object space, for the shapes auto touches.
Bounds bounds(const Shape& s) {
  switch (s.kind) {
    case ShapeKind::sphere: return {{0, 0, 0}, s.radius};
    case ShapeKind::torus: return {{0, 0, 0}, s.outer_radius + s.inner_radius};
    case ShapeKind::cone: return {{0, 0, s.height / 2}, std::hypot(s.base, s.height / 2)};
    case ShapeKind::cylinder: return {{0, 0, s.height / 2}, std::hypot(s.radius, s.height / 2)};
    case ShapeKind::disk: return {{0, 0, 0}, s.outer_radius};
    case ShapeKind::square: return {{0.5, 0.5, 0}, std::sqrt(0.5)};
    default: return {};
  }
}

// `error` is in object units.
void choose(Shape& s, double error) {
  switch (s.kind) {
    case ShapeKind::sphere:
      s.slices = chords_for(s.radius, error / 2, 3, kMaxTessellation);
      // stacks cut a half circle: n stacks are 2n chords of the full circle
      s.stacks = std::max(2, (chords_for(s.radius, error / 2, 4, 2 * kMaxTessellation) + 1) / 2);
      break;
    case ShapeKind::torus:
      s.sides = chords_for(s.inner_radius, error / 2, 3, kMaxTessellation);
      s.rings = chords_for(s.outer_radius + s.inner_radius, error / 2, 3, kMaxTessellation);
      break;
    case ShapeKind::cone:
      s.slices = chords_for(s.base, error, 3, kMaxTessellation);
      break;
    case ShapeKind::cylinder:
      s.slices = chords_for(s.radius, error, 3, kMaxGluSlices);
      break;
    case ShapeKind::disk:
      s.slices = chords_for(s.outer_radius, error, 3, kMaxGluSlices);
      break;
    case ShapeKind::square: s.subdivisions = {1, 1}; break;
    default: break;
  }
}

// ---- a square lit per vertex ----------------------------------------------
//
// A flat square has no geometric error, but lit per vertex (flat, smooth) it
// needs vertices where the lighting changes: a spotlight that lands inside a
// 1 x 1 square is not seen at all. SquareLighting evaluates the equation
// (api/lighting.h) at points (u, v) of the unit square, remembered, and
// predicts what n x n subdivisions would draw there: the contract's triangles
// (v00, v10, v11), (v00, v11, v01), interpolated (smooth: linear over each
// triangle in object space, which is what perspective-correct interpolation
// is) or the last vertex's colour (flat). Colours are compared after the
// clamp, in 8-bit levels, the largest channel.
class SquareLighting {
 public:
  SquareLighting(const Scene& scene, const Object& object, const glm::dmat4& modelview,
                 const std::vector<EyeLight>& lights, std::int64_t& work)
      : scene_(scene), lights_(lights), modelview_(modelview), work_(work) {
    const glm::dmat3 linear(modelview);
    normal_ = glm::transpose(glm::inverse(linear)) * glm::dvec3(0, 0, 1);
    // Which side faces the viewer, at the centre (as the reference renderer decides it).
    const glm::dvec3 centre = glm::dvec3(modelview * glm::dvec4(0.5, 0.5, 0, 1));
    const double winding = glm::determinant(linear) < 0 ? -1 : 1;
    const bool back =
        scene.light_model.two_side && seen_from_back(scene.camera, winding * normal_, centre);
    material_ = back ? &object.back_material : &object.material;
    if (back) normal_ = -normal_;
  }

  // The mean error over an m x m lattice (m a multiple of n) of drawing the
  // square with n x n subdivisions, flat or smooth.
  double mean_error(int n, int m, bool flat) {
    work_ += std::int64_t{m + 1} * (m + 1);
    double sum = 0;
    const int step = m / n;
    for (int b = 0; b <= m; ++b) {
      for (int a = 0; a <= m; ++a) {
        const int i = std::min(a / step, n - 1), j = std::min(b / step, n - 1);
        const double s = static_cast<double>(a - i * step) / step;
        const double t = static_cast<double>(b - j * step) / step;
        const glm::dvec3 v00 = at(i * step, j * step, m), v11 = at((i + 1) * step, (j + 1) * step, m);
        glm::dvec3 predicted;
        if (s >= t) {  // (v00, v10, v11)
          const glm::dvec3 v10 = at((i + 1) * step, j * step, m);
          predicted = flat ? v11 : (1 - s) * v00 + (s - t) * v10 + t * v11;
        } else {  // (v00, v11, v01)
          const glm::dvec3 v01 = at(i * step, (j + 1) * step, m);
          predicted = flat ? v01 : (1 - t) * v00 + (t - s) * v01 + s * v11;
        }
        const glm::dvec3 d = glm::abs(glm::clamp(predicted, 0.0, 1.0) - glm::clamp(at(a, b, m), 0.0, 1.0));
        sum += 255 * std::max({d.r, d.g, d.b});
      }
    }
    return sum / ((m + 1.0) * (m + 1.0));
  }

 private:
  // The per-vertex colour (primary + secondary, each clamped as GL clamps
  // them) at lattice point (a, b) of an m x m lattice.
  glm::dvec3 at(int a, int b, int m) {
    const int scale = kFinest / m;
    std::optional<glm::dvec3>& memo = memo_[(b * scale) * (kFinest + 1) + a * scale];
    if (!memo) {
      work_ += static_cast<std::int64_t>(lights_.size());
      const glm::dvec4 point(static_cast<double>(a) / m, static_cast<double>(b) / m, 0, 1);
      const LitColor lit = light_point(scene_.light_model, lights_, *material_,
                                       glm::dvec3(modelview_ * point), normal_);
      memo = glm::dvec3(lit.primary) + lit.secondary;
    }
    return *memo;
  }

 public:
  static constexpr int kFinest = 32;  // the finest lattice measured

 private:
  const Scene& scene_;
  const std::vector<EyeLight>& lights_;
  glm::dmat4 modelview_;
  glm::dvec3 normal_;
  std::int64_t& work_;
  const Material* material_ = nullptr;
  std::vector<std::optional<glm::dvec3>> memo_ =
      std::vector<std::optional<glm::dvec3>>((kFinest + 1) * (kFinest + 1));
};

// The square's subdivisions for per-vertex lighting: the fewest n x n, n a
// power of two, whose mean error (above) is at most maxShadingError levels,
// each judged on a lattice twice as fine (and at least 16 x 16: a spot
// narrower than 1/16 of the square may be missed). Up to 16 it is measured;
// past it the error of 16 is extrapolated as falling like 1/n (what a sharp
// spot edge gives, measured: 2.87, 1.33, 0.69, 0.35 levels at 16, 32, 64,
// 128 for the sweep's spotlight; smooth changes fall faster), so the work
// stays bounded (at most 33 x 33 evaluations). Capped at
// kMaxShadingSubdivisions, and where cells would be under 2 pixels across the
// bounding sphere's diameter projected at its nearest point (an upper bound
// on the square's extent, so cells may end up nearer 1 pixel).
//
// `work` counts, over the scene, the lattice points compared and the light
// evaluations (lights per point lit); once it passes kMaxAutoShadingWork the
// squares after it get their cap unmeasured (finer than measuring would
// give: the error only falls), so a body of many lit squares costs the HTTP
// thread at most about kMaxAutoShadingWork steps, in scene order, the same
// on the server and in the worker.
int square_shading_subdivisions(const Scene& scene, const Object& object,
                                const glm::dmat4& modelview, const std::vector<EyeLight>& lights,
                                double pixels_across, std::int64_t& work) {
  int cap = kMaxShadingSubdivisions;
  while (cap > 1 && cap * 2 > pixels_across) cap /= 2;
  if (cap == 1 || lights.empty()) return 1;
  if (work >= kMaxAutoShadingWork) return cap;
  SquareLighting lighting(scene, object, modelview, lights, work);
  const bool flat = object.shade_model == ShadeModel::flat;
  const double target = scene.max_shading_error;
  constexpr int kMeasured = SquareLighting::kFinest / 2;
  for (int n = 1; n <= cap; n *= 2) {
    const double error = lighting.mean_error(n, std::max(2 * n, 16), flat);
    if (error <= target) return n;
    if (n == kMeasured) {
      const double wanted = n * error / target;
      while (n < cap && n < wanted) n *= 2;
      return n;
    }
  }
  return cap;
}

}  // namespace

std::span<const std::string_view> auto_parameters(ShapeKind kind) {
  static constexpr std::string_view kSliceStack[] = {"slices", "stacks"};
  static constexpr std::string_view kSidesRings[] = {"sides", "rings"};
  static constexpr std::string_view kSlices[] = {"slices"};
  static constexpr std::string_view kSubdivisions[] = {"subdivisions"};
  switch (kind) {
    case ShapeKind::sphere: return kSliceStack;
    case ShapeKind::torus: return kSidesRings;
    case ShapeKind::cone:
    case ShapeKind::cylinder:
    case ShapeKind::disk: return kSlices;
    case ShapeKind::square: return kSubdivisions;
    default: return {};
  }
}

bool is_automatic(const Scene& scene, const Object& object) {
  return object.detail == ObjectDetail::automatic ||
         (object.detail == ObjectDetail::scene && scene.detail == Detail::automatic);
}

bool any_automatic(const Scene& scene) {
  return std::any_of(scene.objects.begin(), scene.objects.end(),
                     [&](const Object& o) { return is_automatic(scene, o); });
}

int chords_for(double radius, double error, int minimum, int cap) {
  if (!(radius > 0)) return minimum;
  if (!(error > 0)) return cap;
  const double ratio = error / radius;
  if (ratio >= 1) return std::min(minimum, cap);  // a sagitta of r: any polygon will do
  const double n = std::numbers::pi / std::acos(1 - ratio);
  if (!(n < cap)) return cap;
  return std::clamp(static_cast<int>(std::ceil(n - 1e-9)), minimum, cap);
}

double pixels_per_unit(const Scene& scene, const glm::dvec3& centre, double radius) {
  const Camera& c = scene.camera;
  if (c.projection == Projection::ortho)
    return std::max(scene.width / (c.right - c.left), scene.height / (c.top - c.bottom));
  const double nearest = std::max(-centre.z - radius, c.near_plane);
  const double half_height = std::tan(c.fovy_deg * std::numbers::pi / 360.0) * nearest;
  return scene.height / (2 * half_height);  // square pixels: the same along x
}

namespace {

// What resolving the scene's objects in order carries from one to the next.
struct Resolving {
  std::optional<std::vector<EyeLight>> lights;  // only if a square needs them
  std::int64_t shading_work = 0;                // square_shading_subdivisions' count
};

// Gives one automatic object the counts auto chooses, in place.
void resolve_object(const Scene& scene, const glm::dmat4& view, Resolving& state, Object& o) {
  const glm::dmat4 modelview = view * model_matrix(o.transform);
  const double stretch = spectral_norm(modelview);
  const Bounds b = bounds(o.shape);
  const glm::dvec3 centre = glm::dvec3(modelview * glm::dvec4(b.centre, 1));
  const double scale = stretch * pixels_per_unit(scene, centre, stretch * b.radius);
  choose(o.shape, scale > 0 ? scene.max_pixel_error / scale : 1e300);
  if (o.shape.kind == ShapeKind::square && o.shade_model != ShadeModel::phong) {
    if (!state.lights) state.lights = eye_lights(scene);
    const int n = square_shading_subdivisions(scene, o, modelview, *state.lights,
                                              2 * b.radius * scale, state.shading_work);
    o.shape.subdivisions = {n, n};
  }
}

bool chooses_counts(const Scene& scene, const Object& o) {
  return is_automatic(scene, o) && !auto_parameters(o.shape.kind).empty();
}

}  // namespace

Scene resolve_detail(const Scene& scene) {
  Scene out = scene;
  const glm::dmat4 view = view_matrix(scene.camera);
  Resolving state;
  for (Object& o : out.objects) {
    const bool automatic = is_automatic(scene, o);
    o.detail = automatic ? ObjectDetail::automatic : ObjectDetail::fixed;
    if (chooses_counts(scene, o)) resolve_object(scene, view, state, o);
  }
  return out;
}

std::int64_t drawn_triangles(const Scene& scene) {
  const glm::dmat4 view = view_matrix(scene.camera);
  Resolving state;
  std::int64_t total = 0;
  for (const Object& o : scene.objects) {
    if (!chooses_counts(scene, o)) {
      total += triangle_count(o.shape);
      continue;
    }
    Object resolved = o;  // an analytic shape: no mesh arrays to copy
    resolve_object(scene, view, state, resolved);
    total += triangle_count(resolved.shape);
  }
  return total;
}

}  // namespace glint
