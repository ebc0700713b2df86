#include "renderer/framebuffer.h"

#include <algorithm>
#include <string>

#include "renderer/error.h"
#include "renderer/renderer.h"

namespace glint {
namespace {

GLuint renderbuffer(GLenum internal_format, int samples, int width, int height) {
  GLuint rb = 0;
  glCreateRenderbuffers(1, &rb);
  if (samples > 1)
    glNamedRenderbufferStorageMultisample(rb, samples, internal_format, width, height);
  else
    glNamedRenderbufferStorage(rb, internal_format, width, height);
  return rb;
}

void require_complete(GLuint fbo, const FramebufferSpec& spec) {
  GLenum status = glCheckNamedFramebufferStatus(fbo, GL_FRAMEBUFFER);
  if (status != GL_FRAMEBUFFER_COMPLETE)
    throw Error("framebuffer " + std::to_string(spec.width) + "x" + std::to_string(spec.height) +
                " samples=" + std::to_string(spec.samples) + " incomplete (status 0x" +
                std::to_string(status) + ")");
}

void release(const Framebuffer& fb) {
  const GLuint fbos[] = {fb.draw_fbo, fb.resolve_fbo};
  const GLuint rbs[] = {fb.color_rb, fb.depth_rb, fb.resolve_rb};
  glDeleteFramebuffers(2, fbos);
  glDeleteRenderbuffers(3, rbs);
}

// Nothing leaks when the driver refuses: what was made is released.
Framebuffer create(const FramebufferSpec& spec) {
  Framebuffer fb;
  fb.spec = spec;
  const GLenum color_format = color_internal_format(spec.format);
  glCreateFramebuffers(1, &fb.draw_fbo);
  fb.color_rb = renderbuffer(color_format, spec.samples, spec.width, spec.height);
  fb.depth_rb = renderbuffer(GL_DEPTH_COMPONENT24, spec.samples, spec.width, spec.height);
  glNamedFramebufferRenderbuffer(fb.draw_fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fb.color_rb);
  glNamedFramebufferRenderbuffer(fb.draw_fbo, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, fb.depth_rb);
  try {
    require_complete(fb.draw_fbo, spec);
    if (spec.samples > 1) {
      glCreateFramebuffers(1, &fb.resolve_fbo);
      fb.resolve_rb = renderbuffer(color_format, 1, spec.width, spec.height);
      glNamedFramebufferRenderbuffer(fb.resolve_fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fb.resolve_rb);
      require_complete(fb.resolve_fbo, spec);
    }
    check_gl("FramebufferCache create");
  } catch (...) {
    release(fb);
    throw;
  }
  return fb;
}

}  // namespace

GLenum color_internal_format(ImageFormat format) {
  switch (format) {
    case ImageFormat::png: return GL_RGBA8;
    case ImageFormat::png16: return GL_RGBA16;
    case ImageFormat::exr: return GL_RGBA32F;
  }
  return GL_RGBA8;
}

std::size_t framebuffer_bytes(const FramebufferSpec& spec) {
  std::size_t color = 4;
  if (spec.format == ImageFormat::png16) color = 8;
  if (spec.format == ImageFormat::exr) color = 16;
  const std::size_t pixels = static_cast<std::size_t>(spec.width) * static_cast<std::size_t>(spec.height);
  const std::size_t samples = static_cast<std::size_t>(std::max(spec.samples, 1));
  return pixels * (samples * (color + 4) + (samples > 1 ? color : 0));
}

std::size_t render_target_bytes(const Scene& scene) {
  if (scene.renderer == RendererKind::reference) return 0;
  return framebuffer_bytes({scene.width, scene.height, scene.samples, scene.format});
}

std::size_t FramebufferSpecHash::operator()(const FramebufferSpec& spec) const {
  std::size_t h = static_cast<std::size_t>(spec.width);
  for (std::size_t v : {std::size_t(spec.height), std::size_t(spec.samples), std::size_t(spec.format)})
    h = h * 31 + v;
  return h;
}

FramebufferCache::FramebufferCache(std::size_t byte_budget)
    : framebuffers_(byte_budget, [](Framebuffer& fb) { release(fb); }) {}

const Framebuffer& FramebufferCache::get(const FramebufferSpec& spec) {
  end_frame();
  if (const Framebuffer* found = framebuffers_.find(spec)) return *found;
  Framebuffer fb = create(spec);
  ++creations_;
  const std::size_t bytes = framebuffer_bytes(spec);
  if (bytes <= framebuffers_.max_bytes()) return *framebuffers_.insert(spec, fb, bytes);
  return oversized_.emplace(fb);
}

void FramebufferCache::end_frame() {
  if (oversized_) release(*oversized_);
  oversized_.reset();
}

FramebufferCache::~FramebufferCache() { end_frame(); }

}  // namespace glint
