// The classic OpenGL material table, by name: `"material": "brass"` where the
// scene's own `materials` does not define that name (docs/SCENE.md, "Classic
// materials"). The values are the published ones, cited in
// classic_materials.cpp; names are snake_case ("polished_gold",
// "black_plastic").
#pragma once

#include <optional>
#include <span>
#include <string_view>

#include "api/scene.h"

namespace glint {

struct ClassicMaterial {
  std::string_view name;
  Material material;
  std::string_view source;  // "teapots.c" or "SIGGRAPH 99 notes, table 7"
};

// Every entry, in the table's published order.
std::span<const ClassicMaterial> classic_materials();

// The entry of that name, or nullopt.
std::optional<Material> classic_material(std::string_view name);

}  // namespace glint
