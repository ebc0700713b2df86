// The render workers as separate processes, against the real server: a
// worker killed idle or mid-render is replaced and the server keeps serving;
// a render that overruns its deadline is cut off (503); a full queue is 503
// with Retry-After; workers that cannot start leave /readyz at 503; SIGTERM
// under load loses no in-flight response; a second server on the same port
// fails to start with a clear message.
#include <signal.h>
#include <sys/wait.h>

#include <atomic>
#include <future>
#include <thread>

#include "http_expect.h"
#include "server_process.h"

namespace glint::test {
namespace {

using namespace std::chrono_literals;

// Seconds of work for llvmpipe: 2M triangles, 2048x2048 with 4x MSAA.
const std::string kHeavyScene =
    R"({"width": 2048, "height": 2048, "samples": 4, "shadeModel": "phong", "objects": [{"shape": "sphere", "slices": 1024, "stacks": 1024, "material": {"specular": 1, "shininess": 30}}]})";

std::string small_scene(int variant) {
  return R"({"width": 32, "height": 32, "background": )" + std::to_string(variant / 1000.0) +
         R"(, "objects": [{"shape": "cube"}]})";
}

httplib::Result post(httplib::Client& client, const std::string& scene) {
  return client.Post("/v1/render", scene, "application/json");
}

nlohmann::json info(const ServerProcess& server) {
  auto client = server.client();
  auto res = client.Get("/v1/info");
  return res ? nlohmann::json::parse(res->body) : nlohmann::json();
}

int only_worker_pid(const ServerProcess& server) {
  nlohmann::json workers = info(server)["server"]["workers"];
  return workers.size() == 1 && workers[0]["ready"].get<bool>() ? workers[0]["pid"].get<int>() : 0;
}

class Workers : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    server_ = new ServerProcess({"--workers", "1", "--worker-pipeline", "2", "--queue", "1", "--deadline-ms", "1500"});
    ASSERT_TRUE(server_->wait_ready()) << server_->stderr_text();
  }
  static void TearDownTestSuite() { delete server_; }
  void SetUp() override { ASSERT_TRUE(server_->wait_ready()); }

  static double restarts() {
    auto client = server_->client();
    return metrics_value(client, "glint_worker_restarts_total").value_or(-1);
  }
  static void expect_serving() {
    auto client = server_->client();
    static int variant = 0;
    auto res = post(client, small_scene(++variant));
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 200) << res->body;
  }
  static inline ServerProcess* server_ = nullptr;
};

TEST_F(Workers, IdleWorkerKilledIsReplaced) {
  int pid = only_worker_pid(*server_);
  ASSERT_GT(pid, 0);
  double before = restarts();
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  EXPECT_TRUE(eventually([&] { int now = only_worker_pid(*server_); return now > 0 && now != pid; }));
  EXPECT_EQ(restarts(), before + 1);
  expect_serving();
}

TEST_F(Workers, WorkerKilledMidRenderFailsOnlyItsRequestWith500) {
  int pid = only_worker_pid(*server_);
  ASSERT_GT(pid, 0);
  auto heavy = std::async(std::launch::async, [] {
    auto client = server_->client();
    return post(client, kHeavyScene);
  });
  ASSERT_TRUE(eventually([] { return info(*server_)["server"]["workers"][0]["busy"] == true; }, 10s));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  expect_problem(heavy.get(), 500, "worker_crashed");
  ASSERT_TRUE(server_->wait_ready());
  expect_serving();
}

TEST_F(Workers, RenderOverrunningTheDeadlineIs503AndItsWorkerReplaced) {
  double before = restarts();
  auto client = server_->client();
  auto start = std::chrono::steady_clock::now();
  auto res = post(client, kHeavyScene);
  auto took = std::chrono::steady_clock::now() - start;
  nlohmann::json body = expect_problem(res, 503, "deadline_exceeded");
  EXPECT_EQ(res->get_header_value("Retry-After"), "1");
  EXPECT_LT(took, 5s) << "the deadline is 1.5 s";
  EXPECT_EQ(restarts(), before + 1);
  ASSERT_TRUE(server_->wait_ready());
  expect_serving();
}

TEST_F(Workers, FullQueueIs503WithRetryAfter) {
  auto occupy = [](const char* background) {
    return std::async(std::launch::async, [background] {
      auto client = server_->client();
      return post(client, R"({"background": )" + std::string(background) + ", " + kHeavyScene.substr(1));
    });
  };
  // The one worker holds two (--worker-pipeline 2: it renders one while it encodes the other).
  auto occupying = occupy("0.001");
  ASSERT_TRUE(eventually([] { return info(*server_)["server"]["workers"][0]["busy"] == true; }, 10s));
  auto second = occupy("0.002");
  auto client = server_->client();
  ASSERT_TRUE(eventually([&] { return metrics_value(client, "glint_renders_in_flight").value_or(0) == 2; }, 10s));
  auto queued = std::async(std::launch::async, [] {
    auto client = server_->client();
    return post(client, small_scene(5000));  // the one queue place
  });
  ASSERT_TRUE(eventually([&] { return metrics_value(client, "glint_render_queue_depth").value_or(0) == 1; }, 10s));
  auto refused = post(client, small_scene(5001));
  nlohmann::json body = expect_problem(refused, 503, "queue_full");
  EXPECT_EQ(refused->get_header_value("Retry-After"), "1");
  EXPECT_EQ(body["retryAfter"], 1);
  occupying.get();
  second.get();
  queued.get();
  ASSERT_TRUE(server_->wait_ready());
  expect_serving();
}

TEST(WorkersUnavailable, ReadyzAndRendersAre503WhileNoWorkerCanStart) {
  ServerProcess server({"--workers", "1", "--deadline-ms", "400"}, {{"GLINT_EGL_PLATFORM", "no-such-platform"}});
  ASSERT_GT(server.port(), 0) << server.stderr_text();
  auto client = server.client();
  auto health = client.Get("/healthz");
  ASSERT_TRUE(health);
  EXPECT_EQ(health->status, 200);
  auto ready = client.Get("/readyz");
  expect_problem(ready, 503, "not_ready");
  EXPECT_EQ(ready->get_header_value("Retry-After"), "1");
  expect_problem(post(client, small_scene(1)), 503, "deadline_exceeded");
  expect_problem(post(client, "{\"width\": -1}"), 422, "invalid_scene");  // validation needs no worker
  EXPECT_TRUE(info(server)["gl"].is_null());
  EXPECT_TRUE(eventually([&] { return server.stderr_text().find("no-such-platform") != std::string::npos; }, 20s))
      << "the worker's failure is logged";
}

TEST(Shutdown, SigtermUnderLoadLosesNoInFlightResponse) {
  ServerProcess server({"--workers", "2", "--cache-bytes", "0"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  constexpr int kClients = 8;
  std::vector<std::future<httplib::Result>> responses;
  for (int i = 0; i < kClients; ++i)
    responses.push_back(std::async(std::launch::async, [&server, i] {
      auto client = server.client();
      return post(client, R"({"width": 512, "height": 512, "samples": 4, "background": )" + std::to_string(i / 100.0) +
                              R"(, "objects": [{"shape": "teapot"}]})");
    }));
  auto client = server.client();
  ASSERT_TRUE(eventually([&] {  // all 8 are in the server (the metrics request itself is the 9th)
    return metrics_value(client, "glint_http_requests_in_flight").value_or(0) >= kClients + 1;
  }, 20s));
  std::optional<int> status = server.stop(SIGTERM, 60s);
  for (auto& response : responses) {
    httplib::Result res = response.get();
    ASSERT_TRUE(res) << httplib::to_string(res.error());
    EXPECT_EQ(res->status, 200) << res->body;
    EXPECT_EQ(res->body.rfind("\x89PNG", 0), 0u);
  }
  ASSERT_TRUE(status) << "the server did not exit";
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0) << *status;
}

TEST(Shutdown, SigintOnAnIdleServerExitsZero) {
  ServerProcess server({"--workers", "1"});
  ASSERT_TRUE(server.wait_ready()) << server.stderr_text();
  std::optional<int> status = server.stop(SIGINT, 30s);
  ASSERT_TRUE(status);
  EXPECT_TRUE(WIFEXITED(*status) && WEXITSTATUS(*status) == 0);
}

TEST(Listening, SecondServerOnTheSamePortFailsClearly) {
  ServerProcess first({"--workers", "1"});
  ASSERT_GT(first.port(), 0);
  std::string port = std::to_string(first.port());
  RunResult second = run_program({kGlintBinary, "serve", "--host", "127.0.0.1", "--port", port, "--workers", "1"}, 20s);
  EXPECT_EQ(second.exit_code, 1);
  EXPECT_NE(second.stderr_text.find("cannot listen on 127.0.0.1:" + port), std::string::npos) << second.stderr_text;
  EXPECT_NE(second.stderr_text.find("Address already in use"), std::string::npos) << second.stderr_text;
  auto client = first.client();
  auto res = client.Get("/healthz");  // the first one is untouched
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
}

TEST(Listening, BadFlagsExitWithUsageStatus) {
  RunResult bad = run_program({kGlintBinary, "serve", "--workers", "zero"}, 10s);
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.stderr_text.find("--workers"), std::string::npos);
}

}  // namespace
}  // namespace glint::test
