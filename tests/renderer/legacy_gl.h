// The reference for the conformance test: a Scene drawn by Mesa's own legacy
// fixed-function pipeline (glLight*, glMaterial*, glLightModel*, glShadeModel,
// client vertex arrays) in a compatibility-profile context, with the same
// matrices and the same tessellate() triangles as glint's Renderer, so that
// only the lighting can differ. Test and benchmark code only (bench/ links
// it too): the product never uses the legacy pipeline.
#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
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
  // timings: as glint::RenderTimings measures them, for the benchmark.
  std::vector<std::uint8_t> render(const Scene& scene, RenderTimings* timings = nullptr);

 private:
  // A shape's tessellation in buffer objects (GL 1.5), made once, as glint
  // keeps its meshes: the benchmark times drawing, not tessellating.
  struct Buffers {
    unsigned vertices = 0, indices = 0;  // positions then normals; GL_TRIANGLES indices
    int index_count = 0;
    std::size_t normals_offset = 0;  // bytes
  };
  void resize(int width, int height);
  const Buffers& buffers(const Shape& shape);
  void draw_object(const Object& object, const glm::dmat4& view, bool avoid_zero_shininess);

  EglContext context_;
  std::unordered_map<std::string, Buffers> meshes_;  // by renderer/mesh_cache.h shape_cache_key
  unsigned fbo_ = 0, color_rb_ = 0, depth_rb_ = 0;
  int width_ = 0, height_ = 0;
};

}  // namespace glint::test
