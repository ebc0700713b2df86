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
  Image render(const std::string& file, const std::string& extra = "",
               const std::string& transform = R"("transform": [{"rotate": [30, 0, 1, 0]}],)") {
    const std::string bytes = test::model_file(file);
    const ModelImport imported = import_model(bytes, std::nullopt, {});
    EXPECT_TRUE(imported.mesh) << file << ": " << imported.message;
    if (!imported.mesh) return {};
    const ModelInfo info = store().put(bytes, imported.format, *imported.mesh);
    Limits limits;
    limits.models = &store();
    const std::string scene = R"({"width": 128, "height": 128, "camera": {"eye": [0, 0.5, 3]},)" + extra +
                              R"("lights": [{"position": [1, 1, 1, 0], "specular": 1}],
      "objects": [{"shape": "model", "model": ")" + info.id + R"(", )" + transform + R"(
                   "material": {"color": [0.8, 0.6, 0.3], "specular": 0.5, "shininess": 30}}]})";
    const ParseResult parsed = parse_scene_text(scene, limits);
    EXPECT_TRUE(parsed.ok()) << (parsed.ok() ? "" : to_string(parsed.problems.front()));
    if (!parsed.ok()) return {};
    return test::shared_renderer().render(
        with_model_meshes(*parsed.scene, [&](const std::string& id) { return store().load_mesh(id); }));
  }

  static inline ModelStore* store_ = nullptr;
};

// The files are one mesh exported by Blender to each format, so their
// geometry agrees to the rounding of the printed coordinates (OBJ, OFF, ASCII
// STL: 6 digits; PLY, binary STL: float). Two things differ by file, and the
// tests say which they compare:
// - Normals: OBJ and PLY carry Blender's vertex normals (PLY's split at UV
//   seams: 11,152 vertices to OBJ's 2,117), OFF and STL get the contract's
//   area-weighted ones (STL's facet normals are dropped, model_import.cpp).
//   Measured on average: 0.83 levels for Wuson OBJ vs PLY (both Blender's),
//   0.15 for Wuson OBJ vs STL and 0.13 for Spider OBJ vs STL (Blender's
//   smooth normals are close to area-weighted ones on these meshes).
// - Winding: Wuson.off is wound clockwise (its signed volume is -1.1228 where
//   the OBJ's and STL's are +1.1228), so its computed normals point inward:
//   compared under two-sided lighting, which lights each face with the normal
//   facing the viewer, it is the STL's image.
// The silhouette (pixels covered at all) does not depend on normals: under
// 0.5% of the pixels may differ (edge pixels of the rounded coordinates).
struct Tolerance {
  double mean;    // mean error, 8-bit levels over R, G and B of every pixel
  double over_8;  // fraction of pixels off by more than 8 levels
};
constexpr Tolerance kSameNormals{1.0, 0.05};
constexpr Tolerance kOtherNormals{0.5, 0.02};
constexpr double kMaxSilhouetteDifference = 0.005;
// The reference renderer supersamples 8x8, the GL path 1 sample: its edge
// pixels are partly covered (measured: 0.76% of the pixels differ in
// coverage, a mean error of 0.46, 1.9% of pixels over 8 levels).
constexpr double kReferenceSilhouetteDifference = 0.02;
constexpr Tolerance kReference{1.0, 0.05};

double silhouette_difference(const Image& a, const Image& b) {
  std::size_t differ = 0;
  for (std::size_t i = 0; i + 3 < a.rgba8.size(); i += 4) {
    const bool covered_a = a.rgba8[i] + a.rgba8[i + 1] + a.rgba8[i + 2] > 0;
    const bool covered_b = b.rgba8[i] + b.rgba8[i + 1] + b.rgba8[i + 2] > 0;
    differ += covered_a != covered_b;
  }
  return static_cast<double>(differ) / static_cast<double>(a.rgba8.size() / 4);
}

void expect_close(const Image& a, const Image& b, Tolerance tolerance, const std::string& label,
                  double max_silhouette = kMaxSilhouetteDifference) {
  ASSERT_FALSE(a.rgba8.empty());
  ASSERT_FALSE(b.rgba8.empty());
  const ImageComparison c = compare_images(a, b);
  const double silhouette = silhouette_difference(a, b);
  EXPECT_LE(c.mean_error, tolerance.mean) << label;
  EXPECT_LE(c.fraction_over_8, tolerance.over_8) << label;
  EXPECT_LE(silhouette, max_silhouette) << label;
  std::printf("[ models   ] %s: mean %.3f, over 8 %.4f, max %.0f, silhouette %.4f\n", label.c_str(), c.mean_error,
              c.fraction_over_8, c.max_error, silhouette);
}

int covered_pixels(const Image& image) {
  int covered = 0;
  for (std::size_t i = 0; i + 3 < image.rgba8.size(); i += 4)
    covered += image.rgba8[i] + image.rgba8[i + 1] + image.rgba8[i + 2] > 0;
  return covered;
}

constexpr const char* kTwoSided = R"("lightModel": {"twoSide": true},)";

TEST_F(ModelRender, WusonLooksTheSameInEveryFormat) {
  const Image obj = render("OBJ/WusonOBJ.obj"), ply = render("PLY/Wuson.ply"), stl = render("STL/Wuson.stl");
  const Image stl_two_sided = render("STL/Wuson.stl", kTwoSided), off_two_sided = render("OFF/Wuson.off", kTwoSided);
  expect_close(obj, ply, kSameNormals, "Wuson OBJ vs PLY (file normals)");
  expect_close(stl_two_sided, off_two_sided, kSameNormals, "Wuson STL vs OFF, two-sided (computed normals)");
  expect_close(obj, stl, kOtherNormals, "Wuson OBJ vs STL (file vs computed normals)");
  // Not vacuous: the model is drawn, and one-sided the OFF's inward normals do show.
  EXPECT_GT(covered_pixels(obj), 500);
  EXPECT_GT(compare_images(stl, render("OFF/Wuson.off")).mean_error, 2 * kSameNormals.mean);
}

TEST_F(ModelRender, SpiderLooksTheSameAsObjAndBothStls) {
  // Spider's STLs have the OBJ's y and z swapped (found by matching their
  // fitted vertices under each of the 48 axis permutations and signs): the
  // OBJ is drawn through that swap, a matrix step, before the common rotation.
  const char* kSwapYZ = R"("transform": [{"rotate": [30, 0, 1, 0]}, {"matrix": [1,0,0,0, 0,0,1,0, 0,1,0,0, 0,0,0,1]}],)";
  const Image obj = render("OBJ/spider.obj", "", kSwapYZ), ascii = render("STL/Spider_ascii.stl");
  const Image binary = render("STL/Spider_binary.stl");
  expect_close(ascii, binary, kSameNormals, "Spider ASCII vs binary STL");
  expect_close(obj, binary, kOtherNormals, "Spider OBJ (y, z swapped) vs binary STL");
  EXPECT_GT(covered_pixels(binary), 500);
}

TEST_F(ModelRender, PhongShadesAModelToo) {
  const Image smooth = render("STL/Wuson.stl"), phong = render("STL/Wuson.stl", R"("shadeModel": "phong",)");
  const ImageComparison c = compare_images(smooth, phong);
  EXPECT_GT(c.max_error, 0);  // per-pixel lighting differs from per-vertex somewhere
  EXPECT_LE(silhouette_difference(smooth, phong), kMaxSilhouetteDifference);
}

TEST_F(ModelRender, TheReferenceRendererDrawsAModel) {
  const Image gl = render("STL/Wuson.stl");
  const Image reference = render("STL/Wuson.stl", R"("renderer": "reference",)");
  expect_close(gl, reference, kReference, "Wuson GL vs reference", kReferenceSilhouetteDifference);
}

}  // namespace
}  // namespace glint
