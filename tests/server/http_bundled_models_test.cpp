// The soccer-ball preset names a bundled model (presets/models/): it renders
// through a server whose model store is empty, and through the CLI with no
// store and no --model, on a fresh install.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "server_process.h"

namespace glint::test {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string kBallId = "sha256:29e84cb8b78cbb389032d566f5a7377622902eaacf63bad6305bd049e1268bf1";

std::string temp_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("glint-bundled-" + name + "-" + std::to_string(getpid()));
  fs::remove_all(dir);
  return dir.string();
}

// A PNG's width and height from its IHDR.
std::pair<int, int> png_size(const std::string& png) {
  if (png.size() < 24 || png.compare(1, 3, "PNG") != 0) return {0, 0};
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) | (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  return {static_cast<int>(be32(16)), static_cast<int>(be32(20))};
}

TEST(BundledModelPreset, RendersThroughAServerWithAnEmptyStore) {
  const std::string dir = temp_dir("server");
  ServerProcess server({"--workers", "1", "--model-dir", dir});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  auto client = server.client();
  client.set_read_timeout(60);
  auto listed = client.Get("/v1/presets");
  ASSERT_TRUE(listed && listed->status == 200);
  const Json presets = Json::parse(listed->body);
  EXPECT_EQ(std::count_if(presets.begin(), presets.end(), [](const Json& p) { return p["name"] == "soccer-ball"; }), 1);
  auto preset = client.Get("/v1/presets/soccer-ball");
  ASSERT_TRUE(preset && preset->status == 200);
  const Json scene = Json::parse(preset->body);
  EXPECT_EQ(scene["objects"][0]["model"], kBallId);
  auto models = client.Get("/v1/models");
  ASSERT_TRUE(models && models->status == 200);
  EXPECT_TRUE(Json::parse(models->body)["models"].empty()) << "nothing was uploaded: " << models->body;

  auto image = client.Post("/v1/render", preset->body, "application/json");
  ASSERT_TRUE(image);
  ASSERT_EQ(image->status, 200) << image->body;
  EXPECT_EQ(image->get_header_value("Content-Type"), "image/png");
  EXPECT_EQ(image->get_header_value("X-Glint-Triangles"), "116");
  EXPECT_EQ(png_size(image->body), std::make_pair(512, 512));

  // It is described though not stored, and a DELETE of it (nothing stored)
  // takes nothing away: it still renders.
  auto described = client.Get("/v1/models/" + kBallId);
  ASSERT_TRUE(described);
  ASSERT_EQ(described->status, 200) << described->body;
  EXPECT_EQ(Json::parse(described->body)["bundled"], "soccer-ball.obj");
  EXPECT_EQ(Json::parse(described->body)["triangles"], 116);
  auto deleted = client.Delete("/v1/models/" + kBallId);
  ASSERT_TRUE(deleted);
  EXPECT_EQ(deleted->status, 404);
  Json other = scene;
  other["width"] = other["height"] = 64;  // not the cached image: drawn again
  auto again = client.Post("/v1/render", other.dump(), "application/json");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200) << again->body;
  EXPECT_EQ(png_size(again->body), std::make_pair(64, 64));
  fs::remove_all(dir);
}

TEST(BundledModelPreset, RendersThroughTheCliWithNoStoreAndNoFlag) {
  const std::string cache = temp_dir("cli-cache"), out = temp_dir("cli") + ".png";
  const char* previous = std::getenv("XDG_CACHE_HOME");
  const std::string saved = previous != nullptr ? previous : "";
  ::setenv("XDG_CACHE_HOME", cache.c_str(), 1);  // a fresh install's (empty) model store
  const RunResult result = run_program({kGlintBinary, "render", "--preset", "soccer-ball", "-o", out}, std::chrono::seconds(60));
  if (previous != nullptr) ::setenv("XDG_CACHE_HOME", saved.c_str(), 1); else ::unsetenv("XDG_CACHE_HOME");
  EXPECT_EQ(result.exit_code, 0) << result.stderr_text;
  EXPECT_EQ(png_size(read_file(out)), std::make_pair(512, 512));
  fs::remove(out);
  fs::remove_all(cache);
}

}  // namespace
}  // namespace glint::test
