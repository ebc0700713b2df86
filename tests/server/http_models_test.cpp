// /v1/models against a real `glint serve`: upload by content, list, describe,
// delete, render a model; limits; and every model file of assimp-testmodels'
// main formats either imports or is a clear problem, never a dead server.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include "http_expect.h"
#include "server_process.h"
#include "tests/renderer/model_test_files.h"

namespace glint::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

std::string temp_model_dir(const std::string& name) {
  return (fs::temp_directory_path() / ("glint-http-models-" + name + "-" + std::to_string(getpid()))).string();
}

class HttpModels : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    fs::remove_all(temp_model_dir("suite"));
    server_ = new ServerProcess({"--workers", "1", "--model-dir", temp_model_dir("suite")});
    ASSERT_TRUE(server_->wait_ready()) << server_->stderr_text();
  }
  static void TearDownTestSuite() {
    delete server_;
    fs::remove_all(temp_model_dir("suite"));
  }
  void SetUp() override { GLINT_SKIP_WITHOUT_ASSIMP_MODELS(); }

  static httplib::Result upload(const std::string& relative) {
    auto client = server_->client();
    client.set_read_timeout(60);
    const std::string name = fs::path(relative).filename().string();
    return client.Post("/v1/models?filename=" + url_encode(name), model_file(relative), "application/octet-stream");
  }
  static std::string scene_with(const std::string& id) {
    return R"({"width": 64, "height": 64, "objects": [{"shape": "model", "model": ")" + id + R"("}]})";
  }

  static inline ServerProcess* server_ = nullptr;
};

TEST_F(HttpModels, TheSameBytesGiveTheSameIdOnce) {
  auto first = upload("OFF/Wuson.off");
  ASSERT_TRUE(first);
  ASSERT_TRUE(first->status == 201 || first->status == 200) << first->body;
  const Json info = Json::parse(first->body);
  EXPECT_EQ(info["format"], "off");
  EXPECT_EQ(info["triangles"], 3732);
  EXPECT_EQ(info["id"].get<std::string>().rfind("sha256:", 0), 0u);
  EXPECT_TRUE(info.contains("bounds") && info.contains("vertices"));
  auto second = upload("OFF/Wuson.off");
  ASSERT_TRUE(second);
  EXPECT_EQ(second->status, 200);
  EXPECT_EQ(Json::parse(second->body)["id"], info["id"]);

  auto client = server_->client();
  auto listed = client.Get("/v1/models");
  ASSERT_TRUE(listed && listed->status == 200);
  const Json list = Json::parse(listed->body);
  EXPECT_EQ(std::count_if(list["models"].begin(), list["models"].end(), [&](const Json& m) { return m["id"] == info["id"]; }), 1);
  auto described = client.Get("/v1/models/" + info["id"].get<std::string>());
  ASSERT_TRUE(described && described->status == 200);
  EXPECT_EQ(Json::parse(described->body)["triangles"], 3732);
}

TEST_F(HttpModels, AStoredModelRendersAndItsIdIsInTheEtag) {
  auto off = upload("OFF/Wuson.off"), stl = upload("STL/Wuson.stl");
  ASSERT_TRUE(off && stl);
  const std::string off_id = Json::parse(off->body)["id"], stl_id = Json::parse(stl->body)["id"];
  auto client = server_->client();
  client.set_read_timeout(60);
  auto a = client.Post("/v1/render", scene_with(off_id), "application/json");
  auto b = client.Post("/v1/render", scene_with(stl_id), "application/json");
  ASSERT_TRUE(a && b);
  ASSERT_EQ(a->status, 200) << a->body;
  ASSERT_EQ(b->status, 200) << b->body;
  EXPECT_EQ(a->get_header_value("Content-Type"), "image/png");
  EXPECT_EQ(a->get_header_value("X-Glint-Triangles"), "3732");
  EXPECT_NE(a->get_header_value("ETag"), b->get_header_value("ETag"));
}

TEST_F(HttpModels, AnUnknownIdIsA422AtItsPointer) {
  auto client = server_->client();
  auto res = client.Post("/v1/render", scene_with("sha256:" + std::string(64, '0')), "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 422);
  const Json problem = Json::parse(res->body);
  EXPECT_EQ(problem["errors"][0]["pointer"], "/objects/0/model");
  EXPECT_EQ(problem["errors"][0]["code"], "unknown_model");
  EXPECT_NE(problem["errors"][0]["message"].get<std::string>().find("POST /v1/models"), std::string::npos);
}

TEST_F(HttpModels, DeleteRemovesIt) {
  auto up = upload("STL/Spider_binary.stl");
  ASSERT_TRUE(up);
  const std::string id = Json::parse(up->body)["id"];
  auto client = server_->client();
  auto deleted = client.Delete("/v1/models/" + id);
  ASSERT_TRUE(deleted);
  EXPECT_EQ(deleted->status, 204);
  auto described = client.Get("/v1/models/" + id);
  ASSERT_TRUE(described);
  EXPECT_EQ(described->status, 404);
  auto again = client.Delete("/v1/models/" + id);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 404);
  auto render = client.Post("/v1/render", scene_with(id), "application/json");
  ASSERT_TRUE(render);
  EXPECT_EQ(render->status, 422);
}

TEST_F(HttpModels, BadFilesAreClearProblems) {
  auto client = server_->client();
  auto res = client.Post("/v1/models", "not a model at all", "application/octet-stream");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 422);
  EXPECT_EQ(Json::parse(res->body)["code"], "unsupported_format");
  res = client.Post("/v1/models?format=fbx", "x", "application/octet-stream");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 422);
  res = client.Post("/v1/models?format=stl", "solid broken\nfacet", "application/octet-stream");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 422);
  EXPECT_EQ(Json::parse(res->body)["code"], "invalid_model");
  res = client.Post("/v1/models", "", "application/octet-stream");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
}

// The files of the formats glint supports, structurally bounded: every file
// directly in OBJ/, PLY/, STL/, OFF/, and the .gltf/.glb files of glTF2/'s
// first-level sample folders (their subfolders hold variants of the same).
std::vector<std::string> survey_files() {
  std::vector<std::string> files;
  for (const char* folder : {"OBJ", "PLY", "STL", "OFF"})
    for (const auto& entry : fs::directory_iterator(kAssimpModels + "/" + folder)) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && ext != ".mtl" && ext != ".jpg" && ext != ".png")
        files.push_back(std::string(folder) + "/" + entry.path().filename().string());
    }
  for (const auto& sample : fs::directory_iterator(kAssimpModels + "/glTF2")) {
    if (!sample.is_directory()) continue;
    for (const auto& entry : fs::directory_iterator(sample.path())) {
      const std::string ext = entry.path().extension().string();
      if (entry.is_regular_file() && (ext == ".gltf" || ext == ".glb"))
        files.push_back(fs::relative(entry.path(), kAssimpModels).string());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST_F(HttpModels, EveryTestModelImportsOrIsAClearProblem) {
  const std::vector<std::string> files = survey_files();
  ASSERT_GT(files.size(), 40u);
  int stored = 0, refused = 0;
  for (const std::string& file : files) {
    SCOPED_TRACE(file);
    auto res = upload(file);
    ASSERT_TRUE(res) << httplib::to_string(res.error());
    if (res->status == 200 || res->status == 201) {
      ++stored;
      EXPECT_GT(Json::parse(res->body)["triangles"].get<int>(), 0);
      continue;
    }
    ++refused;
    EXPECT_TRUE(res->status == 422 || res->status == 413) << res->status << " " << res->body;
    const Json problem = Json::parse(res->body, nullptr, false);
    ASSERT_TRUE(problem.is_object()) << res->body;
    EXPECT_FALSE(problem.value("code", "").empty());
    EXPECT_FALSE(problem.value("detail", "").empty());
  }
  std::printf("[ models   ] %zu files: %d stored, %d refused with a problem\n", files.size(), stored, refused);
  EXPECT_GE(stored, 20);
  auto client = server_->client();
  auto health = client.Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  auto ready = client.Get("/readyz");
  ASSERT_TRUE(ready);
}

TEST(HttpModelLimits, FileBytesAndTrianglesAreProblems) {
  GLINT_SKIP_WITHOUT_ASSIMP_MODELS();
  const std::string dir = temp_model_dir("limits");
  ServerProcess server({"--workers", "1", "--model-dir", dir, "--max-model-bytes", "100000", "--max-triangles", "1000"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  auto client = server.client();
  client.set_read_timeout(60);
  auto big = client.Post("/v1/models", model_file("PLY/Wuson.ply"), "application/octet-stream");  // 915 KB
  ASSERT_TRUE(big);
  EXPECT_EQ(big->status, 413);
  EXPECT_EQ(Json::parse(big->body)["code"], "model_too_large");
  auto many = client.Post("/v1/models", model_file("STL/Spider_binary.stl"), "model/stl");  // 68 KB, 1368 triangles
  ASSERT_TRUE(many);
  EXPECT_EQ(many->status, 422);
  EXPECT_EQ(Json::parse(many->body)["code"], "too_many_triangles");
  server.stop(SIGTERM);
  fs::remove_all(dir);
}

// A height field of n x n quads as OBJ text: 2n^2 triangles.
std::string grid_obj(int n) {
  std::string text;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      text += "v " + std::to_string(i) + " " + std::to_string(j) + " " + std::to_string((i * j) % 7) + "\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i + 1, b = a + 1, c = a + n + 2, d = a + n + 1;
      text += "f " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + "\n";
      text += "f " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
    }
  return text;
}

// The import runs in a child of the worker held to --max-import-memory: past
// it the upload is a clear 422, the worker is not lost, the next file imports.
TEST(HttpModelLimits, AnImportPastItsMemoryIsAProblemAndTheWorkerStays) {
  const std::string dir = temp_model_dir("memory");
  ServerProcess server({"--workers", "1", "--model-dir", dir, "--max-import-memory", std::to_string(16 << 20)});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  auto client = server.client();
  client.set_read_timeout(60);
  const std::string big = grid_obj(400);  // 320,000 triangles, ~7 MB: Assimp needs ~250 MB for it
  auto refused = client.Post("/v1/models", big, "model/obj");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 422) << refused->body;
  const Json problem = Json::parse(refused->body);
  EXPECT_EQ(problem["code"], "import_memory_exceeded");
  EXPECT_NE(problem["detail"].get<std::string>().find("--max-import-memory"), std::string::npos);
  auto small = client.Post("/v1/models", grid_obj(4), "model/obj");
  ASSERT_TRUE(small);
  EXPECT_EQ(small->status, 201) << small->body;
  EXPECT_EQ(Json::parse(small->body)["triangles"], 32);
  EXPECT_EQ(metrics_value(client, "glint_worker_restarts_total"), 0.0);
  // Nothing of the refused file was stored.
  auto listed = client.Get("/v1/models");
  ASSERT_TRUE(listed && listed->status == 200);
  EXPECT_EQ(Json::parse(listed->body)["models"].size(), 1u);
  server.stop(SIGTERM);
  fs::remove_all(dir);
}

// An import past its deadline is stopped by its worker (the child killed),
// answered 503, and the worker, with its GL context, is kept.
TEST(HttpModelLimits, AnImportPastItsDeadlineIsStoppedAndTheWorkerStays) {
  const std::string dir = temp_model_dir("deadline");
  ServerProcess server({"--workers", "1", "--model-dir", dir, "--deadline-ms", "100"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  auto client = server.client();
  client.set_read_timeout(60);
  auto late = client.Post("/v1/models", grid_obj(600), "model/obj");  // 720,000 triangles: seconds of Assimp
  ASSERT_TRUE(late);
  EXPECT_EQ(late->status, 503) << late->body;
  // Once the worker has answered the stopped import, it is still the first one.
  ASSERT_TRUE(eventually([&] { return metrics_value(client, "glint_renders_in_flight") == 0.0; }));
  EXPECT_EQ(metrics_value(client, "glint_worker_restarts_total"), 0.0);
  auto listed = client.Get("/v1/models");
  ASSERT_TRUE(listed && listed->status == 200);
  EXPECT_EQ(Json::parse(listed->body)["models"].size(), 0u) << "nothing of the stopped import was stored";
  server.stop(SIGTERM);
  fs::remove_all(dir);
}

// The same file with the default budget imports: the budget is what refused it.
TEST(HttpModelLimits, TheDefaultImportBudgetTakesTheSameFile) {
  const std::string dir = temp_model_dir("memory-default");
  ServerProcess server({"--workers", "1", "--model-dir", dir});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  auto client = server.client();
  client.set_read_timeout(120);
  auto stored = client.Post("/v1/models", grid_obj(400), "model/obj");
  ASSERT_TRUE(stored);
  EXPECT_EQ(stored->status, 201) << stored->body;
  EXPECT_EQ(Json::parse(stored->body)["triangles"], 320000);
  server.stop(SIGTERM);
  fs::remove_all(dir);
}

TEST(HttpModelStore, ModelsSurviveARestartOfTheServer) {
  GLINT_SKIP_WITHOUT_ASSIMP_MODELS();
  const std::string dir = temp_model_dir("restart");
  std::string id;
  {
    ServerProcess server({"--workers", "1", "--model-dir", dir});
    ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
    auto client = server.client();
    client.set_read_timeout(60);
    auto up = client.Post("/v1/models", model_file("OBJ/spider.obj"), "model/obj");
    ASSERT_TRUE(up);
    ASSERT_EQ(up->status, 201) << up->body;
    id = Json::parse(up->body)["id"];
    server.stop(SIGTERM);
  }
  ServerProcess server({"--workers", "1", "--model-dir", dir});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  auto client = server.client();
  client.set_read_timeout(60);
  auto again = client.Post("/v1/models", model_file("OBJ/spider.obj"), "model/obj");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200);
  auto render = client.Post("/v1/render", R"({"width": 32, "height": 32, "objects": [{"shape": "model", "model": ")" + id + R"("}]})",
                            "application/json");
  ASSERT_TRUE(render);
  EXPECT_EQ(render->status, 200) << render->body;
  server.stop(SIGTERM);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace glint::test
