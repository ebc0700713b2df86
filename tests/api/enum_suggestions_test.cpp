// "Did you mean" for enum values, as for field names: one helper
// (parsing::did_you_mean) serves both, so a near miss of a shape, a shade
// model or a light-model enum names the value meant; a far miss names none.
#include <gtest/gtest.h>

#include "api_test_helpers.h"

namespace glint {
namespace {

struct Case {
  const char* text;
  const char* pointer;
  const char* suggestion;  // "" where none must be offered
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.text; }

class EnumSuggestion : public testing::TestWithParam<Case> {};

TEST_P(EnumSuggestion, NamesTheNearestValueOnlyForANearMiss) {
  const Case& c = GetParam();
  const ParseResult result = test::parse(c.text);
  ASSERT_EQ(result.problems.size(), 1u);
  const Problem& p = result.problems[0];
  EXPECT_EQ(p.pointer, c.pointer) << to_string(p);
  EXPECT_EQ(p.code, "invalid_value") << to_string(p);
  EXPECT_NE(p.message.find("expected one of "), std::string::npos) << to_string(p);
  if (*c.suggestion == '\0')
    EXPECT_EQ(p.message.find("did you mean"), std::string::npos) << to_string(p);
  else
    EXPECT_NE(p.message.find(std::string(" (did you mean \"") + c.suggestion + "\"?)"),
              std::string::npos)
        << to_string(p);
}

INSTANTIATE_TEST_SUITE_P(
    Values, EnumSuggestion,
    testing::Values(
        Case{R"({"objects": [{"shape": "teapott"}]})", "/objects/0/shape", "teapot"},
        Case{R"({"objects": [{"shape": "Sphere"}]})", "/objects/0/shape", "sphere"},
        Case{R"({"objects": [{"shape": "banana"}]})", "/objects/0/shape", ""},
        Case{R"({"shadeModel": "smoth"})", "/shadeModel", "smooth"},
        Case{R"({"objects": [{"shape": "cube", "shadeModel": "phnog"}]})",
             "/objects/0/shadeModel", "phong"},
        Case{R"({"shadeModel": "gouraud"})", "/shadeModel", ""},
        Case{R"({"lightModel": {"colorControl": "separateSpeculr"}})", "/lightModel/colorControl",
             "separateSpecular"},
        Case{R"({"lightModel": {"specularTerm": "halfvector"}})", "/lightModel/specularTerm",
             "halfVector"},
        Case{R"({"lightModel": {"specularTerm": "phong"}})", "/lightModel/specularTerm", ""}));

// A long wrong value is not compared at all (the edit distance's cost stays
// bounded by the names' lengths), and its echo stays bounded.
TEST(EnumSuggestion, ALongValueCostsNoComparisonAndIsEchoedBounded) {
  const std::string text = R"({"shadeModel": ")" + std::string(100000, 'x') + R"("})";
  const ParseResult result = test::parse(text);
  ASSERT_EQ(result.problems.size(), 1u);
  EXPECT_EQ(result.problems[0].message.find("did you mean"), std::string::npos);
  EXPECT_LT(result.problems[0].message.size(), 400u);
}

}  // namespace
}  // namespace glint
