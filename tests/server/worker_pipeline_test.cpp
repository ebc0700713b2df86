// server/worker_pool.h with `pipeline` 2, against real `glint worker`
// processes: a worker holds two GL renders at once (it renders the second
// while it encodes the first) and each request gets its own image; with
// pipeline 1 the second waits in the queue; an idle worker is served before
// a busy one takes a second; a reference render takes its worker alone; a
// worker killed holding two fails both and is replaced; an overrun fails the
// request that overran and renders the one behind it again; a request whose
// deadline passes behind another is answered then, and the worker stays.
#include <signal.h>

#include <future>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "http_expect.h"
#include "tests/api/api_test_helpers.h"
#include "server/worker_pool.h"
#include "server_process.h"

namespace glint {
namespace {

using namespace std::chrono_literals;
using Status = RenderOutcome::Status;

// Seconds of work for llvmpipe (as in http_workers_test.cpp): 2M triangles,
// 2048x2048 with 4x MSAA.
const std::string kHeavy =
    R"({"width": 2048, "height": 2048, "samples": 4, "shadeModel": "phong", "objects": [{"shape": "sphere", "slices": 1024, "stacks": 1024, "material": {"specular": 1, "shininess": 30}}]})";

std::string small(int variant) {
  return R"({"width": 24, "height": 16, "background": )" + std::to_string(variant / 100.0) +
         R"(, "objects": [{"shape": "cube"}]})";
}

WorkerPoolOptions pool_options(int workers, int pipeline) {
  ::setenv("GLINT_WARM_UP", "0", 1);  // the workers start in a moment
  WorkerPoolOptions options;
  options.workers = workers;
  options.pipeline = pipeline;
  options.executable = test::kGlintBinary;
  return options;
}

Clock::time_point in(std::chrono::milliseconds ms) { return Clock::now() + ms; }

std::string text(const std::vector<std::uint8_t>& bytes) { return std::string(bytes.begin(), bytes.end()); }

// The small scene's image rendered alone: what it must be when pipelined.
std::vector<std::uint8_t> alone(WorkerPool& pool, int variant) {
  RenderOutcome outcome = pool.render(test::parse_ok(small(variant)), in(60s));
  EXPECT_EQ(outcome.status, Status::ok) << outcome.error;
  return outcome.image;
}

std::future<RenderOutcome> start(WorkerPool& pool, const std::string& json, Clock::time_point deadline) {
  return std::async(std::launch::async, [&pool, scene = test::parse_ok(json), deadline] {
    return pool.render(scene, deadline);
  });
}

int held_by_first_worker(const WorkerPool& pool) { return pool.workers().at(0).in_flight; }

TEST(WorkerPipeline, AWorkerHoldsTwoGlRendersAndEachGetsItsOwnImage) {
  WorkerPool pool(pool_options(1, 2));
  ASSERT_TRUE(test::eventually([&] { return pool.ready(); }));
  const std::vector<std::uint8_t> expected = alone(pool, 1);
  std::future<RenderOutcome> heavy = start(pool, kHeavy, in(120s));
  ASSERT_TRUE(test::eventually([&] { return held_by_first_worker(pool) == 1; }));
  std::future<RenderOutcome> light = start(pool, small(1), in(120s));
  ASSERT_TRUE(test::eventually([&] { return held_by_first_worker(pool) == 2; }));
  EXPECT_EQ(pool.queue_depth(), 0u) << "the second went to the worker, not the queue";
  EXPECT_EQ(pool.in_flight(), 2);
  EXPECT_TRUE(pool.workers()[0].busy);
  const RenderOutcome big = heavy.get(), tiny = light.get();
  ASSERT_EQ(big.status, Status::ok) << big.error;
  ASSERT_EQ(tiny.status, Status::ok) << tiny.error;
  EXPECT_EQ(test::png_size(text(big.image)), std::make_pair(2048u, 2048u));
  EXPECT_EQ(tiny.image, expected) << "the pipelined render's bytes are the lone render's";
  EXPECT_EQ(pool.restarts(), 0u);
  EXPECT_EQ(held_by_first_worker(pool), 0);
}

TEST(WorkerPipeline, WithPipelineOneTheSecondWaitsInTheQueue) {
  WorkerPool pool(pool_options(1, 1));
  ASSERT_TRUE(test::eventually([&] { return pool.ready(); }));
  std::future<RenderOutcome> heavy = start(pool, kHeavy, in(120s));
  ASSERT_TRUE(test::eventually([&] { return held_by_first_worker(pool) == 1; }));
  std::future<RenderOutcome> light = start(pool, small(2), in(120s));
  ASSERT_TRUE(test::eventually([&] { return pool.queue_depth() == 1; }));
  EXPECT_EQ(held_by_first_worker(pool), 1);
  EXPECT_EQ(heavy.get().status, Status::ok);
  EXPECT_EQ(light.get().status, Status::ok);
}

TEST(WorkerPipeline, AnIdleWorkerIsServedBeforeABusyOneTakesASecond) {
  WorkerPool pool(pool_options(2, 2));
  ASSERT_TRUE(test::eventually([&] { return pool.ready(); }));
  std::future<RenderOutcome> heavy = start(pool, kHeavy, in(120s));
  ASSERT_TRUE(test::eventually([&] { return pool.in_flight() == 1; }));
  const std::vector<WorkerStatus> before = pool.workers();
  const RenderOutcome light = pool.render(test::parse_ok(small(3)), in(60s));
  ASSERT_EQ(light.status, Status::ok) << light.error;
  const std::vector<WorkerStatus> after = pool.workers();
  ASSERT_EQ(after.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    if (after[i].in_flight == 1)
      EXPECT_EQ(after[i].renders, before[i].renders) << "the busy worker was not given the light render";
    else
      EXPECT_EQ(after[i].renders, before[i].renders + 1) << "the idle worker rendered it";
  }
  EXPECT_EQ(heavy.get().status, Status::ok);
}

TEST(WorkerPipeline, AReferenceRenderTakesItsWorkerAlone) {
  WorkerPool pool(pool_options(1, 2));
  ASSERT_TRUE(test::eventually([&] { return pool.ready(); }));
  const std::string reference =
      R"({"width": 1024, "height": 1024, "renderer": "reference", "objects": [{"shape": "torus"}]})";
  std::future<RenderOutcome> slow = start(pool, reference, in(3s));
  ASSERT_TRUE(test::eventually([&] { return pool.reference_in_flight() == 1; }));
  std::future<RenderOutcome> light = start(pool, small(4), in(60s));
  ASSERT_TRUE(test::eventually([&] { return pool.queue_depth() == 1; }));
  EXPECT_EQ(pool.in_flight(), 1);
  EXPECT_EQ(slow.get().status, Status::deadline_exceeded) << "stopped at its deadline, as without pipelining";
  EXPECT_EQ(light.get().status, Status::ok);
  EXPECT_EQ(pool.restarts(), 0u);
}

// The heavy render sent to the pool's one worker, then a light one held
// behind it at the same worker.
struct HeldTwo {
  std::future<RenderOutcome> heavy, light;
};
HeldTwo hold_two(WorkerPool& pool, Clock::time_point heavy_deadline, const std::string& light_scene,
                 Clock::time_point light_deadline) {
  HeldTwo held;
  held.heavy = start(pool, kHeavy, heavy_deadline);
  EXPECT_TRUE(test::eventually([&] { return held_by_first_worker(pool) == 1; }));
  held.light = start(pool, light_scene, light_deadline);
  EXPECT_TRUE(test::eventually([&] { return held_by_first_worker(pool) == 2; }));
  return held;
}

TEST(WorkerPipeline, AWorkerKilledHoldingTwoFailsBothAndIsReplaced) {
  WorkerPool pool(pool_options(1, 2));
  ASSERT_TRUE(test::eventually([&] { return pool.ready(); }));
  const std::vector<std::uint8_t> expected = alone(pool, 5);
  const pid_t pid = pool.workers()[0].pid;
  HeldTwo held = hold_two(pool, in(120s), small(5), in(120s));
  ASSERT_EQ(::kill(pid, SIGKILL), 0);
  EXPECT_EQ(held.heavy.get().status, Status::worker_crashed);
  EXPECT_EQ(held.light.get().status, Status::worker_crashed);
  EXPECT_EQ(pool.restarts(), 1u);
  ASSERT_TRUE(test::eventually([&] { return pool.ready() && pool.workers()[0].pid != pid; }));
  EXPECT_EQ(alone(pool, 5), expected);
}

TEST(WorkerPipeline, AnOverrunFailsItsRequestAndTheOneBehindIsRenderedAgain) {
  WorkerPool pool(pool_options(1, 2));
  ASSERT_TRUE(test::eventually([&] { return pool.ready(); }));
  const std::vector<std::uint8_t> expected = alone(pool, 6);
  HeldTwo held = hold_two(pool, in(500ms), small(6), in(120s));  // the heavy render alone is >= 2 s here
  const RenderOutcome overrun = held.heavy.get();
  EXPECT_EQ(overrun.status, Status::deadline_exceeded);
  EXPECT_NE(overrun.error.find("overran"), std::string::npos) << overrun.error;
  const RenderOutcome behind = held.light.get();
  ASSERT_EQ(behind.status, Status::ok) << behind.error;
  EXPECT_EQ(behind.image, expected) << "its own image, from the replacement worker";
  EXPECT_EQ(pool.restarts(), 1u);
}

TEST(WorkerPipeline, ADeadlinePassingBehindAnotherRenderIsAnsweredAndTheWorkerStays) {
  WorkerPool pool(pool_options(1, 2));
  ASSERT_TRUE(test::eventually([&] { return pool.ready(); }));
  const pid_t pid = pool.workers()[0].pid;
  HeldTwo held = hold_two(pool, in(120s), small(7), in(800ms));
  const RenderOutcome late = held.light.get();
  EXPECT_EQ(late.status, Status::deadline_exceeded);
  EXPECT_NE(late.error.find("the request before it"), std::string::npos) << late.error;
  const RenderOutcome big = held.heavy.get();
  EXPECT_EQ(big.status, Status::ok) << big.error;
  EXPECT_EQ(test::png_size(text(big.image)), std::make_pair(2048u, 2048u));
  ASSERT_TRUE(test::eventually([&] { return held_by_first_worker(pool) == 0; }));
  EXPECT_EQ(pool.restarts(), 0u);
  EXPECT_EQ(pool.workers()[0].pid, pid) << "the same worker, not a replacement";
  EXPECT_EQ(pool.render(test::parse_ok(small(8)), in(60s)).status, Status::ok);
}

}  // namespace
}  // namespace glint
