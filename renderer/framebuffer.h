// Offscreen render targets: colour + depth renderbuffers, multisampled when
// samples > 1 with a single-sample target to resolve into. Reused by size,
// sample count and format (renderer/lru_cache.h, bounded by the bytes of
// their renderbuffers), so a repeated request allocates none. One larger than
// the whole budget is made for its render and released by end_frame().
#pragma once

#include <cstdint>
#include <list>
#include <optional>

#include "api/scene.h"
#include "renderer/gl.h"
#include "renderer/lru_cache.h"

namespace glint {

struct FramebufferSpec {
  int width = 0, height = 0, samples = 1;
  ImageFormat format = ImageFormat::png;
  bool operator==(const FramebufferSpec&) const = default;
};

struct FramebufferSpecHash {
  std::size_t operator()(const FramebufferSpec& spec) const;
};

struct Framebuffer {
  FramebufferSpec spec;
  GLuint draw_fbo = 0, color_rb = 0, depth_rb = 0;  // what is drawn into
  GLuint resolve_fbo = 0, resolve_rb = 0;           // samples > 1 only
  GLuint read_fbo() const { return resolve_fbo ? resolve_fbo : draw_fbo; }
};

// The colour renderbuffer's internal format for an output format: the
// framebuffer holds what the file will (8-bit, 16-bit or float), as GL's
// own conversion to the framebuffer's format would quantize it.
GLenum color_internal_format(ImageFormat format);

// The bytes a framebuffer's renderbuffers hold: colour and 24-bit depth
// (stored in 32 bits) per sample, and the single-sample resolve target.
std::size_t framebuffer_bytes(const FramebufferSpec& spec);

class FramebufferCache {
 public:
  // 4096x4096 RGBA8 single-sampled is 128 MiB: kept; with 4 samples it is
  // 576 MiB, released after its render.
  static constexpr std::size_t kDefaultBytes = std::size_t{128} << 20;

  explicit FramebufferCache(std::size_t byte_budget = kDefaultBytes);
  ~FramebufferCache();
  FramebufferCache(const FramebufferCache&) = delete;
  FramebufferCache& operator=(const FramebufferCache&) = delete;

  // Valid until the next get() or end_frame(); throws glint::Error if incomplete.
  const Framebuffer& get(const FramebufferSpec& spec);
  void end_frame();  // releases a framebuffer too large to keep
  std::uint64_t creations() const { return creations_; }
  std::size_t bytes() const { return framebuffers_.bytes(); }

 private:
  LruCache<FramebufferSpec, Framebuffer, FramebufferSpecHash> framebuffers_;
  std::optional<Framebuffer> oversized_;
  std::uint64_t creations_ = 0;
};

}  // namespace glint
