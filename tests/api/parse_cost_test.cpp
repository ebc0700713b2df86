// What one body can cost the parser and validator, asserted by structure
// (counts and sizes), never by time: problem documents bounded whatever the
// body, the canonical form at most kExpansion bytes per body byte, duplicate
// keys, nesting and key length refused, detail "auto" bounded per scene.
// Timings are bench/parse_bench.cpp's.
#include <gtest/gtest.h>

#include <algorithm>

#include "api/canonical.h"
#include "api/detail.h"
#include "api/parse.h"
#include "api/parse_internal.h"
#include "api/schema.h"
#include "api/triangle_count.h"
#include "tests/api/adversarial_bodies.h"
#include "tests/api/api_test_helpers.h"

namespace glint {
namespace {

// The worst canonical expansion: a minimal disk, {"shape":"disk"} and a comma
// (17 bytes), is written as 419 (every parameter, both materials inlined):
// 24.65 bytes per byte. Lights, capped at 8, add a constant.
constexpr std::size_t kExpansion = 25;
constexpr std::size_t kConstant = 4096;

// Any problem: a pointer holds at most two user keys (a material name, an
// unknown key; each at most kMaxKeyBytes, escaped at most 2x) and a few
// indices; a message at most two quoted echoes and the field table.
constexpr std::size_t kMaxPointerBytes = 4 * parsing::kMaxQuotedBytes + 4 * kMaxKeyBytes;
constexpr std::size_t kMaxMessageBytes = 2048;
constexpr std::size_t kMaxProblemDocument =
    (parsing::kMaxProblems + 1) * (kMaxPointerBytes + kMaxMessageBytes + 32);

std::size_t problem_bytes(const std::vector<Problem>& problems) {
  std::size_t bytes = 0;
  for (const Problem& p : problems) bytes += p.pointer.size() + p.code.size() + p.message.size();
  return bytes;
}

bool valid_utf8(const std::string& text) { return parsing::sanitize_utf8(text) == text; }

void expect_bounded(const std::string& name, const std::string& body) {
  SCOPED_TRACE(name + ", " + std::to_string(body.size()) + " bytes");
  const ParseResult result = parse_scene_text(body);
  EXPECT_LE(result.problems.size(), parsing::kMaxProblems + 1);
  EXPECT_LE(problem_bytes(result.problems), kMaxProblemDocument);
  for (const Problem& p : result.problems) {
    EXPECT_LE(p.pointer.size(), kMaxPointerBytes) << p.code;
    EXPECT_LE(p.message.size(), kMaxMessageBytes) << p.code;
    EXPECT_TRUE(valid_utf8(p.message) && valid_utf8(p.pointer)) << p.code;
  }
  if (result.ok()) {
    EXPECT_LE(canonical_text(*result.scene).size(), kExpansion * body.size() + kConstant);
  }
}

TEST(ParseCost, EveryAdversarialBodyGivesBoundedOutput) {
  for (const adversarial::Body& body : adversarial::bodies())
    for (const std::size_t size : {std::size_t{4} << 10, std::size_t{256} << 10})
      expect_bounded(body.name, body.make(size));
  expect_bounded("issue_40000_keys", adversarial::issue_40000_keys());
  expect_bounded("issue_20000_materials", adversarial::issue_20000_materials());
}

// The bound is tight: each shape's smallest object, repeated, stays under it,
// and the worst comes within 2 bytes per byte of it.
TEST(ParseCost, CanonicalExpansionOfEveryShapeIsUnderTheBound) {
  double worst = 0;
  for (const std::string_view kind : enum_names<ShapeKind>()) {
    if (kind == "mesh") continue;  // needs positions, which are written back about 2x
    if (kind == "model") continue;  // needs a stored model (tests/api/model_shape_test.cpp)
    const std::string object = R"({"shape":")" + std::string(kind) + R"("})";
    const std::string body = adversarial::repeated(
        "{\"objects\":[", [&](std::size_t) { return object; }, "]}", 16 << 10);  // teapots within the triangle limit
    const ParseResult result = parse_scene_text(body);
    ASSERT_TRUE(result.ok()) << kind;
    const std::size_t canonical = canonical_text(*result.scene).size();
    EXPECT_LE(canonical, kExpansion * body.size() + kConstant) << kind;
    worst = std::max(worst, static_cast<double>(canonical) / static_cast<double>(body.size()));
  }
  EXPECT_GT(worst, kExpansion - 2.0);
}

TEST(ParseCost, NumbersAndShorthandsExpandAtMostTwice) {
  const std::string mesh = adversarial::wide_mesh(64 << 10);
  const ParseResult parsed = parse_scene_text(mesh);
  ASSERT_TRUE(parsed.ok());
  EXPECT_LE(canonical_text(*parsed.scene).size(), 2 * mesh.size() + kConstant);  // "0" -> "0.0"
  const std::string scales = adversarial::repeated(
      R"({"objects":[{"shape":"cube","transform":[)", [](std::size_t) { return std::string(R"({"scale":1})"); },
      "]}]}", 64 << 10);
  const ParseResult scaled = parse_scene_text(scales);
  ASSERT_TRUE(scaled.ok());
  EXPECT_LE(canonical_text(*scaled.scene).size(), 2 * scales.size() + kConstant);  // [1.0,1.0,1.0]
}

TEST(ParseCost, ManyUnknownKeysGiveTheCapOfShortProblems) {
  const ParseResult result = parse_scene_text(adversarial::unknown_keys(1 << 20));
  ASSERT_EQ(result.problems.size(), parsing::kMaxProblems + 1);
  EXPECT_EQ(result.problems.front().pointer, "/k0");
  EXPECT_EQ(result.problems.front().code, "unknown_field");
  EXPECT_EQ(result.problems.back().code, "too_many_problems");
  EXPECT_LE(problem_bytes(result.problems), 101u * 1024);
}

// Not every name: a count and the first few (in name order), and as many of
// the classic table's (api/classic_materials.h), whatever the scene's count.
TEST(ParseCost, UnknownMaterialListsABoundedFewNames) {
  const ParseResult result = parse_scene_text(adversarial::issue_20000_materials());
  ASSERT_FALSE(result.ok());
  const Problem& first = result.problems.front();
  EXPECT_EQ(first.code, "unknown_material");
  EXPECT_NE(first.message.find("one of 20000 names: \"m0\", \"m1\", \"m10\""), std::string::npos)
      << first.message;
  EXPECT_NE(first.message.find("\"m10002\", ...) or of a classic material (one of 29 names: \"emerald\""),
            std::string::npos)
      << first.message;
  EXPECT_NE(first.message.find(", ...; docs/SCENE.md lists them), got \"missing\""), std::string::npos) << first.message;
  EXPECT_LT(first.message.size(), 400u);
  const ParseResult few = parse_scene_text(
      R"({"materials":{"brass":{},"steel":{}},"objects":[{"shape":"cube","material":"tin"}]})");
  ASSERT_EQ(few.problems.size(), 1u);
  EXPECT_NE(few.problems[0].message.find("(\"brass\", \"steel\") or of a classic material"), std::string::npos)
      << few.problems[0].message;
}

TEST(ParseCost, DuplicateKeysAreProblemsAtTheSecond) {
  const ParseResult top = parse_scene_text(R"({"width": 64, "height": 64, "width": 128})");
  ASSERT_EQ(top.problems.size(), 1u);
  EXPECT_EQ(top.problems[0].pointer, "/width");
  EXPECT_EQ(top.problems[0].code, "duplicate_key");
  EXPECT_NE(top.problems[0].message.find("\"width\" again"), std::string::npos);

  // Deep inside, past the linear search's reach, with a key that needs escaping.
  std::string materials;
  for (int i = 0; i < 40; ++i) materials += "\"m" + std::to_string(i) + "\":{},";
  const ParseResult deep = parse_scene_text(R"({"materials":{)" + materials + R"("a/b":{},"m7":{}}})");
  ASSERT_EQ(deep.problems.size(), 1u);
  EXPECT_EQ(deep.problems[0].pointer, "/materials/m7");
  const ParseResult escaped = parse_scene_text(R"({"materials":{"a/b":{},"a/b":{}}})");
  ASSERT_EQ(escaped.problems.size(), 1u);
  EXPECT_EQ(escaped.problems[0].pointer, "/materials/a~1b");

  // Every repeat is one problem, up to the cap; the same key in sibling objects is no repeat.
  EXPECT_EQ(parse_scene_text(adversarial::duplicate_keys(64 << 10)).problems.size(),
            parsing::kMaxProblems + 1);
  EXPECT_TRUE(parse_scene_text(R"({"objects":[{"shape":"cube"},{"shape":"cube"}]})").ok());
}

std::string nested(std::size_t depth) {  // depth arrays under /objects: depth + 1 levels
  return "{\"objects\":" + std::string(depth, '[') + std::string(depth, ']') + "}";
}

TEST(ParseCost, NestingPastTheCapIsTooDeepAtItsPointer) {
  const ParseResult at_cap = parse_scene_text(nested(kMaxJsonDepth - 1));
  ASSERT_FALSE(at_cap.problems.empty());
  EXPECT_NE(at_cap.problems[0].code, "too_deep");  // well-formed: the validator's problems
  const ParseResult past = parse_scene_text(nested(kMaxJsonDepth));
  ASSERT_EQ(past.problems.size(), 1u);
  EXPECT_EQ(past.problems[0].code, "too_deep");
  std::string pointer = "/objects";
  for (std::size_t i = 1; i < kMaxJsonDepth; ++i) pointer += "/0";
  EXPECT_EQ(past.problems[0].pointer, pointer);
  // A million levels: one problem, read no further (the rest is not even checked for syntax).
  const ParseResult deepest = parse_scene_text(std::string(1 << 20, '[') + "}");
  ASSERT_EQ(deepest.problems.size(), 1u);
  EXPECT_EQ(deepest.problems[0].code, "too_deep");
}

TEST(ParseCost, LongKeysAreRefusedAndLongEchoesCutOnACharacter) {
  const ParseResult too_long = parse_scene_text(adversarial::long_key(1 << 20));
  ASSERT_EQ(too_long.problems.size(), 1u);
  EXPECT_EQ(too_long.problems[0].code, "key_too_long");
  EXPECT_EQ(too_long.problems[0].pointer, "");
  EXPECT_LT(too_long.problems[0].message.size(), 400u);

  // Under the cap: accepted as a key, echoed cut, on a character boundary
  // ("é" is 2 bytes; after the "x" every one starts at an odd offset).
  std::string key = "x";
  while (key.size() + 2 <= kMaxKeyBytes) key += "\xC3\xA9";
  const ParseResult unknown = parse_scene_text("{\"" + key + "\":0}");
  ASSERT_EQ(unknown.problems.size(), 1u);
  const std::string& message = unknown.problems[0].message;
  EXPECT_EQ(unknown.problems[0].code, "unknown_field");
  EXPECT_TRUE(valid_utf8(message));
  EXPECT_NE(message.find("\xC3\xA9\xE2\x80\xA6\" (" + std::to_string(key.size()) + " bytes)"),
            std::string::npos)
      << message;
  EXPECT_LT(message.size(), key.size() + 400);
}

// The builder keeps what the validator and error messages relied on before.
TEST(ParseCost, MalformedTextStillGivesItsPlace) {
  const ParseResult result = parse_scene_text("{\"width\": 1, \"width\": 2,\n  \"height\": }");
  ASSERT_EQ(result.problems.size(), 1u);  // malformed wins over the duplicate
  EXPECT_EQ(result.problems[0].code, "malformed_json");
  EXPECT_NE(result.problems[0].message.find("line 2, column 13"), std::string::npos)
      << result.problems[0].message;
  const ParseResult bad_utf8 = parse_scene_text("{\"\xFF\": 1}");
  ASSERT_EQ(bad_utf8.problems.size(), 1u);
  EXPECT_TRUE(valid_utf8(bad_utf8.problems[0].message));
  const ParseResult huge = parse_scene_text(R"({"width": 1e400})");
  ASSERT_EQ(huge.problems.size(), 1u);
  EXPECT_EQ(huge.problems[0].code, "malformed_json");
  EXPECT_NE(huge.problems[0].message.find("(line 1, column 15): number overflow parsing '1e400'"),
            std::string::npos)
      << huge.problems[0].message;
}

TEST(ParseCost, TheBuiltDocumentKeepsOrderAndNumberTypes) {
  const JsonParseResult parsed =
      parse_json_text(R"({"b": [1, -2, 2.5, 18446744073709551615], "a": {"z": null, "y": true}, "c": "s"})");
  ASSERT_TRUE(parsed.document);
  EXPECT_EQ(parsed.document->dump(),
            R"({"b":[1,-2,2.5,18446744073709551615],"a":{"z":null,"y":true},"c":"s"})");
  EXPECT_TRUE((*parsed.document)["b"][0].is_number_unsigned());
  EXPECT_TRUE((*parsed.document)["b"][1].is_number_integer());
  EXPECT_EQ(*parsed.document, nlohmann::ordered_json::parse(R"({"b": [1, -2, 2.5, 18446744073709551615],
      "a": {"z": null, "y": true}, "c": "s"})"));
}

// Past the problem cap, reports are counted (so cascades are still judged)
// but not listed.
TEST(ParseCost, ContextCountsPastTheCap) {
  std::vector<Problem> problems;
  const Limits limits;
  parsing::Context ctx(limits, problems);
  for (int i = 0; i < 1000; ++i) {
    EXPECT_EQ(ctx.full(), i >= static_cast<int>(parsing::kMaxProblems));
    ctx.report("/x", "wrong_type", "m");
  }
  EXPECT_EQ(ctx.count(), 1000u);
  EXPECT_EQ(problems.size(), parsing::kMaxProblems + 1);
}

// detail "auto" measures squares lit per vertex under one budget per scene:
// past it a square gets the finest subdivisions its size allows, unmeasured.
// The first squares get what they get alone; the budget ends the measuring.
TEST(ParseCost, AutoShadingWorkIsBoundedPerScene) {
  const Scene scene = test::parse_ok(adversarial::auto_squares(32 << 10));
  const Scene resolved = resolve_detail(scene);
  ASSERT_GT(resolved.objects.size(), 300u);
  Scene alone = scene;
  alone.objects.resize(1);
  const int first = resolve_detail(alone).objects[0].shape.subdivisions[0];
  EXPECT_EQ(resolved.objects.front().shape.subdivisions[0], first);
  EXPECT_LT(first, kMaxShadingSubdivisions);
  // Each square costs at most 33 x 33 points, each lit by 8 lights, and
  // 4 x 17 x 17 + 33 x 33 comparisons: the budget covers at least this many.
  const std::size_t per_square = 33 * 33 * 8 + 4 * 17 * 17 + 33 * 33;
  const std::size_t measured_at_least = static_cast<std::size_t>(kMaxAutoShadingWork) / per_square;
  std::size_t unmeasured = 0;
  for (std::size_t i = 0; i < resolved.objects.size(); ++i) {
    Scene one = scene;
    one.objects = {scene.objects[i]};
    const int own = resolve_detail(one).objects[0].shape.subdivisions[0];
    const int got = resolved.objects[i].shape.subdivisions[0];
    if (i < measured_at_least) {
      EXPECT_EQ(got, own) << i;
    }
    EXPECT_GE(got, own) << i;  // never coarser than measuring gives
    unmeasured += got != own;
  }
  EXPECT_GT(unmeasured, 0u);
  // The server's count and the worker's tessellation agree.
  std::int64_t triangles = 0;
  for (const Object& o : resolved.objects) triangles += triangle_count(o.shape);
  EXPECT_EQ(drawn_triangles(scene), triangles);
}

}  // namespace
}  // namespace glint
