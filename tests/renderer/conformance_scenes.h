// The scenes of the conformance test (conformance_test.cpp): hand-picked ones
// (conformance_scenes.cpp), each pinning one feature of the GL 2.1 lighting
// model, and randomly generated ones from fixed seeds (conformance_random.cpp).
// Built directly as api/scene.h structs (scene_builders.h), every value inside
// docs/SCENE.md's ranges; flat and smooth shading only (phong and specularTerm
// "reflection" have no fixed-function equivalent).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "api/scene.h"

namespace glint::test {

struct ConformanceCase {
  std::string name;         // what it pins, e.g. "spot-square-32x32-smooth"
  std::string scene_class;  // for the summary: "hand-flat", "hand-smooth", "random"
  Scene scene;
};

// Every hand-picked scene, each in a flat and a smooth variant.
std::vector<ConformanceCase> hand_picked_cases();

// `count` random scenes from the seeds first_seed, first_seed + 1, ...
std::vector<ConformanceCase> random_cases(int count, std::uint32_t first_seed);

// One random scene. Deterministic on every machine: std::mt19937's output is
// fixed by the standard, and every distribution is computed here from its
// 32-bit words (the std:: distributions are implementation-defined).
Scene random_scene(std::uint32_t seed);

}  // namespace glint::test
