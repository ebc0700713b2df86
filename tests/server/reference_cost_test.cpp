// The reference renderer's cost budget on the HTTP side (server/image_source.h):
// a 4096x4096 reference render is refused before any work with a 422 that
// states the estimate, the budget and what to reduce; what the tests render passes.
#include <gtest/gtest.h>

#include "api/parse.h"
#include "server/image_source.h"
#include "server/options.h"

namespace glint {
namespace {

Scene scene(const std::string& text) {
  ParseResult parsed = parse_scene_text(text);
  EXPECT_TRUE(parsed.ok());
  return parsed.ok() ? *parsed.scene : Scene{};
}

const double kBudget = static_cast<double>(ServeOptions{}.max_reference_cost);

TEST(ReferenceCostRefusal, TheLargestImageIsRefusedSayingTheBudgetAndWhatToReduce) {
  const std::string refusal = reference_cost_refusal(
      scene(R"({"width": 4096, "height": 4096, "renderer": "reference", "objects": [{"shape": "sphere"}]})"), kBudget);
  ASSERT_FALSE(refusal.empty());
  EXPECT_NE(refusal.find("3490M work units"), std::string::npos) << refusal;  // 4096^2 x 64 x 3.25
  EXPECT_NE(refusal.find("budget of 500M"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("--max-reference-cost"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("reduce width and height"), std::string::npos) << refusal;

  RenderOutcome outcome;
  outcome.status = RenderOutcome::Status::too_costly;
  outcome.error = refusal;
  const ProblemDetails problem = problem_for_outcome(outcome, 30000);
  EXPECT_EQ(problem.status, 422);
  EXPECT_EQ(problem.code, "reference_too_costly");
  ASSERT_EQ(problem.errors.size(), 1u);
  EXPECT_EQ(problem.errors[0].pointer, "/renderer");
}

TEST(ReferenceCostRefusal, WhatTheTestsRenderAndGlRendersPass) {
  EXPECT_EQ(reference_cost_refusal(scene(R"({"width": 256, "height": 256, "renderer": "reference",
      "objects": [{"shape": "torus"}]})"), kBudget), "");
  // The GL renderer has no such budget: its cost is bounded by the validator's limits.
  EXPECT_EQ(reference_cost_refusal(scene(R"({"width": 4096, "height": 4096, "objects": [{"shape": "sphere"}]})"),
                                   kBudget),
            "");
}

}  // namespace
}  // namespace glint

namespace glint {
namespace {

const std::int64_t kFramebufferBudget = ServeOptions{}.max_framebuffer_bytes;

TEST(FramebufferRefusal, TheLargestMultisampledTargetIsRefusedSayingItsSize) {
  const std::string refusal = framebuffer_refusal(
      scene(R"({"width": 4096, "height": 4096, "samples": 8, "objects": [{"shape": "sphere"}]})"), kFramebufferBudget);
  EXPECT_NE(refusal.find("1088 MiB render target"), std::string::npos) << refusal;  // 4096^2 x (8 x 8 + 4)
  EXPECT_NE(refusal.find("limit of 192 MiB"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("reduce samples"), std::string::npos) << refusal;
  RenderOutcome outcome;
  outcome.status = RenderOutcome::Status::too_large;
  outcome.error = refusal;
  const ProblemDetails problem = problem_for_outcome(outcome, 30000);
  EXPECT_EQ(problem.status, 422);
  EXPECT_EQ(problem.code, "framebuffer_too_large");
}

TEST(FramebufferRefusal, TheTestsHeavyScenesAndTheLargestSingleSampledImagesFit) {
  EXPECT_NE(framebuffer_refusal(scene(R"({"width": 4096, "height": 4096, "samples": 2, "objects": [{"shape": "sphere"}]})"),
                                kFramebufferBudget),
            "") << "4096x4096 with 2 samples: two at once peaked at 2818 MiB";
  for (const char* text : {R"({"width": 2048, "height": 2048, "samples": 4, "objects": [{"shape": "sphere"}]})",
                           R"({"width": 4096, "height": 4096, "objects": [{"shape": "sphere"}]})",
                           R"({"width": 4096, "height": 4096, "format": "png16", "objects": [{"shape": "sphere"}]})",
                           R"({"width": 4096, "height": 4096, "samples": 8, "renderer": "reference",
                               "objects": [{"shape": "sphere"}]})"})
    EXPECT_EQ(framebuffer_refusal(scene(text), kFramebufferBudget), "") << text;
}

}  // namespace
}  // namespace glint
