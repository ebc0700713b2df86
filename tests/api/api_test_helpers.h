// Helpers shared by the api tests: parsing text in one call, and the example
// scenes every test suite runs over (presets, golden cases, hand-written).
#pragma once

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "api/parse.h"

namespace glint::test {

inline ParseResult parse(const std::string& text, const Limits& limits = {}) {
  return parse_scene_text(text, limits);
}

// The scene, which must parse without problems (their text otherwise).
inline Scene parse_ok(const std::string& text) {
  ParseResult result = parse_scene_text(text);
  std::string problems;
  for (const Problem& problem : result.problems) problems += to_string(problem) + "\n";
  if (!result.ok()) throw std::runtime_error("unexpected problems in " + text + ":\n" + problems);
  return *result.scene;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Every scene file in the tree: golden cases' scene.json (preset files hold
// title/description too, and are tested through api/presets.h).
inline std::vector<std::filesystem::path> golden_scene_files() {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path root = std::filesystem::path(GLINT_SOURCE_DIR) / "tests/golden/cases";
  if (!std::filesystem::exists(root)) return files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
    if (entry.path().filename() == "scene.json") files.push_back(entry.path());
  return files;
}

// Hand-written scenes that between them use every field and shorthand.
inline std::vector<std::string> example_scenes() {
  return {
      R"({})",
      R"({"lights": []})",
      R"({"width": 64, "height": 32, "background": [0.1, 0.2, 0.3], "samples": 4,
          "format": "exr", "shadeModel": "phong"})",
      R"({"camera": {"eye": [1, 2, 3], "center": [0, 1, 0], "up": [0, 0, 1],
                     "projection": "ortho", "left": -2, "right": 2, "bottom": -1, "top": 1,
                     "near": -5, "far": 5, "fovy": 30}})",
      R"({"lightModel": {"ambient": 0.1, "localViewer": true, "twoSide": true,
                         "colorControl": "separateSpecular", "specularTerm": "reflection"}})",
      R"({"lights": [{"enabled": false, "position": [1, 2, 3, 1], "space": "eye",
                      "color": [1, 0.5, 0], "specular": 1, "constantAttenuation": 0.5,
                      "linearAttenuation": 0.1, "quadraticAttenuation": 0.01,
                      "spotDirection": [0, -1, 0], "spotCutoff": 30, "spotExponent": 8},
                     {"ambient": [0.1, 0.1, 0.1, 1], "diffuse": 0.5, "spotCutoff": 180}]})",
      R"({"materials": {"red": {"color": [1, 0, 0], "specular": 1, "shininess": 40},
                        "glow": {"emission": [0, 0.2, 0, 0.5], "ambient": 0, "diffuse": 0}},
          "objects": [{"shape": "sphere", "radius": 2, "slices": 8, "stacks": 4,
                       "material": "red", "backMaterial": "glow", "shadeModel": "flat"},
                      {"shape": "cube", "size": 0.5, "material": {"diffuse": [0, 0, 1, 0.5]}}]})",
      R"({"detail": "auto", "maxPixelError": 0.25, "maxShadingError": 2, "objects": [
          {"shape": "sphere", "slices": 7}, {"shape": "square", "detail": "fixed", "subdivisions": [3, 2]},
          {"shape": "cylinder", "stacks": 4}]})",
      R"({"objects": [{"shape": "torus", "detail": "auto"}, {"shape": "square", "detail": "auto"},
          {"shape": "disk", "detail": "auto", "loops": 3}]})",
      R"({"objects": [
          {"shape": "cone", "base": 0.5, "height": 2, "slices": 5, "stacks": 2},
          {"shape": "cylinder", "radius": 0.3, "height": 1.5, "slices": 7, "stacks": 3},
          {"shape": "torus", "innerRadius": 0.1, "outerRadius": 0.9, "sides": 5, "rings": 6},
          {"shape": "disk", "innerRadius": 0.2, "outerRadius": 0.8, "slices": 9, "loops": 2},
          {"shape": "square", "subdivisions": [3, 2]},
          {"shape": "teapot", "size": 0.7},
          {"shape": "tetrahedron"}, {"shape": "octahedron"},
          {"shape": "dodecahedron"}, {"shape": "icosahedron"},
          {"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0]},
          {"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0],
           "normals": [0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1], "indices": [0, 1, 2, 2, 1, 3]}]})",
      R"({"objects": [{"shape": "sphere", "transform": [
          {"translate": [1, 2, 3]}, {"rotate": [45, 0, 0, 2]}, {"scale": 2},
          {"scale": [1, -1, 0.5]},
          {"matrix": [1, 0, 0, 0, 0, 2, 0, 0, 0, 0, 3, 0, 4, 5, 6, 1]}]}]})",
  };
}

}  // namespace glint::test
