// The classic OpenGL material table. A table, not logic.
//
// Sources:
// - the SGI teapots demo (teapots.c, (c) Silicon Graphics, Inc., 1994, Mark
//   J. Kilgard), as tabulated at http://devernay.free.fr/cours/opengl/materials.html:
//   24 materials, ambient, diffuse and specular RGB (alpha 1, as teapots.c
//   sets it), shininess as a fraction that teapots.c multiplies by 128;
// - the five the demo lacks (polished_bronze, polished_copper, polished_gold,
//   pewter, polished_silver) from "Advanced Graphics Programming Techniques
//   Using OpenGL", SIGGRAPH '99 course notes (McReynolds, Blythe), section
//   10.8, table 7 "Parameters for Common Materials" (alpha 1.0 there too;
//   shininess as GL_SHININESS).
// Emission is black, as neither source sets it.
#include "api/classic_materials.h"

#include <algorithm>

namespace glint {
namespace {

constexpr std::string_view kTeapots = "teapots.c";
constexpr std::string_view kSiggraph99 = "SIGGRAPH 99 notes, table 7";

struct Row {
  std::string_view name;
  double ambient[3], diffuse[3], specular[3];
  double shininess;  // GL_SHININESS, [0, 128]
  std::string_view source;
};

// teapots.c's shininess is a fraction of 128.
constexpr double x128(double fraction) { return fraction * 128; }

constexpr Row kRows[] = {
    {"emerald", {0.0215, 0.1745, 0.0215}, {0.07568, 0.61424, 0.07568}, {0.633, 0.727811, 0.633}, x128(0.6), kTeapots},
    {"jade", {0.135, 0.2225, 0.1575}, {0.54, 0.89, 0.63}, {0.316228, 0.316228, 0.316228}, x128(0.1), kTeapots},
    {"obsidian", {0.05375, 0.05, 0.06625}, {0.18275, 0.17, 0.22525}, {0.332741, 0.328634, 0.346435}, x128(0.3), kTeapots},
    {"pearl", {0.25, 0.20725, 0.20725}, {1, 0.829, 0.829}, {0.296648, 0.296648, 0.296648}, x128(0.088), kTeapots},
    {"ruby", {0.1745, 0.01175, 0.01175}, {0.61424, 0.04136, 0.04136}, {0.727811, 0.626959, 0.626959}, x128(0.6), kTeapots},
    {"turquoise", {0.1, 0.18725, 0.1745}, {0.396, 0.74151, 0.69102}, {0.297254, 0.30829, 0.306678}, x128(0.1), kTeapots},
    {"brass", {0.329412, 0.223529, 0.027451}, {0.780392, 0.568627, 0.113725}, {0.992157, 0.941176, 0.807843}, x128(0.21794872), kTeapots},
    {"bronze", {0.2125, 0.1275, 0.054}, {0.714, 0.4284, 0.18144}, {0.393548, 0.271906, 0.166721}, x128(0.2), kTeapots},
    {"chrome", {0.25, 0.25, 0.25}, {0.4, 0.4, 0.4}, {0.774597, 0.774597, 0.774597}, x128(0.6), kTeapots},
    {"copper", {0.19125, 0.0735, 0.0225}, {0.7038, 0.27048, 0.0828}, {0.256777, 0.137622, 0.086014}, x128(0.1), kTeapots},
    {"gold", {0.24725, 0.1995, 0.0745}, {0.75164, 0.60648, 0.22648}, {0.628281, 0.555802, 0.366065}, x128(0.4), kTeapots},
    {"silver", {0.19225, 0.19225, 0.19225}, {0.50754, 0.50754, 0.50754}, {0.508273, 0.508273, 0.508273}, x128(0.4), kTeapots},
    {"black_plastic", {0, 0, 0}, {0.01, 0.01, 0.01}, {0.5, 0.5, 0.5}, x128(0.25), kTeapots},
    {"cyan_plastic", {0, 0.1, 0.06}, {0, 0.50980392, 0.50980392}, {0.50196078, 0.50196078, 0.50196078}, x128(0.25), kTeapots},
    {"green_plastic", {0, 0, 0}, {0.1, 0.35, 0.1}, {0.45, 0.55, 0.45}, x128(0.25), kTeapots},
    {"red_plastic", {0, 0, 0}, {0.5, 0, 0}, {0.7, 0.6, 0.6}, x128(0.25), kTeapots},
    {"white_plastic", {0, 0, 0}, {0.55, 0.55, 0.55}, {0.7, 0.7, 0.7}, x128(0.25), kTeapots},
    {"yellow_plastic", {0, 0, 0}, {0.5, 0.5, 0}, {0.6, 0.6, 0.5}, x128(0.25), kTeapots},
    {"black_rubber", {0.02, 0.02, 0.02}, {0.01, 0.01, 0.01}, {0.4, 0.4, 0.4}, x128(0.078125), kTeapots},
    {"cyan_rubber", {0, 0.05, 0.05}, {0.4, 0.5, 0.5}, {0.04, 0.7, 0.7}, x128(0.078125), kTeapots},
    {"green_rubber", {0, 0.05, 0}, {0.4, 0.5, 0.4}, {0.04, 0.7, 0.04}, x128(0.078125), kTeapots},
    {"red_rubber", {0.05, 0, 0}, {0.5, 0.4, 0.4}, {0.7, 0.04, 0.04}, x128(0.078125), kTeapots},
    {"white_rubber", {0.05, 0.05, 0.05}, {0.5, 0.5, 0.5}, {0.7, 0.7, 0.7}, x128(0.078125), kTeapots},
    {"yellow_rubber", {0.05, 0.05, 0}, {0.5, 0.5, 0.4}, {0.7, 0.7, 0.04}, x128(0.078125), kTeapots},
    {"polished_bronze", {0.25, 0.148, 0.06475}, {0.4, 0.2368, 0.1036}, {0.774597, 0.458561, 0.200621}, 76.8, kSiggraph99},
    {"polished_copper", {0.2295, 0.08825, 0.0275}, {0.5508, 0.2118, 0.066}, {0.580594, 0.223257, 0.0695701}, 51.2, kSiggraph99},
    {"polished_gold", {0.24725, 0.2245, 0.0645}, {0.34615, 0.3143, 0.0903}, {0.797357, 0.723991, 0.208006}, 83.2, kSiggraph99},
    {"pewter", {0.105882, 0.058824, 0.113725}, {0.427451, 0.470588, 0.541176}, {0.333333, 0.333333, 0.521569}, 9.84615, kSiggraph99},
    {"polished_silver", {0.23125, 0.23125, 0.23125}, {0.2775, 0.2775, 0.2775}, {0.773911, 0.773911, 0.773911}, 89.6, kSiggraph99},
};

Color opaque(const double (&rgb)[3]) { return {rgb[0], rgb[1], rgb[2], 1}; }

std::vector<ClassicMaterial> make_table() {
  std::vector<ClassicMaterial> table;
  for (const Row& row : kRows) {
    Material m;
    m.ambient = opaque(row.ambient);
    m.diffuse = opaque(row.diffuse);
    m.specular = opaque(row.specular);
    m.emission = {0, 0, 0, 1};
    m.shininess = row.shininess;
    table.push_back({row.name, m, row.source});
  }
  return table;
}

}  // namespace

std::span<const ClassicMaterial> classic_materials() {
  static const std::vector<ClassicMaterial> table = make_table();
  return table;
}

std::optional<Material> classic_material(std::string_view name) {
  const auto table = classic_materials();
  const auto found = std::find_if(table.begin(), table.end(),
                                  [&](const ClassicMaterial& entry) { return entry.name == name; });
  if (found == table.end()) return std::nullopt;
  return found->material;
}

}  // namespace glint
