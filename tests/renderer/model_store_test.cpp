// renderer/model_store.h: content addressing, LRU by bytes, restart survival,
// removal, and the model -> mesh resolution the renderers draw.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <thread>

#include "api/parse.h"
#include "renderer/error.h"
#include "renderer/model_store.h"

namespace glint {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  std::string path = (fs::temp_directory_path() / ("glint-model-store-" + std::to_string(getpid()) + "-" +
                                                   std::to_string(counter++)))
                         .string();
  ~TempDir() { fs::remove_all(path); }
  static inline int counter = 0;
};

// n triangles of a fan: distinct bytes, distinct ids, sizes growing with n.
std::string fan_obj(int n) {
  std::string obj = "v 0 0 0\n";
  for (int i = 0; i <= n; ++i)
    obj += "v " + std::to_string(std::cos(i * 0.01)) + " " + std::to_string(std::sin(i * 0.01)) + " 0\n";
  for (int i = 0; i < n; ++i) obj += "f 1 " + std::to_string(i + 2) + " " + std::to_string(i + 3) + "\n";
  return obj;
}

ModelInfo put(ModelStore& store, const std::string& bytes) {
  const ModelImport imported = import_model(bytes, ModelFormat::obj, {});
  EXPECT_TRUE(imported.mesh) << imported.message;
  return store.put(bytes, imported.format, *imported.mesh);
}

TEST(ModelStore, SameBytesSameIdAndOneCopy) {
  TempDir dir;
  ModelStore store(dir.path);
  const std::string obj = fan_obj(4);
  const ModelInfo first = put(store, obj), second = put(store, obj);
  EXPECT_EQ(first.id, second.id);
  EXPECT_EQ(first.id, ModelStore::id_of(obj));
  EXPECT_TRUE(ModelStore::valid_id(first.id));
  EXPECT_EQ(store.list().size(), 1u);
  EXPECT_EQ(first.triangles, 4);
  EXPECT_NE(put(store, fan_obj(5)).id, first.id);
}

TEST(ModelStore, SurvivesARestart) {
  TempDir dir;
  std::string id;
  {
    ModelStore store(dir.path);
    id = put(store, fan_obj(6)).id;
  }
  ModelStore reopened(dir.path);  // a new process's view of the same folder
  const std::optional<ModelInfo> info = reopened.find(id);
  ASSERT_TRUE(info);
  EXPECT_EQ(info->triangles, 6);
  const std::optional<ModelMesh> mesh = reopened.load_mesh(id);
  ASSERT_TRUE(mesh);
  EXPECT_EQ(mesh->triangle_count(), 6);
}

TEST(ModelStore, DeleteRemovesEveryFile) {
  TempDir dir;
  ModelStore store(dir.path);
  const std::string id = put(store, fan_obj(3)).id;
  EXPECT_TRUE(store.remove(id));
  EXPECT_FALSE(store.find(id));
  EXPECT_FALSE(store.load_mesh(id));
  EXPECT_FALSE(store.remove(id));
  EXPECT_TRUE(fs::is_empty(dir.path));
}

TEST(ModelStore, EvictsTheLeastRecentlyUsedPastItsBytes) {
  TempDir dir;
  ModelStore unbounded(dir.path);
  const std::string a = put(unbounded, fan_obj(100)).id;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));  // distinct mtimes (ordering, not timing)
  const std::string b = put(unbounded, fan_obj(101)).id;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  const std::string c = put(unbounded, fan_obj(102)).id;
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_TRUE(unbounded.find(a));  // a used: now b is the least recently used
  const std::int64_t all = unbounded.bytes();
  // A budget for two of the three: exactly one goes, and it is b.
  ModelStore bounded(dir.path, all * 3 / 4);
  EXPECT_EQ(bounded.evict(c), 1);
  EXPECT_TRUE(bounded.find(a));
  EXPECT_FALSE(bounded.find(b));
  EXPECT_TRUE(bounded.find(c));
  EXPECT_LE(bounded.bytes(), bounded.max_bytes());
  // The one being stored is never evicted, even alone over the budget.
  ModelStore tiny(dir.path, 1);
  EXPECT_EQ(tiny.evict(c), 1);
  EXPECT_TRUE(tiny.find(c));
}

TEST(ModelStore, RefusesIdsThatAreNotContentIds) {
  TempDir dir;
  ModelStore store(dir.path);
  for (const char* id : {"", "sha256:", "../etc/passwd", "sha256:../../etc/passwd",
                         "sha256:ABCDEF0000000000000000000000000000000000000000000000000000000000"})
    EXPECT_FALSE(store.find(id)) << id;
}

TEST(ModelStore, AModelShapeIsValidatedAgainstTheStoreAndDrawnAsItsMesh) {
  TempDir dir;
  ModelStore store(dir.path);
  const ModelInfo info = put(store, fan_obj(10));
  Limits limits;
  limits.models = &store;
  const std::string scene = R"({"objects": [{"shape": "model", "model": ")" + info.id + R"("}]})";
  ParseResult parsed = parse_scene_text(scene, limits);
  ASSERT_TRUE(parsed.ok()) << to_string(parsed.problems.front());
  const Scene drawn = with_model_meshes(*parsed.scene, [&](const std::string& id) { return store.load_mesh(id); });
  const Object& object = drawn.objects.front();
  EXPECT_EQ(object.shape.kind, ShapeKind::mesh);
  EXPECT_EQ(object.shape.indices.size(), 30u);
  // fit (the default): one matrix step mapping the bounds into the unit sphere.
  ASSERT_EQ(object.transform.size(), 1u);
  const glm::dmat4 m = model_matrix(object.transform);
  const glm::dvec3 low = m * glm::dvec4(info.bounds_min, 1), high = m * glm::dvec4(info.bounds_max, 1);
  EXPECT_NEAR(glm::length(high - low), 2.0, 1e-12);
  EXPECT_NEAR(glm::length(high + low), 0.0, 1e-12);
  // The triangle limit counts the model's triangles.
  limits.max_triangles = 9;
  const ParseResult over = parse_scene_text(scene, limits);
  ASSERT_FALSE(over.ok());
  EXPECT_EQ(over.problems.front().code, "too_many_triangles");
  // Removed after validation: drawing it is an error, not a crash; validating it again, unknown_model.
  store.remove(info.id);
  EXPECT_THROW(with_model_meshes(*parsed.scene, [&](const std::string& id) { return store.load_mesh(id); }), Error);
  limits.max_triangles = 1000;
  const ParseResult gone = parse_scene_text(scene, limits);
  ASSERT_FALSE(gone.ok());
  EXPECT_EQ(gone.problems.front().pointer, "/objects/0/model");
  EXPECT_EQ(gone.problems.front().code, "unknown_model");
}

}  // namespace
}  // namespace glint
