// Limits::max_objects: a scene of many objects is refused at /objects, and
// the objects past the limit are not read (their cost stays bounded).
#include <gtest/gtest.h>

#include <string>

#include "api/parse.h"

namespace glint {
namespace {

std::string scene_of(int objects, const std::string& object) {
  std::string text = R"({"objects": [)";
  for (int i = 0; i < objects; ++i) text += (i ? "," : "") + object;
  return text + "]}";
}

TEST(ObjectLimit, AtTheLimitIsAccepted) {
  Limits limits;
  limits.max_objects = 5;
  ParseResult parsed = parse_scene_text(scene_of(5, R"({"shape": "cube"})"), limits);
  ASSERT_TRUE(parsed.ok()) << to_string(parsed.problems.front());
  EXPECT_EQ(parsed.scene->objects.size(), 5u);
}

TEST(ObjectLimit, PastItIsOneProblemAtObjectsNamingTheLimit) {
  Limits limits;
  limits.max_objects = 5;
  ParseResult parsed = parse_scene_text(scene_of(6, R"({"shape": "cube"})"), limits);
  ASSERT_FALSE(parsed.ok());
  ASSERT_EQ(parsed.problems.size(), 1u);
  EXPECT_EQ(parsed.problems[0].pointer, "/objects");
  EXPECT_EQ(parsed.problems[0].code, "too_many_objects");
  EXPECT_NE(parsed.problems[0].message.find("at most 5 objects"), std::string::npos);
  EXPECT_NE(parsed.problems[0].message.find("got 6"), std::string::npos);
}

TEST(ObjectLimit, ObjectsPastTheLimitAreNotRead) {
  // 1,000 invalid objects past a limit of 2: only the first two are
  // validated, so their problems are the only ones besides the limit's.
  Limits limits;
  limits.max_objects = 2;
  ParseResult parsed = parse_scene_text(scene_of(1000, R"({"shape": "cube", "size": -1})"), limits);
  ASSERT_FALSE(parsed.ok());
  int size_problems = 0;
  for (const Problem& p : parsed.problems) size_problems += p.pointer.ends_with("/size");
  EXPECT_EQ(size_problems, 2);
  EXPECT_EQ(parsed.problems.front().code, "too_many_objects");
}

TEST(ObjectLimit, TheDefaultIsTenThousand) { EXPECT_EQ(Limits{}.max_objects, 10'000); }

}  // namespace
}  // namespace glint
