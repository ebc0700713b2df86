// The version `glint --version`, /v1/info and the OpenAPI document report.
// It is project(glint VERSION ...) of the top CMakeLists.txt (GLINT_VERSION,
// defined for glint_server and whatever links it).
// It is part of every ETag, so a new release never serves an old image as
// current.
#pragma once

namespace glint {

inline constexpr const char* kVersion = GLINT_VERSION;

}  // namespace glint
