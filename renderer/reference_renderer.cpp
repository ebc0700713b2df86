// render_reference(): rays through the GL path's camera, nearest hit over
// the scene's objects, light_point() at the hit, stratified supersampling,
// rows shared among threads. The shapes are in reference_shapes.cpp
// (analytic) and reference_mesh.cpp (triangles).
#include "renderer/reference_renderer.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>
#include <vector>

#include "api/lighting.h"
#include "api/terms.h"
#include "api/triangle_count.h"
#include "renderer/cpus.h"
#include "renderer/reference_shapes.h"

namespace glint {
namespace {

using reference_detail::Hit;
using reference_detail::Ray;
using reference_detail::TriangleMesh;
using reference_detail::winding_sign;

glm::dvec3 dehomogenize(const glm::dvec4& p) { return glm::dvec3(p) / p.w; }

bool is_finite(const glm::dmat4& m) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      if (!std::isfinite(m[c][r])) return false;
  return true;
}

// One object, ready for rays: its modelview and what is derived from it.
struct PreparedObject {
  const Object* object = nullptr;
  glm::dmat4 modelview{1.0}, inverse{1.0};
  glm::dmat3 normal_matrix{1.0};  // inverse transpose of the modelview's 3x3 (§2.11.3)
  // +1, or -1 for a mirroring modelview: it reverses the window-space
  // winding, and so which side GL calls the front, without turning normals;
  // turned again for frontFace "cw" (glFrontFace(GL_CW)).
  double winding_sign = 1;
  bool affine = true;  // last row (0, 0, 0, 1): t is the same in object and eye space
  std::unique_ptr<TriangleMesh> mesh;  // null for analytic shapes
};

struct SceneSetup {
  const Scene& scene;
  std::vector<EyeLight> lights;
  glm::dmat4 inverse_projection{1.0};
  glm::dvec4 background{0};
  std::vector<PreparedObject> objects;
};

// A singular modelview flattens the object and leaves its normals undefined
// (docs/LIGHTING.md, Spaces): such an object is not drawn.
std::optional<PreparedObject> prepare_object(const Object& object, const glm::dmat4& view) {
  PreparedObject out;
  out.object = &object;
  out.modelview = view * model_matrix(object.transform);
  const glm::dmat3 linear(out.modelview);
  const double determinant = glm::determinant(linear);
  if (!(determinant != 0) || !std::isfinite(determinant)) return std::nullopt;
  out.inverse = glm::inverse(out.modelview);
  if (!is_finite(out.inverse)) return std::nullopt;
  out.normal_matrix = glm::transpose(glm::inverse(linear));
  out.winding_sign = winding_sign(determinant, object.front_face);
  const glm::dvec4 last_row(out.modelview[0][3], out.modelview[1][3], out.modelview[2][3],
                            out.modelview[3][3]);
  out.affine = last_row == glm::dvec4(0, 0, 0, 1);
  if (!reference_detail::is_analytic(object.shape.kind))
    out.mesh = std::make_unique<TriangleMesh>(object.shape, out.normal_matrix);
  return out;
}

SceneSetup prepare(const Scene& scene) {
  SceneSetup setup{scene, eye_lights(scene), {}, {}, {}};
  setup.inverse_projection =
      glm::inverse(projection_matrix(scene.camera, scene.width, scene.height));
  // Clearing a fixed-point buffer clamps the colour to [0,1]; a float one keeps it.
  setup.background =
      scene.format == ImageFormat::exr ? scene.background : glm::clamp(scene.background, 0.0, 1.0);
  const glm::dmat4 view = view_matrix(scene.camera);
  for (const Object& object : scene.objects) {
    if (auto prepared = prepare_object(object, view)) setup.objects.push_back(std::move(*prepared));
  }
  return setup;
}

// The eye-space ray through window position (x, y): from the near plane
// (t = 0) to the far plane (t = 1), so GL's depth clipping is t in [0, 1].
Ray eye_ray(const SceneSetup& setup, double window_x, double window_y) {
  const double ndc_x = 2 * window_x / setup.scene.width - 1;
  const double ndc_y = 2 * window_y / setup.scene.height - 1;
  const glm::dvec3 near_point =
      dehomogenize(setup.inverse_projection * glm::dvec4(ndc_x, ndc_y, -1, 1));
  const glm::dvec3 far_point =
      dehomogenize(setup.inverse_projection * glm::dvec4(ndc_x, ndc_y, 1, 1));
  return Ray{near_point, far_point - near_point, 0, 1};
}

struct SceneHit {
  const PreparedObject* object = nullptr;
  double t = 0;
  glm::dvec3 position_eye{0};
  Hit hit;
};

// The ray in the object's space. Affine: the same t. Projective (a `matrix`
// step with a perspective row): the segment's end points are carried over
// instead, and t is recovered from the eye-space hit; a segment crossing the
// object's plane at infinity (w changing sign) is not traced.
std::optional<SceneHit> intersect_object(const PreparedObject& object, const Ray& eye) {
  Ray ray = eye;
  if (object.affine) {
    ray.origin = glm::dvec3(object.inverse * glm::dvec4(eye.origin, 1));
    ray.direction = glm::dmat3(object.inverse) * eye.direction;
  } else {
    const glm::dvec4 start = object.inverse * glm::dvec4(eye.origin, 1);
    const glm::dvec4 end = object.inverse * glm::dvec4(eye.origin + eye.direction, 1);
    if (!(start.w * end.w > 0)) return std::nullopt;
    ray.origin = dehomogenize(start);
    ray.direction = dehomogenize(end) - ray.origin;
  }
  const std::optional<Hit> hit =
      object.mesh ? object.mesh->intersect(ray)
                  : reference_detail::intersect_analytic(object.object->shape, ray);
  if (!hit) return std::nullopt;
  SceneHit out{&object, hit->t, {}, *hit};
  if (object.affine) {
    out.position_eye = eye.origin + hit->t * eye.direction;
  } else {
    out.position_eye = dehomogenize(object.modelview * glm::dvec4(hit->position, 1));
    out.t = glm::dot(out.position_eye - eye.origin, eye.direction) /
            glm::dot(eye.direction, eye.direction);
  }
  return out;
}

std::optional<SceneHit> nearest_hit(const SceneSetup& setup, const Ray& eye) {
  std::optional<SceneHit> nearest;
  for (const PreparedObject& object : setup.objects) {
    std::optional<SceneHit> hit = intersect_object(object, eye);
    if (hit && (!nearest || hit->t < nearest->t)) nearest = std::move(hit);  // GL_LESS
  }
  return nearest;
}

// One sub-sample's colour: the nearest hit lit, or the background. With a
// sample, what was hit and every term of the equation there are written
// into it (trace_reference_sample(): the same code as the image's).
glm::dvec4 shade_ray(const SceneSetup& setup, const Ray& eye, ReferenceSample* sample = nullptr) {
  const std::optional<SceneHit> nearest = nearest_hit(setup, eye);
  if (!nearest) return setup.background;
  const PreparedObject& object = *nearest->object;
  // GL_LIGHTING disabled: the current colour, the front material's diffuse
  // on either side, clamped as GL clamps it (§2.14.6).
  if (!setup.scene.lighting) return glm::clamp(object.object->material.diffuse, 0.0, 1.0);
  const glm::dvec3 normal_eye = rescaled(object.normal_matrix * rescaled(nearest->hit.normal));
  const glm::dvec3 facing_eye =
      object.winding_sign * (object.normal_matrix * rescaled(nearest->hit.facing_normal));
  const bool back = seen_from_back(setup.scene.camera, facing_eye, nearest->position_eye);
  const bool two_side = setup.scene.light_model.two_side;
  const Material& material =
      back && two_side ? object.object->back_material : object.object->material;
  const LitColor lit =
      light_point(setup.scene.light_model, setup.lights, material, nearest->position_eye,
                  back && two_side ? -normal_eye : normal_eye, sample ? &sample->report : nullptr);
  if (sample) {
    sample->hit = true;
    sample->object = static_cast<int>(object.object - setup.scene.objects.data());
    sample->back = back;
    sample->back_material = back && two_side;
    sample->position_eye = nearest->position_eye;
    sample->position_object = nearest->hit.position;
    sample->lit = lit;
  }
  return lit.sum();
}

// Pixel (x, row): the mean of n x n stratified sub-samples (cell centres).
glm::dvec4 shade_pixel(const SceneSetup& setup, int x, int row, int n) {
  const double window_y = setup.scene.height - 1 - row;  // window rows run bottom up
  glm::dvec4 sum(0);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      sum += shade_ray(setup, eye_ray(setup, x + (i + 0.5) / n, window_y + (j + 0.5) / n));
    }
  }
  return sum / static_cast<double>(n * n);
}

// GL's conversion to an n-bit unsigned normalized value: round to nearest.
template <typename T>
T to_unorm(double c, double scale) {
  return static_cast<T>(std::lround(std::clamp(c, 0.0, 1.0) * scale));
}

void store(Image& image, std::size_t pixel, const glm::dvec4& color) {
  for (int k = 0; k < 4; ++k) {
    const std::size_t at = pixel * 4 + static_cast<std::size_t>(k);
    switch (image.format) {
      case ImageFormat::png:
        image.rgba8[at] = to_unorm<std::uint8_t>(color[k], 255);
        break;
      case ImageFormat::png16:
        image.rgba16[at] = to_unorm<std::uint16_t>(color[k], 65535);
        break;
      case ImageFormat::exr:
        image.rgba32f[at] = static_cast<float>(color[k]);
        break;
    }
  }
}

}  // namespace

ReferenceCost estimate_reference_cost(const Scene& scene, int supersample) {
  ReferenceCost cost;
  const double n = std::max(supersample, 1);
  cost.rays = static_cast<double>(scene.width) * scene.height * n * n;
  int lights = 0;
  for (const Light& light : scene.lights) lights += light.enabled ? 1 : 0;
  cost.per_ray = 2 + lights / 4.0;
  for (const Object& object : scene.objects) {
    if (object.shape.kind == ShapeKind::torus) {
      cost.per_ray += 4;  // a quartic's roots
    } else if (reference_detail::is_analytic(object.shape.kind)) {
      cost.per_ray += 1;
    } else {
      const double triangles = std::max<double>(1, static_cast<double>(triangle_count(object.shape)));
      cost.per_ray += 1 + std::log2(triangles) / 2;
      cost.setup += triangles * (1 + std::log2(triangles));
    }
  }
  return cost;
}

ReferenceSample trace_reference_sample(const Scene& scene, double window_x, double window_y) {
  const SceneSetup setup = prepare(scene);
  ReferenceSample sample;
  const Ray ray = eye_ray(setup, window_x, window_y);
  sample.ray_origin = ray.origin;
  sample.ray_direction = ray.direction;
  sample.color = shade_ray(setup, ray, &sample);
  return sample;
}

Image render_reference(const Scene& scene, const ReferenceOptions& options) {
  // Only the chosen terms (api/terms.h): the scene with the others' colours zero.
  if (!scene.terms.empty()) return render_reference(select_terms(scene), options);
  assert(options.supersample >= 1 && "glint::render_reference(): supersample must be >= 1");
  assert(scene.width >= 1 && scene.height >= 1 && "glint::render_reference(): empty image");
  const SceneSetup setup = prepare(scene);
  Image image;
  image.width = scene.width;
  image.height = scene.height;
  image.format = scene.format;
  const std::size_t values = static_cast<std::size_t>(scene.width) * scene.height * 4;
  switch (scene.format) {
    case ImageFormat::png:
      image.rgba8.resize(values);
      break;
    case ImageFormat::png16:
      image.rgba16.resize(values);
      break;
    case ImageFormat::exr:
      image.rgba32f.resize(values);
      break;
  }

  const int n = std::max(options.supersample, 1);
  std::atomic<int> next_row{0};
  std::atomic<bool> late{false}, stop{false};
  std::mutex failure_mutex;
  std::exception_ptr failure;  // the first thread's exception, rethrown here
  // Each thread checks the deadline before every pixel (a pixel is n^2 rays,
  // far more than a clock read), so a render stops within a pixel's time of
  // it, and every thread stops once one has seen it or has failed.
  const auto work = [&]() noexcept {
    try {
      for (int row = next_row++; row < scene.height && !stop; row = next_row++) {
        for (int x = 0; x < scene.width; ++x) {
          if (stop) return;
          if (Clock::now() >= options.deadline) {
            late = stop = true;
            return;
          }
          store(image, static_cast<std::size_t>(row) * scene.width + x, shade_pixel(setup, x, row, n));
        }
      }
    } catch (...) {
      std::lock_guard lock(failure_mutex);
      if (!failure) failure = std::current_exception();
      stop = true;
    }
  };
  const int threads = std::clamp(options.threads > 0 ? options.threads : usable_cpus(), 1, scene.height);
  std::vector<std::thread> pool;
  try {
    for (int i = 1; i < threads; ++i) pool.emplace_back(work);
  } catch (const std::system_error&) {
    // No more threads to be had: the ones started (and this one) do it all.
  }
  work();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
  if (late)
    throw DeadlineExceeded("the reference render was stopped at the request's deadline, at row " +
                           std::to_string(std::min(next_row.load(), scene.height)) + " of " +
                           std::to_string(scene.height));
  return image;
}

}  // namespace glint
