// Hostile clients against the real `glint serve` on loopback (issue 11, the
// HTTP layer): slow clients that hold no thread, bounded heads, deadlines per
// head and body, no body read to EOF, no compressed body inflated, no
// multi-part range assembled, a connection cap, a shutdown that answers every
// connection it accepted, and the browser-facing headers (nosniff, CSP,
// CORS). Raw sockets where a well-behaved client could not send the request.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <future>
#include <thread>

#include <gtest/gtest.h>

#include "server/http_server.h"
#include "tests/server/http_expect.h"
#include "tests/server/raw_client.h"
#include "tests/server/server_process.h"

namespace glint::test {
namespace {

using namespace std::chrono_literals;

// Resident memory of a process, from /proc.
std::int64_t rss_bytes(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);)
    if (line.rfind("VmRSS:", 0) == 0) return std::stoll(line.substr(6)) * 1024;
  return -1;
}

// `bytes` zero bytes, gzip-compressed (about 1000:1), by cpp-httplib's own compressor.
std::string gzip_of_zeros(std::size_t bytes) {
  httplib::detail::gzip_compressor compressor;
  std::string zeros(1 << 20, '\0'), out;
  for (std::size_t done = 0; done < bytes; done += zeros.size())
    compressor.compress(zeros.data(), zeros.size(), done + zeros.size() >= bytes, [&](const char* data, std::size_t size) {
      out.append(data, size);
      return true;
    });
  return out;
}

const std::string kScene = R"({"width": 96, "height": 64, "objects": [{"shape": "cube"}]})";

// One server for the tests that need no special flags.
class HttpHostile : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    server_ = new ServerProcess({"--workers", "1", "--http-threads", "4", "--max-head-bytes", "4096",
                                 "--max-headers", "20", "--head-timeout-ms", "1500", "--body-timeout-ms", "1500",
                                 "--max-body", "65536"});
    ASSERT_TRUE(server_->wait_ready()) << server_->stderr_text();
  }
  static void TearDownTestSuite() { delete server_; }
  static ServerProcess* server_;
};
ServerProcess* HttpHostile::server_ = nullptr;

TEST(HttpSlowClients, HoldNoThreadAndHealthzAnswers) {
  // 300 clients, each sending its head a byte every 200 ms, against 4 HTTP
  // threads: with a thread per connection none would be left for /healthz.
  ServerProcess server({"--workers", "1", "--http-threads", "4"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  constexpr int kSlow = 300;
  const std::string head = "GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Slow: ";
  std::vector<std::unique_ptr<Raw>> slow;
  for (int i = 0; i < kSlow; ++i) {
    slow.push_back(std::make_unique<Raw>(server.port()));
    ASSERT_TRUE(slow.back()->connected());
  }
  auto client = server.client();
  std::optional<double> open;
  for (std::size_t byte = 0; byte < 8; ++byte) {
    for (auto& raw : slow) raw->send(head.substr(byte, 1));
    auto res = client.Get("/healthz");
    ASSERT_TRUE(res) << httplib::to_string(res.error());
    EXPECT_EQ(res->status, 200);
    if (byte == 4) open = metrics_value(client, "glint_http_connections_open");
    std::this_thread::sleep_for(200ms);
  }
  ASSERT_TRUE(open);
  EXPECT_GE(*open, kSlow) << "the slow clients were all connected at once";
}

TEST_F(HttpHostile, HeadOverTheLimitIs431) {
  Raw raw(server_->port());
  raw.send("GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\nX-Big: " + std::string(5000, 'a') + "\r\n\r\n");
  std::string response = raw.response();
  EXPECT_EQ(status_of(response), 431) << response;
  EXPECT_EQ(code_of(response), "header_too_large");
  EXPECT_NE(body_of(response).find("4096"), std::string::npos) << "names the limit: " << response;
  EXPECT_EQ(header_of(response, "Content-Type"), "application/problem+json");
  EXPECT_EQ(header_of(response, "Connection"), "close");
  EXPECT_FALSE(header_of(response, "X-Request-Id").empty());
}

TEST_F(HttpHostile, TooManyHeadersIs431) {
  std::string request = "GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n";
  for (int i = 0; i < 19; ++i) request += "X-H" + std::to_string(i) + ": 1\r\n";  // 20 fields: the limit
  Raw within(server_->port());
  within.send(request + "\r\n");
  EXPECT_EQ(status_of(within.response()), 200);

  Raw over(server_->port());
  over.send(request + "X-One-Too-Many: 1\r\n\r\n");
  std::string response = over.response();
  EXPECT_EQ(status_of(response), 431) << response;
  EXPECT_NE(body_of(response).find("more than 20 header fields"), std::string::npos) << response;
}

TEST_F(HttpHostile, GarbageOrUnterminatedRequestLineIs400) {
  Raw garbage(server_->port());
  garbage.send("GET\x01/ HTTP/1.1\r\n\r\n");
  std::string response = garbage.response();
  EXPECT_EQ(status_of(response), 400) << response;
  EXPECT_EQ(code_of(response), "bad_request");

  Raw cut(server_->port());
  cut.send("GET /healthz HTTP/1.1");  // then only our side closes
  cut.shut_write();
  response = cut.response();
  EXPECT_EQ(status_of(response), 400) << response;
  EXPECT_NE(body_of(response).find("blank line"), std::string::npos) << response;
}

TEST_F(HttpHostile, HeadAndBodyDeadlinesAre408) {
  Raw head(server_->port());
  head.send("GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n");  // and nothing more
  std::string response = head.response();
  EXPECT_EQ(status_of(response), 408) << response;
  EXPECT_EQ(code_of(response), "request_timeout");
  EXPECT_NE(body_of(response).find("head-timeout-ms"), std::string::npos) << response;

  Raw body(server_->port());
  body.send("POST /v1/render HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
            "Content-Length: 100\r\n\r\n{\"width\"");
  response = body.response();
  EXPECT_EQ(status_of(response), 408) << response;
  EXPECT_NE(body_of(response).find("body-timeout-ms"), std::string::npos) << response;
}

TEST_F(HttpHostile, CompressedBodyIs415AndNeverInflated) {
  std::string bomb = gzip_of_zeros(256u << 20);  // 256 MiB of zeros in ~250 KiB
  ASSERT_LT(bomb.size(), 1u << 20);
  std::int64_t before = rss_bytes(server_->pid());
  for (const std::string& framing : {"Content-Length: " + std::to_string(bomb.size()), std::string("Transfer-Encoding: chunked")}) {
    Raw raw(server_->port());
    std::string body = framing[0] == 'C' ? bomb : "40000\r\n" + bomb.substr(0, 0x40000) + "\r\n0\r\n\r\n";
    raw.send("POST /v1/nothing HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Encoding: gzip\r\n" + framing + "\r\n\r\n");
    raw.send(body);
    std::string response = raw.response();
    EXPECT_EQ(status_of(response), 415) << response;
    EXPECT_EQ(code_of(response), "unsupported_content_encoding");
    EXPECT_NE(body_of(response).find("Content-Encoding"), std::string::npos) << response;
  }
  std::int64_t after = rss_bytes(server_->pid());
  ASSERT_GT(before, 0);
  EXPECT_LT(after - before, 32 << 20) << "the server grew from " << before << " to " << after << " bytes";
}

TEST_F(HttpHostile, BodyWithoutLengthIsNoBody) {
  // Neither Content-Length nor Transfer-Encoding: no body (RFC 9112 §6.3),
  // answered without waiting for the client to close.
  Raw raw(server_->port());
  raw.send("POST /v1/nothing HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  std::string response = raw.response();
  EXPECT_EQ(status_of(response), 404) << response;
  raw.send("DELETE /v1/render HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");  // the same connection
  EXPECT_EQ(status_of(raw.response()), 405);
}

TEST_F(HttpHostile, AmbiguousFramingIs400) {
  Raw both(server_->port());
  both.send("POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Length: 5\r\nTransfer-Encoding: chunked\r\n\r\n");
  EXPECT_EQ(status_of(both.response()), 400);
  Raw twice(server_->port());
  twice.send("POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Length: 5\r\nContent-Length: 6\r\n\r\n");
  EXPECT_EQ(status_of(twice.response()), 400);
  Raw other(server_->port());
  other.send("POST /v1/render HTTP/1.1\r\nHost: x\r\nTransfer-Encoding: gzip\r\n\r\n");
  std::string response = other.response();
  EXPECT_EQ(status_of(response), 501) << response;
  EXPECT_EQ(code_of(response), "unsupported_transfer_encoding");
}

TEST_F(HttpHostile, MultiRangeGetsTheWholeImageOneRangeItsPart) {
  auto client = server_->client();
  std::string path = "/v1/render?scene=" + url_encode(kScene);
  auto whole = client.Get(path.c_str());
  ASSERT_TRUE(whole);
  ASSERT_EQ(whole->status, 200);
  ASSERT_TRUE(is_png(whole->body));

  std::string ranges = "bytes=0-";
  for (int i = 0; i < 63; ++i) ranges += ",0-";
  auto many = client.Get(path.c_str(), {{"Range", ranges}});
  ASSERT_TRUE(many);
  EXPECT_EQ(many->status, 200);
  EXPECT_EQ(many->body, whole->body) << "one copy of the image, not 64 parts";

  auto part = client.Get(path.c_str(), {{"Range", "bytes=0-99"}});
  ASSERT_TRUE(part);
  EXPECT_EQ(part->status, 206);
  EXPECT_EQ(part->body, whole->body.substr(0, 100));
  EXPECT_EQ(part->get_header_value("Content-Range"), "bytes 0-99/" + std::to_string(whole->body.size()));
}

TEST_F(HttpHostile, ExpectContinueIsAnsweredOnce) {
  std::string scene = R"({"width": 0})";
  Raw raw(server_->port());
  raw.send("POST /v1/render HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\nContent-Length: " +
           std::to_string(scene.size()) + "\r\nExpect: 100-continue\r\n\r\n");
  // The 100 comes before the body is sent.
  char first[25] = {};
  ASSERT_EQ(::recv(raw.fd(), first, sizeof first, MSG_WAITALL), 25);
  EXPECT_EQ(std::string(first, 25), "HTTP/1.1 100 Continue\r\n\r\n");
  raw.send(scene);
  std::string response = raw.response();
  EXPECT_EQ(status_of(response), 422) << response;
  EXPECT_TRUE(raw.interim.empty()) << "a second 100: " << raw.interim.front();
}

TEST_F(HttpHostile, PipelinedRequestsAreAnsweredInOrder) {
  Raw raw(server_->port());
  raw.send("GET /healthz HTTP/1.1\r\nHost: x\r\n\r\nGET /v1/nothing HTTP/1.1\r\nHost: x\r\n\r\n"
           "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(status_of(raw.response()), 200);
  EXPECT_EQ(status_of(raw.response()), 404);
  EXPECT_EQ(status_of(raw.response()), 200);
}

// After a keep-alive response the HTTP thread waits a moment for the next
// request and serves it itself when it is whole (its head, and its body if
// it has one); everything else goes back to the reactor with the bytes
// already read. Each request below is sent the moment the previous response
// is in, so that the thread is the one that reads it.
TEST_F(HttpHostile, TheNextRequestIsServedWhateverShapeItArrivesIn) {
  Raw raw(server_->port());
  const std::string get = "GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n";
  const std::string post = "POST /v1/render HTTP/1.1\r\nHost: x\r\nContent-Type: application/json\r\nContent-Length: " +
                           std::to_string(kScene.size()) + "\r\n\r\n";
  raw.send(get);
  ASSERT_EQ(status_of(raw.response()), 200);
  raw.send(get);  // whole: the thread's
  EXPECT_EQ(status_of(raw.response()), 200);
  raw.send(post + kScene);  // head and body whole: the thread's
  std::string rendered = raw.response();
  EXPECT_EQ(status_of(rendered), 200) << rendered;
  EXPECT_EQ(header_of(rendered, "Content-Type"), "image/png");
  raw.send(post);  // the body after a pause: the reactor's
  std::this_thread::sleep_for(50ms);
  raw.send(kScene);
  EXPECT_EQ(status_of(raw.response()), 200);
  raw.send(get.substr(0, 10));  // a head in two parts
  std::this_thread::sleep_for(50ms);
  raw.send(get.substr(10));
  EXPECT_EQ(status_of(raw.response()), 200);
  raw.send(get + get.substr(0, 7));  // one whole, and the next begun
  EXPECT_EQ(status_of(raw.response()), 200);
  std::this_thread::sleep_for(50ms);
  raw.send(get.substr(7));
  EXPECT_EQ(status_of(raw.response()), 200);
  raw.send("GET /v1/nothing HTTP/1.1\r\nHost: x\r\n\r\n");
  EXPECT_EQ(status_of(raw.response()), 404);
  raw.send("GET /healthz HTTP/1.1\r\nHost: x\r\nX-Big: " + std::string(5000, 'a') + "\r\n\r\n");  // over 4096
  EXPECT_EQ(status_of(raw.response()), 431);
  EXPECT_EQ(raw.response(), "") << "a refusal closes the connection";
}

TEST_F(HttpHostile, AHeadBegunRightAfterAResponseHasTheHeadDeadline) {
  Raw raw(server_->port());
  raw.send("GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n");
  ASSERT_EQ(status_of(raw.response()), 200);
  raw.send("GET /healthz HTTP/1.1\r\n");  // and nothing more
  std::string response = raw.response();
  EXPECT_EQ(status_of(response), 408) << response;
  EXPECT_NE(body_of(response).find("head-timeout-ms"), std::string::npos) << response;
}

TEST_F(HttpHostile, NosniffOnEveryResponse) {
  auto client = server_->client();
  for (const char* path : {"/healthz", "/v1/presets", "/metrics", "/v1/nothing", "/openapi.json"}) {
    auto res = client.Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->get_header_value("X-Content-Type-Options"), "nosniff") << path;
  }
  auto render = client.Post("/v1/render", kScene, "application/json");
  ASSERT_TRUE(render);
  EXPECT_EQ(render->get_header_value("X-Content-Type-Options"), "nosniff");
}

TEST_F(HttpHostile, RefusalsAreCounted) {
  auto client = server_->client();
  double before = metrics_value(client, "glint_http_refused_total{reason=\"header_too_large\"}").value_or(0);
  Raw raw(server_->port());
  raw.send("GET / HTTP/1.1\r\nX: " + std::string(8000, 'b') + "\r\n\r\n");
  EXPECT_EQ(status_of(raw.response()), 431);
  EXPECT_EQ(metrics_value(client, "glint_http_refused_total{reason=\"header_too_large\"}").value_or(0), before + 1);
}

TEST(HttpBrowser, ThePageHasAPolicyAndCorsIsOffByDefault) {
  ServerProcess server({"--workers", "1"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  auto client = server.client();
  auto page = client.Get("/");
  ASSERT_TRUE(page);
  ASSERT_EQ(page->status, 200);
  std::string policy = page->get_header_value("Content-Security-Policy");
  EXPECT_NE(policy.find("default-src 'self'"), std::string::npos) << policy;
  EXPECT_NE(policy.find("script-src 'self'"), std::string::npos) << policy;
  EXPECT_NE(policy.find("img-src 'self' blob: data:"), std::string::npos) << policy;  // the rendered image is a blob:
  EXPECT_EQ(policy.find("unsafe"), std::string::npos) << policy;
  EXPECT_EQ(page->get_header_value("X-Content-Type-Options"), "nosniff");

  auto cross = client.Get("/healthz", {{"Origin", "http://elsewhere.example"}});
  ASSERT_TRUE(cross);
  EXPECT_FALSE(cross->has_header("Access-Control-Allow-Origin"));
  auto preflight = client.Options("/v1/render", {{"Origin", "http://elsewhere.example"},
                                                 {"Access-Control-Request-Method", "POST"}});
  ASSERT_TRUE(preflight);
  EXPECT_FALSE(preflight->has_header("Access-Control-Allow-Origin"));
  EXPECT_FALSE(preflight->has_header("Access-Control-Allow-Methods"));
}

TEST(HttpBrowser, CorsForExactlyTheOriginsNamed) {
  ServerProcess server({"--workers", "1", "--allow-origin", "http://a.example", "--allow-origin", "https://b.example:8443"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  auto client = server.client();
  for (const char* origin : {"http://a.example", "https://b.example:8443"}) {
    auto res = client.Get("/healthz", {{"Origin", origin}});
    ASSERT_TRUE(res);
    EXPECT_EQ(res->get_header_value("Access-Control-Allow-Origin"), origin);
    EXPECT_NE(res->get_header_value("Vary").find("Origin"), std::string::npos);
    EXPECT_NE(res->get_header_value("Access-Control-Expose-Headers").find("X-Request-Id"), std::string::npos);
  }
  auto other = client.Get("/healthz", {{"Origin", "http://a.example.evil"}});
  ASSERT_TRUE(other);
  EXPECT_FALSE(other->has_header("Access-Control-Allow-Origin"));
  EXPECT_NE(other->get_header_value("Vary").find("Origin"), std::string::npos);

  auto preflight = client.Options("/v1/render", {{"Origin", "http://a.example"},
                                                 {"Access-Control-Request-Method", "POST"},
                                                 {"Access-Control-Request-Headers", "content-type"}});
  ASSERT_TRUE(preflight);
  EXPECT_EQ(preflight->status, 204);
  EXPECT_EQ(preflight->get_header_value("Access-Control-Allow-Origin"), "http://a.example");
  EXPECT_NE(preflight->get_header_value("Access-Control-Allow-Methods").find("POST"), std::string::npos);
  EXPECT_NE(preflight->get_header_value("Access-Control-Allow-Headers").find("Content-Type"), std::string::npos);
}

TEST(HttpLimits, BodiesInFlightAreBoundedInSum) {
  // --max-body 1000, --max-body-in-flight 2000: two bodies being sent hold
  // the budget; a third is 503 too_busy at once (unread), a chunked one too
  // (it counts as --max-body); requests without a body are served; once one
  // body is answered its bytes are free again.
  ServerProcess server({"--workers", "1", "--max-body", "1000", "--max-body-in-flight", "2000"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  const std::string head = "POST /v1/render HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n";
  std::string body = R"({"width": 8, "height": 8})";
  body.resize(1000, ' ');
  Raw first(server.port()), second(server.port());
  ASSERT_TRUE(first.send(head + "Content-Length: 1000\r\n\r\n" + body.substr(0, 10)));
  ASSERT_TRUE(second.send(head + "Content-Length: 1000\r\n\r\n" + body.substr(0, 10)));
  auto client = server.client();
  ASSERT_TRUE(eventually([&] {
    Raw third(server.port());
    third.send(head + "Content-Length: 1000\r\n\r\n" + body);
    std::string response = third.response();
    if (status_of(response) != 503) return false;  // until both heads are read
    EXPECT_EQ(code_of(response), "too_busy") << response;
    EXPECT_NE(body_of(response).find("2000 bytes"), std::string::npos) << response;
    EXPECT_NE(body_of(response).find("--max-body-in-flight"), std::string::npos) << response;
    EXPECT_EQ(header_of(response, "Retry-After"), "1");
    return true;
  }, 20s));
  Raw chunked(server.port());
  chunked.send(head + "Transfer-Encoding: chunked\r\n\r\n5\r\n{\"a\":\r\n");
  EXPECT_EQ(code_of(chunked.response()), "too_busy");
  // A body sent the moment a keep-alive response is in is read by the HTTP
  // thread that answered (HttpServer::follow_up), from the same budget.
  Raw keeper(server.port());
  keeper.send("GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n");
  ASSERT_EQ(status_of(keeper.response()), 200);
  keeper.send(head + "Content-Length: 1000\r\n\r\n" + body);
  EXPECT_EQ(code_of(keeper.response()), "too_busy") << "a follow-up must not pass the budget";
  auto health = client.Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200) << "a request without a body needs none of the budget";

  ASSERT_TRUE(first.send(body.substr(10)));
  EXPECT_EQ(status_of(first.response()), 200);
  // The first's bytes are given back once its connection is back with the
  // reactor, just after the response: a fourth body then fits.
  EXPECT_TRUE(eventually([&] {
    Raw fourth(server.port());
    fourth.send(head + "Content-Length: 1000\r\n\r\n" + body);
    return status_of(fourth.response()) == 200;
  }, 20s)) << "the first body's bytes were given back";
  EXPECT_GE(metrics_value(client, "glint_http_refused_total{reason=\"too_busy\"}").value_or(0), 2);
}

TEST(HttpLimits, ModelUploadsHaveABudgetOfTheirOwn) {
  // A model upload is hashed and passed to a worker, never parsed here: it
  // is held against twice the largest model body read (2 x 3000 here), not
  // --max-body-in-flight, so two uploads being sent leave a third 503 while
  // JSON bodies still pass, and a file larger than the JSON budget is taken.
  ServerProcess server({"--workers", "1", "--max-body", "1000", "--max-body-in-flight", "1000", "--max-model-bytes",
                        "3000", "--model-dir", ::testing::TempDir() + "glint-model-budget"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  const std::string upload = "POST /v1/models?format=obj HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: model/obj\r\n";
  auto first = std::make_unique<Raw>(server.port()), second = std::make_unique<Raw>(server.port());
  ASSERT_TRUE(first->send(upload + "Content-Length: 3000\r\n\r\nv 0 0 0\n"));
  ASSERT_TRUE(second->send(upload + "Content-Length: 3000\r\n\r\nv 0 0 0\n"));
  ASSERT_TRUE(eventually([&] {
    Raw third(server.port());
    third.send(upload + "Content-Length: 10\r\n\r\nv 0 0 0\n\n\n");
    std::string response = third.response();
    if (status_of(response) != 503) return false;  // until both heads are read
    EXPECT_EQ(code_of(response), "too_busy") << response;
    EXPECT_NE(body_of(response).find("model uploads of 6000 bytes"), std::string::npos) << response;
    EXPECT_NE(body_of(response).find("--max-model-bytes"), std::string::npos) << response;
    return true;
  }, 20s));
  Raw json(server.port());
  json.send("POST /v1/render HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: application/json\r\n"
            "Content-Length: 25\r\n\r\n{\"width\": 8, \"height\": 8}");
  EXPECT_EQ(status_of(json.response()), 200) << "JSON bodies have their own budget";

  first.reset();  // the two uploads end unfinished: their bytes are given back
  second.reset();
  std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  obj.resize(2500, '\n');  // over the JSON budget, within the model limit
  EXPECT_TRUE(eventually([&] {
    Raw large(server.port());
    large.send(upload + "Content-Length: 2500\r\n\r\n" + obj);
    const int status = status_of(large.response());
    return status == 201 || status == 200;
  }, 20s));
}

TEST(HttpKeepAlive, ReusableAtTheAdvertisedTimeoutThenClosedWithAFin) {
  // A client that reuses an idle connection exactly when the Keep-Alive
  // header says it may must not meet the server's close (that is the
  // ECONNRESET a browser test once got): the header advertises a second
  // under --keep-alive-ms, and the close is a FIN, never a reset.
  EXPECT_EQ(advertised_keep_alive_s(5000), 4);
  EXPECT_EQ(advertised_keep_alive_s(3000), 2);
  EXPECT_EQ(advertised_keep_alive_s(1500), 1);
  EXPECT_EQ(advertised_keep_alive_s(1), 1);
  ServerProcess server({"--workers", "1", "--keep-alive-ms", "3000"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  Raw raw(server.port());
  const std::string request = "GET /healthz HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
  raw.send(request);
  std::string first = raw.response();
  ASSERT_EQ(status_of(first), 200) << first;
  EXPECT_EQ(header_of(first, "Keep-Alive").rfind("timeout=2", 0), 0u) << first;
  std::this_thread::sleep_for(2s);  // the advertised idle time; the server keeps it 3 s
  ASSERT_TRUE(raw.send(request));
  std::string second = raw.response();
  EXPECT_EQ(status_of(second), 200) << "reused at the advertised timeout: " << second;
  // Then left idle past 3 s: the server closes with a FIN (recv sees the end).
  EXPECT_EQ(raw.response(), "");
  EXPECT_FALSE(raw.reset()) << "an idle close must not reset the connection";
}

TEST(HttpLimits, PastTheConnectionCapIs503AndServingGoesOn) {
  ServerProcess server({"--workers", "1", "--max-connections", "8"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  std::vector<std::unique_ptr<Raw>> held;
  for (int i = 0; i < 8; ++i) held.push_back(std::make_unique<Raw>(server.port()));
  auto client = server.client();
  // Once all 8 are open (accepted in order), the next one is answered and closed.
  ASSERT_TRUE(eventually([&] {
    Raw probe(server.port());
    probe.send("GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n");
    std::string response = probe.response();
    if (status_of(response) != 503) return false;
    EXPECT_EQ(code_of(response), "too_many_connections");
    EXPECT_NE(body_of(response).find("8 connections"), std::string::npos) << response;
    EXPECT_EQ(header_of(response, "Retry-After"), "1");
    EXPECT_EQ(header_of(response, "Connection"), "close");
    return true;
  }, 20s));
  held.clear();  // the 8 close: the server serves again
  EXPECT_TRUE(eventually([&] {
    auto res = client.Get("/healthz");
    return res && res->status == 200;
  }, 20s));
  EXPECT_GE(metrics_value(client, "glint_http_refused_total{reason=\"too_many_connections\"}").value_or(0), 1);
}

TEST(HttpLimits, SigtermAnswersEveryConnectionItAccepted) {
  ServerProcess server({"--workers", "1", "--cache-bytes", "0"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  auto client = server.client();
  // Renders in flight: served to the end.
  std::vector<std::future<httplib::Result>> renders;
  for (int i = 0; i < 2; ++i)
    renders.push_back(std::async(std::launch::async, [&server, i] {
      auto mine = server.client();
      return mine.Post("/v1/render",
                       R"({"width": 384, "height": 384, "samples": 4, "background": )" + std::to_string(i / 10.0) +
                           R"(, "objects": [{"shape": "teapot"}]})",
                       "application/json");
    }));
  // Connections with half a head, and connections with nothing sent yet.
  std::vector<std::unique_ptr<Raw>> partial, silent, queued;
  for (int i = 0; i < 3; ++i) {
    partial.push_back(std::make_unique<Raw>(server.port(), 60));
    partial.back()->send("GET /healthz HTTP/1.1\r\nHo");
    silent.push_back(std::make_unique<Raw>(server.port(), 60));
  }
  ASSERT_TRUE(eventually([&] {
    return metrics_value(client, "glint_http_requests_in_flight").value_or(0) >= 3 &&
           metrics_value(client, "glint_http_connections_open").value_or(0) >= 9;
  }, 20s));
  // Connections the kernel queues while the server is stopped: complete
  // requests in its backlog, not yet accepted when SIGTERM arrives.
  ::kill(server.pid(), SIGSTOP);
  for (int i = 0; i < 10; ++i) {
    queued.push_back(std::make_unique<Raw>(server.port(), 60));
    EXPECT_TRUE(queued.back()->connected());
    queued.back()->send("GET /healthz HTTP/1.1\r\nHost: x\r\n\r\n");
  }
  ::kill(server.pid(), SIGTERM);
  ::kill(server.pid(), SIGCONT);
  for (auto& raw : queued) {
    std::string response = raw->response();
    int status = status_of(response);
    EXPECT_TRUE(status == 200 || (status == 503 && code_of(response) == "shutting_down")) << response;
  }
  for (auto* group : {&partial, &silent})
    for (auto& raw : *group) {
      std::string response = raw->response();
      EXPECT_EQ(status_of(response), 503) << response;
      EXPECT_EQ(code_of(response), "shutting_down");
    }
  for (auto& render : renders) {
    httplib::Result res = render.get();
    ASSERT_TRUE(res) << httplib::to_string(res.error());
    EXPECT_EQ(res->status, 200) << res->body;
    EXPECT_TRUE(is_png(res->body));
  }
  std::optional<int> status = server.stop(SIGTERM, 60s);
  ASSERT_TRUE(status) << "the server did not exit";
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << *status;
}

// The fuzzing seam: raw bytes through the same checks and routing, in memory.
TEST(HttpServeBuffer, RawBytesInResponsesOut) {
  ServeOptions options;
  options.max_headers = 5;
  Service service(options);
  HttpServer server(service);
  std::string out = server.serve_buffer("GET /healthz HTTP/1.1\r\nHost: x\r\n\r\nGET /v1/nothing HTTP/1.1\r\n\r\n");
  EXPECT_EQ(out.rfind("HTTP/1.1 200 OK\r\n", 0), 0u) << out;
  EXPECT_NE(out.find("HTTP/1.1 404 "), std::string::npos) << out;
  EXPECT_EQ(status_of(server.serve_buffer("GET / HTTP/1.1\r\nA: 1\r\nB: 1\r\nC: 1\r\nD: 1\r\nE: 1\r\nF: 1\r\n\r\n")), 431);
  EXPECT_EQ(status_of(server.serve_buffer("GET /healthz HTTP/1.1\r\nHost")), 400);
  EXPECT_EQ(status_of(server.serve_buffer(std::string("\x00\xff garbage\r\n\r\n", 14))), 400);
  EXPECT_TRUE(server.serve_buffer("\r\n").empty());
}

}  // namespace
}  // namespace glint::test
