// Golden images: every preset (tests/golden/presets/<name>.png), every
// case (tests/golden/cases/<case>/scene.json + expected.png; what each pins
// is in tests/golden/README.md) and every model case (tests/golden/models/,
// files of assimp-testmodels), compared with OpenImageIO's
// ImageBufAlgo::compare.
//
// Tolerances (8-bit levels, per channel):
//   - warn above 1 level: llvmpipe is deterministic for one Mesa/LLVM build
//     (the same scene gives the same bytes), but another CPU's SIMD width or
//     another LLVM may contract a*b+c into an FMA and move a value across a
//     rounding boundary: one level, never more, away from edges.
//   - fail when more than 0.1% of the pixels are off by more than 1 level,
//     or any pixel by more than 32 levels: a changed edge pixel (coverage
//     decided by one ulp of a vertex) may differ by a lot, but only along
//     silhouettes, which are well under 0.1% of these images.
// On failure actual.png and diff.png go to the build tree, never the source
// tree, and the worst pixel is printed.
//
// Regenerate after an intended change (then look at every changed image):
//   GLINT_UPDATE_GOLDENS=1 build/tests/renderer_tests --gtest_filter='Golden*'
// (tests/golden/README.md: how to review the diff).
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "api/parse.h"
#include "api/presets.h"
#include "renderer/image_io.h"
#include "renderer/model_store.h"
#include "renderer/named_models.h"
#include "renderer/renderer.h"
#include "tests/renderer/model_test_files.h"
#include "tests/renderer/shared_renderer.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

constexpr double kWarnLevels = 1.0;
constexpr double kFailFraction = 0.001;
constexpr double kHardFailLevels = 32.0;

const fs::path kGoldenDir = fs::path(GLINT_SOURCE_DIR) / "tests" / "golden";
const fs::path kOutputDir = fs::path(GLINT_BINARY_DIR) / "golden-output";

using test::shared_renderer;

OIIO::ImageBuf to_buffer(const Image& image) {
  OIIO::ImageSpec spec(image.width, image.height, 4, OIIO::TypeDesc::UINT8);
  OIIO::ImageBuf buffer(spec);
  buffer.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, image.rgba8.data());
  return buffer;
}

void write_png(const fs::path& path, const Image& image) {
  fs::create_directories(path.parent_path());
  const std::vector<std::uint8_t> bytes = encode_image(image);
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                              static_cast<std::streamsize>(bytes.size()));
}

// Renders the scene and compares it with the golden PNG at `expected_path`.
// A model a scene names is a bundled one (presets/models/) unless `models`
// and `meshes` (the case's files, tests/golden/models/) know it.
void check_golden(const nlohmann::json& document, const fs::path& expected_path, const std::string& name,
                  const ModelCatalog* models = nullptr, const ModelLoader& meshes = {}) {
  Renderer& renderer = shared_renderer();
  Limits limits = renderer.gl_limits();
  limits.models = models;
  ParseResult parsed = parse_scene(document, limits);
  ASSERT_TRUE(parsed.ok()) << name << ": " << to_string(parsed.problems.front());
  Scene scene = with_model_meshes(*parsed.scene, [&](const std::string& id) {
    return meshes ? meshes(id) : std::nullopt;
  });
  scene.format = ImageFormat::png;
  const Image actual = renderer.render(scene);
  if (std::getenv("GLINT_UPDATE_GOLDENS") != nullptr) {
    write_png(expected_path, actual);
    std::printf("[ updated  ] %s\n", expected_path.c_str());
    return;
  }
  ASSERT_TRUE(fs::exists(expected_path)) << expected_path << " missing: run with GLINT_UPDATE_GOLDENS=1";
  OIIO::ImageBuf expected(expected_path.string());
  ASSERT_TRUE(expected.read(0, 0, true, OIIO::TypeDesc::FLOAT)) << expected.geterror();
  ASSERT_EQ(expected.spec().width, actual.width);
  ASSERT_EQ(expected.spec().height, actual.height);
  const OIIO::ImageBuf actual_buffer = to_buffer(actual);
  OIIO::ROI colour = actual_buffer.roi();  // R, G and B (renderer/compare.h): opaque goldens are RGB files
  colour.chend = 3;
  const auto result = OIIO::ImageBufAlgo::compare(actual_buffer, expected, kWarnLevels / 255.0 + 1e-6,
                                                  kWarnLevels / 255.0 + 1e-6, colour);
  const double pixels = double(actual.width) * actual.height;
  const double fraction_off = double(result.nfail) / pixels;
  std::printf("[ golden   ] %-28s max %.0f levels at (%d,%d), %.4f%% beyond %g, PSNR %.1f\n", name.c_str(),
              result.maxerror * 255, result.maxx, result.maxy, 100 * fraction_off, kWarnLevels,
              result.PSNR);
  const bool failed = fraction_off > kFailFraction || result.maxerror * 255 > kHardFailLevels + 1e-9;
  if (failed) {
    const fs::path out = kOutputDir / name;
    write_png(out / "actual.png", actual);
    OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(actual_buffer, expected);
    diff = OIIO::ImageBufAlgo::mul(diff, 16.0f);
    fs::create_directories(out);
    diff.write((out / "diff.png").string(), OIIO::TypeDesc::UINT8);
  }
  EXPECT_FALSE(failed) << name << ": " << result.nfail << " pixels beyond " << kWarnLevels
                       << " level(s), worst " << result.maxerror * 255 << " at (" << result.maxx << ","
                       << result.maxy << "); see " << (kOutputDir / name);
}

// GoogleTest names allow no '-'.
std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = info.param;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

class GoldenPreset : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenPreset, MatchesExpectedImage) {
  auto document = preset_scene(GetParam());
  ASSERT_TRUE(document.has_value());
  check_golden(*document, kGoldenDir / "presets" / (GetParam() + ".png"), "preset-" + GetParam());
}

std::vector<std::string> preset_names() {
  std::vector<std::string> names;
  for (const PresetInfo& info : list_presets()) names.push_back(info.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Presets, GoldenPreset, ::testing::ValuesIn(preset_names()),
                         test_name);

class GoldenCase : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenCase, MatchesExpectedImage) {
  const fs::path dir = kGoldenDir / "cases" / GetParam();
  std::ifstream in(dir / "scene.json");
  ASSERT_TRUE(in) << dir / "scene.json";
  std::stringstream text;
  text << in.rdbuf();
  check_golden(nlohmann::json::parse(text.str()), dir / "expected.png", GetParam());
}

// The folders of tests/golden/<folder>/ that hold a scene.json, sorted.
std::vector<std::string> case_names(const char* folder = "cases") {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(kGoldenDir / folder))
    if (fs::exists(entry.path() / "scene.json")) names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

INSTANTIATE_TEST_SUITE_P(Cases, GoldenCase, ::testing::ValuesIn(case_names()), test_name);

// The model cases (tests/golden/models/<case>/): scene.json names each model
// by a name that models.json maps to a file of Debian's assimp-testmodels
// (installed by ./setup.sh test, never committed), imported here as the CLI's
// --model NAME=FILE does. Without the package they fail, saying so: a golden
// that is not compared is not passed.
// Imports the file (relative to the package's models folder) as `name`.
void add_case_model(NamedModels& models, const std::string& name, const std::string& relative) {
  const std::string bytes = test::model_file(relative);
  ASSERT_FALSE(bytes.empty()) << test::kAssimpModels << "/" << relative << " is missing or empty";
  ModelImport imported = import_model(bytes, format_of_path(relative), {});
  ASSERT_TRUE(imported.mesh) << relative << ": " << imported.code << ": " << imported.message;
  models.add(name, bytes, std::move(imported));
}

class GoldenModel : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenModel, MatchesExpectedImage) {
  ASSERT_TRUE(test::have_assimp_models())
      << "assimp-testmodels is not installed (" << test::kAssimpModels
      << " missing): ./setup.sh test installs it; these goldens draw its files";
  const fs::path dir = kGoldenDir / "models" / GetParam();
  std::ifstream scene_in(dir / "scene.json"), models_in(dir / "models.json");
  ASSERT_TRUE(scene_in && models_in) << dir << " needs scene.json and models.json";
  NamedModels models;
  const nlohmann::json files = nlohmann::json::parse(models_in);
  for (const auto& [name, file] : files.items()) {
    add_case_model(models, name, file.get<std::string>());
    if (HasFatalFailure()) return;
  }
  check_golden(nlohmann::json::parse(scene_in), dir / "expected.png", "model-" + GetParam(), &models,
               [&](const std::string& id) { return models.mesh(id); });
}

INSTANTIATE_TEST_SUITE_P(Models, GoldenModel, ::testing::ValuesIn(case_names("models")), test_name);

// Cases are named by what they pin (tests/golden/README.md), so coverage is
// read from their scenes: every shape kind is drawn by some case in each of
// the three shade models.
TEST(GoldenSuite, CoversEveryPresetAndShape) {
  EXPECT_GE(preset_names().size(), 9u);
  std::set<std::string> drawn;  // "sphere/phong"
  std::vector<fs::path> scenes;
  for (const std::string& name : case_names()) scenes.push_back(kGoldenDir / "cases" / name / "scene.json");
  for (const std::string& name : case_names("models")) scenes.push_back(kGoldenDir / "models" / name / "scene.json");
  for (const fs::path& path : scenes) {
    std::ifstream in(path);
    const nlohmann::json scene = nlohmann::json::parse(in);
    for (const nlohmann::json& object : scene.value("objects", nlohmann::json::array()))
      drawn.insert(object.value("shape", "") + "/" +
                   object.value("shadeModel", scene.value("shadeModel", "smooth")));
  }
  for (const char* shape : {"sphere", "cube", "cone", "cylinder", "torus", "disk", "square", "teapot",
                            "tetrahedron", "octahedron", "dodecahedron", "icosahedron", "mesh", "model"})
    for (const char* shade : {"flat", "smooth", "phong"})
      EXPECT_TRUE(drawn.count(std::string(shape) + "/" + shade)) << shape << " in " << shade;
}

}  // namespace
}  // namespace glint
