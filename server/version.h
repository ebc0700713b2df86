// The version `glint --version`, /v1/info and the OpenAPI document report.
// Keep in step with project(glint VERSION ...) in the top CMakeLists.txt.
// It is part of every ETag, so a new release never serves an old image as
// current.
#pragma once

namespace glint {

inline constexpr const char* kVersion = "0.1.0";

}  // namespace glint
