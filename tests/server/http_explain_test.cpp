// POST /v1/explain against the real server: the breakdown at a pixel, its
// terms adding up, the GL image's value from a worker's render (the same as
// /v1/render's image there), the background, and every refusal with its
// JSON Pointer.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "http_expect.h"
#include "renderer/image_io.h"
#include "server_process.h"

namespace glint::test {
namespace {

using Json = nlohmann::json;

const Json kScene = Json::parse(R"({"width": 64, "height": 48, "shadeModel": "smooth",
  "lights": [{"position": [1, 2, 3, 0], "specular": 1},
             {"position": [0, 0, 3, 1], "diffuse": [0.3, 0.3, 0.6], "linearAttenuation": 0.2},
             {"enabled": false},
             {"position": [0, 2, 2, 1], "spotDirection": [0, -1, -1], "spotCutoff": 30, "diffuse": 0.5}],
  "objects": [{"shape": "sphere", "material": {"color": [0.8, 0.3, 0.2], "specular": 1, "shininess": 40,
                                               "emission": [0.05, 0, 0]}}]})");

class HttpExplain : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    server_ = new ServerProcess({"--workers", "1"});
    ASSERT_TRUE(server_->wait_ready()) << server_->stderr_text();
  }
  static void TearDownTestSuite() { delete server_; }
  static httplib::Result post(const std::string& path, const std::string& body) {
    auto client = server_->client();
    client.set_read_timeout(60);
    return client.Post(path, body, "application/json");
  }
  static Json explain(const Json& request) {
    auto res = post("/v1/explain", request.dump());
    EXPECT_TRUE(res);
    if (!res) return nullptr;
    EXPECT_EQ(res->status, 200) << res->body;
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/json");
    return Json::parse(res->body, nullptr, false);
  }
  static ServerProcess* server_;
};
ServerProcess* HttpExplain::server_ = nullptr;

std::array<double, 3> rgb(const Json& v) { return {v[0].get<double>(), v[1].get<double>(), v[2].get<double>()}; }

TEST_F(HttpExplain, TheTermsAddUpAndTheImageIsTheRenderedPixel) {
  const Json answer = explain({{"scene", kScene}, {"x", 30}, {"y", 20}});
  ASSERT_TRUE(answer.is_object());
  EXPECT_EQ(answer["hit"], true);
  EXPECT_EQ(answer["object"], 0);
  EXPECT_EQ(answer["shape"], "sphere");
  EXPECT_EQ(answer["face"], "front");
  EXPECT_EQ(answer["shadeModel"], "smooth");
  // The enabled lights, by their index in the scene (2 is disabled).
  ASSERT_EQ(answer["lights"].size(), 3u);
  EXPECT_EQ(answer["lights"][0]["type"], "directional");
  EXPECT_EQ(answer["lights"][1]["type"], "point");
  EXPECT_EQ(answer["lights"][2]["light"], 3);
  EXPECT_EQ(answer["lights"][2]["type"], "spot");
  EXPECT_EQ(answer["lights"][2]["gl"], "GL_LIGHT3");
  EXPECT_TRUE(answer["lights"][2]["spot"].contains("excluded"));
  EXPECT_NEAR(answer["lights"][1]["attenuation"].get<double>(),
              1 / (1 + 0.2 * answer["lights"][1]["distance"].get<double>()), 1e-8);
  // Emission + global ambient + every light's parts = c_pri (single colour control: c_sec 0).
  std::array<double, 3> sum = rgb(answer["emission"]["rgb"]);
  for (int k = 0; k < 3; ++k) sum[k] += rgb(answer["globalAmbient"]["rgb"])[k];
  for (const Json& light : answer["lights"])
    for (const char* part : {"ambient", "diffuse", "specular"})
      for (int k = 0; k < 3; ++k) sum[k] += rgb(light[part]["rgb"])[k];
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(sum[k], rgb(answer["sum"]["primary"])[k], 1e-8);
    EXPECT_NEAR(std::clamp(sum[k], 0.0, 1.0), rgb(answer["sum"]["color"])[k], 1e-8);
  }
  // The image's value is /v1/render's pixel.
  auto render = post("/v1/render", kScene.dump());
  ASSERT_TRUE(render);
  const DecodedImage image = decode_image(std::vector<std::uint8_t>(render->body.begin(), render->body.end()));
  const std::size_t at = (20 * 64 + 30) * static_cast<std::size_t>(image.channels);
  for (int k = 0; k < 3; ++k)
    EXPECT_EQ(answer["image"]["rgba8"][k].get<int>(), std::lround(image.pixels[at + k] * 255));
  // And the GL triangle's prediction is that value here (inside the sphere, away from edges).
  EXPECT_LE(answer["difference"]["predictedToImage"].get<int>(), 1) << answer.dump(2);
  EXPECT_EQ(answer["gl"]["vertices"].size(), 3u);
  EXPECT_FALSE(answer["difference"]["explanation"].empty());
}

TEST_F(HttpExplain, APixelOnTheBackgroundSaysSo) {
  Json scene = kScene;
  scene["background"] = {0.2, 0.4, 0.6};  // 51, 102, 153 exactly: no rounding tie
  const Json answer = explain({{"scene", scene}, {"x", 0}, {"y", 0}});
  EXPECT_EQ(answer["hit"], false);
  EXPECT_EQ(answer["background"], Json::parse("[0.2, 0.4, 0.6, 1.0]"));
  EXPECT_EQ(answer["image"]["rgba8"], Json::parse("[51, 102, 153, 255]"));
  EXPECT_FALSE(answer.contains("lights"));
}

TEST_F(HttpExplain, TermsAreExplainedAsDrawn) {
  Json scene = kScene;
  scene["terms"] = {"diffuse"};
  const Json answer = explain({{"scene", scene}, {"x", 30}, {"y", 20}});
  EXPECT_EQ(answer["terms"], Json::parse(R"(["diffuse"])"));
  EXPECT_EQ(answer["emission"]["rgb"], Json::parse("[0.0, 0.0, 0.0]"));
  EXPECT_EQ(answer["lights"][0]["specular"]["rgb"], Json::parse("[0.0, 0.0, 0.0]"));
  EXPECT_GT(answer["lights"][0]["diffuse"]["rgb"][0].get<double>(), 0);
}

TEST_F(HttpExplain, RefusalsNameTheField) {
  struct Case {
    Json body;
    const char* pointer;
    const char* code;
  };
  for (const Case& c : {Case{{{"scene", kScene}, {"x", 64}, {"y", 0}}, "/x", "out_of_range"},
                        Case{{{"scene", kScene}, {"x", 0}, {"y", 48}}, "/y", "out_of_range"},
                        Case{{{"scene", kScene}, {"x", -1}, {"y", 0}}, "/x", "out_of_range"},
                        Case{{{"scene", kScene}, {"x", 1.5}, {"y", 0}}, "/x", "wrong_type"},
                        Case{{{"scene", kScene}, {"x", 1}}, "/y", "missing_field"},
                        Case{{{"x", 1}, {"y", 1}}, "/scene", "missing_field"},
                        Case{{{"scene", {{"width", 0}}}, {"x", 0}, {"y", 0}}, "/scene/width", "out_of_range"},
                        Case{{{"scene", kScene}, {"x", 1}, {"y", 1}, {"z", 1}}, "/z", "unknown_field"}}) {
    const Json problem = expect_problem(post("/v1/explain", c.body.dump()), 422, "invalid_scene");
    ASSERT_TRUE(problem.is_object()) << c.body.dump();
    ASSERT_FALSE(problem["errors"].empty());
    EXPECT_EQ(problem["errors"][0]["pointer"], c.pointer) << c.body.dump();
    EXPECT_EQ(problem["errors"][0]["code"], c.code) << c.body.dump();
  }
  expect_problem(post("/v1/explain", "{"), 400, "malformed_json");
}

// The explanation's own work (a ray, and the bounding volumes of the scene's
// triangle objects) is done on the HTTP thread: it is held to
// --max-reference-cost before any of it starts.
TEST(HttpExplainCost, OverTheReferenceBudgetIsRefusedBeforeAnyWork) {
  ServerProcess server({"--workers", "1", "--max-reference-cost", "1000"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  auto client = server.client();
  const Json body = {{"scene", {{"width", 64}, {"height", 48}, {"objects", {{{"shape", "teapot"}}}}}}, {"x", 32}, {"y", 24}};
  auto res = client.Post("/v1/explain", body.dump(), "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 422) << res->body;
  const Json problem = Json::parse(res->body);
  EXPECT_EQ(problem["code"], "reference_too_costly");
  EXPECT_NE(problem["detail"].get<std::string>().find("--max-reference-cost"), std::string::npos) << res->body;
  auto health = client.Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
}

}  // namespace
}  // namespace glint::test
