// The reference for the conformance test: a Scene drawn by Mesa's own legacy
// fixed-function pipeline (glLight*, glMaterial*, glLightModel*, glShadeModel,
// client vertex arrays) in a compatibility-profile context, with the same
// matrices and the same tessellate() triangles as glint's Renderer, so that
// only the lighting can differ. Test code only: the product never uses the
// legacy pipeline.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "api/scene.h"
#include "renderer/egl_context.h"

namespace glint::test {

class LegacyRenderer {
 public:
  // A compatibility-profile context on the platform's display; give it the
  // platform glint's Renderer uses, so that one driver draws both images.
  // Throws glint::Error.
  explicit LegacyRenderer(EglPlatform platform);
  ~LegacyRenderer();
  LegacyRenderer(const LegacyRenderer&) = delete;
  LegacyRenderer& operator=(const LegacyRenderer&) = delete;

  // GL_VERSION and GL_RENDERER of the compatibility context.
  std::string description();

  // Renders a validated scene (samples 1, shade models flat and smooth,
  // specularTerm halfVector only: the others have no fixed-function
  // equivalent). RGBA8, top row first, like glint::Image::rgba8.
  std::vector<std::uint8_t> render(const Scene& scene);

 private:
  void resize(int width, int height);

  EglContext context_;
  unsigned fbo_ = 0, color_rb_ = 0, depth_rb_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace glint::test
