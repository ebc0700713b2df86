// The GLU 9.0 quadrics (src/libutil/quad.c): gluCylinder and gluDisk with
// the quadric defaults glint's contract implies (GLU_FILL, GLU_SMOOTH normals,
// no texture coordinates), written from reading quad.c.
//
// What is reproduced deliberately:
// - immediate mode: every glVertex3f is a vertex of its own carrying the
//   current normal, so strips share only the vertices GL shares;
// - GLU's angles run clockwise from +y (x = r sin a, y = r cos a);
// - a slice count of CACHE_SIZE (240) or more is cut to 239, as quad.c cuts
//   it; api/triangle_count.cpp counts with the same limit;
// - the arithmetic: the angle is rounded to a GLfloat, then sin/cos are
//   taken in double (SIN/COS are sin/cos: gluint.h maps them to the float
//   functions only under _EXTENSIONS_); radii, heights and normal factors mix
//   double parameters with GLfloat locals exactly as quad.c does.
//
// The capped cylinder is what a GLUT-era program draws:
//   gluCylinder(q, r, r, h, slices, stacks);
//   gluQuadricOrientation(q, GLU_INSIDE);  gluDisk(q, 0, r, slices, 1);
//   glTranslatef(0, 0, h);
//   gluQuadricOrientation(q, GLU_OUTSIDE); gluDisk(q, 0, r, slices, 1);
// GLU_INSIDE keeps the bottom disk's vertices where the side's are (a
// 180-degree rotation would mirror them) and turns it to face -z by reversing
// its winding and negating its normal. The translation is folded into the
// top disk's z.
#include <cmath>
#include <cstdint>
#include <vector>

#include "api/limits.h"
#include "renderer/shapes_internal.h"

namespace glint::shapes_detail {
namespace {

constexpr int kCacheSize = 240;                 // quad.c's CACHE_SIZE
static_assert(kCacheSize - 1 == kMaxGluSlices, "the validator's slice limit is what GLU draws");
constexpr double kPi = 3.14159265358979323846;  // quad.c's PI

int clamp_slices(int slices) { return slices >= kCacheSize ? kCacheSize - 1 : slices; }

enum class Orientation { outside, inside };  // GLU_OUTSIDE, GLU_INSIDE

// gluPartialDisk(q, inner, outer, slices, loops, 0, 360): a fan for the
// innermost loop when inner == 0 (listed counter-clockwise seen from the
// facing side), then one quad strip per remaining loop from the outside in.
void disk(double inner, double outer, int slices, int loops, Orientation orientation, float z,
          MeshBuilder& out) {
  slices = clamp_slices(slices);
  if (slices < 2 || loops < 1 || outer <= 0.0 || inner < 0.0 || inner > outer)
    return;  // GLU_INVALID_VALUE

  constexpr double kStartAngle = 0.0, kSweepAngle = 360.0;
  const float angle_offset = static_cast<float>(kStartAngle / 180.0 * kPi);
  std::vector<float> sin_cache(slices + 1), cos_cache(slices + 1);
  for (int i = 0; i <= slices; ++i) {
    const float angle =
        static_cast<float>(angle_offset + ((kPi * kSweepAngle) / 180.0) * i / slices);
    sin_cache[i] = static_cast<float>(std::sin(static_cast<double>(angle)));
    cos_cache[i] = static_cast<float>(std::cos(static_cast<double>(angle)));
  }
  sin_cache[slices] = sin_cache[0];  // a full sweep closes exactly
  cos_cache[slices] = cos_cache[0];

  const bool outside = orientation == Orientation::outside;
  const float normal_z = outside ? 1.0f : -1.0f;
  const float delta_radius = static_cast<float>(outer - inner);
  const auto ring_vertex = [&](float radius, int i) {
    return out.vertex(radius * sin_cache[i], radius * cos_cache[i], z, 0.0f, 0.0f, normal_z);
  };
  // outer - delta * (j / loops): the quotient in float, the difference in double.
  const auto loop_radius = [&](int j) {
    return static_cast<float>(outer -
                              delta_radius * (static_cast<float>(j) / static_cast<float>(loops)));
  };

  int strip_loops = loops;
  std::vector<std::uint32_t> strip;
  strip.reserve(2 * (slices + 1));
  if (inner == 0.0) {
    strip_loops = loops - 1;
    const float radius = loop_radius(loops - 1);
    strip.push_back(out.vertex(0.0f, 0.0f, z, 0.0f, 0.0f, normal_z));
    for (int k = 0; k <= slices; ++k)
      strip.push_back(ring_vertex(radius, outside ? slices - k : k));
    out.triangle_fan(strip);
  }
  for (int j = 0; j < strip_loops; ++j) {
    const float radius_low = loop_radius(j);  // the outer edge of loop j
    const float radius_high = loop_radius(j + 1);
    strip.clear();
    for (int i = 0; i <= slices; ++i) {
      const float first = outside ? radius_low : radius_high;
      const float second = outside ? radius_high : radius_low;
      strip.push_back(ring_vertex(first, i));
      strip.push_back(ring_vertex(second, i));
    }
    out.quad_strip(strip);
  }
}

// gluCylinder(q, base, top, height, slices, stacks), GLU_OUTSIDE: one quad
// strip per stack from z = 0 up, each slice's pair (low, high) sharing the
// slice's smooth normal.
void cylinder_side(double base_radius, double top_radius, double height, int slices, int stacks,
                   MeshBuilder& out) {
  slices = clamp_slices(slices);
  if (slices < 2 || stacks < 1 || base_radius < 0.0 || top_radius < 0.0 || height < 0.0) return;
  const float delta_radius = static_cast<float>(base_radius - top_radius);
  const float length = static_cast<float>(std::sqrt(delta_radius * delta_radius + height * height));
  if (length == 0.0) return;  // GLU_INVALID_VALUE
  const float normal_z = delta_radius / length;
  const float xy_normal_ratio = static_cast<float>(height / length);

  std::vector<float> sin_cache(slices + 1), cos_cache(slices + 1);
  std::vector<float> normal_x(slices + 1), normal_y(slices + 1);
  for (int i = 0; i < slices; ++i) {
    const float angle = static_cast<float>(2 * kPi * i / slices);
    const double sin_angle = std::sin(static_cast<double>(angle));
    const double cos_angle = std::cos(static_cast<double>(angle));
    normal_x[i] = static_cast<float>(xy_normal_ratio * sin_angle);
    normal_y[i] = static_cast<float>(xy_normal_ratio * cos_angle);
    sin_cache[i] = static_cast<float>(sin_angle);
    cos_cache[i] = static_cast<float>(cos_angle);
  }
  sin_cache[slices] = sin_cache[0], cos_cache[slices] = cos_cache[0];
  normal_x[slices] = normal_x[0], normal_y[slices] = normal_y[0];

  std::vector<std::uint32_t> strip;
  strip.reserve(2 * (slices + 1));
  for (int j = 0; j < stacks; ++j) {
    const float z_low = static_cast<float>(j * height / stacks);
    const float z_high = static_cast<float>((j + 1) * height / stacks);
    const float radius_low = static_cast<float>(
        base_radius - delta_radius * (static_cast<float>(j) / static_cast<float>(stacks)));
    const float radius_high = static_cast<float>(
        base_radius - delta_radius * (static_cast<float>(j + 1) / static_cast<float>(stacks)));
    strip.clear();
    for (int i = 0; i <= slices; ++i) {
      strip.push_back(out.vertex(radius_low * sin_cache[i], radius_low * cos_cache[i], z_low,
                                 normal_x[i], normal_y[i], normal_z));
      strip.push_back(out.vertex(radius_high * sin_cache[i], radius_high * cos_cache[i], z_high,
                                 normal_x[i], normal_y[i], normal_z));
    }
    out.quad_strip(strip);
  }
}

}  // namespace

void glu_cylinder_with_caps(const Shape& shape, MeshBuilder& out) {
  cylinder_side(shape.radius, shape.radius, shape.height, shape.slices, shape.stacks, out);
  disk(0.0, shape.radius, shape.slices, 1, Orientation::inside, 0.0f, out);
  disk(0.0, shape.radius, shape.slices, 1, Orientation::outside, static_cast<float>(shape.height),
       out);
}

void glu_disk(const Shape& shape, MeshBuilder& out) {
  disk(shape.inner_radius, shape.outer_radius, shape.slices, shape.loops, Orientation::outside,
       0.0f, out);
}

}  // namespace glint::shapes_detail
