#include "server/problem.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace glint {
namespace {

TEST(Problem, InvalidSceneListsEveryProblemAs422) {
  ProblemDetails problem = problem_for_scene({{"/lights/1/spotCutoff", "out_of_range", "expected 0..90 or 180, got 120"},
                                              {"/shinyness", "unknown_field", "expected one of ..."}});
  problem.request_id = "abc";
  problem.instance = "/v1/render";
  nlohmann::json body = nlohmann::json::parse(to_json_text(problem));
  EXPECT_EQ(body["type"], "urn:glint:problem:invalid_scene");
  EXPECT_EQ(body["title"], "Invalid scene");
  EXPECT_EQ(body["status"], 422);
  EXPECT_EQ(body["code"], "invalid_scene");
  EXPECT_EQ(body["instance"], "/v1/render");
  EXPECT_EQ(body["requestId"], "abc");
  EXPECT_NE(body["detail"].get<std::string>().find("2 problems"), std::string::npos);
  ASSERT_EQ(body["errors"].size(), 2u);
  EXPECT_EQ(body["errors"][0]["pointer"], "/lights/1/spotCutoff");
  EXPECT_EQ(body["errors"][0]["code"], "out_of_range");
  EXPECT_EQ(body["errors"][0]["message"], "expected 0..90 or 180, got 120");
  EXPECT_EQ(body["errors"][1]["pointer"], "/shinyness");
}

TEST(Problem, MalformedJsonIs400WithLineAndColumn) {
  ProblemDetails problem =
      problem_for_scene({{"", "malformed_json", "malformed JSON at byte 12 (line 2, column 5): unexpected ','"}});
  nlohmann::json body = nlohmann::json::parse(to_json_text(problem));
  EXPECT_EQ(body["status"], 400);
  EXPECT_EQ(body["code"], "malformed_json");
  EXPECT_EQ(body["line"], 2);
  EXPECT_EQ(body["column"], 5);
  EXPECT_EQ(body["errors"][0]["pointer"], "");
}

TEST(Problem, InvalidUtf8IsReplacedNotThrown) {
  ProblemDetails problem = make_problem(400, "malformed_json", "Malformed JSON", "bad byte \xff\xfe here");
  problem.errors.push_back({"/\xc3", "wrong_type", "got \"\xe2\x82\""});
  std::string text;
  ASSERT_NO_THROW(text = to_json_text(problem));
  nlohmann::json body = nlohmann::json::parse(text);  // valid UTF-8 now
  EXPECT_NE(body["detail"].get<std::string>().find("\xef\xbf\xbd"), std::string::npos);  // U+FFFD
}

TEST(Problem, RetryAfterAndBareStatuses) {
  nlohmann::json body = nlohmann::json::parse(to_json_text(make_problem(503, "queue_full", "Render queue full", "x", 1)));
  EXPECT_EQ(body["retryAfter"], 1);
  for (int status : {400, 404, 413, 414, 500}) {
    ProblemDetails problem = problem_for_status(status);
    EXPECT_EQ(problem.status, status);
    EXPECT_FALSE(problem.code.empty());
    EXPECT_FALSE(problem.title.empty());
    EXPECT_FALSE(problem.detail.empty());
  }
  EXPECT_EQ(problem_for_status(404).code, "not_found");
  EXPECT_EQ(problem_for_status(413).code, "body_too_large");
}

}  // namespace
}  // namespace glint
