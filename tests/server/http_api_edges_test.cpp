// The API's edges as a student with curl meets them (issue 16 item 10):
// curl's default Content-Type named in the 415, GET /v1/render?preset= for
// <img> tags with size overrides, and the words of counted things.
#include <algorithm>
#include <cctype>

#include "http_expect.h"
#include "raw_client.h"
#include "server/text.h"
#include "server_process.h"

namespace glint::test {
namespace {

class HttpApiEdges : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    server_ = new ServerProcess({"--workers", "1"});
    ASSERT_GT(server_->port(), 0) << server_->stderr_text();
  }
  static void TearDownTestSuite() { delete server_; }
  static ServerProcess* server_;
};
ServerProcess* HttpApiEdges::server_ = nullptr;

TEST_F(HttpApiEdges, CurlsDefaultContentTypeIsNamedWithTheFlagThatFixesIt) {
  httplib::Client client = server_->client();
  nlohmann::json body = expect_problem(client.Post("/v1/render", "{}", "application/x-www-form-urlencoded"), 415,
                                       "unsupported_media_type");
  const std::string detail = body.value("detail", "");
  EXPECT_NE(detail.find("Content-Type: application/json"), std::string::npos) << detail;
  EXPECT_NE(detail.find("got Content-Type \"application/x-www-form-urlencoded\""), std::string::npos) << detail;
  EXPECT_NE(detail.find("-H 'Content-Type: application/json'"), std::string::npos) << detail;
  // Another wrong type is named, without the curl hint that would not apply.
  body = expect_problem(client.Post("/v1/render", "{}", "text/plain"), 415, "unsupported_media_type");
  EXPECT_NE(body.value("detail", "").find("got Content-Type \"text/plain\""), std::string::npos);
  EXPECT_EQ(body.value("detail", "").find("curl"), std::string::npos) << body.value("detail", "");
}

TEST_F(HttpApiEdges, APresetRendersByNameWithSizeOverrides) {
  httplib::Client client = server_->client();
  httplib::Result res = client.Get("/v1/render?preset=sphere&width=48&height=24");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  ASSERT_TRUE(is_png(res->body));
  EXPECT_EQ(png_size(res->body), std::make_pair(48u, 24u));
  // The same image as the preset's scene posted with the same sizes: one ETag.
  httplib::Result scene = client.Get("/v1/presets/sphere");
  ASSERT_TRUE(scene && scene->status == 200);
  nlohmann::json document = nlohmann::json::parse(scene->body);
  document["width"] = 48;
  document["height"] = 24;
  httplib::Result posted = client.Post("/v1/render", document.dump(), "application/json");
  ASSERT_TRUE(posted && posted->status == 200);
  EXPECT_EQ(posted->get_header_value("ETag"), res->get_header_value("ETag"));
}

TEST_F(HttpApiEdges, SizeOverridesAreValidatedLikeTheScenesOwnFields) {
  httplib::Client client = server_->client();
  nlohmann::json body = expect_problem(client.Get("/v1/render?preset=sphere&width=wide"), 422, "invalid_scene");
  ASSERT_TRUE(body.is_object());
  ASSERT_FALSE(body["errors"].empty());
  EXPECT_EQ(body["errors"][0].value("pointer", ""), "/width");
  body = expect_problem(client.Get("/v1/render?preset=sphere&height=0"), 422, "invalid_scene");
  ASSERT_TRUE(body.is_object());
  EXPECT_EQ(body["errors"][0].value("pointer", ""), "/height");
}

TEST_F(HttpApiEdges, AnUnknownPresetOrAmbiguousQueryIsAProblem) {
  httplib::Client client = server_->client();
  nlohmann::json body = expect_problem(client.Get("/v1/render?preset=teapott"), 404, "unknown_preset");
  EXPECT_NE(body.value("detail", "").find("teddy-bear"), std::string::npos) << "the presets are listed";
  expect_problem(client.Get("/v1/render?preset=sphere&scene=%7B%7D"), 400, "conflicting_parameters");
  expect_problem(client.Get("/v1/render"), 400, "missing_scene");
}

// The head as written, lower-cased: header names are case-insensitive.
std::string lower_head(const std::string& response) {
  std::string head = response.substr(0, response.find("\r\n\r\n") + 4);
  std::transform(head.begin(), head.end(), head.begin(), [](unsigned char c) { return std::tolower(c); });
  return head;
}

// RFC 9110 §8.6: a 304 may carry Content-Length only if it equals the 200's
// (a client may take it for the image's length): glint sends none. Read from
// the raw bytes, POST and GET alike, and the keep-alive connection goes on.
TEST_F(HttpApiEdges, A304CarriesNoContentLength) {
  httplib::Client client = server_->client();
  const std::string scene = R"({"width": 8, "height": 8})";
  httplib::Result first = client.Post("/v1/render", scene, "application/json");
  ASSERT_TRUE(first && first->status == 200);
  const std::string etag = first->get_header_value("ETag");
  ASSERT_FALSE(etag.empty());
  EXPECT_TRUE(first->has_header("Content-Length")) << "the 200 has one";

  Raw raw(server_->port());
  ASSERT_TRUE(raw.connected());
  raw.send("POST /v1/render HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
           "If-None-Match: " + etag + "\r\nContent-Length: " + std::to_string(scene.size()) +
           "\r\n\r\n" + scene);
  std::string response = raw.response();
  ASSERT_EQ(status_of(response), 304) << response;
  EXPECT_EQ(lower_head(response).find("content-length"), std::string::npos) << response;
  EXPECT_EQ(header_of(response, "ETag"), etag);
  EXPECT_EQ(body_of(response), "");

  const std::string get = "/v1/render?preset=sphere&width=8&height=8";
  httplib::Result by_get = client.Get(get);
  ASSERT_TRUE(by_get && by_get->status == 200);
  raw.send("GET " + get + " HTTP/1.1\r\nHost: 127.0.0.1\r\nIf-None-Match: " +
           by_get->get_header_value("ETag") + "\r\n\r\n");
  response = raw.response();
  ASSERT_EQ(status_of(response), 304) << response;
  EXPECT_EQ(lower_head(response).find("content-length"), std::string::npos) << response;

  raw.send("GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");  // the same connection
  EXPECT_EQ(status_of(raw.response()), 200);
}

TEST(Wording, CountsAreSingularForOne) {
  EXPECT_EQ(counted(1, "render worker"), "1 render worker");
  EXPECT_EQ(counted(0, "render worker"), "0 render workers");
  EXPECT_EQ(counted(2, "step"), "2 steps");
}

}  // namespace
}  // namespace glint::test
