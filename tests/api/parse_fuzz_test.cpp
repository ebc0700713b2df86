// The validator on mutated documents (tests/api/mutations.h): 6,000 of them,
// from every example scene and preset. For each: no exception; every problem
// has a code, a message that is valid UTF-8, and a pointer that is valid RFC
// 6901 and names the value in the document (or, for a missing member, its
// parent); the problems are capped; the text and the parsed document give the
// same problems; and a document that passes round-trips through the
// canonical form (so its ETag is well defined).
#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <tuple>

#include "api/canonical.h"
#include "tests/api/mutations.h"

namespace glint {
namespace {

using nlohmann::json;

std::set<std::pair<std::string, std::string>> pointers_and_codes(const std::vector<Problem>& problems) {
  std::set<std::pair<std::string, std::string>> out;
  for (const Problem& p : problems) out.emplace(p.pointer, p.code);
  return out;
}

// Arrays and objects nested in the document, itself included.
std::size_t depth(const json& value) {
  std::size_t deepest = 0;
  if (value.is_structured())
    for (const json& item : value) deepest = std::max(deepest, depth(item));
  return value.is_structured() ? deepest + 1 : 0;
}

// The pointer names a value of the document, or the object a missing member
// would be in.
bool names_the_document(const json& document, const std::string& pointer) {
  const json::json_pointer at(pointer);  // throws on a malformed pointer
  return document.contains(at) || (!at.empty() && document.contains(at.parent_pointer()));
}

TEST(ParseFuzz, MutatedDocumentsGetNamedProblemsOrRoundTrip) {
  const std::vector<json> bases = test::mutation_bases();
  int accepted = 0, rejected = 0, problems = 0;
  for (std::uint32_t seed = 1; seed <= 6000; ++seed) {
    test::Mutator mutator(seed);
    const json& base = bases[seed % bases.size()];
    const json document = mutator.mutate(base, mutator.integer(1, 4));
    SCOPED_TRACE("seed " + std::to_string(seed) + ": " + document.dump().substr(0, 400));
    const ParseResult parsed = parse_scene(document);
    const std::string text = document.dump();
    const ParseResult from_text = parse_scene_text(text);
    if (depth(document) > kMaxJsonDepth) {  // the text parser refuses it whole (a built document is not limited)
      ASSERT_EQ(from_text.problems.size(), 1u);
      EXPECT_EQ(from_text.problems[0].code, "too_deep");
      continue;
    }
    EXPECT_EQ(pointers_and_codes(parsed.problems), pointers_and_codes(from_text.problems));
    EXPECT_LE(parsed.problems.size(), 101u);  // kMaxProblems and one too_many_problems
    for (const Problem& problem : parsed.problems) {
      ++problems;
      EXPECT_FALSE(problem.code.empty());
      EXPECT_FALSE(problem.message.empty());
      EXPECT_NO_THROW((void)json(problem.message).dump()) << "message not UTF-8: " << problem.code;
      bool named = false;
      EXPECT_NO_THROW(named = names_the_document(document, problem.pointer)) << problem.pointer;
      EXPECT_TRUE(named) << to_string(problem);
    }
    if (parsed.ok()) {
      ++accepted;
      const ParseResult again = parse_scene(canonical_json(*parsed.scene));
      ASSERT_TRUE(again.ok()) << to_string(again.problems.front());
      EXPECT_EQ(*again.scene, *parsed.scene);
      EXPECT_EQ(canonical_text(*again.scene), canonical_text(*parsed.scene));
      EXPECT_EQ(canonical_text(*parsed.scene), canonical_json(*parsed.scene).dump());
    } else {
      ++rejected;
    }
    if (HasFailure()) return;  // one seed's report is enough
  }
  std::printf("[ fuzz     ] 6000 mutated documents: %d accepted, %d rejected with %d problems\n",
              accepted, rejected, problems);
  // Both outcomes exercised (measured: 2022 accepted, 3978 rejected).
  EXPECT_GT(accepted, 1000);
  EXPECT_GT(rejected, 3000);
}

}  // namespace
}  // namespace glint
