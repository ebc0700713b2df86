// The environment's failures (no EGL display, a context that cannot be made,
// a shader that fails to compile, an incomplete FBO, an encoder error) throw
// this one type. The user's mistakes never do: they are api/parse.h Problems.
#pragma once

#include <stdexcept>
#include <string>

namespace glint {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace glint
