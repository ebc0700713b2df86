// The OpenGL 2.1 lighting equation in double precision on the CPU (GL 2.1
// spec §2.14.1, docs/LIGHTING.md), and the eye-space light setup that
// the GL renderer uploads as uniforms. The GLSL path (renderer/shaders/
// lighting.glsl) is tested against light_point() here.
#pragma once

#include <vector>

#include <glm/glm.hpp>

#include "api/scene.h"

namespace glint {

// One enabled light, carried to eye space as GL carries it (§2.14.2): the
// position by the modelview current when it was specified (the viewing
// matrix for space "world", identity for "eye"), the spot direction by that
// matrix's upper 3x3 (Mesa light.c).
struct EyeLight {
  bool positional = false;
  glm::dvec3 position{0};   // positional: the point, divided by w
  glm::dvec3 direction{0};  // directional: unit vector towards the light
  glm::dvec3 attenuation{1, 0, 0};
  bool spot = false;
  glm::dvec3 spot_direction{0, 0, -1};  // unit
  double spot_cos_cutoff = -1;
  double spot_exponent = 0;
  Color ambient{0}, diffuse{0}, specular{0};
};

// The scene's enabled lights in order, in eye space.
std::vector<EyeLight> eye_lights(const Scene& scene);

struct LitColor {
  glm::dvec4 primary{0};    // clamped c_pri, alpha = diffuse alpha
  glm::dvec3 secondary{0};  // clamped c_sec (zero unless separateSpecular)
  glm::dvec4 sum() const;   // the colour sum (§3.9), clamped
};

// k0 + k1 d + k2 d^2, as (k1 + k2 d) d like lighting.glsl, with GL's
// 0 x inf = 0 (§2.1.1): a zero coefficient adds nothing, however far.
double attenuation_denominator(const glm::dvec3& k, double d);

// Whether a surface is seen from its back at an eye-space point: its
// eye-space normal, turned by the modelling's handedness as window-space
// winding is (§2.14.1 eq. 2.6), points away from the viewer -- from the point
// to the eye for a perspective view; +z for ortho, whatever near and far are
// (a far plane nearer than the near one reverses the ray, not the winding).
bool seen_from_back(const Camera& camera, const glm::dvec3& facing_normal_eye,
                    const glm::dvec3& position_eye);

// What light_point() computed for one light, each value the one the sum used
// (issue 15's explanation; docs/EXPLAIN.md).
struct LightTermReport {
  bool positional = false, spot = false;
  glm::dvec3 light_dir{0};  // L̂: unit, from the point towards the light
  double distance = 0;      // d (positional lights; 0 for directional)
  double attenuation = 1;   // att = 1 / (k0 + k1 d + k2 d²); 1 for directional
  double spot_cos = 1;      // c = (−L̂)·ŝ (spotlights)
  bool spot_excluded = false;  // c < cos(cutoff): the light adds nothing here
  double spot_factor = 1;      // c^e, 0 when excluded, 1 without a spot
  double n_dot_l = 0;          // n·L̂, unclamped
  bool gate = false;           // f_i: n·L̂ > 0
  glm::dvec3 half_vector{0};   // ĥ (halfVector), or r (reflection); zero where the gate is shut
  double n_dot_h = 0;          // n·ĥ, or r·v; 0 where the gate is shut
  double specular_power = 0;   // max(n·ĥ, 0)^s (1 for s = 0) where the gate is open
  // Each already times att·spot: what this light adds.
  glm::dvec3 ambient{0}, diffuse{0}, specular{0};
};

struct LightingReport {
  glm::dvec3 normal{0};    // n: unit (or zero), as lit
  glm::dvec3 view_dir{0};  // v: (0,0,1), or normalize(−V) with a local viewer
  glm::dvec3 emission{0}, global_ambient{0};  // e_cm, a_cm·a_cs
  std::vector<LightTermReport> lights;        // as the lights passed in
  glm::dvec3 primary{0}, secondary{0};        // c_pri, c_sec before their clamps
};

// The equation at one point. position: eye space; normal: eye space, any
// length (normalized here, as GL_NORMALIZE does; zero stays zero). With a
// report, every term the sum is made of is written into it as well (the
// same computation: the sum's bits do not depend on whether one is asked).
LitColor light_point(const LightModel& model, const std::vector<EyeLight>& lights,
                     const Material& material, const glm::dvec3& position, glm::dvec3 normal,
                     LightingReport* report = nullptr);

}  // namespace glint
