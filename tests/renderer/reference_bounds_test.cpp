// The reference renderer's bounds (issue 11, item 4): its cost estimated
// before any work, by the formula in renderer/reference_renderer.h, and a
// cooperative stop at the request's deadline.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "api/parse.h"
#include "api/triangle_count.h"
#include "renderer/reference_renderer.h"
#include "tests/renderer/shared_renderer.h"

namespace glint {
namespace {

Scene scene(const std::string& text) {
  ParseResult parsed = parse_scene_text(text);
  EXPECT_TRUE(parsed.ok()) << (parsed.problems.empty() ? "" : to_string(parsed.problems.front()));
  return parsed.ok() ? *parsed.scene : Scene{};
}

TEST(ReferenceCost, RaysArePixelsTimesSubSamples) {
  // One sphere, GL_LIGHT0 alone: 2 (ray and shading) + 1/4 (the light) + 1 (the sphere) per ray.
  const Scene one = scene(R"({"width": 64, "height": 32, "objects": [{"shape": "sphere"}]})");
  const ReferenceCost cost = estimate_reference_cost(one);
  EXPECT_EQ(cost.rays, 64.0 * 32 * 64);
  EXPECT_EQ(cost.per_ray, 3.25);
  EXPECT_EQ(cost.setup, 0);
  EXPECT_EQ(cost.units(), 64.0 * 32 * 64 * 3.25);
  EXPECT_EQ(estimate_reference_cost(one, 2).rays, 64.0 * 32 * 4);
}

TEST(ReferenceCost, GrowsWithObjectsLightsAndTriangles) {
  const double base = estimate_reference_cost(scene(R"({"objects": [{"shape": "sphere"}]})")).per_ray;
  EXPECT_EQ(estimate_reference_cost(scene(R"({"objects": [{"shape": "sphere"}, {"shape": "disk"}]})")).per_ray,
            base + 1);
  EXPECT_EQ(estimate_reference_cost(scene(R"({"objects": [{"shape": "torus"}]})")).per_ray, base + 3);
  EXPECT_EQ(estimate_reference_cost(scene(R"({"lights": [{}, {}, {}, {}, {}], "objects": [{"shape": "sphere"}]})"))
                .per_ray,
            base + 1);
  const Scene teapot = scene(R"({"objects": [{"shape": "teapot"}]})");
  const double triangles = static_cast<double>(triangle_count(teapot.objects.front().shape));
  const ReferenceCost cost = estimate_reference_cost(teapot);
  EXPECT_DOUBLE_EQ(cost.per_ray, 2.25 + 1 + std::log2(triangles) / 2);
  EXPECT_DOUBLE_EQ(cost.setup, triangles * (1 + std::log2(triangles)));
}

// The default budget's two sides (server --max-reference-cost, 5e8): the
// largest image refused, what the server tests render (256x256 torus) and
// the sweep's largest size (512x512) accepted.
TEST(ReferenceCost, TheDefaultBudgetRefusesTheLargestImageAndKeepsTheTestedOnes) {
  constexpr double kDefaultBudget = 5e8;
  EXPECT_GT(estimate_reference_cost(scene(R"({"width": 4096, "height": 4096, "objects": [{"shape": "sphere"}]})"))
                .units(),
            kDefaultBudget);
  EXPECT_LT(estimate_reference_cost(scene(R"({"width": 256, "height": 256, "objects": [{"shape": "torus"}]})"))
                .units(),
            kDefaultBudget / 10);
  EXPECT_LT(estimate_reference_cost(
                scene(R"({"width": 512, "height": 512, "lights": [{}, {}, {}], "objects": [{"shape": "teapot"}]})"))
                .units(),
            kDefaultBudget);
}

TEST(ReferenceDeadline, APassedDeadlineStopsBeforeAnyPixel) {
  const Scene s = scene(R"({"width": 64, "height": 64, "objects": [{"shape": "sphere"}]})");
  ReferenceOptions options;
  options.deadline = Clock::now() - std::chrono::seconds(1);
  EXPECT_THROW(render_reference(s, options), DeadlineExceeded);
  // Through the Renderer, as a worker calls it.
  Scene reference = s;
  reference.renderer = RendererKind::reference;
  EXPECT_THROW(test::shared_renderer().render(reference, nullptr, options.deadline), DeadlineExceeded);
}

// 1024x1024 x 64 sub-samples is seconds of work on any machine; a deadline
// 50 ms away stops it part way, on every thread, with the row it reached.
TEST(ReferenceDeadline, ADeadlineMidRenderStopsEveryThread) {
  const Scene s = scene(R"({"width": 1024, "height": 1024, "objects": [{"shape": "torus"}]})");
  ReferenceOptions options;
  options.threads = 2;
  options.deadline = Clock::now() + std::chrono::milliseconds(50);
  try {
    render_reference(s, options);
    FAIL() << "finished 67M rays within the deadline";
  } catch (const DeadlineExceeded& error) {
    EXPECT_NE(std::string(error.what()).find("of 1024"), std::string::npos) << error.what();
  }
}

}  // namespace
}  // namespace glint
