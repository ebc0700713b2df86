// The bundled models (api/bundled_models.h, presets/models/): each embedded
// file is what its generator writes, its id is the hash of its bytes, its
// description is what its import gives, and a scene naming it draws with no
// store at all.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>

#include "api/bundled_models.h"
#include "api/parse.h"
#include "api/presets.h"
#include "renderer/bundled_meshes.h"
#include "renderer/error.h"
#include "renderer/model_store.h"

namespace glint {
namespace {

const std::filesystem::path kModelsDir = std::filesystem::path(GLINT_SOURCE_DIR) / "presets" / "models";

std::string output_of(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  ::pclose(pipe);
  return out;
}

TEST(BundledModels, EachIsWholeAndItsDescriptionIsItsImport) {
  ASSERT_FALSE(bundled_models().empty()) << "presets/models/*.obj with their .json are embedded at build time";
  for (const BundledModel& model : bundled_models()) {
    EXPECT_EQ(ModelStore::id_of(model.bytes), model.info.id) << model.name << ": the id is the file's sha256";
    const ModelImport imported = import_model(model.bytes, format_from_name(model.info.format), {});
    ASSERT_TRUE(imported.mesh) << model.name << ": " << imported.message;
    EXPECT_EQ(describe_model(model.info.id, model.bytes, imported.format, *imported.mesh), model.info)
        << model.name << ".json is not what the import gives: regenerate it with `glint models add "
        << model.file_name << "` and copy the store's .json";
    EXPECT_EQ(find_bundled_model(model.info.id), &model);
    const std::optional<ModelMesh> mesh = bundled_mesh(model.info.id);
    ASSERT_TRUE(mesh) << model.name;
    EXPECT_EQ(mesh->positions, imported.mesh->positions);
    EXPECT_EQ(mesh->indices, imported.mesh->indices);
  }
  EXPECT_EQ(find_bundled_model("sha256:" + std::string(64, '0')), nullptr);
  EXPECT_FALSE(bundled_mesh("sha256:" + std::string(64, '0')));
}

// The soccer ball is glint's own: its generator gives exactly the committed
// file (python3 is installed by ./setup.sh test).
TEST(BundledModels, TheSoccerBallIsWhatItsGeneratorWrites) {
  const BundledModel* ball = nullptr;
  for (const BundledModel& model : bundled_models())
    if (model.name == "soccer-ball") ball = &model;
  ASSERT_NE(ball, nullptr);
  const std::string written = output_of("python3 " + (kModelsDir / "make_soccer_ball.py").string());
  ASSERT_FALSE(written.empty()) << "python3 presets/models/make_soccer_ball.py wrote nothing (is python3 installed?)";
  EXPECT_EQ(written, std::string(ball->bytes));
  // A truncated icosahedron, one normal per face: 12 pentagons of 3
  // triangles, 20 hexagons of 4, each face's vertices its own.
  EXPECT_EQ(ball->info.triangles, 12 * 3 + 20 * 4);
  EXPECT_EQ(ball->info.vertices, 12 * 5 + 20 * 6);
}

// A scene naming a bundled model validates with no catalog and draws with a
// loader that finds nothing: the mesh is built in.
TEST(BundledModels, AScenesBundledModelNeedsNoStore) {
  const BundledModel& model = bundled_models().front();
  const std::string text = R"({"objects": [{"shape": "model", "model": ")" + model.info.id + R"("}]})";
  ParseResult parsed = parse_scene_text(text, Limits{});
  ASSERT_TRUE(parsed.ok()) << to_string(parsed.problems.front());
  EXPECT_EQ(parsed.scene->objects[0].shape.model_triangles, model.info.triangles);
  const Scene drawn = with_model_meshes(*parsed.scene, [](const std::string&) { return std::nullopt; });
  ASSERT_EQ(drawn.objects[0].shape.kind, ShapeKind::mesh);
  EXPECT_EQ(static_cast<std::int64_t>(drawn.objects[0].shape.indices.size()), 3 * model.info.triangles);
  EXPECT_EQ(drawn.objects[0].transform.size(), 1u) << "fit's matrix";
}

// Every model a preset names is bundled, so every preset works on a fresh install.
TEST(BundledModels, EveryPresetsModelIsBundled) {
  int named = 0;
  for (const PresetInfo& preset : list_presets())
    for (const auto& object : preset_scene(preset.name)->value("objects", nlohmann::json::array()))
      if (object.value("shape", "") == "model") {
        ++named;
        EXPECT_NE(find_bundled_model(object.value("model", "")), nullptr) << preset.name;
      }
  EXPECT_GE(named, 1) << "the soccer-ball preset names a model";
}

}  // namespace
}  // namespace glint
