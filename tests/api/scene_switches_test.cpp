// The fields added to version 1 after it was published -- an object's
// frontFace, the scene's lighting -- and the classic material table: parsed,
// validated, and left out of the canonical form at their defaults so that
// the canonical text (the ETag) of every older scene is what it was.
#include <gtest/gtest.h>

#include <set>

#include "api/canonical.h"
#include "api/classic_materials.h"
#include "api/schema.h"
#include "api_test_helpers.h"

namespace glint {
namespace {

using nlohmann::json;

TEST(FrontFace, ParsesCcwByDefaultAndCw) {
  EXPECT_EQ(test::parse_ok(R"({"objects": [{"shape": "teapot"}]})").objects[0].front_face,
            FrontFace::ccw);
  EXPECT_EQ(test::parse_ok(R"({"objects": [{"shape": "teapot", "frontFace": "cw"}]})")
                .objects[0]
                .front_face,
            FrontFace::cw);
}

TEST(FrontFace, ABadValueNamesTheValuesAndTheNearMiss) {
  const ParseResult result = test::parse(R"({"objects": [{"shape": "cube", "frontFace": "CW"}]})");
  ASSERT_EQ(result.problems.size(), 1u);
  EXPECT_EQ(result.problems[0].pointer, "/objects/0/frontFace");
  EXPECT_EQ(result.problems[0].code, "invalid_value");
  EXPECT_NE(result.problems[0].message.find(R"(expected one of "ccw", "cw", got "CW" (did you mean "cw"?))"),
            std::string::npos)
      << result.problems[0].message;
}

TEST(Lighting, ParsesTrueByDefaultAndFalse) {
  EXPECT_TRUE(test::parse_ok("{}").lighting);
  EXPECT_FALSE(test::parse_ok(R"({"lighting": false})").lighting);
  const ParseResult result = test::parse(R"({"lighting": 0})");
  ASSERT_EQ(result.problems.size(), 1u);
  EXPECT_EQ(result.problems[0].code, "wrong_type");
}

// Lights, light model and materials are read and checked with lighting off too.
TEST(Lighting, OffStillValidatesEverything) {
  const ParseResult result = test::parse(R"({"lighting": false,
      "lights": [{"spotCutoff": 120}], "lightModel": {"twoSided": true},
      "objects": [{"shape": "cube", "material": {"shininess": 500}}]})");
  ASSERT_EQ(result.problems.size(), 3u);
  EXPECT_EQ(result.problems[0].pointer, "/lights/0/spotCutoff");
  EXPECT_EQ(result.problems[1].pointer, "/lightModel/twoSided");
  EXPECT_EQ(result.problems[2].pointer, "/objects/0/material/shininess");
}

// At their defaults the new fields are not in the canonical form (an older
// scene's text and ETag stay as they were); set, they are, in both writers.
TEST(SceneSwitches, CanonicalOmitsThemAtTheirDefaults) {
  const Scene plain = test::parse_ok(R"({"objects": [{"shape": "teapot"}]})");
  const std::string text = canonical_text(plain);
  EXPECT_EQ(text.find("frontFace"), std::string::npos);
  EXPECT_EQ(text.find("\"lighting\""), std::string::npos);
  EXPECT_EQ(text, canonical_json(plain).dump());
  const Scene explicit_defaults = test::parse_ok(
      R"({"lighting": true, "objects": [{"shape": "teapot", "frontFace": "ccw"}]})");
  EXPECT_EQ(canonical_text(explicit_defaults), text);

  const Scene set = test::parse_ok(
      R"({"lighting": false, "objects": [{"shape": "teapot", "frontFace": "cw"}]})");
  const json canonical = canonical_json(set);
  EXPECT_EQ(canonical["lighting"], false);
  EXPECT_EQ(canonical["objects"][0]["frontFace"], "cw");
  EXPECT_EQ(canonical_text(set), canonical.dump());
  EXPECT_EQ(test::parse_ok(canonical_text(set)), set);  // round trip
  EXPECT_NE(canonical_text(set), text);
}

// The schema and the page's table know both, with their defaults.
TEST(SceneSwitches, SchemaCarriesThemWithDefaults) {
  const json schema = scene_json_schema();
  EXPECT_EQ(schema["properties"]["lighting"]["default"], true);
  EXPECT_EQ(schema["properties"]["lighting"]["x-glName"], "glEnable(GL_LIGHTING)");
  const json& teapot = schema["$defs"]["object"]["oneOf"][7]["properties"];
  EXPECT_EQ(teapot["shape"]["const"], "teapot");
  EXPECT_EQ(teapot["frontFace"]["default"], "ccw");
  EXPECT_EQ(teapot["frontFace"]["enum"], json({"ccw", "cw"}));
}

// ------------------------------------------------------------ classic materials

TEST(ClassicMaterials, TheTableIsThePublishedOne) {
  const auto table = classic_materials();
  EXPECT_EQ(table.size(), 29u);
  std::set<std::string_view> names;
  for (const ClassicMaterial& entry : table) {
    EXPECT_TRUE(names.insert(entry.name).second) << entry.name;
    for (char c : entry.name) EXPECT_TRUE((c >= 'a' && c <= 'z') || c == '_') << entry.name;
    EXPECT_GE(entry.material.shininess, 0) << entry.name;
    EXPECT_LE(entry.material.shininess, 128) << entry.name;
    for (const Color& c : {entry.material.ambient, entry.material.diffuse, entry.material.specular})
      EXPECT_EQ(c.a, 1) << entry.name;
    EXPECT_EQ(entry.material.emission, Color(0, 0, 0, 1)) << entry.name;
  }
  for (const char* name : {"brass", "bronze", "polished_bronze", "chrome", "copper",
                           "polished_copper", "gold", "polished_gold", "pewter", "silver",
                           "polished_silver", "emerald", "jade", "obsidian", "pearl", "ruby",
                           "turquoise", "black_plastic", "cyan_plastic", "green_plastic",
                           "red_plastic", "white_plastic", "yellow_plastic", "black_rubber",
                           "cyan_rubber", "green_rubber", "red_rubber", "white_rubber",
                           "yellow_rubber"})
    EXPECT_TRUE(names.contains(name)) << name;
  // Spot checks against the sources: teapots.c's brass (shininess 0.21794872 x 128)
  // and the SIGGRAPH '99 table's polished silver.
  const Material brass = *classic_material("brass");
  EXPECT_EQ(brass.diffuse, Color(0.780392, 0.568627, 0.113725, 1));
  EXPECT_DOUBLE_EQ(brass.shininess, 27.89743616);
  EXPECT_EQ(classic_material("polished_silver")->shininess, 89.6);
  EXPECT_EQ(classic_material("ruby")->specular, Color(0.727811, 0.626959, 0.626959, 1));
  EXPECT_FALSE(classic_material("Brass").has_value());
}

TEST(ClassicMaterials, ANameResolvesUnlessTheSceneDefinesIt) {
  const Scene named = test::parse_ok(
      R"({"objects": [{"shape": "cube", "material": "jade", "backMaterial": "obsidian"}]})");
  EXPECT_EQ(named.objects[0].material, *classic_material("jade"));
  EXPECT_EQ(named.objects[0].back_material, *classic_material("obsidian"));
  const Scene own = test::parse_ok(
      R"({"materials": {"jade": {"color": [1, 0, 0]}}, "objects": [{"shape": "cube", "material": "jade"}]})");
  EXPECT_EQ(own.objects[0].material.diffuse, Color(1, 0, 0, 1));
}

// A named material is inlined: "brass" and brass's values written out are
// the same scene, canonical text (ETag) included.
TEST(ClassicMaterials, ANameIsTheSameSceneAsItsValuesInline) {
  const Scene named = test::parse_ok(R"({"objects": [{"shape": "sphere", "material": "brass"}]})");
  const Scene inline_values = test::parse_ok(R"({"objects": [{"shape": "sphere", "material": {
      "ambient": [0.329412, 0.223529, 0.027451], "diffuse": [0.780392, 0.568627, 0.113725],
      "specular": [0.992157, 0.941176, 0.807843], "shininess": 27.89743616}}]})");
  EXPECT_EQ(named, inline_values);
  EXPECT_EQ(canonical_text(named), canonical_text(inline_values));
}

TEST(ClassicMaterials, AnUnknownNameListsBothKindsAndTheNearMiss) {
  const ParseResult result = test::parse(
      R"({"materials": {"steel": {}}, "objects": [{"shape": "cube", "material": "bras"}]})");
  ASSERT_EQ(result.problems.size(), 1u);
  const Problem& p = result.problems[0];
  EXPECT_EQ(p.pointer, "/objects/0/material");
  EXPECT_EQ(p.code, "unknown_material");
  EXPECT_NE(p.message.find(R"(in /materials ("steel") or of a classic material (one of 29 names: "emerald", "jade", )"),
            std::string::npos)
      << p.message;
  EXPECT_NE(p.message.find(R"(, ...; docs/SCENE.md lists them), got "bras" (did you mean "brass"?))"),
            std::string::npos)
      << p.message;
  // A far miss offers nothing; a near miss of the scene's own names is found too.
  EXPECT_EQ(test::parse(R"({"objects": [{"shape": "cube", "material": "zzzzzz"}]})")
                .problems[0]
                .message.find("did you mean"),
            std::string::npos);
  EXPECT_NE(test::parse(R"({"materials": {"steel": {}}, "objects": [{"shape": "cube", "material": "stel"}]})")
                .problems[0]
                .message.find(R"((did you mean "steel"?))"),
            std::string::npos);
}

TEST(ClassicMaterials, TheSchemaListsThemWithTheirValues) {
  const json schema = scene_json_schema();
  const json& classic = schema["$defs"]["classicMaterial"];
  ASSERT_EQ(classic["enum"].size(), classic_materials().size());
  EXPECT_EQ(classic["enum"][0], "emerald");
  EXPECT_EQ(classic["x-materials"]["brass"]["shininess"], classic_material("brass")->shininess);
  EXPECT_EQ(classic["x-materials"]["gold"]["diffuse"], json({0.75164, 0.60648, 0.22648, 1.0}));
}

}  // namespace
}  // namespace glint
