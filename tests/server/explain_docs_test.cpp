// docs/EXPLAIN.md's worked example is the code's own output: the table of
// `glint explain docs/examples/explain.json --at 30,20`, between the markers
//   <!-- BEGIN GENERATED: explain ... -->  and  <!-- END GENERATED: explain -->.
// The part computed in double (everything before the GL image's line) must
// be exactly what the code gives today; the GL image's value is written by
// the regeneration and not compared (another GPU may round a level apart).
// Regenerate: GLINT_UPDATE_DOCS=1 build/tests/server_tests --gtest_filter='ExplainDocs*'
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "api/parse.h"
#include "renderer/explain.h"
#include "renderer/renderer.h"
#include "server/explain_json.h"

namespace glint {
namespace {

namespace fs = std::filesystem;
const fs::path kSource = GLINT_SOURCE_DIR;
constexpr const char* kBegin =
    "<!-- BEGIN GENERATED: explain (tests/server/explain_docs_test.cpp; regenerate: GLINT_UPDATE_DOCS=1 "
    "build/tests/server_tests --gtest_filter='ExplainDocs*') -->";
constexpr const char* kEnd = "<!-- END GENERATED: explain -->";

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string before_gl_image(const std::string& table) { return table.substr(0, table.find("  GL image rgba8")); }

TEST(ExplainDocs, TheWorkedExampleIsTheCodesOutput) {
  const ParseResult parsed = parse_scene_text(read(kSource / "docs/examples/explain.json"));
  ASSERT_TRUE(parsed.ok());
  const Scene& scene = *parsed.scene;
  const int x = 30, y = 20;
  Renderer renderer;
  const Image image = renderer.render(gl_scene_for_explain(scene));
  std::array<int, 4> pixel{};
  for (std::size_t k = 0; k < 4; ++k) pixel[k] = image.rgba8[(static_cast<std::size_t>(y) * scene.width + x) * 4 + k];
  const std::string table = explain_table(explain_json(scene, explain_pixel(scene, x, y), pixel));
  const std::string block = std::string(kBegin) + "\n```text\n$ glint explain docs/examples/explain.json --at 30,20\n" +
                            table + "```\n" + kEnd;

  const fs::path doc = kSource / "docs/EXPLAIN.md";
  std::string text = read(doc);
  const std::size_t begin = text.find(kBegin), end = text.find(kEnd);
  ASSERT_NE(begin, std::string::npos) << "no BEGIN marker in " << doc;
  ASSERT_NE(end, std::string::npos) << "no END marker in " << doc;
  const std::string committed = text.substr(begin, end + std::string(kEnd).size() - begin);
  if (std::getenv("GLINT_UPDATE_DOCS")) {
    text.replace(begin, committed.size(), block);
    std::ofstream(doc, std::ios::binary) << text;
    return;
  }
  EXPECT_EQ(before_gl_image(committed), before_gl_image(block))
      << "docs/EXPLAIN.md's example is stale: GLINT_UPDATE_DOCS=1 build/tests/server_tests "
         "--gtest_filter='ExplainDocs*'";
}

}  // namespace
}  // namespace glint
