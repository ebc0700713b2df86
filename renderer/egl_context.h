// A headless EGL display and OpenGL context, made once and reused.
//
// Platforms: the EGL device platform (EGL_EXT_platform_device) where a GPU
// driver offers a hardware device, else Mesa's surfaceless platform
// (EGL_PLATFORM_SURFACELESS_MESA, llvmpipe here). No surface: rendering goes
// into framebuffer objects.
#pragma once

#include <string>

#include "renderer/renderer.h"

namespace glint {

enum class GlProfile { core, compatibility };

class EglContext {
 public:
  // Throws glint::Error when no display or context can be had.
  EglContext(EglPlatform platform, GlProfile profile);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  void make_current();  // on the calling thread; nothing to do when it already is
  const std::string& platform_name() const { return platform_name_; }
  std::string egl_vendor() const;
  std::string egl_version() const;

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
  std::string platform_name_;
};

// The platform asked for in the environment (GLINT_EGL_PLATFORM=surfaceless|device),
// or `fallback` when unset. Throws glint::Error on an unknown value.
EglPlatform platform_from_environment(EglPlatform fallback);

}  // namespace glint
