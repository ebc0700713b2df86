// How many triangles a shape tessellates into, computed without building it,
// so the validator can enforce Limits::max_triangles before any GL work.
// tests/renderer/shapes_test.cpp checks it against the real tessellation.
#pragma once

#include <cstdint>

#include "api/scene.h"

namespace glint {

std::int64_t triangle_count(const Shape& shape);

}  // namespace glint
