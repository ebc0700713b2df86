// The seed lecture's demos as scene files (presets/*.json), embedded in the
// binary at build time and loadable by name: `glint render --preset teddy-bear`.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace glint {

struct PresetInfo {
  std::string name;         // "teddy-bear" (the file name without .json)
  std::string title;        // "Lit teddy bear"
  std::string description;  // one line
};

// Every preset, sorted by name. A preset file is a scene with two extra
// top-level keys, "title" and "description", that preset_scene() strips.
const std::vector<PresetInfo>& list_presets();

// The preset's scene JSON (without title/description), or nullopt.
std::optional<nlohmann::json> preset_scene(std::string_view name);
// The same as compact JSON text, made once per preset (GET /v1/render?preset=
// answers a cached image with no JSON of its own to build), or null.
const std::string* preset_scene_text(std::string_view name);

}  // namespace glint
