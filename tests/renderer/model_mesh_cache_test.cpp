// A stored model drawn by the GL path is read from the store once, then drawn
// from its cached buffers by its id (Renderer::set_model_loader,
// with_model_fits): the same bytes as the scene with the mesh written out
// (with_model_meshes), in every shade model and in the reference renderer.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "api/parse.h"
#include "renderer/error.h"
#include "renderer/model_store.h"
#include "tests/renderer/shared_renderer.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

// z = 0.3 sin(3x) cos(2y) over [-1.5, 1.5] x [-1, 1], off-centre so that fit
// has something to move: n x n quads, normals of the surface.
ModelMesh bump(int n) {
  ModelMesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = -1.5 + 3.0 * i / n, y = -1.0 + 2.0 * j / n;
      const double dzdx = 0.9 * std::cos(3 * x) * std::cos(2 * y), dzdy = -0.6 * std::sin(3 * x) * std::sin(2 * y);
      const double length = std::sqrt(dzdx * dzdx + dzdy * dzdy + 1);
      for (double v : {x + 2, y + 1, 0.3 * std::sin(3 * x) * std::cos(2 * y)})
        mesh.positions.push_back(static_cast<float>(v));
      for (double v : {-dzdx / length, -dzdy / length, 1 / length}) mesh.normals.push_back(static_cast<float>(v));
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const auto a = static_cast<std::uint32_t>(j * (n + 1) + i), row = static_cast<std::uint32_t>(n + 1);
      for (std::uint32_t v : {a, a + 1, a + row + 1, a, a + row + 1, a + row}) mesh.indices.push_back(v);
    }
  return mesh;
}

class ModelMeshCache : public ::testing::Test {
 protected:
  ModelMeshCache() : store_(directory_) {
    // Bytes no other test stores: the renderer is shared, and so are its cached buffers.
    info_ = store_.put("model-mesh-cache-test " + std::to_string(getpid()) + " " +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name(),
                       ModelFormat::obj, bump(24));
    test::shared_renderer().set_model_loader([this](const std::string& id) {
      ++loads_;
      return store_.load_mesh(id);
    });
  }
  ~ModelMeshCache() override {
    test::shared_renderer().set_model_loader({});
    fs::remove_all(directory_);
  }

  Scene scene(const std::string& shade, const std::string& eye = "[0, 0.5, 3]", bool fit = true,
              const std::string& renderer = "gl") {
    Limits limits;
    limits.models = &store_;
    const ParseResult parsed = parse_scene_text(
        R"({"width": 96, "height": 96, "renderer": ")" + renderer + R"(", "camera": {"eye": )" + eye +
            R"(}, "lights": [{"position": [1, 1, 1, 0], "specular": 1}, {"position": [-1, 0, 2, 1], "diffuse": [0.3, 0.3, 0.8]}],
            "objects": [{"shape": "model", "model": ")" + info_.id + R"(", "fit": )" + (fit ? "true" : "false") +
            R"(, "shadeModel": ")" + shade + R"(", "transform": [{"rotate": [-50, 1, 0, 0]}],
                         "material": {"color": [0.8, 0.6, 0.3], "specular": 0.5, "shininess": 30}}]})",
        limits);
    EXPECT_TRUE(parsed.ok()) << (parsed.ok() ? "" : to_string(parsed.problems.front()));
    return parsed.ok() ? *parsed.scene : Scene{};
  }
  Image lazily(const Scene& s) { return test::shared_renderer().render(with_model_fits(s, &store_)); }
  Image eagerly(const Scene& s) {
    return test::shared_renderer().render(
        with_model_meshes(s, [this](const std::string& id) { return store_.load_mesh(id); }));
  }

  const std::string directory_ =
      (fs::temp_directory_path() / ("glint-model-mesh-cache-" + std::to_string(getpid()))).string();
  ModelStore store_;
  ModelInfo info_;
  int loads_ = 0;
};

TEST_F(ModelMeshCache, DrawsTheSameBytesAsTheMeshWrittenOut) {
  for (const char* shade : {"flat", "smooth", "phong"})
    for (bool fit : {true, false}) {
      const Scene s = scene(shade, "[0, 0.5, 3]", fit);
      const Image lazy = lazily(s), eager = eagerly(s);
      ASSERT_EQ(lazy.rgba8.size(), eager.rgba8.size());
      EXPECT_TRUE(lazy.rgba8 == eager.rgba8) << shade << (fit ? ", fit" : ", not fit");
      // Not a blank image equal to a blank image: the model covers pixels.
      std::size_t lit = 0;
      for (std::size_t i = 0; i < lazy.rgba8.size(); i += 4) lit += lazy.rgba8[i] > 0;
      EXPECT_GT(lit, lazy.rgba8.size() / 4 / 20) << shade;
    }
}

TEST_F(ModelMeshCache, ReadsTheStoreOnceForEveryViewAndShadeModel) {
  const CacheStats before = test::shared_renderer().cache_stats();
  lazily(scene("smooth"));
  EXPECT_EQ(loads_, 1);
  for (const char* eye : {"[0.5, 0.5, 3]", "[0, 2, 2]", "[-1, 0, 3]"})
    for (const char* shade : {"flat", "smooth", "phong"}) lazily(scene(shade, eye));
  EXPECT_EQ(loads_, 1);
  const CacheStats after = test::shared_renderer().cache_stats();
  EXPECT_EQ(after.mesh_uploads, before.mesh_uploads + 1);
  EXPECT_EQ(after.model_loads, before.model_loads + 1);
}

TEST_F(ModelMeshCache, FitIsAppliedOnceFromTheStoredBounds) {
  const Scene s = scene("smooth");
  const Scene fitted = with_model_fits(s, &store_);
  ASSERT_EQ(fitted.objects.size(), 1u);
  EXPECT_EQ(fitted.objects[0].shape.kind, ShapeKind::model);
  EXPECT_FALSE(fitted.objects[0].shape.fit);
  EXPECT_EQ(fitted.objects[0].transform.size(), s.objects[0].transform.size() + 1);
  EXPECT_EQ(loads_, 0);  // bounds from the description, no mesh read
  // Drawn eagerly again, the already-fitted scene gains no second fit.
  const Scene drawn = with_model_meshes(fitted, [this](const std::string& id) { return store_.load_mesh(id); });
  EXPECT_EQ(drawn.objects[0].transform.size(), fitted.objects[0].transform.size());
}

TEST_F(ModelMeshCache, TheReferenceRendererLoadsWhatItDraws) {
  const Scene s = scene("phong", "[0, 0.5, 3]", true, "reference");
  const Image lazy = lazily(s), eager = eagerly(s);
  EXPECT_EQ(loads_, 1);  // the reference keeps no buffers
  EXPECT_TRUE(lazy.rgba8 == eager.rgba8);
}

TEST_F(ModelMeshCache, AModelNoLongerStoredAndNotCachedIsAnError) {
  const Scene fitted = scene("smooth"), unfitted = scene("smooth", "[0, 0.5, 3]", false);
  ASSERT_TRUE(store_.remove(info_.id));
  EXPECT_THROW(lazily(fitted), Error);    // its bounds are gone with it
  EXPECT_THROW(lazily(unfitted), Error);  // and its mesh: the loader finds nothing
  EXPECT_EQ(loads_, 1);
  test::shared_renderer().set_model_loader({});
  EXPECT_THROW(test::shared_renderer().render(unfitted), Error);  // no loader at all
}

}  // namespace
}  // namespace glint
