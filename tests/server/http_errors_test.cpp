// Every error status the service answers, provoked against the real server
// and checked field by field; the body limit for chunked bodies; 405 + Allow;
// static files that must not escape the web root.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "http_expect.h"
#include "tests/api/mutations.h"
#include "server_process.h"

namespace glint::test {
namespace {

namespace fs = std::filesystem;

constexpr int kMaxBody = 65536;

class HttpErrors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    web_root_ = new fs::path(fs::temp_directory_path() / ("glint-web-" + std::to_string(::getpid())));
    fs::create_directories(*web_root_ / "sub");
    std::ofstream(*web_root_ / "index.html") << "<!doctype html><title>glint</title>";
    std::ofstream(*web_root_ / "sub" / "app.js") << "console.log('glint');";
    std::ofstream(web_root_->string() + "-secret.txt") << "outside the root";
    fs::create_symlink(web_root_->string() + "-secret.txt", *web_root_ / "escape.txt");
    server_ = new ServerProcess({"--workers", "1", "--max-body", std::to_string(kMaxBody), "--web-root",
                                 web_root_->string(), "--log-format", "json"});
    ASSERT_GT(server_->port(), 0) << server_->stderr_text();
  }
  static void TearDownTestSuite() {
    delete server_;
    fs::remove_all(*web_root_);
    fs::remove(web_root_->string() + "-secret.txt");
    delete web_root_;
  }

  // Sends raw bytes and returns what comes back until the server closes or
  // (unless until_closed) one response has arrived.
  static std::string raw_exchange(const std::string& request, bool until_closed = false) {
    int sock = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(server_->port()));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    timeval timeout{10, 0};
    ::setsockopt(sock, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    std::string response;
    if (::connect(sock, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0) {
      ::send(sock, request.data(), request.size(), MSG_NOSIGNAL);
      char buffer[4096];
      for (ssize_t n; (n = ::recv(sock, buffer, sizeof buffer, 0)) > 0;) {
        response.append(buffer, static_cast<std::size_t>(n));
        if (until_closed) continue;
        std::size_t end = response.find("\r\n\r\n");
        if (end == std::string::npos) continue;
        std::size_t length_at = response.find("Content-Length: ");
        if (length_at != std::string::npos && length_at < end &&
            response.size() >= end + 4 + std::stoul(response.substr(length_at + 16)))
          break;
      }
    }
    ::close(sock);
    return response;
  }

  static int status_of(const std::string& raw) { return raw.size() > 12 ? std::stoi(raw.substr(9, 3)) : 0; }
  static nlohmann::json body_of(const std::string& raw) {
    std::size_t end = raw.find("\r\n\r\n");
    std::size_t length_at = raw.find("Content-Length: ");
    if (end == std::string::npos || length_at == std::string::npos) return nullptr;
    return nlohmann::json::parse(raw.substr(end + 4, std::stoul(raw.substr(length_at + 16))), nullptr, false);
  }

  static inline ServerProcess* server_ = nullptr;
  static inline fs::path* web_root_ = nullptr;
};

TEST_F(HttpErrors, HealthzIsAliveWithTimingAndRequestId) {
  auto client = server_->client();
  auto res = client.Get("/healthz");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(nlohmann::json::parse(res->body)["status"], "ok");
  EXPECT_EQ(res->get_header_value("X-Request-Id").size(), 16u);
  auto timing = parse_server_timing(res->get_header_value("Server-Timing"));
  for (const char* name : {"parse", "queue", "render", "readback", "encode", "total"}) EXPECT_TRUE(timing.count(name)) << name;
}

TEST_F(HttpErrors, ClientRequestIdIsEchoedAndUnsafeOnesReplaced) {
  auto client = server_->client();
  auto res = client.Get("/healthz", {{"X-Request-Id", "trace-42.a_b"}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->get_header_value("X-Request-Id"), "trace-42.a_b");
  res = client.Get("/healthz", {{"X-Request-Id", "bad id with spaces"}});
  ASSERT_TRUE(res);
  EXPECT_NE(res->get_header_value("X-Request-Id"), "bad id with spaces");
}

TEST_F(HttpErrors, MalformedJsonIs400WithLineAndColumn) {
  auto client = server_->client();
  nlohmann::json body = expect_problem(client.Post("/v1/render", "{\n  \"width\": 64,,\n}", "application/json"), 400,
                                       "malformed_json");
  ASSERT_TRUE(body.is_object());
  EXPECT_EQ(body["line"], 2);
  EXPECT_GT(body["column"].get<int>(), 1);
  ASSERT_EQ(body["errors"].size(), 1u);
  EXPECT_EQ(body["errors"][0]["pointer"], "");
  EXPECT_EQ(body["errors"][0]["code"], "malformed_json");
  EXPECT_EQ(body["instance"], "/v1/render");
}

// Both are malformed JSON (RFC 8259 8.1 and nlohmann's number overflow), said
// as such, and the problem body stays valid JSON around the bad bytes.
TEST_F(HttpErrors, InvalidUtf8AndHugeNumbersAreMalformedJsonNot500) {
  auto client = server_->client();
  auto res = client.Post("/v1/render", "{\"width\": \"\xff\xfe\"}", "application/json");
  nlohmann::json body = expect_problem(res, 400, "malformed_json");
  ASSERT_TRUE(body.is_object());
  EXPECT_NE(body["detail"].get<std::string>().find("UTF-8"), std::string::npos) << body["detail"];
  body = expect_problem(client.Post("/v1/render", "{\"width\": 1e400}", "application/json"), 400, "malformed_json");
  ASSERT_TRUE(body.is_object());
  EXPECT_NE(body["detail"].get<std::string>().find("1e400"), std::string::npos) << body["detail"];
}

TEST_F(HttpErrors, InvalidSceneIs422ListingEveryProblem) {
  auto client = server_->client();
  nlohmann::json body = expect_problem(
      client.Post("/v1/render", R"({"width": 0, "lights": [{"spotCutoff": 120}], "shinyness": 3})", "application/json"),
      422, "invalid_scene");
  ASSERT_TRUE(body.is_object());
  std::set<std::string> pointers;
  for (const auto& error : body["errors"]) {
    EXPECT_FALSE(error.value("code", "").empty());
    EXPECT_FALSE(error.value("message", "").empty());
    pointers.insert(error.value("pointer", ""));
  }
  EXPECT_TRUE(pointers.count("/width"));
  EXPECT_TRUE(pointers.count("/lights/0/spotCutoff"));
  EXPECT_TRUE(pointers.count("/shinyness"));
}

TEST_F(HttpErrors, ServerLimitsAreEnforcedBeforeRendering) {
  auto client = server_->client();
  nlohmann::json body = expect_problem(
      client.Post("/v1/render", R"({"width": 4096, "height": 4096, "samples": 64})", "application/json"), 422,
      "invalid_scene");
  ASSERT_TRUE(body.is_object());
  EXPECT_EQ(body["errors"][0]["pointer"], "/samples");
}

TEST_F(HttpErrors, WrongContentTypeIs415) {
  auto client = server_->client();
  auto res = client.Post("/v1/render", "{}", "text/plain");
  expect_problem(res, 415, "unsupported_media_type");
  EXPECT_EQ(res->get_header_value("Accept-Post"), "application/json");
  expect_problem(client.Post("/v1/render", "{}", "application/x-www-form-urlencoded"), 415, "unsupported_media_type");
  auto ok = client.Post("/v1/render", R"({"width": 8, "height": 8})", "application/json; charset=utf-8");
  ASSERT_TRUE(ok);
  EXPECT_NE(ok->status, 415);
}

TEST_F(HttpErrors, BodyOverTheLimitIs413WithoutReadingIt) {
  auto client = server_->client();
  auto res = client.Post("/v1/render", std::string(kMaxBody + 1, ' '), "application/json");
  nlohmann::json body = expect_problem(res, 413, "body_too_large");
  EXPECT_EQ(res->get_header_value("Connection"), "close");
}

TEST_F(HttpErrors, ChunkedBodyOverTheLimitIs413) {
  std::string request =
      "POST /v1/render HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
      "Transfer-Encoding: chunked\r\n\r\n";
  std::string chunk(16384, ' ');
  char size_line[16];
  std::snprintf(size_line, sizeof size_line, "%zx\r\n", chunk.size());
  for (int i = 0; i < 8; ++i) request += size_line + chunk + "\r\n";  // 128 KiB > 64 KiB
  request += "0\r\n\r\n";
  std::string raw = raw_exchange(request, true);
  EXPECT_EQ(status_of(raw), 413) << raw.substr(0, 300);
  EXPECT_NE(raw.find("Content-Type: application/problem+json"), std::string::npos);
  EXPECT_NE(raw.find("Connection: close"), std::string::npos);
  nlohmann::json body = body_of(raw);
  ASSERT_TRUE(body.is_object()) << raw;
  EXPECT_EQ(body.value("code", ""), "body_too_large");
  // The server closed the connection rather than reading the rest of the
  // body as further requests: one response only.
  std::size_t responses = 0;
  for (std::size_t at = raw.find("HTTP/1.1 "); at != std::string::npos; at = raw.find("HTTP/1.1 ", at + 1)) ++responses;
  EXPECT_EQ(responses, 1u) << raw;
}

TEST_F(HttpErrors, ChunkedBodyUnderTheLimitIsRead) {
  std::string scene = R"({"width": 0})";
  char size_line[16];
  std::snprintf(size_line, sizeof size_line, "%zx\r\n", scene.size());
  std::string raw = raw_exchange(
      "POST /v1/render HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
      "Transfer-Encoding: chunked\r\nConnection: close\r\n\r\n" +
      std::string(size_line) + scene + "\r\n0\r\n\r\n");
  EXPECT_EQ(status_of(raw), 422) << raw.substr(0, 300);
  EXPECT_EQ(body_of(raw)["errors"][0].value("pointer", ""), "/width");
}

TEST_F(HttpErrors, UnknownPathsAre404) {
  auto client = server_->client();
  expect_problem(client.Get("/v2/render"), 404, "not_found");
  expect_problem(client.Post("/v1/nothing", "{}", "application/json"), 404, "not_found");
  nlohmann::json body = expect_problem(client.Get("/v1/presets/no-such-preset"), 404, "unknown_preset");
  ASSERT_TRUE(body.is_object());
  EXPECT_NE(body["detail"].get<std::string>().find("sphere"), std::string::npos);  // lists the real ones
}

TEST_F(HttpErrors, WrongMethodIs405WithAllow) {
  auto client = server_->client();
  auto res = client.Delete("/v1/render");
  expect_problem(res, 405, "method_not_allowed");
  EXPECT_EQ(res->get_header_value("Allow"), "GET, HEAD, POST, OPTIONS");
  res = client.Put("/healthz", "x", "text/plain");
  expect_problem(res, 405, "method_not_allowed");
  EXPECT_EQ(res->get_header_value("Allow"), "GET, HEAD, OPTIONS");
  res = client.Post("/v1/presets/sphere", "{}", "application/json");
  expect_problem(res, 405, "method_not_allowed");
  res = client.Options("/v1/render");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 204);
  EXPECT_EQ(res->get_header_value("Allow"), "GET, HEAD, POST, OPTIONS");
}

TEST_F(HttpErrors, GetRenderWithoutSceneIs400) {
  auto client = server_->client();
  expect_problem(client.Get("/v1/render"), 400, "missing_scene");
}

TEST_F(HttpErrors, HttplibsOwnErrorsBecomeProblemJson) {
  auto client = server_->client();
  expect_problem(client.Get(("/v1/render?scene=" + std::string(10000, 'x')).c_str()), 414, "uri_too_long");
  std::string raw = raw_exchange("NOT A REQUEST LINE\r\n\r\n");
  EXPECT_EQ(status_of(raw), 400) << raw;
  EXPECT_NE(raw.find("application/problem+json"), std::string::npos) << raw;
  EXPECT_NE(raw.find("X-Request-Id: "), std::string::npos) << raw;
}

TEST_F(HttpErrors, ReadyzAnswersWhenWorkersAreUp) {
  ASSERT_TRUE(server_->wait_ready());
  auto client = server_->client();
  auto res = client.Get("/readyz");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(nlohmann::json::parse(res->body)["workersReady"], 1);
}

TEST_F(HttpErrors, StaticFilesStayInsideTheWebRoot) {
  auto client = server_->client();
  auto res = client.Get("/");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(res->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(res->body.find("<title>glint</title>"), std::string::npos);
  res = client.Get("/sub/app.js");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(res->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  expect_problem(client.Get("/escape.txt"), 404, "not_found");  // a symlink out of the root
  for (const char* attack : {"/../glint-secret.txt", "/sub/../../etc/passwd", "/%2e%2e/%2e%2e/etc/passwd",
                             "/sub/%2e%2e/%2e%2e/etc/passwd"}) {
    std::string raw = raw_exchange(std::string("GET ") + attack + " HTTP/1.1\r\nHost: x\r\nConnection: close\r\n\r\n");
    EXPECT_EQ(raw.find("root:"), std::string::npos) << attack;
    EXPECT_EQ(raw.find("outside the root"), std::string::npos) << attack;
    EXPECT_NE(status_of(raw), 200) << attack;
  }
}

TEST_F(HttpErrors, AccessLogHasOneJsonLinePerRequest) {
  auto client = server_->client();
  auto health = client.Get("/healthz", {{"X-Request-Id", "log-line-probe"}});
  ASSERT_TRUE(health);
  // An image is written from the cache's bytes, not the response's body: its size is logged all the same.
  auto image = client.Get("/v1/render?preset=sphere&width=24&height=16", {{"X-Request-Id", "log-line-image"}});
  ASSERT_TRUE(image);
  ASSERT_EQ(image->status, 200);
  ASSERT_GT(image->body.size(), 0u);
  const std::map<std::string, std::pair<std::string, std::size_t>> probes = {
      {"log-line-probe", {"/healthz", health->body.size()}}, {"log-line-image", {"/v1/render", image->body.size()}}};
  // The line is written after the response: wait (up to 5 s) until both are there, whole.
  std::string log;
  EXPECT_TRUE(eventually(
      [&] {
        log = server_->stderr_text();
        const std::size_t at = log.find("log-line-image");
        return log.find("log-line-probe") != std::string::npos && at != std::string::npos &&
               log.find('\n', at) != std::string::npos;
      },
      std::chrono::seconds(5)));
  std::istringstream lines(log);
  std::map<std::string, int> found;
  for (std::string line; std::getline(lines, line);) {
    nlohmann::json entry = nlohmann::json::parse(line, nullptr, false);
    if (!entry.is_object()) continue;
    const auto probe = probes.find(entry.value("requestId", ""));
    if (probe == probes.end()) continue;
    ++found[probe->first];
    EXPECT_EQ(entry["status"], 200);
    EXPECT_EQ(entry["path"], probe->second.first);
    EXPECT_EQ(entry["method"], "GET");
    EXPECT_EQ(entry["bytes"], probe->second.second) << probe->first;
    EXPECT_TRUE(entry["durationMs"].is_number());
  }
  EXPECT_EQ(found["log-line-probe"], 1);
  EXPECT_EQ(found["log-line-image"], 1);
}

TEST_F(HttpErrors, MetricsCountRequestsByRouteAndStatus) {
  auto client = server_->client();
  const std::string series = R"(glint_http_requests_total{route="/v1/render",method="DELETE",status="405"})";
  double before = metrics_value(client, series).value_or(0);
  ASSERT_TRUE(client.Delete("/v1/render"));
  EXPECT_EQ(metrics_value(client, series).value_or(0), before + 1);
  auto res = client.Get("/metrics");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->get_header_value("Content-Type"), "text/plain; version=0.0.4; charset=utf-8");
  for (const char* name : {"glint_parse_duration_seconds_bucket{le=\"+Inf\"}", "glint_queue_duration_seconds_count",
                           "glint_render_duration_seconds_sum", "glint_encode_duration_seconds_count",
                           "glint_render_queue_depth", "glint_cache_hits_total", "glint_cache_misses_total",
                           "glint_renders_in_flight", "glint_worker_restarts_total", "glint_http_requests_in_flight"})
    EXPECT_NE(res->body.find(name), std::string::npos) << name;
}

// Mutated scenes (tests/api/mutations.h) over HTTP, through the validator
// and the workers, a fifth of them also broken as bytes: every answer is an
// image or a problem (400, 413, 422),
// never a 5xx, and the server keeps serving. Small limits keep renders short.
TEST(HttpFuzz, MutatedScenesGetAnImageOrAProblemNever5xx) {
  ServerProcess server({"--workers", "2", "--max-pixels", "65536", "--max-triangles", "200000"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  auto client = server.client();
  const std::vector<nlohmann::json> bases = mutation_bases();
  std::map<int, int> statuses;
  for (std::uint32_t seed = 1; seed <= 300; ++seed) {
    Mutator mutator(seed);
    std::string body = small_mutated_scene(bases, seed, mutator).dump();
    if (seed % 5 == 0)  // and bytes: cut short, or a stray byte (invalid UTF-8 or a brace)
      body = seed % 10 ? body.substr(0, static_cast<std::size_t>(mutator.integer(0, static_cast<int>(body.size()) - 1)))
                       : body.insert(static_cast<std::size_t>(mutator.integer(0, static_cast<int>(body.size()))),
                                     1, seed % 20 ? '\xff' : '{');
    auto res = client.Post("/v1/render", body, "application/json");
    ASSERT_TRUE(res) << "seed " << seed << ": no answer: " << httplib::to_string(res.error());
    ++statuses[res->status];
    if (res->status == 200) {
      EXPECT_TRUE(res->get_header_value("Content-Type").rfind("image/", 0) == 0) << "seed " << seed;
    } else {
      EXPECT_TRUE(res->status == 400 || res->status == 413 || res->status == 422)
          << "seed " << seed << ": " << res->status << " " << res->body.substr(0, 300) << "\nfor " << body.substr(0, 300);
      EXPECT_EQ(res->get_header_value("Content-Type"), "application/problem+json") << "seed " << seed;
    }
  }
  std::string summary;
  for (const auto& [status, count] : statuses) summary += " " + std::to_string(status) + ": " + std::to_string(count);
  std::printf("[ fuzz     ] 300 mutated scenes over HTTP:%s\n", summary.c_str());
  EXPECT_GT(statuses[200], 50);  // images were made, not only problems (measured: 112, 53 and 135)
  EXPECT_GT(statuses[422], 100);
  EXPECT_GT(statuses[400], 30);  // the cut and broken bodies
  auto health = client.Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  EXPECT_EQ(metrics_value(client, "glint_worker_restarts_total").value_or(-1), 0);  // no worker died
}

TEST_F(HttpErrors, KeepAliveServesManyRequestsOnOneConnection) {
  auto client = server_->client();
  client.set_keep_alive(true);
  std::set<std::string> ids;
  for (int i = 0; i < 50; ++i) {
    auto res = client.Get("/healthz");
    ASSERT_TRUE(res) << i;
    EXPECT_EQ(res->status, 200);
    EXPECT_NE(res->get_header_value("Connection"), "close") << i;
    ids.insert(res->get_header_value("X-Request-Id"));
  }
  EXPECT_EQ(ids.size(), 50u);
}

}  // namespace
}  // namespace glint::test
