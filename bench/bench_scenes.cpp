#include "bench/bench_scenes.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "api/parse.h"
#include "api/presets.h"
#include "tests/renderer/scene_builders.h"

namespace glint::bench {

using namespace test::build;

namespace {

Scene sphere_one_light(ShadeModel shade) {
  Scene scene = base_scene(shade);
  scene.lights = {directional({1, 1, 1}, gray(1), gray(1))};
  scene.objects.push_back(
      object(sphere(64, 32), {}, shiny(rgb(0.8, 0.3, 0.2), gray(1), 40), shade));
  return scene;
}

// Two directional, two point, two attenuated point, two spot lights.
Scene torus_eight_lights(ShadeModel shade) {
  Scene scene = base_scene(shade);
  scene.lights = {
      directional({1, 1, 1}, rgb(0.4, 0.1, 0.1), gray(0.3)),
      directional({-1, 0.5, 0.5}, rgb(0.1, 0.3, 0.1), gray(0.2)),
      point({2, 2, 2}, rgb(0.2, 0.2, 0.5), gray(0.5)),
      point({-2, -1, 3}, rgb(0.3, 0.3, 0.1), gray(0.2)),
      attenuated(point({0, 2, 1}, gray(0.6), gray(0.6)), 1, 0.2, 0.05),
      attenuated(point({1, -2, 1}, rgb(0.5, 0.2, 0.4), gray(0.4)), 0.5, 0.1, 0.1),
      spot({0, 0, 4}, {0, 0, -1}, 20, 8, rgb(0.5, 0.5, 0.3)),
      attenuated(spot({3, 0, 2}, {-3, 0, -2}, 30, 2, rgb(0.2, 0.5, 0.5)), 1, 0.05, 0),
  };
  Shape torus = shape(ShapeKind::torus);
  torus.inner_radius = 0.3;
  torus.outer_radius = 1;
  torus.sides = 32;
  torus.rings = 64;
  scene.objects.push_back(
      object(torus, {rotate(30, 1, 0, 0)}, shiny(rgb(0.7, 0.7, 0.7), gray(0.8), 30), shade));
  return scene;
}

Scene spotlight_square(ShadeModel shade) {
  Scene scene = base_scene(shade);
  scene.camera.eye = {0, -2, 3};
  scene.lights = {spot({0, 0, 1.5}, {0, 0, -1}, 25, 10, gray(1))};
  scene.objects.push_back(
      object(square(64, 64), centred_square(3), shiny(rgb(0.8, 0.8, 0.8), gray(0.5), 20), shade));
  return scene;
}

}  // namespace

const char* shade_name(ShadeModel shade) {
  switch (shade) {
    case ShadeModel::flat:
      return "flat";
    case ShadeModel::smooth:
      return "smooth";
    case ShadeModel::phong:
      return "phong";
  }
  return "?";
}

Scene with_shade_model(Scene scene, ShadeModel shade) {
  for (Object& object : scene.objects) object.shade_model = shade;
  return scene;
}

std::vector<NamedScene> canonical_scenes(ShadeModel shade, int width, int height) {
  std::vector<NamedScene> scenes = {{"sphere-64x32-1light", sphere_one_light(shade)},
                                    {"torus-8lights", torus_eight_lights(shade)},
                                    {"spotlight-square-64x64", spotlight_square(shade)}};
  for (NamedScene& s : scenes) {
    s.scene.width = width;
    s.scene.height = height;
  }
  return scenes;
}

NamedScene json_scene(const std::string& path) {
  std::ifstream file(path);
  std::stringstream text;
  text << file.rdbuf();
  ParseResult parsed = parse_scene_text(text.str());
  if (!file || !parsed.scene)
    throw std::runtime_error(
        path + ": " + (parsed.problems.empty() ? "unreadable" : to_string(parsed.problems[0])));
  return {std::filesystem::path(path).stem().string(), std::move(*parsed.scene)};
}

std::vector<NamedScene> preset_scenes() {
  std::vector<NamedScene> scenes;
  for (const PresetInfo& info : list_presets()) {
    ParseResult parsed = parse_scene(*preset_scene(info.name));
    if (parsed.scene) scenes.push_back({"preset/" + info.name, std::move(*parsed.scene)});
  }
  return scenes;
}

}  // namespace glint::bench
