#include "renderer/egl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <dlfcn.h>
#include <link.h>

#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <string_view>
#include <vector>

#include "renderer/error.h"

namespace glint {
namespace {

std::string egl_error_text(const char* what) {
  char code[16];
  std::snprintf(code, sizeof code, "0x%04x", static_cast<unsigned>(eglGetError()));
  return std::string(what) + " failed (EGL error " + code + ")";
}

bool has_extension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view all(list);
  for (std::size_t at = 0; (at = all.find(name, at)) != std::string_view::npos; at += name.size()) {
    const bool starts = at == 0 || all[at - 1] == ' ';
    const bool ends = at + name.size() == all.size() || all[at + name.size()] == ' ';
    if (starts && ends) return true;
  }
  return false;
}

template <typename Fn>
Fn egl_proc(const char* name) {
  auto fn = reinterpret_cast<Fn>(eglGetProcAddress(name));
  if (fn == nullptr) throw Error(std::string("EGL entry point missing: ") + name);
  return fn;
}

// The first hardware EGL device (one that is not Mesa's software device), or
// EGL_NO_DEVICE_EXT.
EGLDeviceEXT find_hardware_device() {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (!has_extension(client, "EGL_EXT_device_enumeration") ||
      !has_extension(client, "EGL_EXT_platform_device"))
    return EGL_NO_DEVICE_EXT;
  auto query_devices = egl_proc<PFNEGLQUERYDEVICESEXTPROC>("eglQueryDevicesEXT");
  auto query_string = egl_proc<PFNEGLQUERYDEVICESTRINGEXTPROC>("eglQueryDeviceStringEXT");
  EGLint count = 0;
  if (!query_devices(0, nullptr, &count) || count <= 0) return EGL_NO_DEVICE_EXT;
  std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
  query_devices(count, devices.data(), &count);
  for (EGLDeviceEXT device : devices) {
    const char* ext = query_string(device, EGL_EXTENSIONS);
    if (!has_extension(ext, "EGL_MESA_device_software")) return device;
  }
  return EGL_NO_DEVICE_EXT;
}

// EGL returns the same EGLDisplay for the same platform and native display,
// and eglTerminate on it destroys every context made on it, not only ours:
// count the EglContexts per display and terminate with the last one.
std::mutex display_users_mutex;
std::map<EGLDisplay, int> display_users;

bool initialize_display(EGLDisplay display) {
  std::lock_guard<std::mutex> lock(display_users_mutex);
  EGLint major = 0, minor = 0;
  if (!eglInitialize(display, &major, &minor)) return false;
  ++display_users[display];
  return true;
}

void release_display(EGLDisplay display) {
  std::lock_guard<std::mutex> lock(display_users_mutex);
  if (--display_users[display] == 0) {
    display_users.erase(display);
    eglTerminate(display);
  }
}

}  // namespace

EglPlatform platform_from_environment(EglPlatform fallback) {
  const char* value = std::getenv("GLINT_EGL_PLATFORM");
  if (value == nullptr || *value == '\0') return fallback;
  std::string_view v(value);
  if (v == "surfaceless") return EglPlatform::surfaceless;
  if (v == "device") return EglPlatform::device;
  if (v == "auto") return EglPlatform::automatic;
  throw Error("GLINT_EGL_PLATFORM: expected surfaceless, device or auto, got " + std::string(v));
}

#if defined(__SANITIZE_ADDRESS__)
#define GLINT_LEAK_CHECKED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define GLINT_LEAK_CHECKED 1
#endif
#endif

namespace {

// Under LeakSanitizer only: the EGL loaders unload Mesa's driver when the
// last display is terminated, before the leak check at exit, whose reports
// of what the driver kept then name no module and match no suppression
// (cmake/lsan.supp names Mesa's libraries). So every library loaded once a
// display is up stays loaded until exit.
void keep_drivers_loaded() {
#ifdef GLINT_LEAK_CHECKED
  dl_iterate_phdr(
      [](dl_phdr_info* info, std::size_t, void*) {
        if (info->dlpi_name != nullptr && info->dlpi_name[0] != '\0')
          dlopen(info->dlpi_name, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE);  // a reference never dropped
        return 0;
      },
      nullptr);
#endif
}

}  // namespace

EglContext::EglContext(EglPlatform platform, GlProfile profile) {
  auto get_display = egl_proc<PFNEGLGETPLATFORMDISPLAYEXTPROC>("eglGetPlatformDisplayEXT");
  EGLDisplay display = EGL_NO_DISPLAY;
  if (platform != EglPlatform::surfaceless) {
    EGLDeviceEXT device = find_hardware_device();
    if (device != EGL_NO_DEVICE_EXT) {
      display = get_display(EGL_PLATFORM_DEVICE_EXT, device, nullptr);
      platform_name_ = "device";
    } else if (platform == EglPlatform::device) {
      throw Error("EGL device platform requested, but no hardware EGL device was found");
    }
  }
  if (display == EGL_NO_DISPLAY) {
    display = get_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    platform_name_ = "surfaceless";
  }
  if (display == EGL_NO_DISPLAY) throw Error(egl_error_text("eglGetPlatformDisplayEXT"));
  if (!initialize_display(display)) throw Error(egl_error_text("eglInitialize"));
  keep_drivers_loaded();
  // From here a throw releases what was made: the constructor never
  // finishes, so the destructor would not.
  struct Partial {
    EGLDisplay display;
    EGLContext context = EGL_NO_CONTEXT;
    bool kept = false;
    ~Partial() {
      if (kept) return;
      if (context != EGL_NO_CONTEXT) {
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
      }
      release_display(display);
    }
  } partial{display};
  display_ = display;
  if (!eglBindAPI(EGL_OPENGL_API)) throw Error(egl_error_text("eglBindAPI(EGL_OPENGL_API)"));

  const EGLint profile_bit = profile == GlProfile::core ? EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT
                                                        : EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT;
  const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION, profile == GlProfile::core ? 4 : 2,
                               EGL_CONTEXT_MINOR_VERSION, profile == GlProfile::core ? 5 : 1,
                               EGL_CONTEXT_OPENGL_PROFILE_MASK, profile_bit, EGL_NONE};
  // EGL_KHR_no_config_context: no surface, so no config is needed.
  EGLContext context = eglCreateContext(display, EGL_NO_CONFIG_KHR, EGL_NO_CONTEXT, attributes);
  if (context == EGL_NO_CONTEXT) throw Error(egl_error_text("eglCreateContext (OpenGL 4.5 core)"));
  partial.context = context;
  context_ = context;
  make_current();
  partial.kept = true;
}

EglContext::~EglContext() {
  eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display_, context_);
  release_display(display_);
}

void EglContext::make_current() {
  if (eglGetCurrentContext() == context_) return;  // the usual case: one context per worker
  if (!eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
    throw Error(egl_error_text("eglMakeCurrent"));
}

std::string EglContext::egl_vendor() const { return eglQueryString(display_, EGL_VENDOR); }
std::string EglContext::egl_version() const { return eglQueryString(display_, EGL_VERSION); }

}  // namespace glint
