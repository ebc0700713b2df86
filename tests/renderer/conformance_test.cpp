// Conformance against OpenGL itself (issue 2): every scene is drawn twice,
// by glint's Renderer (GLSL, core profile) and by Mesa's legacy fixed-function
// pipeline (legacy_gl.h: glLight*, glMaterial*, glLightModel*, glShadeModel in
// a compatibility-profile context), with the same matrices and the same
// triangles, and the two RGBA8 images are compared per channel.
//
// Requirement: on every scene at least 99.9% of the pixels agree within 1/255
// on every channel. Each case prints its numbers (max error, fraction within
// 1, pixels beyond, the worst pixel) and the suite prints a table of all
// cases and a summary per scene class at the end. A case with any pixel
// beyond 1 writes actual.png (glint), expected.png (fixed function) and
// diff.png into <build>/conformance/<case>/.
//
// The remainder (pixels beyond 1/255), measured with Mesa 22.3.6 llvmpipe on
// 64 hand-picked and 60 random cases: one pixel, in random-29, at (66,53):
// glint (56,164,56), GL (106,123,19), a pixel on the silhouette of a sphere
// that glint's triangles cover and Mesa's do not, so GL shows the object
// behind it. Coverage, not lighting: glint's MVP is formed in double and
// rounded once, Mesa multiplies the float projection and modelview in
// float, and a pixel centre lying within that rounding of an edge can fall
// on either side. Every other pixel of every case is within 1/255 (the
// table's "max" column); the 1/255 steps are float rounding of the same
// equation computed in a different order (Mesa's rsq normalization, LIT,
// float normal matrix), landing on either side of a quantization step.
//
// Two defects of Mesa's fixed-function lighting, not of glint, are kept out
// of the comparison, each where it is met: shininess 0 with a spot or
// attenuated light (legacy_gl.cpp: Mesa computes (n.l)^(n.l) for (n.h)^0),
// and shininess 0 on one side only of a two-sided object (conformance_random.cpp:
// llvmpipe's pow(0, 0) is 0 on Mesa's general path).
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "renderer/renderer.h"
#include "tests/renderer/conformance_scenes.h"
#include "tests/renderer/legacy_gl.h"

namespace glint::test {
namespace {

constexpr double kRequiredFraction = 0.999;  // issue 2: within 1/255 on at least 99.9% of pixels
constexpr int kTolerance = 1;                // per channel, in 1/255
constexpr int kRandomScenes = 60;
constexpr std::uint32_t kFirstSeed = 1;

struct Comparison {
  int max_error = 0;       // over all pixels and channels, in 1/255
  long pixels = 0;         // all pixels
  long covered = 0;        // pixels where either image is not the background
  long beyond = 0;         // pixels with a channel differing by more than kTolerance
  long covered_exact = 0;  // covered pixels identical in every channel
  int worst_x = -1, worst_y = -1;
  std::uint8_t worst_actual[4] = {}, worst_expected[4] = {};

  double fraction_within() const {
    return pixels ? 1.0 - static_cast<double>(beyond) / pixels : 1.0;
  }
  double covered_fraction_within() const {
    return covered ? 1.0 - static_cast<double>(beyond) / covered : 1.0;
  }
};

// The clear colour as the RGBA8 framebuffer stores it (round to nearest).
std::array<std::uint8_t, 4> background_bytes(const Scene& scene) {
  std::array<std::uint8_t, 4> bytes{};
  for (int k = 0; k < 4; ++k)
    bytes[static_cast<std::size_t>(k)] =
        static_cast<std::uint8_t>(std::lround(std::clamp(scene.background[k], 0.0, 1.0) * 255));
  return bytes;
}

Comparison compare(const std::vector<std::uint8_t>& actual,
                   const std::vector<std::uint8_t>& expected, const Scene& scene) {
  const int width = scene.width;
  Comparison c;
  c.pixels = static_cast<long>(width) * scene.height;
  const std::array<std::uint8_t, 4> background_rgba = background_bytes(scene);
  const std::uint8_t* background = background_rgba.data();
  for (long p = 0; p < c.pixels; ++p) {
    const std::uint8_t* a = &actual[static_cast<std::size_t>(p) * 4];
    const std::uint8_t* e = &expected[static_cast<std::size_t>(p) * 4];
    int error = 0;
    for (int k = 0; k < 4; ++k) error = std::max(error, std::abs(int(a[k]) - int(e[k])));
    const bool is_covered = !std::equal(a, a + 4, background) || !std::equal(e, e + 4, background);
    c.covered += is_covered;
    c.covered_exact += is_covered && error == 0;
    c.beyond += error > kTolerance;
    if (error > c.max_error) {
      c.max_error = error;
      c.worst_x = static_cast<int>(p % width);
      c.worst_y = static_cast<int>(p / width);
      std::copy(a, a + 4, c.worst_actual);
      std::copy(e, e + 4, c.worst_expected);
    }
  }
  return c;
}

void write_png(const std::filesystem::path& path, const std::vector<std::uint8_t>& rgba, int width,
               int height) {
  auto out = OIIO::ImageOutput::create(path.string());
  ASSERT_TRUE(out) << "no PNG writer for " << path;
  const OIIO::ImageSpec spec(width, height, 4, OIIO::TypeDesc::UINT8);
  ASSERT_TRUE(out->open(path.string(), spec)) << out->geterror();
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT8, rgba.data())) << out->geterror();
  out->close();
}

// actual.png, expected.png and diff.png (|actual - expected| x 32 per
// channel, opaque) into the build tree, never the source tree.
std::filesystem::path write_failure_images(const std::string& name,
                                           const std::vector<std::uint8_t>& actual,
                                           const std::vector<std::uint8_t>& expected, int width,
                                           int height) {
  const std::filesystem::path dir = std::filesystem::path(GLINT_BINARY_DIR) / "conformance" / name;
  std::filesystem::create_directories(dir);
  std::vector<std::uint8_t> diff(actual.size());
  for (std::size_t i = 0; i < diff.size(); ++i)
    diff[i] = i % 4 == 3 ? 255
                         : static_cast<std::uint8_t>(
                               std::min(255, 32 * std::abs(int(actual[i]) - int(expected[i]))));
  write_png(dir / "actual.png", actual, width, height);
  write_png(dir / "expected.png", expected, width, height);
  write_png(dir / "diff.png", diff, width, height);
  return dir;
}

std::string rgba_text(const std::uint8_t* c) {
  char text[32];
  std::snprintf(text, sizeof text, "(%d,%d,%d,%d)", c[0], c[1], c[2], c[3]);
  return text;
}

struct Row {
  std::string name, scene_class;
  Comparison result;
};

std::string row_text(const Row& row) {
  const Comparison& c = row.result;
  char text[256];
  std::snprintf(
      text, sizeof text,
      "%-34s %-11s max %3d  within1 %9.5f%%  (covered %6ld: %9.5f%%, exact %6.2f%%)  beyond %4ld",
      row.name.c_str(), row.scene_class.c_str(), c.max_error, 100 * c.fraction_within(), c.covered,
      100 * c.covered_fraction_within(),
      c.covered ? 100.0 * static_cast<double>(c.covered_exact) / c.covered : 100.0, c.beyond);
  std::string out = text;
  if (c.max_error > 0)
    out += "  worst (" + std::to_string(c.worst_x) + "," + std::to_string(c.worst_y) + ") glint " +
           rgba_text(c.worst_actual) + " GL " + rgba_text(c.worst_expected);
  return out;
}

std::vector<Row>& rows() {
  static std::vector<Row> all;
  return all;
}

void print_table();

// Prints the table of every case run, after the last suite.
class TableEnvironment : public ::testing::Environment {
 public:
  void SetUp() override { start_ = std::chrono::steady_clock::now(); }
  void TearDown() override {
    if (rows().empty()) return;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    std::printf(
        "\n[conformance] %zu cases in %.1f s; per case: max error (1/255), fraction of all pixels "
        "within 1,"
        " of covered pixels, exact, pixels beyond 1\n",
        rows().size(), seconds);
    print_table();
  }

 private:
  std::chrono::steady_clock::time_point start_;
};
[[maybe_unused]] ::testing::Environment* const kTableEnvironment =
    ::testing::AddGlobalTestEnvironment(new TableEnvironment);

class Conformance : public ::testing::TestWithParam<ConformanceCase> {
 protected:
  // Both contexts live for the suite, on one display (EglContext counts its
  // users, so the last one to go terminates it, whichever that is).
  static void SetUpTestSuite() {
    // Mesa's surfaceless llvmpipe unless GLINT_EGL_PLATFORM=device asks for
    // a GPU driver's own fixed-function pipeline; the Renderer reads the
    // same variable.
    const EglPlatform platform = platform_from_environment(EglPlatform::surfaceless);
    legacy_ = std::make_unique<LegacyRenderer>(platform);
    glint_ = std::make_unique<Renderer>(RendererOptions{platform});
    std::printf("[conformance] glint: %s, %s\n[conformance] fixed function: %s\n",
                glint_->info().gl_renderer.c_str(), glint_->info().gl_version.c_str(),
                legacy_->description().c_str());
  }

  static void TearDownTestSuite() {
    legacy_.reset();
    glint_.reset();
  }

  static std::unique_ptr<LegacyRenderer> legacy_;
  static std::unique_ptr<Renderer> glint_;
};

std::unique_ptr<LegacyRenderer> Conformance::legacy_;
std::unique_ptr<Renderer> Conformance::glint_;

void print_table() {
  const std::vector<Row>& all = rows();
  for (const Row& row : all) std::printf("[conformance] %s\n", row_text(row).c_str());
  std::printf("\n[conformance] summary per scene class:\n");
  std::vector<std::string> classes;
  for (const Row& row : all)
    if (std::find(classes.begin(), classes.end(), row.scene_class) == classes.end())
      classes.push_back(row.scene_class);
  for (const std::string& name : classes) {
    int cases = 0, max_error = 0, cases_beyond = 0;
    long pixels = 0, covered = 0, beyond = 0;
    double worst_fraction = 1;
    for (const Row& row : all) {
      if (row.scene_class != name) continue;
      ++cases;
      max_error = std::max(max_error, row.result.max_error);
      pixels += row.result.pixels;
      covered += row.result.covered;
      beyond += row.result.beyond;
      cases_beyond += row.result.beyond > 0;
      worst_fraction = std::min(worst_fraction, row.result.fraction_within());
    }
    std::printf(
        "[conformance]   %-11s %3d cases  max error %3d  beyond 1: %ld of %ld pixels (%ld "
        "covered), in %d cases;"
        " worst case within 1: %.5f%%\n",
        name.c_str(), cases, max_error, beyond, pixels, covered, cases_beyond,
        100 * worst_fraction);
  }
}

TEST_P(Conformance, MatchesFixedFunctionPipeline) {
  const ConformanceCase& test_case = GetParam();
  const Scene& scene = test_case.scene;
  const Image image = glint_->render(scene);
  const std::vector<std::uint8_t> expected = legacy_->render(scene);
  ASSERT_EQ(image.rgba8.size(), expected.size());

  const Comparison result = compare(image.rgba8, expected, scene);
  const Row row{test_case.name, test_case.scene_class, result};
  rows().push_back(row);
  std::printf("[conformance] %s\n", row_text(row).c_str());
  if (result.beyond > 0) {
    const auto dir =
        write_failure_images(test_case.name, image.rgba8, expected, scene.width, scene.height);
    std::printf("[conformance]   images: %s\n", dir.string().c_str());
  }
  EXPECT_GE(result.fraction_within(), kRequiredFraction)
      << result.beyond << " of " << result.pixels << " pixels differ by more than " << kTolerance
      << "/255; worst at (" << result.worst_x << "," << result.worst_y << "): glint "
      << rgba_text(result.worst_actual) << ", fixed function " << rgba_text(result.worst_expected);
}

}  // namespace

// Names the case in gtest's messages instead of dumping its bytes.
void PrintTo(const ConformanceCase& test_case, std::ostream* out) { *out << test_case.name; }

namespace {

std::string case_name(const ::testing::TestParamInfo<ConformanceCase>& info) {
  std::string name = info.param.name;
  std::replace(name.begin(), name.end(), '-', '_');
  return name;
}

INSTANTIATE_TEST_SUITE_P(HandPicked, Conformance, ::testing::ValuesIn(hand_picked_cases()),
                         case_name);
INSTANTIATE_TEST_SUITE_P(Random, Conformance,
                         ::testing::ValuesIn(random_cases(kRandomScenes, kFirstSeed)), case_name);

}  // namespace
}  // namespace glint::test
