// Ray intersection with the analytic shapes, in object space and double
// precision. The surfaces are the ones the tessellations approximate
// (renderer/shapes_glut.cpp, shapes_glu.cpp, shapes.cpp), with the outward
// normal of the exact surface:
// - sphere: |p| = radius (glutSolidSphere);
// - square: z = 0, (x, y) in [0,1]^2, normal +z (TW's twDrawUnitSquare);
// - disk: z = 0, innerRadius <= |(x, y)| <= outerRadius, normal +z (gluDisk);
// - cylinder: |(x, y)| = radius for 0 <= z <= height, normal radial; caps
//   z = 0 (normal -z) and z = height (normal +z), as gluCylinder + 2 gluDisk;
// - cone: |(x, y)| = base (1 - z / height) for 0 <= z <= height, normal
//   (cos a * height, sin a * height, base) / slant as glutSolidCone's; the
//   base z = 0, normal -z;
// - torus: the points at distance innerRadius (the tube) from the circle of
//   radius outerRadius in z = 0 (glutSolidTorus), a quartic.
#include "renderer/reference_shapes.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace glint::reference_detail {
namespace {

// The nearest hit so far; a candidate counts when its t lies in the ray's
// range and is strictly nearer (ties keep the first, like GL_LESS).
struct Nearest {
  const Ray& ray;
  std::optional<Hit> hit;

  bool accepts(double t) const { return t >= ray.t_min && t <= ray.t_max && (!hit || t < hit->t); }
  void take(double t, const glm::dvec3& position, const glm::dvec3& normal) {
    hit = Hit{t, position, normal, normal};
  }
};

glm::dvec3 point_at(const Ray& ray, double t) { return ray.origin + t * ray.direction; }

// The ray parameter of the point nearest the object's origin. Solving the
// quadrics and the quartic about that point instead of the ray's origin
// (which may lie a far plane away) keeps their coefficients of the object's
// own size, so no digits cancel.
double closest_approach(const Ray& ray) {
  const double dd = glm::dot(ray.direction, ray.direction);
  return dd > 0 ? -glm::dot(ray.origin, ray.direction) / dd : 0.0;
}

// A plane z = z0 with the given normal, inside `inside(x, y)`.
template <typename Inside>
void plane(Nearest& nearest, double z0, double normal_z, Inside inside) {
  const Ray& ray = nearest.ray;
  if (ray.direction.z == 0) return;  // parallel: seen edge-on, covers nothing
  const double t = (z0 - ray.origin.z) / ray.direction.z;
  if (!nearest.accepts(t)) return;
  glm::dvec3 p = point_at(ray, t);
  p.z = z0;  // exactly on the plane
  if (inside(p.x, p.y)) nearest.take(t, p, {0, 0, normal_z});
}

void disk(Nearest& nearest, double z0, double normal_z, double inner, double outer) {
  plane(nearest, z0, normal_z, [&](double x, double y) {
    const double rho2 = x * x + y * y;
    return rho2 <= outer * outer && rho2 >= inner * inner;
  });
}

void sphere(Nearest& nearest, double radius) {
  const Ray& ray = nearest.ray;
  const double t0 = closest_approach(ray);
  const glm::dvec3 q = point_at(ray, t0);
  const double dd = glm::dot(ray.direction, ray.direction);
  // (r - |q|)(r + |q|): the squared half chord, without r^2 - |q|^2's cancellation.
  const double q_len = glm::length(q);
  const double half_chord2 = (radius - q_len) * (radius + q_len);
  if (half_chord2 < 0 || dd == 0) return;
  const double half = std::sqrt(half_chord2 / dd);
  for (double t : {t0 - half, t0 + half}) {
    if (!nearest.accepts(t)) continue;
    const glm::dvec3 p = point_at(ray, t);
    nearest.take(t, p, p / radius);
    return;
  }
}

// The side x^2 + y^2 = (radius_at_0 - slope z)^2 for 0 <= z <= height: the
// cylinder (slope 0) and the cone (slope base / height). Normal: radial
// scaled by height, plus base along z (the cone's slant normal), normalized.
void side(Nearest& nearest, double radius_at_0, double slope, double height) {
  const Ray& ray = nearest.ray;
  const double t0 = closest_approach(ray);
  const glm::dvec3 o = point_at(ray, t0), d = ray.direction;
  const double w0 = radius_at_0 - slope * o.z;  // the radius at o's height
  const double a = d.x * d.x + d.y * d.y - slope * slope * d.z * d.z;
  const double b = 2 * (o.x * d.x + o.y * d.y + slope * w0 * d.z);
  const double c = o.x * o.x + o.y * o.y - w0 * w0;
  double roots[2];
  const int count = solve_quadratic(a, b, c, roots);
  for (int i = 0; i < count; ++i) {
    const double t = t0 + roots[i];
    if (!nearest.accepts(t)) continue;
    const glm::dvec3 p = point_at(ray, t);
    if (p.z < 0 || p.z > height) continue;
    const double rho = std::hypot(p.x, p.y);
    // The apex (rho = 0) has no normal; +z is the limit of none, any will do.
    const glm::dvec3 normal =
        rho > 0 ? glm::dvec3(p.x / rho * height, p.y / rho * height, slope * height)
                : glm::dvec3(0, 0, 1);
    nearest.take(t, p, glm::normalize(normal));
    return;
  }
}

// A quartic has at most 4 real roots, but polynomial_roots() counts sign
// changes and exact zeros of the rounded polynomial, which can report up to
// 6 (a zero at the start plus one per piece): buffers leave room for 8.
constexpr int kMaxRoots = 8;

// Polynomial c[0] + c[1] x + ... + c[n] x^n and its derivative, by Horner.
double evaluate(const double* c, int n, double x, double* derivative = nullptr) {
  double value = c[n], slope = 0;
  for (int i = n - 1; i >= 0; --i) {
    slope = slope * x + value;
    value = value * x + c[i];
  }
  if (derivative) *derivative = slope;
  return value;
}

// The root in [lo, hi] of a polynomial monotone there with f(lo), f(hi) of
// opposite signs: Newton steps, falling back to bisection whenever a step
// leaves the bracket (so it always converges).
double monotone_root(const double* c, int n, double lo, double hi, double f_lo) {
  double x = 0.5 * (lo + hi);
  for (int iteration = 0; iteration < 100; ++iteration) {
    double slope = 0;
    const double f = evaluate(c, n, x, &slope);
    if (f == 0) return x;
    if ((f < 0) == (f_lo < 0)) {
      lo = x;
      f_lo = f;
    } else {
      hi = x;
    }
    double next = slope != 0 ? x - f / slope : lo - 1;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - x) <= 1e-15 * (1 + std::abs(x)) || hi - lo <= 1e-15 * (1 + std::abs(x)))
      return next;
    x = next;
  }
  return x;
}

// The real roots in [lo, hi] of a polynomial of degree n <= 4, ascending.
// Between consecutive roots of the derivative the polynomial is monotone, so
// each such piece holds at most one root, found by monotone_root(). A double
// root that touches zero without a sign change (a ray grazing the surface)
// is found only where it evaluates to exactly zero: a set of rays of measure
// zero, invisible after supersampling.
int polynomial_roots(const double* c, int n, double lo, double hi, double* roots) {
  if (n <= 2) {
    double all[2];
    const int count =
        n == 2 ? solve_quadratic(c[2], c[1], c[0], all) : solve_quadratic(0, c[1], c[0], all);
    int kept = 0;
    for (int i = 0; i < count; ++i)
      if (all[i] >= lo && all[i] <= hi) roots[kept++] = all[i];
    return kept;
  }
  double derivative[4];
  for (int i = 0; i < n; ++i) derivative[i] = (i + 1) * c[i + 1];
  double ends[kMaxRoots + 2];  // lo, the derivative's roots, hi
  ends[0] = lo;
  const int critical = polynomial_roots(derivative, n - 1, lo, hi, ends + 1);
  ends[critical + 1] = hi;
  int count = 0;
  double f_a = evaluate(c, n, lo);
  if (f_a == 0) roots[count++] = lo;
  for (int i = 0; i <= critical; ++i) {
    const double a = ends[i], b = ends[i + 1];
    const double f_b = evaluate(c, n, b);
    if (f_b == 0) {
      if (count == 0 || roots[count - 1] != b) roots[count++] = b;
    } else if (f_a != 0 && (f_a < 0) != (f_b < 0)) {
      roots[count++] = monotone_root(c, n, a, b, f_a);
    }
    f_a = f_b;
  }
  return count;
}

void torus(Nearest& nearest, double tube, double ring) {
  const Ray& ray = nearest.ray;
  const double dd = glm::dot(ray.direction, ray.direction);
  if (dd == 0) return;
  // Bounding sphere |p| <= ring + tube: the interval where roots can lie.
  const double t0 = closest_approach(ray);
  const double length = std::sqrt(dd);
  const glm::dvec3 o = point_at(ray, t0), d = ray.direction / length;  // d unit
  const double bound = ring + tube, o_len = glm::length(o);
  const double half_chord2 = (bound - o_len) * (bound + o_len);
  if (half_chord2 < 0) return;
  const double half = std::sqrt(half_chord2);
  // s = (t - t0) * length: distance along the ray from o.
  const double lo = std::max(-half, (ray.t_min - t0) * length);
  const double hi = std::min(half, (ray.t_max - t0) * length);
  if (lo > hi) return;
  // (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2) with p = o + s d, |d| = 1.
  const double b = 2 * glm::dot(o, d);
  const double c = glm::dot(o, o) + ring * ring - tube * tube;
  const double r4 = 4 * ring * ring;
  const double a2 = d.x * d.x + d.y * d.y;
  const double a1 = 2 * (o.x * d.x + o.y * d.y);
  const double a0 = o.x * o.x + o.y * o.y;
  const double coefficients[5] = {c * c - r4 * a0, 2 * b * c - r4 * a1, b * b + 2 * c - r4 * a2,
                                  2 * b, 1};
  double roots[kMaxRoots];
  const int count = polynomial_roots(coefficients, 4, lo, hi, roots);
  for (int i = 0; i < count; ++i) {
    const double t = t0 + roots[i] / length;
    if (!nearest.accepts(t)) continue;
    const glm::dvec3 p = point_at(ray, t);
    const double rho = std::hypot(p.x, p.y);
    // The tube's centre nearest p: on the ring where |p|^2 + R^2 - r^2 =
    // 2 R rho; on its far side (a tube wider than the ring) where it is -2 R rho.
    const double side_sign = glm::dot(p, p) + ring * ring - tube * tube >= 0 ? 1.0 : -1.0;
    const glm::dvec3 centre =
        rho > 0 ? glm::dvec3(p.x, p.y, 0) * (side_sign * ring / rho) : glm::dvec3(0);
    nearest.take(t, p, (p - centre) / tube);
    return;
  }
}

}  // namespace

int solve_quadratic(double a, double b, double c, double roots[2]) {
  if (a == 0) {
    if (b == 0) return 0;
    roots[0] = -c / b;
    return 1;
  }
  const double discriminant = b * b - 4 * a * c;
  if (discriminant < 0) return 0;
  // q = -(b + sign(b) sqrt(disc)) / 2 never cancels; the roots are q/a and c/q.
  const double q = -0.5 * (b + std::copysign(std::sqrt(discriminant), b));
  double x0 = q / a, x1 = q != 0 ? c / q : x0;
  if (x0 > x1) std::swap(x0, x1);
  roots[0] = x0;
  roots[1] = x1;
  return 2;
}

bool is_analytic(ShapeKind kind) {
  switch (kind) {
    case ShapeKind::sphere:
    case ShapeKind::square:
    case ShapeKind::disk:
    case ShapeKind::cylinder:
    case ShapeKind::cone:
    case ShapeKind::torus:
      return true;
    default:
      return false;
  }
}

std::optional<Hit> intersect_analytic(const Shape& shape, const Ray& ray) {
  Nearest nearest{ray, std::nullopt};
  switch (shape.kind) {
    case ShapeKind::sphere:
      sphere(nearest, shape.radius);
      break;
    case ShapeKind::square:
      plane(nearest, 0, 1, [](double x, double y) { return x >= 0 && x <= 1 && y >= 0 && y <= 1; });
      break;
    case ShapeKind::disk:
      disk(nearest, 0, 1, shape.inner_radius, shape.outer_radius);
      break;
    case ShapeKind::cylinder:
      side(nearest, shape.radius, 0, shape.height);
      disk(nearest, 0, -1, 0, shape.radius);
      disk(nearest, shape.height, 1, 0, shape.radius);
      break;
    case ShapeKind::cone:
      side(nearest, shape.base, shape.base / shape.height, shape.height);
      disk(nearest, 0, -1, 0, shape.base);
      break;
    case ShapeKind::torus:
      torus(nearest, shape.inner_radius, shape.outer_radius);
      break;
    default:
      assert(!"glint::reference_detail::intersect_analytic(): not an analytic shape");
      break;
  }
  return nearest.hit;
}

}  // namespace glint::reference_detail
