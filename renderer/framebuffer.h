// Offscreen render targets: colour + depth renderbuffers, multisampled when
// samples > 1 with a single-sample target to resolve into. Reused by size,
// sample count and format (a small LRU), so a repeated request allocates none.
#pragma once

#include <cstdint>
#include <list>

#include "api/scene.h"
#include "renderer/gl.h"

namespace glint {

struct FramebufferSpec {
  int width = 0, height = 0, samples = 1;
  ImageFormat format = ImageFormat::png;
  bool operator==(const FramebufferSpec&) const = default;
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

class FramebufferCache {
 public:
  explicit FramebufferCache(std::size_t capacity = 4) : capacity_(capacity) {}
  ~FramebufferCache();
  FramebufferCache(const FramebufferCache&) = delete;
  FramebufferCache& operator=(const FramebufferCache&) = delete;

  const Framebuffer& get(const FramebufferSpec& spec);  // throws glint::Error if incomplete
  std::uint64_t creations() const { return creations_; }

 private:
  std::size_t capacity_;
  std::list<Framebuffer> lru_;  // most recent first
  std::uint64_t creations_ = 0;
};

}  // namespace glint
