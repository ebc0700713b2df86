// server/worker_pool.h against real `glint worker` processes, without HTTP:
// a request frame over the frame limit fails only its request (no
// std::terminate on the slot thread, the worker stays); reference renders
// take at most their share of the workers while GL renders pass them; a
// reference render stopped at its deadline keeps its worker.
#include "server/worker_pool.h"

#include <cstdlib>
#include <future>
#include <mutex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "http_expect.h"
#include "tests/api/api_test_helpers.h"
#include "server_process.h"

namespace glint {
namespace {

using namespace std::chrono_literals;
using Status = RenderOutcome::Status;

const Scene kSmallGl = test::parse_ok(R"({"width": 16, "height": 16, "objects": [{"shape": "cube"}]})");

Scene reference_torus(int size, double background) {
  return test::parse_ok(R"({"width": )" + std::to_string(size) + R"(, "height": )" + std::to_string(size) +
                        R"(, "renderer": "reference", "background": )" + std::to_string(background) +
                        R"(, "objects": [{"shape": "torus"}]})");
}

WorkerPoolOptions pool_options(int workers) {
  ::setenv("GLINT_WARM_UP", "0", 1);  // the workers start in a moment
  WorkerPoolOptions options;
  options.workers = workers;
  options.executable = test::kGlintBinary;
  return options;
}

Clock::time_point in(std::chrono::milliseconds ms) { return Clock::now() + ms; }

TEST(WorkerPool, ARequestFrameOverTheLimitFailsOnlyItsRequest) {
  WorkerPoolOptions options = pool_options(1);
  options.max_frame_bytes = 4096;
  WorkerPool pool(options);
  ASSERT_TRUE(test::eventually([&] { return pool.ready(); }));
  Scene large = kSmallGl;  // its encoded scene over the limit
  large.objects.assign(64, kSmallGl.objects.front());
  const RenderOutcome refused = pool.render(large, in(30s));
  EXPECT_EQ(refused.status, Status::render_failed);
  EXPECT_NE(refused.error.find("over the worker frame limit of 4096"), std::string::npos) << refused.error;
  EXPECT_EQ(pool.restarts(), 0u) << "nothing was sent: the worker keeps serving";
  const RenderOutcome served = pool.render(kSmallGl, in(30s));
  EXPECT_EQ(served.status, Status::ok) << served.error;
  EXPECT_FALSE(served.image.empty());
}

TEST(WorkerPool, ReferenceRendersTakeAtMostHalfTheWorkersAndGlOnesPassThem) {
  WorkerPool pool(pool_options(2));
  ASSERT_EQ(pool.max_reference(), 1);
  ASSERT_TRUE(test::eventually([&] { return pool.ready(); }));
  std::mutex order_mutex;
  std::vector<std::string> finished;  // in order
  auto render = [&](std::string name, const Scene& scene) {
    RenderOutcome outcome = pool.render(scene, in(120s));
    std::lock_guard lock(order_mutex);
    finished.push_back(name);
    return outcome;
  };
  std::vector<std::future<RenderOutcome>> references;
  for (int i = 0; i < 3; ++i)
    references.push_back(std::async(std::launch::async, render, "reference" + std::to_string(i),
                                    reference_torus(160, 0.1 * i)));
  // Two reference renders wait in the queue, one worker renders the third...
  ASSERT_TRUE(test::eventually([&] { return pool.reference_in_flight() == 1 && pool.queue_depth() == 2; }));
  EXPECT_EQ(pool.in_flight(), 1) << "the other worker stays free for GL renders";
  // ... and a GL render queued behind them is served by the free worker.
  const RenderOutcome light = render("gl", kSmallGl);
  EXPECT_EQ(light.status, Status::ok) << light.error;
  for (auto& reference : references) {
    const RenderOutcome outcome = reference.get();
    EXPECT_EQ(outcome.status, Status::ok) << outcome.error;
  }
  EXPECT_EQ(pool.peak_reference_in_flight(), 1);
  ASSERT_EQ(finished.size(), 4u);
  EXPECT_NE(finished.back(), "gl") << "the GL render went past the queued reference renders";
  EXPECT_EQ(pool.restarts(), 0u);
}

TEST(WorkerPool, AReferenceRenderStoppedAtItsDeadlineKeepsItsWorker) {
  WorkerPool pool(pool_options(1));
  ASSERT_TRUE(test::eventually([&] { return pool.ready(); }));
  const std::vector<WorkerStatus> before = pool.workers();
  const RenderOutcome stopped = pool.render(reference_torus(1024, 0.25), in(300ms));
  EXPECT_EQ(stopped.status, Status::deadline_exceeded);
  EXPECT_NE(stopped.error.find("stopped at the request's deadline"), std::string::npos) << stopped.error;
  EXPECT_EQ(pool.restarts(), 0u);
  ASSERT_EQ(pool.workers().size(), 1u);
  EXPECT_EQ(pool.workers()[0].pid, before[0].pid) << "the same worker, not a replacement";
  EXPECT_EQ(pool.render(kSmallGl, in(30s)).status, Status::ok);
}

}  // namespace
}  // namespace glint
