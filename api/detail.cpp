#include "api/detail.h"

#include <algorithm>
#include <cmath>

#include "api/limits.h"

namespace glint {
namespace {

constexpr double kPi = 3.14159265358979323846;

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
  const double n = kPi / std::acos(1 - ratio);
  if (!(n < cap)) return cap;
  return std::clamp(static_cast<int>(std::ceil(n - 1e-9)), minimum, cap);
}

double pixels_per_unit(const Scene& scene, const glm::dvec3& centre, double radius) {
  const Camera& c = scene.camera;
  if (c.projection == Projection::ortho)
    return std::max(scene.width / (c.right - c.left), scene.height / (c.top - c.bottom));
  const double nearest = std::max(-centre.z - radius, c.near_plane);
  const double half_height = std::tan(c.fovy_deg * kPi / 360.0) * nearest;
  return scene.height / (2 * half_height);  // square pixels: the same along x
}

Scene resolve_detail(const Scene& scene) {
  Scene out = scene;
  const glm::dmat4 view = view_matrix(scene.camera);
  for (Object& o : out.objects) {
    const bool automatic = is_automatic(scene, o);
    o.detail = automatic ? ObjectDetail::automatic : ObjectDetail::fixed;
    if (!automatic || auto_parameters(o.shape.kind).empty()) continue;
    const glm::dmat4 modelview = view * model_matrix(o.transform);
    const double stretch = spectral_norm(modelview);
    const Bounds b = bounds(o.shape);
    const glm::dvec3 centre = glm::dvec3(modelview * glm::dvec4(b.centre, 1));
    const double scale = stretch * pixels_per_unit(scene, centre, stretch * b.radius);
    choose(o.shape, scale > 0 ? scene.max_pixel_error / scale : 1e300);
  }
  return out;
}

}  // namespace glint
