// The same model in different file formats renders the same image, by the GL
// path and the reference renderer (assimp-testmodels' Wuson and Spider).
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>

#include "api/parse.h"
#include "renderer/compare.h"
#include "renderer/model_store.h"
#include "tests/renderer/model_test_files.h"
#include "tests/renderer/shared_renderer.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

class ModelRender : public ::testing::Test {
 protected:
  void SetUp() override { GLINT_SKIP_WITHOUT_ASSIMP_MODELS(); }
  static void TearDownTestSuite() {
    delete store_;
    store_ = nullptr;
    fs::remove_all(directory());
  }
  static std::string directory() { return (fs::temp_directory_path() / ("glint-model-render-" + std::to_string(getpid()))).string(); }
  static ModelStore& store() {
    if (store_ == nullptr) store_ = new ModelStore(directory());
    return *store_;
  }

  // The file, stored, drawn lit from the upper right, fitted into the unit sphere.
  Image render(const std::string& file, const std::string& extra = "") {
    const std::string bytes = test::model_file(file);
    const ModelImport imported = import_model(bytes, std::nullopt, {});
    EXPECT_TRUE(imported.mesh) << file << ": " << imported.message;
    if (!imported.mesh) return {};
    const ModelInfo info = store().put(bytes, imported.format, *imported.mesh);
    Limits limits;
    limits.models = &store();
    const std::string scene = R"({"width": 128, "height": 128, "camera": {"eye": [0, 0.5, 3]},)" + extra +
                              R"("lights": [{"position": [1, 1, 1, 0], "specular": 1}],
      "objects": [{"shape": "model", "model": ")" + info.id + R"(", "transform": [{"rotate": [30, 0, 1, 0]}],
                   "material": {"color": [0.8, 0.6, 0.3], "specular": 0.5, "shininess": 30}}]})";
    const ParseResult parsed = parse_scene_text(scene, limits);
    EXPECT_TRUE(parsed.ok()) << (parsed.ok() ? "" : to_string(parsed.problems.front()));
    if (!parsed.ok()) return {};
    return test::shared_renderer().render(
        with_model_meshes(*parsed.scene, [&](const std::string& id) { return store().load_mesh(id); }));
  }

  static inline ModelStore* store_ = nullptr;
};

// Thresholds, in 8-bit levels over R, G and B of every pixel. The files are
// one mesh exported by Blender to each format, so the silhouettes agree to
// the rounding of their printed coordinates (OBJ/OFF/ASCII 6 digits, PLY and
// binary STL float): a few edge pixels flip. Normals differ by source: OBJ and
// PLY carry Blender's own vertex normals, OFF and STL get the contract's
// area-weighted ones (STL's facet normals are dropped, see model_import.cpp),
// so the smooth shading of curved parts differs by a few levels between the
// two groups and barely within each.
struct Tolerance {
  double mean;          // mean error
  double over_8;        // fraction of pixels off by more than 8 levels
};
constexpr Tolerance kSameNormals{0.25, 0.01};
constexpr Tolerance kOtherNormals{1.5, 0.04};

void expect_close(const Image& a, const Image& b, Tolerance tolerance, const std::string& label) {
  ASSERT_FALSE(a.rgba8.empty());
  ASSERT_FALSE(b.rgba8.empty());
  const ImageComparison c = compare_images(a, b);
  EXPECT_LE(c.mean_error, tolerance.mean) << label;
  EXPECT_LE(c.fraction_over_8, tolerance.over_8) << label;
  std::printf("[ models   ] %s: mean %.3f, over 8 %.4f, max %.0f\n", label.c_str(), c.mean_error, c.fraction_over_8,
              c.max_error);
}

TEST_F(ModelRender, WusonLooksTheSameInEveryFormat) {
  const Image obj = render("OBJ/WusonOBJ.obj"), ply = render("PLY/Wuson.ply");
  const Image stl = render("STL/Wuson.stl"), off = render("OFF/Wuson.off");
  expect_close(obj, ply, kSameNormals, "Wuson OBJ vs PLY (file normals)");
  expect_close(stl, off, kSameNormals, "Wuson STL vs OFF (computed normals)");
  expect_close(obj, off, kOtherNormals, "Wuson OBJ vs OFF");
  // Not vacuous: the model covers a good part of the image.
  const DecodedImage decoded = decoded_channels(obj, 3);
  int lit = 0;
  for (std::size_t i = 0; i < decoded.pixels.size(); i += 3) lit += decoded.pixels[i] > 0.05f;
  EXPECT_GT(lit, 128 * 128 / 10);
}

TEST_F(ModelRender, SpiderLooksTheSameAsObjAndBothStls) {
  const Image obj = render("OBJ/spider.obj"), ascii = render("STL/Spider_ascii.stl");
  const Image binary = render("STL/Spider_binary.stl");
  expect_close(ascii, binary, kSameNormals, "Spider ASCII vs binary STL");
  expect_close(obj, binary, kOtherNormals, "Spider OBJ vs binary STL");
}

TEST_F(ModelRender, FlatShadingIgnoresTheNormalsSource) {
  // Flat: one normal per triangle, whatever the file's vertex normals.
  const Image obj = render("OBJ/WusonOBJ.obj", R"("shadeModel": "flat",)");
  const Image off = render("OFF/Wuson.off", R"("shadeModel": "flat",)");
  expect_close(obj, off, kOtherNormals, "Wuson flat OBJ vs OFF");
}

TEST_F(ModelRender, TheReferenceRendererDrawsAModel) {
  const Image gl = render("OFF/Wuson.off");
  const Image reference = render("OFF/Wuson.off", R"("renderer": "reference",)");
  expect_close(gl, reference, kOtherNormals, "Wuson GL vs reference");
}

}  // namespace
}  // namespace glint
