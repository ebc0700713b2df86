// The scene's "terms" (issue 15): which contributions of the lighting
// equation (docs/LIGHTING.md) an image shows. A contribution is one of
//   emission       e_cm
//   globalAmbient  a_cm·a_cs
//   ambient        att_i·spot_i·a_cm·a_cli      for every light i
//   diffuse        att_i·spot_i·(n⊙L̂ᵢ)·d_cm·d_cli
//   specular       att_i·spot_i·f_i·(n⊙ĥᵢ)^s·s_cm·s_cli
// and "light:N" names the ambient, diffuse and specular of lights[N]. A
// contribution is drawn when any named term covers it (a union), and the
// clamps of §2.14.6 apply to the sum of what is drawn, as to the full sum.
//
// The equation is not written again for this: select_terms() returns the
// scene with the colours of the left-out contributions set to zero (the
// emission, the global ambient, a light's ambient, diffuse or specular
// colour), so the GL path's material x light products (the shader's
// uniforms) and the reference renderer's light_point() compute exactly the
// chosen part, in every shade model.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "api/scene.h"

namespace glint {

// The term names, in the order the canonical form lists them.
inline constexpr std::string_view kTermNames[] = {"emission", "globalAmbient", "ambient",
                                                  "diffuse", "specular"};

// What a list of terms selects. Every member true: the whole equation.
struct TermSelection {
  bool emission = true, global_ambient = true;
  bool ambient = true, diffuse = true, specular = true;  // of every light
  unsigned lights = 0;  // bit N: everything from lights[N]
  bool light_ambient(std::size_t i) const { return ambient || ((lights >> i) & 1u); }
  bool light_diffuse(std::size_t i) const { return diffuse || ((lights >> i) & 1u); }
  bool light_specular(std::size_t i) const { return specular || ((lights >> i) & 1u); }
};

// The selection of scene.terms (empty: everything).
TermSelection term_selection(const std::vector<std::string>& terms);

// The scene with every contribution that scene.terms leaves out set to zero,
// and terms cleared; the scene itself when terms is empty.
Scene select_terms(const Scene& scene);

// A term's place in the canonical order, or nullopt for a name that is not a
// term ("light:N" is placed after the others, by N; N is not checked here).
std::optional<int> term_rank(std::string_view name);
// N of "light:N" (decimal digits only, no sign, no leading zeros but "0").
std::optional<int> light_term_index(std::string_view name);

}  // namespace glint
