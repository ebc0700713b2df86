// POST /v1/compare against the real server: identical scenes, a known
// difference over R, G and B (checked against the formulas and against the
// two images fetched from /v1/render), GL phong against the reference
// renderer, the heat map, mixed formats, and every refusal, each problem
// {pointer, code, message} as the scene validator words it.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "http_expect.h"
#include "renderer/image_io.h"
#include "server_process.h"

namespace glint::test {
namespace {

using Json = nlohmann::json;

// A sphere lit only by one light's ambient term: every covered pixel is
// exactly that ambient level (material colour 1, no global ambient), the
// background black.
Json ambient_sphere(double ambient) {
  return Json::parse(R"({"width": 48, "height": 40, "lightModel": {"ambient": 0},
    "lights": [{"ambient": )" + std::to_string(ambient) + R"(, "diffuse": 0, "specular": 0}],
    "objects": [{"shape": "sphere", "material": {"color": 1, "specular": 0}}]})");
}

// Seen through a small orthographic window, the sphere fills the image: no
// silhouette, so GL and the reference renderer can agree to a level.
const Json kFilledPhongSphere = Json::parse(R"({"width": 64, "height": 64, "shadeModel": "phong",
  "camera": {"projection": "ortho", "left": -0.4, "right": 0.4, "bottom": -0.4, "top": 0.4},
  "lights": [{"position": [1, 2, 3, 0], "specular": 1}],
  "objects": [{"shape": "sphere", "slices": 256, "stacks": 256,
               "material": {"color": [0.8, 0.3, 0.2], "specular": 1, "shininess": 40}}]})");

class HttpCompare : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    server_ = new ServerProcess({"--workers", "2"});
    ASSERT_TRUE(server_->wait_ready()) << server_->stderr_text();
  }
  static void TearDownTestSuite() { delete server_; }
  static httplib::Result compare(const std::string& body) {
    auto client = server_->client();
    client.set_read_timeout(60);
    return client.Post("/v1/compare", body, "application/json");
  }
  static Json metrics(const Json& request) {
    auto res = compare(request.dump());
    EXPECT_TRUE(res);
    if (!res) return nullptr;
    EXPECT_EQ(res->status, 200) << res->body;
    EXPECT_EQ(res->get_header_value("Content-Type"), "application/json");
    EXPECT_TRUE(res->has_header("Server-Timing"));
    return Json::parse(res->body, nullptr, false);
  }
  static DecodedImage render(const Json& scene) {
    auto client = server_->client();
    auto res = client.Post("/v1/render", scene.dump(), "application/json");
    EXPECT_TRUE(res && res->status == 200);
    return decode_image(std::vector<std::uint8_t>(res->body.begin(), res->body.end()));
  }
  static inline ServerProcess* server_ = nullptr;
};

TEST_F(HttpCompare, IdenticalScenesGiveZerosAndNullPsnr) {
  Json result = metrics({{"a", ambient_sphere(0.2)}, {"b", ambient_sphere(0.2)}});
  EXPECT_EQ(result["width"], 48);
  EXPECT_EQ(result["height"], 40);
  for (const char* key : {"maxError", "meanError", "rmse", "fractionOver1", "fractionOver2", "fractionOver8"})
    EXPECT_EQ(result[key], 0) << key;
  EXPECT_TRUE(result["psnr"].is_null());
  EXPECT_TRUE(result["worstPixel"].is_null());
  EXPECT_FALSE(result.contains("heatmap"));
}

TEST_F(HttpCompare, OneLightsColourChangedGivesTheKnownDifference) {
  Json result = metrics({{"a", ambient_sphere(0.2)}, {"b", ambient_sphere(0.6)}});
  // 0.2 and 0.6 are 51 and 153 levels: 102 in R, G and B of every covered
  // pixel. Image error is over R, G and B (alpha never counts), so the mean
  // is 102 times the covered fraction, not 3/4 of it as over RGBA.
  EXPECT_EQ(result["maxError"], 102);
  double covered = result["fractionOver8"];
  EXPECT_GT(covered, 0.02);
  EXPECT_LT(covered, 0.95);
  EXPECT_EQ(result["fractionOver1"], covered);
  EXPECT_EQ(result["fractionOver2"], covered);
  EXPECT_NEAR(result["meanError"].get<double>(), 102 * covered, 1e-6);
  double rmse = std::sqrt(102.0 * 102.0 * covered);
  EXPECT_NEAR(result["rmse"].get<double>(), rmse, 1e-6);
  EXPECT_NEAR(result["psnr"].get<double>(), 20 * std::log10(255 / rmse), 1e-6);
  const Json& worst = result["worstPixel"];
  ASSERT_TRUE(worst.is_object()) << result.dump();
  EXPECT_EQ(worst["a"], Json({51, 51, 51, 255}));
  EXPECT_EQ(worst["b"], Json({153, 153, 153, 255}));

  // The same numbers from the two images /v1/render gives, by a plain loop
  // over R, G and B (as the page's image-metrics.js and the sweep count).
  DecodedImage a = render(ambient_sphere(0.2)), b = render(ambient_sphere(0.6));
  ASSERT_EQ(a.pixels.size(), b.pixels.size());
  ASSERT_EQ(a.channels, 3) << "opaque: RGB";
  ASSERT_EQ(b.channels, 3);
  double sum = 0;
  int over_1 = 0;
  for (std::size_t p = 0; p < a.pixels.size(); p += 3) {
    double largest = 0;
    for (int c = 0; c < 3; ++c) {
      double error = std::abs(a.pixels[p + c] - b.pixels[p + c]) * 255;
      sum += error;
      largest = std::max(largest, error);
    }
    over_1 += largest > 1.001;
  }
  EXPECT_NEAR(result["meanError"].get<double>(), sum / (3.0 * 48 * 40), 1e-4);
  EXPECT_EQ(result["fractionOver1"], over_1 / (48.0 * 40.0));
  int x = worst["x"], y = worst["y"];
  EXPECT_NEAR(a.pixels[3 * (y * 48 + x)] * 255, 51, 1e-3);
}

TEST_F(HttpCompare, GlPhongAtHighTessellationIsCloseToTheReference) {
  Json result = metrics({{"a", kFilledPhongSphere}, {"b", "reference"}});
  ASSERT_TRUE(result.is_object());
  EXPECT_LE(result["maxError"].get<double>(), 2) << result.dump();
  EXPECT_EQ(result["fractionOver2"], 0) << result.dump();
  EXPECT_LT(result["meanError"].get<double>(), 0.5) << result.dump();
  // "reference" is a itself with "renderer": "reference".
  Json explicit_reference = kFilledPhongSphere;
  explicit_reference["renderer"] = "reference";
  EXPECT_EQ(metrics({{"a", kFilledPhongSphere}, {"b", explicit_reference}}), result);
}

TEST_F(HttpCompare, HeatmapIsABase64PngOfTheImageSize) {
  Json result = metrics({{"a", ambient_sphere(0.2)}, {"b", ambient_sphere(0.6)}, {"heatmap", true}});
  ASSERT_TRUE(result.contains("heatmap"));
  std::string text = result["heatmap"];
  static const std::string kAlphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<std::uint8_t> bytes;
  std::uint32_t bits = 0;
  int count = 0;
  for (char c : text) {
    if (c == '=') break;
    std::size_t value = kAlphabet.find(c);
    ASSERT_NE(value, std::string::npos) << c;
    bits = bits << 6 | static_cast<std::uint32_t>(value);
    if ((count += 6) >= 8) bytes.push_back(static_cast<std::uint8_t>(bits >> (count -= 8)));
  }
  DecodedImage heatmap = decode_image(bytes);
  EXPECT_EQ(heatmap.width, 48);
  EXPECT_EQ(heatmap.height, 40);
  int x = result["worstPixel"]["x"], y = result["worstPixel"]["y"];
  const float* hot = &heatmap.pixels[static_cast<std::size_t>(heatmap.channels) * (y * 48 + x)];
  const float* cold = &heatmap.pixels[0];  // a corner: background in both
  EXPECT_GT(hot[0] + hot[1], 1.5f);  // inferno's top is yellow
  EXPECT_LT(cold[0] + cold[1] + cold[2], 0.1f);
}

TEST_F(HttpCompare, SizeMismatchIs422WithAPointer) {
  Json b = ambient_sphere(0.2);
  b["width"] = 32;
  auto res = compare(Json{{"a", ambient_sphere(0.2)}, {"b", b}}.dump());
  Json body = expect_problem(res, 422, "size_mismatch");
  ASSERT_EQ(body["errors"].size(), 1u);
  EXPECT_EQ(body["errors"][0]["pointer"], "/b/width");
  EXPECT_NE(body["detail"].get<std::string>().find("48x40"), std::string::npos);
}

TEST_F(HttpCompare, InvalidScenesAndFieldsAre422WithPointersUnderAAndB) {
  auto res = compare(R"({"a": {"width": 0}, "b": {"objects": [{"shape": "blob"}]}, "heatmap": 1, "c": 2})");
  Json body = expect_problem(res, 422, "invalid_scene");
  std::vector<std::string> pointers;
  for (const auto& error : body["errors"]) pointers.push_back(error["pointer"]);
  for (const char* pointer : {"/a/width", "/b/objects/0/shape", "/heatmap", "/c"})
    EXPECT_NE(std::find(pointers.begin(), pointers.end(), pointer), pointers.end()) << pointer << " in " << body.dump();
  expect_problem(compare(R"({"a": {}})"), 422, "invalid_scene");
  expect_problem(compare(R"({"a": {}, "b": "gl"})"), 422, "invalid_scene");
  expect_problem(compare(R"([1, 2])"), 422, "invalid_scene");
}

TEST_F(HttpCompare, MalformedJsonIs400WithLineAndColumn) {
  Json body = expect_problem(compare("{\"a\": {},\n \"b\": }"), 400, "malformed_json");
  EXPECT_EQ(body["line"], 2);
  auto client = server_->client();
  expect_problem(client.Post("/v1/compare", "{}", "text/plain"), 415, "unsupported_media_type");
  expect_problem(client.Get("/v1/compare"), 405, "method_not_allowed");
}

// The pointers of a problem document's errors, checking that each error is
// exactly {pointer, code, message}, as a scene's are.
std::vector<std::string> error_pointers(const Json& body) {
  std::vector<std::string> pointers;
  for (const Json& error : body["errors"]) {
    EXPECT_EQ(error.size(), 3u) << error.dump();
    for (const char* key : {"pointer", "code", "message"})
      EXPECT_TRUE(error.contains(key) && error[key].is_string()) << error.dump();
    pointers.push_back(error.value("pointer", ""));
  }
  return pointers;
}

const Json* find_error(const Json& body, const std::string& pointer) {
  for (const Json& error : body["errors"])
    if (error["pointer"] == pointer) return &error;
  return nullptr;
}

TEST_F(HttpCompare, PointersAreEscapedPerRfc6901AndUnknownKeysSuggestTheField) {
  Json body = expect_problem(compare(R"({"a": {"x/y~z": 1}, "b": "reference", "m~n/o": 1, "heatmpa": true})"),
                             422, "invalid_scene");
  EXPECT_EQ(error_pointers(body), (std::vector<std::string>{"/a/x~1y~0z", "/m~0n~1o", "/heatmpa"})) << body.dump();
  for (const Json& error : body["errors"]) EXPECT_EQ(error["code"], "unknown_field");
  const Json* typo = find_error(body, "/heatmpa");
  ASSERT_TRUE(typo);
  EXPECT_NE((*typo)["message"].get<std::string>().find("did you mean \"heatmap\"?"), std::string::npos)
      << typo->dump();
}

TEST_F(HttpCompare, ProblemsUnderAAndBAreTheScenesOwn) {
  const Json scene = Json::parse(R"({"width": 0, "lights": [{"spotCutoff": 120}], "objects": [{"shape": "blob"}],
                                     "shinyness": 3})");
  auto client = server_->client();
  Json alone = expect_problem(client.Post("/v1/render", scene.dump(), "application/json"), 422, "invalid_scene");
  Json both = expect_problem(compare(Json{{"a", scene}, {"b", scene}}.dump()), 422, "invalid_scene");
  ASSERT_GE(alone["errors"].size(), 4u) << alone.dump();
  Json expected = Json::array();
  for (const char* side : {"/a", "/b"})
    for (Json error : alone["errors"]) {
      error["pointer"] = side + error["pointer"].get<std::string>();
      expected.push_back(error);
    }
  EXPECT_EQ(both["errors"], expected);
}

TEST_F(HttpCompare, EachMissingOrWrongMemberHasItsCode) {
  auto codes = [](const std::string& request) {
    Json body = expect_problem(compare(request), 422, "invalid_scene");
    std::map<std::string, std::string> by_pointer;
    for (const Json& error : body["errors"]) by_pointer[error["pointer"]] = error["code"];
    return by_pointer;
  };
  using Codes = std::map<std::string, std::string>;
  EXPECT_EQ(codes("{}"), (Codes{{"/a", "missing_field"}, {"/b", "missing_field"}}));
  EXPECT_EQ(codes(R"({"a": {}, "b": "gl"})"), (Codes{{"/b", "invalid_value"}}));
  EXPECT_EQ(codes(R"({"a": 5, "b": [1]})"), (Codes{{"/a", "wrong_type"}, {"/b", "wrong_type"}}));
  EXPECT_EQ(codes(R"({"a": {}, "b": "reference", "heatmap": 1})"), (Codes{{"/heatmap", "wrong_type"}}));
  EXPECT_EQ(codes("[1, 2]"), (Codes{{"", "wrong_type"}}));
}

TEST_F(HttpCompare, ProblemsAreCappedAtOneHundredAndOne) {
  Json a = Json::object(), b = Json::object();
  for (int i = 0; i < 150; ++i) a["unknown" + std::to_string(i)] = i, b["unknown" + std::to_string(i)] = i;
  Json body = expect_problem(compare(Json{{"a", a}, {"b", b}, {"c", 1}}.dump()), 422, "invalid_scene");
  ASSERT_EQ(body["errors"].size(), 101u);
  EXPECT_EQ(body["errors"][100]["code"], "too_many_problems");
  EXPECT_EQ(body["errors"][100]["pointer"], "");
}

TEST_F(HttpCompare, LongUserInputIsEchoedBounded) {
  const std::string long_text(20000, 'q');
  auto res = compare(Json{{"a", ambient_sphere(0.2)}, {"b", long_text}}.dump());
  Json body = expect_problem(res, 422, "invalid_scene");
  ASSERT_EQ(body["errors"].size(), 1u);
  EXPECT_EQ(body["errors"][0]["code"], "invalid_value");
  EXPECT_LT(res->body.size(), 2000u) << "the 20,000-character value is echoed whole";
}

TEST_F(HttpCompare, TheBodyIsReadByTheScenesTextParser) {
  // A key given twice, and a key longer than any field: refused as in a scene,
  // with the key cut in the answer.
  Json body = expect_problem(compare(R"({"a": {}, "b": "reference", "heatmap": true, "heatmap": false})"), 422,
                             "invalid_scene");
  ASSERT_FALSE(body["errors"].empty());
  EXPECT_EQ(body["errors"][0]["code"], "duplicate_key") << body.dump();
  EXPECT_EQ(body["errors"][0]["pointer"], "/heatmap");
  auto res = compare(Json{{"a", Json::object()}, {"b", "reference"}, {std::string(20000, 'k'), 1}}.dump());
  body = expect_problem(res, 422, "invalid_scene");
  ASSERT_FALSE(body["errors"].empty());
  EXPECT_EQ(body["errors"][0]["code"], "key_too_long") << body.dump();
  EXPECT_LT(res->body.size(), 4000u) << "the 20,000-byte key is echoed whole";
}

TEST_F(HttpCompare, FormatsMayDifferAndAreComparedAsFloats) {
  Json exr = ambient_sphere(0.2);
  exr["format"] = "exr";
  // An EXR holds the unrounded 0.2: the 8-bit PNG is 51/255, 0.2 x 255 = 51 exactly.
  Json result = metrics({{"a", ambient_sphere(0.2)}, {"b", exr}});
  EXPECT_LE(result["maxError"].get<double>(), 0.5) << result.dump();
  Json off = ambient_sphere(0.6);
  off["format"] = "png16";
  EXPECT_EQ(metrics({{"a", exr}, {"b", off}})["maxError"], 102);
}

}  // namespace
}  // namespace glint::test
