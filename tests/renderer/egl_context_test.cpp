// EGL contexts share one display per platform: destroying one must leave the
// others working (eglTerminate would destroy them all).
#include <gtest/gtest.h>

#include <memory>

#include "renderer/egl_context.h"
#include "renderer/renderer.h"

namespace glint {
namespace {

Scene tiny_scene() {
  Scene scene;
  scene.width = scene.height = 8;
  Object sphere;
  scene.objects.push_back(sphere);
  return scene;
}

TEST(EglContext, DestroyingOneContextLeavesOthersWorking) {
  Renderer renderer;
  const Image before = renderer.render(tiny_scene());
  {
    EglContext other(EglPlatform::surfaceless, GlProfile::compatibility);
    other.make_current();
  }
  Image after;
  ASSERT_NO_THROW(after = renderer.render(tiny_scene()));
  EXPECT_EQ(before.rgba8, after.rgba8);
}

TEST(EglContext, ReportsItsPlatform) {
  EglContext context(EglPlatform::surfaceless, GlProfile::core);
  EXPECT_EQ(context.platform_name(), "surfaceless");
  EXPECT_FALSE(context.egl_vendor().empty());
}

TEST(EglContext, EnvironmentChoosesThePlatform) {
  ASSERT_EQ(setenv("GLINT_EGL_PLATFORM", "surfaceless", 1), 0);
  EXPECT_EQ(platform_from_environment(EglPlatform::device), EglPlatform::surfaceless);
  ASSERT_EQ(setenv("GLINT_EGL_PLATFORM", "bogus", 1), 0);
  EXPECT_THROW(platform_from_environment(EglPlatform::automatic), std::runtime_error);
  unsetenv("GLINT_EGL_PLATFORM");
  EXPECT_EQ(platform_from_environment(EglPlatform::device), EglPlatform::device);
}

}  // namespace
}  // namespace glint
