// Rendering over HTTP against the real server: every preset byte-identical
// to `glint render`, GET and POST alike, ETag and 304, the cache path,
// Server-Timing, many concurrent clients, /v1/info and the OpenAPI document.
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <latch>
#include <map>
#include <random>
#include <regex>
#include <thread>

#include "api/detail.h"
#include "api/limits.h"
#include "api/parse.h"
#include "api/schema.h"
#include "renderer/image_io.h"
#include "http_expect.h"
#include "server_process.h"

namespace glint::test {
namespace {

const std::string kSmallScene =
    R"({"width": 96, "height": 64, "objects": [{"shape": "sphere", "material": {"color": [0.8, 0.3, 0.2], "specular": 1, "shininess": 40}}]})";

// A scene no other test asks for, so it cannot come from the cache.
std::string unique_scene(int size = 64) {
  static std::atomic<int> counter{0};
  double gray = (++counter % 1000) / 1000.0 + static_cast<double>(::getpid() % 997) / 1e7;
  return R"({"width": )" + std::to_string(size) + R"(, "height": )" + std::to_string(size) +
         R"(, "background": )" + std::to_string(gray) + R"(, "objects": [{"shape": "torus"}]})";
}

class HttpRender : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    server_ = new ServerProcess({"--workers", "2"});
    ASSERT_TRUE(server_->wait_ready()) << server_->stderr_text();
  }
  static void TearDownTestSuite() { delete server_; }
  static httplib::Result post(httplib::Client& client, const std::string& scene, httplib::Headers headers = {}) {
    return client.Post("/v1/render", headers, scene, "application/json");
  }
  static inline ServerProcess* server_ = nullptr;
};

TEST_F(HttpRender, EveryPresetIsByteIdenticalToTheCli) {
  auto client = server_->client();
  auto list = client.Get("/v1/presets");
  ASSERT_TRUE(list);
  ASSERT_EQ(list->status, 200);
  nlohmann::json presets = nlohmann::json::parse(list->body);
  ASSERT_GE(presets.size(), 5u);
  for (const auto& preset : presets) {
    std::string name = preset["name"];
    SCOPED_TRACE(name);
    EXPECT_FALSE(preset.value("title", "").empty());
    EXPECT_FALSE(preset.value("description", "").empty());
    auto scene = client.Get(("/v1/presets/" + name).c_str());
    ASSERT_TRUE(scene);
    ASSERT_EQ(scene->status, 200);
    auto image = post(client, scene->body);
    ASSERT_TRUE(image);
    ASSERT_EQ(image->status, 200) << image->body;
    EXPECT_EQ(image->get_header_value("Content-Type"), "image/png");
    std::string cli_output = "/tmp/glint-cli-" + std::to_string(::getpid()) + "-" + name + ".png";
    RunResult cli = run_program({kGlintBinary, "render", "--preset", name, "-o", cli_output}, std::chrono::seconds(120));
    ASSERT_EQ(cli.exit_code, 0) << cli.stderr_text;
    EXPECT_TRUE(read_file(cli_output) == image->body) << "server and CLI bytes differ";
    ::unlink(cli_output.c_str());
  }
}

// The same scene at pngCompression 1 and 9: the server's bytes are the CLI's
// at each level, the levels get different ETags and files, and the pixels
// are the same.
TEST_F(HttpRender, PngCompressionIsPartOfTheSceneAndOfItsEtag) {
  auto client = server_->client();
  const std::string base =
      R"({"width": 80, "height": 60, "objects": [{"shape": "teapot", "material": {"specular": 0.8, "shininess": 30}}])";
  struct Answer {
    std::string etag, body;
  };
  std::map<int, Answer> by_level;
  for (int level : {1, 9}) {
    SCOPED_TRACE(level);
    std::string scene = base + R"(, "pngCompression": )" + std::to_string(level) + "}";
    auto image = post(client, scene);
    ASSERT_TRUE(image);
    ASSERT_EQ(image->status, 200) << image->body;
    std::string stem = "/tmp/glint-level-" + std::to_string(::getpid()) + "-" + std::to_string(level);
    {
      std::ofstream(stem + ".json") << scene;
    }
    RunResult cli = run_program({kGlintBinary, "render", stem + ".json", "-o", stem + ".png"}, std::chrono::seconds(120));
    ASSERT_EQ(cli.exit_code, 0) << cli.stderr_text;
    EXPECT_TRUE(read_file(stem + ".png") == image->body) << "server and CLI bytes differ";
    ::unlink((stem + ".json").c_str());
    ::unlink((stem + ".png").c_str());
    by_level[level] = {image->get_header_value("ETag"), image->body};
  }
  // Absent means this server's default, EncodeOptions' (the CLI's) level 1.
  auto absent = post(client, base + "}");
  ASSERT_TRUE(absent);
  EXPECT_EQ(absent->get_header_value("ETag"), by_level[1].etag);
  EXPECT_TRUE(absent->body == by_level[1].body);

  EXPECT_NE(by_level[1].etag, by_level[9].etag);
  EXPECT_FALSE(by_level[1].body == by_level[9].body);
  // No size order is asserted: on an image this small, deflate at level 9
  // can come out a few bytes larger than level 1 (1610 against 1598 seen).
  auto bytes = [](const std::string& body) { return std::vector<std::uint8_t>(body.begin(), body.end()); };
  DecodedImage one = decode_image(bytes(by_level[1].body)), nine = decode_image(bytes(by_level[9].body));
  EXPECT_EQ(one.width, 80);
  EXPECT_EQ(one.channels, 3) << "an opaque image is RGB";
  EXPECT_TRUE(one.pixels == nine.pixels) << "the level changed the pixels";
}

// --png-compression sets what an absent pngCompression means: the bytes and
// ETag are those of the scene that spells the level out.
TEST_F(HttpRender, PngCompressionFlagIsTheDefaultLevel) {
  ServerProcess level9({"--workers", "1", "--png-compression", "9"});
  ASSERT_TRUE(level9.wait_ready()) << level9.stderr_text();
  auto nine = level9.client();
  auto absent = post(nine, kSmallScene);
  std::string explicit_scene = kSmallScene;
  explicit_scene.insert(explicit_scene.size() - 1, R"(, "pngCompression": 9)");
  auto spelled = post(nine, explicit_scene);
  auto client = server_->client();
  auto on_default_server = post(client, explicit_scene);
  ASSERT_TRUE(absent && spelled && on_default_server);
  ASSERT_EQ(absent->status, 200) << absent->body;
  EXPECT_EQ(absent->get_header_value("ETag"), spelled->get_header_value("ETag"));
  EXPECT_EQ(absent->get_header_value("ETag"), on_default_server->get_header_value("ETag"));
  EXPECT_TRUE(absent->body == on_default_server->body);
  auto at_default = post(client, kSmallScene);
  ASSERT_TRUE(at_default);
  EXPECT_NE(at_default->get_header_value("ETag"), absent->get_header_value("ETag"));
  // The schema this server publishes says so too (the web page's default).
  auto openapi = nine.Get("/openapi.json");
  ASSERT_TRUE(openapi);
  const nlohmann::json scene_schema = nlohmann::json::parse(openapi->body)["components"]["schemas"]["Scene"];
  EXPECT_EQ(scene_schema["properties"]["pngCompression"]["default"], 9);
}

TEST_F(HttpRender, GetWithSceneQueryEqualsPost) {
  auto client = server_->client();
  auto posted = post(client, kSmallScene);
  auto got = client.Get(("/v1/render?scene=" + url_encode(kSmallScene)).c_str());
  ASSERT_TRUE(posted && got);
  ASSERT_EQ(got->status, 200) << got->body;
  EXPECT_TRUE(is_png(got->body));
  EXPECT_TRUE(got->body == posted->body);
  EXPECT_EQ(got->get_header_value("ETag"), posted->get_header_value("ETag"));
}

TEST_F(HttpRender, EquivalentScenesShareAStrongEtag) {
  auto client = server_->client();
  auto bare = post(client, R"({"width": 32, "height": 32})");
  auto spelled_out = post(client, R"({"height": 32, "width": 32, "samples": 1, "format": "png", "background": [0, 0, 0]})");
  auto other = post(client, R"({"width": 32, "height": 33})");
  ASSERT_TRUE(bare && spelled_out && other);
  std::string tag = bare->get_header_value("ETag");
  EXPECT_EQ(tag.size(), 34u);
  EXPECT_EQ(tag.front(), '"');
  EXPECT_NE(tag.substr(0, 2), "W/");
  EXPECT_EQ(spelled_out->get_header_value("ETag"), tag);
  EXPECT_NE(other->get_header_value("ETag"), tag);
}

TEST_F(HttpRender, IfNoneMatchGives304) {
  auto client = server_->client();
  auto first = post(client, kSmallScene);
  ASSERT_TRUE(first);
  std::string tag = first->get_header_value("ETag");
  for (std::string header : {tag, "W/" + tag, "\"nope\", " + tag, std::string("*")}) {
    auto again = post(client, kSmallScene, {{"If-None-Match", header}});
    ASSERT_TRUE(again);
    EXPECT_EQ(again->status, 304) << header;
    EXPECT_TRUE(again->body.empty());
    EXPECT_EQ(again->get_header_value("ETag"), tag);
    EXPECT_TRUE(again->has_header("Server-Timing"));
    EXPECT_TRUE(again->has_header("X-Request-Id"));
  }
  auto changed = post(client, kSmallScene, {{"If-None-Match", "\"0000\""}});
  ASSERT_TRUE(changed);
  EXPECT_EQ(changed->status, 200);
  auto via_get = client.Get(("/v1/render?scene=" + url_encode(kSmallScene)).c_str(),
                            {{"If-None-Match", tag}});
  ASSERT_TRUE(via_get);
  EXPECT_EQ(via_get->status, 304);
}

TEST_F(HttpRender, MissRendersAndTimesEveryStepThenTheCacheAnswers) {
  auto client = server_->client();
  std::string scene = unique_scene();
  double hits = metrics_value(client, "glint_cache_hits_total").value_or(-1);
  double misses = metrics_value(client, "glint_cache_misses_total").value_or(-1);

  auto miss = post(client, scene);
  ASSERT_TRUE(miss);
  ASSERT_EQ(miss->status, 200) << miss->body;
  auto timing = parse_server_timing(miss->get_header_value("Server-Timing"));
  for (const char* step : {"parse", "queue", "render", "readback", "encode", "total"}) EXPECT_TRUE(timing.count(step)) << step;
  EXPECT_GT(timing["render"], 0);
  EXPECT_GT(timing["encode"], 0);
  EXPECT_GE(timing["total"], timing["render"] + timing["encode"]);
  EXPECT_NE(miss->get_header_value("Server-Timing").find("cache;desc=miss"), std::string::npos);
  EXPECT_EQ(metrics_value(client, "glint_cache_misses_total").value_or(-1), misses + 1);

  auto hit = post(client, scene);
  ASSERT_TRUE(hit);
  ASSERT_EQ(hit->status, 200);
  EXPECT_TRUE(hit->body == miss->body);
  EXPECT_EQ(hit->get_header_value("ETag"), miss->get_header_value("ETag"));
  EXPECT_NE(hit->get_header_value("Server-Timing").find("cache;desc=hit"), std::string::npos);
  EXPECT_EQ(parse_server_timing(hit->get_header_value("Server-Timing"))["render"], 0);
  EXPECT_EQ(metrics_value(client, "glint_cache_hits_total").value_or(-1), hits + 1);
}

TEST_F(HttpRender, ExrAndPng16AreServedWithTheirTypesAndStableBytes) {
  auto client = server_->client();
  auto exr = post(client, R"({"width": 16, "height": 16, "format": "exr", "objects": [{"shape": "cube"}]})");
  ASSERT_TRUE(exr);
  ASSERT_EQ(exr->status, 200) << exr->body;
  EXPECT_EQ(exr->get_header_value("Content-Type"), "image/x-exr");
  EXPECT_EQ(exr->body.rfind("\x76\x2f\x31\x01", 0), 0u);  // OpenEXR magic
  auto png16 = post(client, R"({"width": 16, "height": 16, "format": "png16"})");
  ASSERT_TRUE(png16);
  EXPECT_EQ(png16->get_header_value("Content-Type"), "image/png");
  EXPECT_TRUE(is_png(png16->body));
}

TEST_F(HttpRender, ManyConcurrentClientsGetCorrectIdenticalImages) {
  ServerProcess uncached({"--workers", "2", "--cache-bytes", "0"});
  ASSERT_TRUE(uncached.wait_ready()) << uncached.stderr_text();
  std::vector<std::string> scenes;
  std::vector<std::string> expected;
  auto client = uncached.client();
  for (int i = 0; i < 4; ++i) {
    scenes.push_back(unique_scene(48 + 16 * i));
    auto res = post(client, scenes.back());
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 200);
    expected.push_back(res->body);
  }
  constexpr int kClients = 16, kRequestsEach = 4;
  std::atomic<int> good{0}, bad{0};
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c)
    clients.emplace_back([&, c] {
      auto mine = uncached.client();
      for (int r = 0; r < kRequestsEach; ++r) {
        int which = (c + r) % 4;
        auto res = post(mine, scenes[which]);
        (res && res->status == 200 && res->body == expected[which] ? good : bad)++;
      }
    });
  for (auto& thread : clients) thread.join();
  EXPECT_EQ(good, kClients * kRequestsEach);
  EXPECT_EQ(bad, 0);
  EXPECT_EQ(metrics_value(client, "glint_cache_hits_total").value_or(-1), 0);  // every one was rendered
}

// Identical concurrent misses are one render (single-flight). The cache is
// off, so a hit cannot stand in for a join; and the window is made by
// structure, not by timing: one worker, busy with another (slow) scene
// before the N clients are released, so the identical scene's leader waits
// in the queue while the rest arrive. Then: one "miss", N - 1 "joined", two
// renders in the histogram (the blocker and the one), the same image for all.
TEST_F(HttpRender, IdenticalConcurrentMissesAreOneRender) {
  ServerProcess uncached({"--workers", "1", "--cache-bytes", "0"});
  ASSERT_TRUE(uncached.wait_ready()) << uncached.stderr_text();
  auto probe = uncached.client();
  const auto renders = [&] { return metrics_value(probe, "glint_render_duration_seconds_count").value_or(-1); };
  const double renders_before = renders();
  std::thread blocker([&] {
    auto client = uncached.client();
    auto res = post(client, R"({"width": 256, "height": 256, "renderer": "reference",
        "background": 0.125, "objects": [{"shape": "torus"}]})");
    EXPECT_TRUE(res && res->status == 200);
  });
  // The worker has taken the blocker (up to 30 s).
  const bool busy = eventually(
      [&] { return metrics_value(probe, "glint_renders_in_flight").value_or(0) >= 1; }, std::chrono::seconds(30));
  if (!busy) blocker.join();
  ASSERT_TRUE(busy) << uncached.stderr_text();

  const std::string scene = R"({"width": 64, "height": 64, "renderer": "reference",
      "background": 0.0625, "objects": [{"shape": "torus"}]})";
  constexpr int kClients = 6;
  struct Answer {
    int status = 0;  // 0: no response
    std::string body, timing;
  };
  std::vector<Answer> results(kClients);
  std::latch start(kClients);
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c)
    clients.emplace_back([&, c] {
      auto mine = uncached.client();
      mine.set_keep_alive(true);
      mine.Get("/healthz");  // connected before the start, so all arrive together
      start.arrive_and_wait();
      if (auto res = post(mine, scene))
        results[c] = {res->status, res->body, res->get_header_value("Server-Timing")};
    });
  for (auto& thread : clients) thread.join();
  blocker.join();
  std::map<std::string, int> labels;
  for (const Answer& answer : results) {
    ASSERT_EQ(answer.status, 200) << answer.body;
    EXPECT_TRUE(is_png(answer.body));
    EXPECT_EQ(answer.body, results[0].body);
    const std::size_t at = answer.timing.find("cache;desc=");
    ASSERT_NE(at, std::string::npos) << answer.timing;
    ++labels[answer.timing.substr(at + 11, answer.timing.find(',', at) - at - 11)];
  }
  EXPECT_EQ(labels, (std::map<std::string, int>{{"joined", kClients - 1}, {"miss", 1}}));
  EXPECT_EQ(renders(), renders_before + 2);
}

// The version /v1/info, the OpenAPI document and the ETags use is project(glint VERSION)
// of the top CMakeLists.txt, read here from the file itself.
TEST_F(HttpRender, VersionIsTheProjectsEverywhere) {
  const std::string cmake = read_file(GLINT_SOURCE_DIR "/CMakeLists.txt");
  std::smatch match;
  ASSERT_TRUE(std::regex_search(cmake, match, std::regex(R"(project\(glint VERSION ([0-9.]+))")));
  const std::string version = match[1];
  auto client = server_->client();
  auto info = client.Get("/v1/info");
  auto openapi = client.Get("/openapi.json");
  ASSERT_TRUE(info && openapi);
  EXPECT_EQ(nlohmann::json::parse(info->body)["version"], version);
  EXPECT_EQ(nlohmann::json::parse(openapi->body)["info"]["version"], version);
}

TEST_F(HttpRender, InfoReportsGlAndTheLimitsInForce) {
  auto client = server_->client();
  auto res = client.Get("/v1/info");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  nlohmann::json info = nlohmann::json::parse(res->body);
  EXPECT_FALSE(info["egl"]["platform"].get<std::string>().empty());
  EXPECT_FALSE(info["gl"]["renderer"].get<std::string>().empty());
  EXPECT_FALSE(info["gl"]["version"].get<std::string>().empty());
  EXPECT_EQ(info["limits"]["maxLights"], kMaxLights);
  EXPECT_EQ(info["limits"]["maxSamples"], info["gl"]["maxSamples"]);
  EXPECT_EQ(info["limits"]["maxBodyBytes"], 4 << 20);
  ASSERT_EQ(info["server"]["workers"].size(), 2u);
  for (const auto& worker : info["server"]["workers"]) EXPECT_GT(worker["pid"].get<int>(), 0);
}

// The worker parses the canonical text: an object's own "detail": "auto"
// must survive it (the text leaves out what auto chooses), and the triangles
// are what auto chose, not the fixed defaults' 32 x 16 sphere (960).
TEST_F(HttpRender, PerObjectAutoRendersThroughTheWorker) {
  auto client = server_->client();
  auto res = post(client, R"({"width": 64, "height": 64, "background": 0.01,
      "objects": [{"shape": "sphere", "detail": "auto"}]})");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  EXPECT_TRUE(is_png(res->body));
  const ParseResult parsed = parse_scene_text(R"({"width": 64, "height": 64,
      "objects": [{"shape": "sphere", "detail": "auto"}]})");
  ASSERT_TRUE(parsed.ok());
  const std::int64_t chosen = drawn_triangles(*parsed.scene);
  EXPECT_NE(chosen, 960);  // the scene still tests auto: it chose other counts
  EXPECT_EQ(res->get_header_value("X-Glint-Triangles"), std::to_string(chosen));
}

TEST_F(HttpRender, PresetSceneIsAValidScene) {
  auto client = server_->client();
  auto res = client.Get("/v1/presets/sphere");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  EXPECT_EQ(res->get_header_value("Content-Type"), "application/json");
  ParseResult parsed = parse_scene_text(res->body);
  EXPECT_TRUE(parsed.ok()) << (parsed.ok() ? "" : to_string(parsed.problems.front()));
}

TEST_F(HttpRender, OpenApiDocumentDescribesEveryRouteWithTheValidatorsSchema) {
  auto client = server_->client();
  auto res = client.Get("/openapi.json");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  nlohmann::json document = nlohmann::json::parse(res->body);
  EXPECT_EQ(document["openapi"], "3.1.0");
  for (const char* path : {"/v1/render", "/v1/compare", "/v1/presets", "/v1/presets/{name}", "/v1/info", "/healthz", "/readyz",
                           "/metrics", "/openapi.json"})
    EXPECT_TRUE(document["paths"].contains(path)) << path;
  EXPECT_TRUE(document["paths"]["/v1/render"].contains("post"));
  EXPECT_TRUE(document["paths"]["/v1/render"].contains("get"));
  EXPECT_TRUE(document["paths"]["/v1/render"]["post"]["responses"].contains("422"));

  nlohmann::json info = nlohmann::json::parse(client.Get("/v1/info")->body);
  Limits limits;
  limits.max_width = info["limits"]["maxWidth"];
  limits.max_height = info["limits"]["maxHeight"];
  limits.max_pixels = info["limits"]["maxPixels"];
  limits.max_samples = info["limits"]["maxSamples"];
  limits.max_triangles = info["limits"]["maxTriangles"];
  EXPECT_EQ(document["components"]["schemas"]["Scene"], scene_json_schema(limits));
}

}  // namespace
}  // namespace glint::test
