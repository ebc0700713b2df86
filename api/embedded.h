// The preset files (presets/*.json), embedded at build time by
// cmake/embed.cmake (api/CMakeLists.txt generates the definitions).
#pragma once

#include <string_view>
#include <vector>

namespace glint {

// The file's text by file name ("teddy-bear.json"); throws std::out_of_range
// for a name that is not embedded.
std::string_view embedded_preset(std::string_view name);
// Every embedded file name, in the order CMake globbed them.
std::vector<std::string_view> embedded_preset_names();

}  // namespace glint
