// The "model" shape in the contract: validated against a catalog (no I/O in
// api/), counted in the triangle limit, and part of the canonical form.
#include <gtest/gtest.h>

#include <map>

#include "api/canonical.h"
#include "api/model_catalog.h"
#include "api/parse.h"
#include "api/triangle_count.h"

namespace glint {
namespace {

class FakeCatalog : public ModelCatalog {
 public:
  std::optional<ModelInfo> find(const std::string& id) const override {
    auto it = models.find(id);
    if (it == models.end()) return std::nullopt;
    return it->second;
  }
  std::map<std::string, ModelInfo> models;
};

const std::string kId = "sha256:" + std::string(64, 'a');

struct ModelShape : ::testing::Test {
  ModelShape() {
    ModelInfo info;
    info.id = kId;
    info.triangles = 5000;
    catalog.models[kId] = info;
    limits.models = &catalog;
  }
  FakeCatalog catalog;
  Limits limits;
};

TEST_F(ModelShape, AKnownIdParsesWithFitOnByDefault) {
  const ParseResult parsed = parse_scene_text(R"({"objects": [{"shape": "model", "model": ")" + kId + R"("}]})", limits);
  ASSERT_TRUE(parsed.ok()) << to_string(parsed.problems.front());
  const Shape& shape = parsed.scene->objects[0].shape;
  EXPECT_EQ(shape.kind, ShapeKind::model);
  EXPECT_EQ(shape.model, kId);
  EXPECT_TRUE(shape.fit);
  EXPECT_EQ(triangle_count(shape), 5000);
}

TEST_F(ModelShape, AnUnknownIdSaysToUploadIt) {
  const ParseResult parsed = parse_scene_text(R"({"objects": [{"shape": "model", "model": "sha256:00"}]})", limits);
  ASSERT_EQ(parsed.problems.size(), 1u);
  EXPECT_EQ(parsed.problems[0].pointer, "/objects/0/model");
  EXPECT_EQ(parsed.problems[0].code, "unknown_model");
  EXPECT_NE(parsed.problems[0].message.find("POST /v1/models"), std::string::npos) << parsed.problems[0].message;
  // Without a catalog every model is unknown.
  EXPECT_EQ(parse_scene_text(R"({"objects": [{"shape": "model", "model": ")" + kId + R"("}]})").problems.at(0).code,
            "unknown_model");
}

TEST_F(ModelShape, MissingOrMistypedFieldsAreNamed) {
  ParseResult parsed = parse_scene_text(R"({"objects": [{"shape": "model"}]})", limits);
  ASSERT_EQ(parsed.problems.size(), 1u);
  EXPECT_EQ(parsed.problems[0].pointer, "/objects/0/model");
  EXPECT_EQ(parsed.problems[0].code, "missing_field");
  parsed = parse_scene_text(R"({"objects": [{"shape": "model", "model": 7}]})", limits);
  EXPECT_EQ(parsed.problems.at(0).code, "wrong_type");
  parsed = parse_scene_text(R"({"objects": [{"shape": "model", "model": ")" + kId + R"(", "fit": "yes"}]})", limits);
  EXPECT_EQ(parsed.problems.at(0).pointer, "/objects/0/fit");
  parsed = parse_scene_text(R"({"objects": [{"shape": "model", "model": ")" + kId + R"(", "radius": 2}]})", limits);
  EXPECT_EQ(parsed.problems.at(0).code, "unknown_field");
}

TEST_F(ModelShape, ItsTrianglesCountInTheLimit) {
  limits.max_triangles = 9999;
  const std::string one = R"({"shape": "model", "model": ")" + kId + R"("})";
  EXPECT_TRUE(parse_scene_text(R"({"objects": [)" + one + "]}", limits).ok());
  const ParseResult two = parse_scene_text(R"({"objects": [)" + one + "," + one + "]}", limits);
  ASSERT_FALSE(two.ok());
  EXPECT_EQ(two.problems[0].code, "too_many_triangles");
}

TEST_F(ModelShape, TheIdAndFitArePartOfTheCanonicalForm) {
  const std::string scene = R"({"objects": [{"shape": "model", "model": ")" + kId + R"(", "fit": false}]})";
  const ParseResult parsed = parse_scene_text(scene, limits);
  ASSERT_TRUE(parsed.ok());
  const std::string text = canonical_text(*parsed.scene);
  EXPECT_NE(text.find("\"model\":\"" + kId + "\""), std::string::npos) << text;
  EXPECT_NE(text.find("\"fit\":false"), std::string::npos) << text;
  EXPECT_EQ(canonical_json(*parsed.scene).dump(), nlohmann::json::parse(text).dump());
  // It parses back to the same scene (as a worker re-reads it).
  const ParseResult again = parse_scene_text(text, limits);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*again.scene, *parsed.scene);
  // Another id, another canonical text (so another ETag).
  ModelInfo other = catalog.models[kId];
  other.id = "sha256:" + std::string(64, 'b');
  catalog.models[other.id] = other;
  std::string changed = scene;
  changed.replace(changed.find(kId), kId.size(), other.id);
  EXPECT_NE(canonical_text(*parse_scene_text(changed, limits).scene), text);
}

TEST(FitMatrix, MapsTheBoundsIntoTheUnitSphere) {
  const glm::dmat4 m = fit_matrix({-1, 2, 10}, {3, 4, 14});
  const glm::dvec3 low = m * glm::dvec4(-1, 2, 10, 1), high = m * glm::dvec4(3, 4, 14, 1);
  EXPECT_NEAR(glm::length(high - low), 2, 1e-12);
  EXPECT_NEAR(glm::length(low + high), 0, 1e-12);
  // A single point is only centred.
  EXPECT_EQ(fit_matrix({1, 1, 1}, {1, 1, 1})[0][0], 1);
}

}  // namespace
}  // namespace glint
