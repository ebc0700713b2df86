// Small wording helpers for messages people read.
#pragma once

#include <string>
#include <string_view>

namespace glint {

// "1 render worker", "2 render workers" (nouns whose plural adds an s).
inline std::string counted(long long n, std::string_view noun) {
  return std::to_string(n) + ' ' + std::string(noun) + (n == 1 ? "" : "s");
}

}  // namespace glint
