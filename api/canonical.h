// The canonical form of a Scene: every field written out with its default
// applied, in a fixed order, so that equivalent requests give the same text
// (and so the same ETag and cache key). parse_scene(canonical_json(s)) == s
// for every s that parse_scene gave (it resets what detail "auto" chooses).
#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "api/scene.h"

namespace glint {

nlohmann::json canonical_json(const Scene& scene);
// The bytes of canonical_json(scene).dump(), written directly (no document:
// a scene of many objects writes about 22 bytes per byte of its body).
std::string canonical_text(const Scene& scene);

}  // namespace glint
