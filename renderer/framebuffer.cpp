#include "renderer/framebuffer.h"

#include <string>

#include "renderer/error.h"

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

Framebuffer create(const FramebufferSpec& spec) {
  Framebuffer fb;
  fb.spec = spec;
  const GLenum color_format = color_internal_format(spec.format);
  glCreateFramebuffers(1, &fb.draw_fbo);
  fb.color_rb = renderbuffer(color_format, spec.samples, spec.width, spec.height);
  fb.depth_rb = renderbuffer(GL_DEPTH_COMPONENT24, spec.samples, spec.width, spec.height);
  glNamedFramebufferRenderbuffer(fb.draw_fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fb.color_rb);
  glNamedFramebufferRenderbuffer(fb.draw_fbo, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, fb.depth_rb);
  require_complete(fb.draw_fbo, spec);
  if (spec.samples > 1) {
    glCreateFramebuffers(1, &fb.resolve_fbo);
    fb.resolve_rb = renderbuffer(color_format, 1, spec.width, spec.height);
    glNamedFramebufferRenderbuffer(fb.resolve_fbo, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, fb.resolve_rb);
    require_complete(fb.resolve_fbo, spec);
  }
  check_gl("FramebufferCache create");
  return fb;
}

void release(const Framebuffer& fb) {
  const GLuint fbos[] = {fb.draw_fbo, fb.resolve_fbo};
  const GLuint rbs[] = {fb.color_rb, fb.depth_rb, fb.resolve_rb};
  glDeleteFramebuffers(2, fbos);
  glDeleteRenderbuffers(3, rbs);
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

const Framebuffer& FramebufferCache::get(const FramebufferSpec& spec) {
  for (auto it = lru_.begin(); it != lru_.end(); ++it) {
    if (it->spec == spec) {
      lru_.splice(lru_.begin(), lru_, it);
      return lru_.front();
    }
  }
  if (lru_.size() >= capacity_) {
    release(lru_.back());
    lru_.pop_back();
  }
  lru_.push_front(create(spec));
  ++creations_;
  return lru_.front();
}

FramebufferCache::~FramebufferCache() {
  for (const Framebuffer& fb : lru_) release(fb);
}

}  // namespace glint
