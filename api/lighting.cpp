#include "api/lighting.h"

#include <algorithm>
#include <cmath>

namespace glint {
namespace {

// x^e with x^0 = 1 (GL's (n.h)^0 = 1 even where n.h = 0).
double power(double x, double e) { return e == 0 ? 1.0 : std::pow(x, e); }

glm::dvec3 clamp01(const glm::dvec3& c) { return glm::clamp(c, 0.0, 1.0); }

}  // namespace

std::vector<EyeLight> eye_lights(const Scene& scene) {
  const glm::dmat4 view = view_matrix(scene.camera);
  std::vector<EyeLight> out;
  for (const Light& light : scene.lights) {
    if (!light.enabled) continue;
    const glm::dmat4 m = light.space == LightSpace::world ? view : glm::dmat4(1.0);
    const glm::dvec4 p = m * light.position;
    EyeLight eye;
    eye.positional = !light.directional();
    if (eye.positional) {
      // A tiny w under a large xyz can leave double's range: the light is
      // then as far as a double says, 1e300, in its direction (its true
      // attenuation is smaller still).
      const glm::dvec3 at = glm::dvec3(p) / p.w;
      eye.position = std::isfinite(length_of(at)) ? at : normalized(glm::dvec3(p) * (p.w < 0 ? -1.0 : 1.0)) * 1e300;
    } else
      eye.direction = normalized(glm::dvec3(p));
    eye.attenuation = {light.constant_attenuation, light.linear_attenuation, light.quadratic_attenuation};
    eye.spot = light.spot();
    eye.spot_direction = normalized(glm::dmat3(m) * light.spot_direction);
    eye.spot_cos_cutoff = std::cos(light.spot_cutoff_deg * M_PI / 180.0);
    eye.spot_exponent = light.spot_exponent;
    eye.ambient = light.ambient;
    eye.diffuse = light.diffuse;
    eye.specular = light.specular;
    out.push_back(eye);
  }
  return out;
}

glm::dvec4 LitColor::sum() const {
  return glm::dvec4(clamp01(glm::dvec3(primary) + secondary), primary.a);
}

LitColor light_point(const LightModel& model, const std::vector<EyeLight>& lights,
                     const Material& material, const glm::dvec3& position, glm::dvec3 normal,
                     LightingReport* report) {
  const glm::dvec3 n = normalized(normal);
  const glm::dvec3 view_dir = model.local_viewer ? normalized(-position) : glm::dvec3(0, 0, 1);
  const glm::dvec3 emission(material.emission);
  const glm::dvec3 global_ambient = glm::dvec3(material.ambient) * glm::dvec3(model.ambient);
  glm::dvec3 primary = emission + global_ambient;
  glm::dvec3 secondary(0);
  if (report) *report = {n, view_dir, emission, global_ambient, {}, {}, {}};
  for (const EyeLight& light : lights) {
    LightTermReport term;
    term.positional = light.positional;
    term.spot = light.spot;
    glm::dvec3 light_dir = light.direction;
    double factor = 1;
    if (light.positional) {
      const glm::dvec3 to_light = light.position - position;
      const double d = length_of(to_light);  // a light at 1e300 too
      light_dir = d > 0 ? to_light / d : n;  // a light on the surface: see lighting.glsl
      factor = 1 / attenuation_denominator(light.attenuation, d);
      term.distance = d;
      term.attenuation = factor;
    }
    if (light.spot) {
      const double c = glm::dot(-light_dir, light.spot_direction);
      const double spot = c >= light.spot_cos_cutoff ? power(std::max(c, 0.0), light.spot_exponent) : 0.0;
      factor *= spot;
      term.spot_cos = c;
      term.spot_excluded = !(c >= light.spot_cos_cutoff);
      term.spot_factor = spot;
    }
    const double n_dot_l = glm::dot(n, light_dir);
    const glm::dvec3 ambient = glm::dvec3(material.ambient) * glm::dvec3(light.ambient);
    const glm::dvec3 diffuse = std::max(n_dot_l, 0.0) * glm::dvec3(material.diffuse) * glm::dvec3(light.diffuse);
    const glm::dvec3 lit = ambient + diffuse;
    glm::dvec3 specular(0);
    if (n_dot_l > 0) {  // the specular gate f_i
      const glm::dvec3 axis = model.specular_term == SpecularTerm::reflection
                                  ? glm::reflect(-light_dir, n)
                                  : normalized(light_dir + view_dir);
      const double base = model.specular_term == SpecularTerm::reflection ? glm::dot(axis, view_dir)
                                                                          : glm::dot(n, axis);
      const double shine = power(std::max(base, 0.0), material.shininess);
      specular = shine * glm::dvec3(material.specular) * glm::dvec3(light.specular);
      term.gate = true;
      term.half_vector = axis;
      term.n_dot_h = base;
      term.specular_power = shine;
    }
    if (model.color_control == ColorControl::separate_specular) {
      primary += factor * lit;
      secondary += factor * specular;
    } else {
      primary += factor * (lit + specular);
    }
    if (report) {
      term.light_dir = light_dir;
      term.n_dot_l = n_dot_l;
      term.ambient = factor * ambient;
      term.diffuse = factor * diffuse;
      term.specular = factor * specular;
      report->lights.push_back(term);
    }
  }
  if (report) {
    report->primary = primary;
    report->secondary = secondary;
  }
  LitColor out;
  out.primary = glm::dvec4(clamp01(primary), std::clamp(material.diffuse.a, 0.0, 1.0));
  out.secondary = clamp01(secondary);
  return out;
}

double attenuation_denominator(const glm::dvec3& k, double d) {
  if (k.z != 0) return k.x + (k.y + k.z * d) * d;
  return k.y != 0 ? k.x + k.y * d : k.x;
}

bool seen_from_back(const Camera& camera, const glm::dvec3& facing_normal_eye,
                    const glm::dvec3& position_eye) {
  const glm::dvec3 toward_viewer =
      camera.projection == Projection::perspective ? -position_eye : glm::dvec3(0, 0, 1);
  return glm::dot(facing_normal_eye, toward_viewer) < 0;
}

}  // namespace glint
