// The renderer's caches bounded in bytes (issue 11, item 3) and keyed so that
// no collision can be built (item 7): the framebuffer cache keeps what fits
// its budget and releases a larger one after its frame; the program cache
// counts bytes; the mesh cache keys a mesh by SHA-256 of its arrays.
#include <gtest/gtest.h>

#include "renderer/framebuffer.h"
#include "renderer/mesh_cache.h"
#include "renderer/programs.h"
#include "tests/renderer/shared_renderer.h"

namespace glint {
namespace {

TEST(FramebufferBytes, ColourAndDepthPerSamplePlusTheResolveTarget) {
  EXPECT_EQ(framebuffer_bytes({256, 256, 1, ImageFormat::png}), 256u * 256 * (4 + 4));
  EXPECT_EQ(framebuffer_bytes({256, 256, 4, ImageFormat::png}), 256u * 256 * (4 * 8 + 4));
  EXPECT_EQ(framebuffer_bytes({100, 10, 8, ImageFormat::exr}), 1000u * (8 * 20 + 16));
  EXPECT_EQ(framebuffer_bytes({4096, 4096, 1, ImageFormat::png}), FramebufferCache::kDefaultBytes)
      << "the largest single-sampled PNG target is the most the default keeps";
}

TEST(FramebufferCacheBudget, KeepsWhatFitsAndReleasesALargerOneAfterItsFrame) {
  test::shared_renderer();  // a current context
  FramebufferCache cache(framebuffer_bytes({128, 128, 1, ImageFormat::png}));
  cache.get({128, 128, 1, ImageFormat::png});
  EXPECT_EQ(cache.creations(), 1u);
  EXPECT_EQ(cache.bytes(), 128u * 128 * 8);
  const Framebuffer& large = cache.get({256, 256, 1, ImageFormat::png});  // over the budget
  EXPECT_NE(large.draw_fbo, 0u);
  EXPECT_EQ(cache.creations(), 2u);
  EXPECT_EQ(cache.bytes(), 128u * 128 * 8) << "the large one is not counted as kept";
  cache.end_frame();
  cache.get({128, 128, 1, ImageFormat::png});
  EXPECT_EQ(cache.creations(), 2u) << "the one that fits stayed";
  cache.get({256, 256, 1, ImageFormat::png});
  EXPECT_EQ(cache.creations(), 3u) << "the large one was released, so it is made again";
  cache.get({64, 64, 1, ImageFormat::png});  // evicts the 128x128 one (least recent)
  cache.get({128, 128, 1, ImageFormat::png});
  EXPECT_EQ(cache.creations(), 5u);
}

TEST(ProgramCacheBudget, CountsEachProgramsBytesAndEvictsPastTheBudget) {
  test::shared_renderer();
  ProgramKey a, b;
  a.shade_model = ShadeModel::flat;
  b.shade_model = ShadeModel::phong;
  ProgramCache roomy;
  roomy.get(a);
  EXPECT_GE(roomy.bytes(), kProgramOverheadBytes);
  ProgramCache one(roomy.bytes() + kProgramOverheadBytes / 2);  // room for about one
  one.get(a);
  one.get(b);
  EXPECT_EQ(one.size(), 1u);
  EXPECT_LE(one.bytes(), roomy.bytes() + kProgramOverheadBytes / 2);
  one.get(b);
  EXPECT_EQ(one.compilations(), 2u);
  one.get(a);
  EXPECT_EQ(one.compilations(), 3u) << "a was evicted by b";
}

Shape triangle_mesh(double x) {
  Shape shape;
  shape.kind = ShapeKind::mesh;
  shape.positions = {0, 0, 0, 1, 0, 0, x, 1, 0};
  shape.indices = {0, 1, 2};
  return shape;
}

TEST(MeshCacheKey, ASha256OfTheArraysTheirLengthsIncluded) {
  EXPECT_EQ(shape_cache_key(triangle_mesh(0)), shape_cache_key(triangle_mesh(0)));
  EXPECT_NE(shape_cache_key(triangle_mesh(0)), shape_cache_key(triangle_mesh(1e-300)));
  Shape normals = triangle_mesh(0);
  normals.normals = {0, 0, 1, 0, 0, 1, 0, 0, 1};
  EXPECT_NE(shape_cache_key(normals), shape_cache_key(triangle_mesh(0)));
  // The same bytes split differently between positions and normals.
  Shape moved = normals;
  moved.positions.insert(moved.positions.end(), moved.normals.begin(), moved.normals.begin() + 3);
  moved.normals.erase(moved.normals.begin(), moved.normals.begin() + 3);
  EXPECT_NE(shape_cache_key(moved), shape_cache_key(normals));
  const std::string key = shape_cache_key(normals);
  EXPECT_EQ(key.size() - key.rfind(':') - 1, 64u) << key << ": 256 bits in hex";
}

}  // namespace
}  // namespace glint
