// One Renderer (one EGL context) for every test of a test process: making a
// context per test would cost ~60 ms each and is what the product never does.
#pragma once

#include "renderer/renderer.h"

namespace glint::test {

inline Renderer& shared_renderer() {
  static Renderer renderer;
  return renderer;
}

}  // namespace glint::test
