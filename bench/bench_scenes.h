// The benchmark's scenes: the canonical ones (a 64x32 sphere with one light,
// eight mixed lights on a torus, a spotlight on a 64x64 square) and every
// preset, by name.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "api/scene.h"

namespace glint::bench {

struct NamedScene {
  std::string name;  // "sphere-64x32-1light", "preset/teddy-bear"
  Scene scene;
};

// The canonical scenes at width x height, every object in `shade`.
std::vector<NamedScene> canonical_scenes(ShadeModel shade, int width = 512, int height = 512);

// A scene file, named after it ("sphere-64x32-1light"); throws
// std::runtime_error when it cannot be read or parsed.
NamedScene json_scene(const std::string& path);

// Every preset as its file states it (its own size and shade models).
std::vector<NamedScene> preset_scenes();

Scene with_shade_model(Scene scene, ShadeModel shade);
const char* shade_name(ShadeModel shade);

}  // namespace glint::bench
