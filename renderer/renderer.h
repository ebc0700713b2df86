// The GL renderer: a Scene in, an image out. One Renderer owns one EGL display
// and context for its whole life (one per process, or per worker process);
// nothing else touches its GL state. Not thread-safe: use from one thread.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "api/limits.h"
#include "api/scene.h"
#include "renderer/clock.h"
#include "renderer/model_import.h"

namespace glint {

enum class EglPlatform { automatic, surfaceless, device };

struct RendererOptions {
  // automatic: the EGL device platform where a GPU driver offers one,
  // else Mesa's surfaceless platform. Overridden by GLINT_EGL_PLATFORM
  // (surfaceless|device) in the environment.
  EglPlatform platform = EglPlatform::automatic;
  // One uber-shader per shade model, its features uniforms, instead of a
  // program specialized to each scene's feature key. The same images; for
  // benchmarks and tests (docs/PERFORMANCE.md).
  bool uber_shader = false;
};

// What the renderer's caches have created so far: a repeated request adds
// nothing to any of these.
struct CacheStats {
  std::uint64_t program_compilations = 0;  // programs compiled and linked
  std::size_t programs = 0;                // held now
  std::uint64_t mesh_uploads = 0;          // meshes tessellated into new buffers
  std::uint64_t model_loads = 0;           // of which stored models read through the loader
  std::uint64_t framebuffer_creations = 0;
};

// What Renderer::warm_up() did.
struct WarmUpStats {
  int scenes = 0;    // drawn
  int programs = 0;  // compiled by it
  double elapsed_ms = 0;
};

struct GlInfo {
  std::string egl_platform;  // "surfaceless" or "device"
  std::string egl_vendor, egl_version;
  std::string gl_vendor, gl_renderer, gl_version, glsl_version;
  int max_samples = 1;            // GL_MAX_SAMPLES
  int max_renderbuffer_size = 0;  // GL_MAX_RENDERBUFFER_SIZE
  int max_viewport_dims[2] = {0, 0};
};

// Pixels as read back, top row first, 4 channels (RGBA).
struct Image {
  int width = 0, height = 0;
  ImageFormat format = ImageFormat::png;  // png: 8-bit; png16: 16-bit; exr: float
  std::vector<std::uint8_t> rgba8;
  std::vector<std::uint16_t> rgba16;
  std::vector<float> rgba32f;
};

// Wall-clock milliseconds of each step, for Server-Timing and benchmarks.
struct RenderTimings {
  double render_ms = 0;    // upload of new meshes, clear, draw, glFinish
  double readback_ms = 0;  // resolve, glReadPixels
};

struct RenderStats {
  std::int64_t triangles = 0;
  RenderTimings timings;
};

// The bytes of the render target a GL render of the scene allocates (colour
// and depth per sample, and the resolve target): framebuffer_bytes() of
// renderer/framebuffer.h, for a server to refuse before any work what would
// not fit its memory. The reference renderer allocates no render target.
std::size_t render_target_bytes(const Scene& scene);

class Renderer {
 public:
  explicit Renderer(const RendererOptions& options = {});  // throws glint::Error
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const GlInfo& info() const;
  // GL's limits, for the validator: max_samples from GL_MAX_SAMPLES, image
  // size from GL_MAX_RENDERBUFFER_SIZE (capped by the defaults).
  Limits gl_limits() const;

  // Renders a validated scene. The format of the returned Image follows
  // scene.format. Throws glint::Error on an environment failure, and
  // DeadlineExceeded (renderer/reference_renderer.h) when a reference render
  // reaches `deadline` (a GL draw is not interrupted).
  Image render(const Scene& scene, RenderStats* stats = nullptr,
               Clock::time_point deadline = Clock::time_point::max());

  // Compiles the programs of the common scenes and draws each once (llvmpipe
  // builds its shader variants at the first draw, not at link time), so
  // that the first request is not the slow one: flat, smooth and phong with
  // GL_LIGHT0's default light or one point light, and every preset in each
  // shade model, drawn at the default size (its framebuffer stays cached).
  // Call before reporting ready. Throws glint::Error.
  WarmUpStats warm_up();

  // Where "model" shapes come from (the model store's load_mesh): the GL
  // path loads a model only when its buffers are not cached already, by its
  // id; a reference render loads every model it draws. A scene with stored
  // models needs one, and with_model_fits() (renderer/model_store.h)
  // applied; bundled models (api/bundled_models.h) need neither.
  void set_model_loader(ModelLoader loader);

  CacheStats cache_stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace glint
