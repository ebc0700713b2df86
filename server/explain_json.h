// POST /v1/explain's answer and `glint explain`'s table (docs/EXPLAIN.md):
// a PixelExplanation (renderer/explain.h) as JSON, with the 8-bit value of
// glint's GL image at the pixel and the difference explained.
#pragma once

#include <array>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "api/scene.h"
#include "renderer/explain.h"
#include "renderer/renderer.h"

namespace glint {

// image: the GL render of the scene (8-bit RGBA, top row first); its pixel
// is compared with the explanation. nullopt: left out of the answer.
nlohmann::ordered_json explain_json(const Scene& scene, const PixelExplanation& explanation,
                                    const std::optional<std::array<int, 4>>& image_pixel);

// The scene glint's GL image is drawn from for an explanation: the scene
// itself with renderer "gl" and 8-bit PNG (the value explained is 8-bit).
Scene gl_scene_for_explain(const Scene& scene);

// explain_json() as a table for a terminal.
std::string explain_table(const nlohmann::ordered_json& answer);

}  // namespace glint
