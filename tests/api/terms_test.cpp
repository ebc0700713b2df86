// The scene's "terms" (api/terms.h): validated with JSON Pointers, written
// in one order by the canonical form and left out of it when absent, and
// select_terms() splitting the equation into parts that add up to the whole
// (light_point() in double; the images are tested in
// tests/renderer/terms_render_test.cpp).
#include <gtest/gtest.h>

#include <random>

#include "api/canonical.h"
#include "api/lighting.h"
#include "api/terms.h"
#include "tests/api/api_test_helpers.h"

namespace glint {
namespace {

using test::parse;
using test::parse_ok;

constexpr const char* kTwoLights =
    R"({"lights": [{"position": [1, 2, 3, 0]}, {"position": [0, 1, 2, 1], "diffuse": 0.5}], "terms": %s})";

std::string with_terms(const std::string& terms) {
  char text[512];
  std::snprintf(text, sizeof text, kTwoLights, terms.c_str());
  return text;
}

const Problem* only_problem(const ParseResult& result) {
  return result.problems.size() == 1 ? &result.problems.front() : nullptr;
}

TEST(Terms, AbsentDrawsEverythingAndLeavesTheCanonicalTextAsItWas) {
  const Scene scene = parse_ok(R"({"lights": [{"position": [1, 2, 3, 0]}]})");
  EXPECT_TRUE(scene.terms.empty());
  EXPECT_EQ(canonical_text(scene).find("terms"), std::string::npos);
  EXPECT_FALSE(canonical_json(scene).contains("terms"));
  EXPECT_EQ(select_terms(scene), scene);
}

TEST(Terms, AreSortedSoEqualSelectionsShareTheirText) {
  const Scene a = parse_ok(with_terms(R"(["light:1", "specular", "emission"])"));
  const Scene b = parse_ok(with_terms(R"(["emission", "light:1", "specular"])"));
  EXPECT_EQ(a.terms, (std::vector<std::string>{"emission", "specular", "light:1"}));
  EXPECT_EQ(canonical_text(a), canonical_text(b));
  EXPECT_EQ(canonical_text(a), canonical_json(a).dump());
  EXPECT_EQ(parse_ok(canonical_text(a)), a);  // round trip
  EXPECT_NE(canonical_text(a), canonical_text(parse_ok(with_terms(R"(["emission"])"))));
}

TEST(Terms, ProblemsNameTheEntry) {
  struct Case {
    const char* terms;
    const char* pointer;
    const char* code;
  };
  for (const Case& c : {Case{R"(["diffuse", "shiny"])", "/terms/1", "invalid_value"},
                        Case{R"(["light:2"])", "/terms/0", "out_of_range"},  // two lights: 0 and 1
                        Case{R"(["light:01"])", "/terms/0", "invalid_value"},
                        Case{R"(["light:-1"])", "/terms/0", "invalid_value"},
                        Case{R"(["ambient", "diffuse", "ambient"])", "/terms/2", "duplicate_term"},
                        Case{R"(["light:1", "light:1"])", "/terms/1", "duplicate_term"},
                        Case{R"([])", "/terms", "wrong_length"},
                        Case{R"("diffuse")", "/terms", "wrong_type"},
                        Case{R"([3])", "/terms/0", "wrong_type"}}) {
    const ParseResult result = parse(with_terms(c.terms));
    const Problem* problem = only_problem(result);
    ASSERT_NE(problem, nullptr) << c.terms << ": " << result.problems.size() << " problems";
    EXPECT_EQ(problem->pointer, c.pointer) << c.terms;
    EXPECT_EQ(problem->code, c.code) << c.terms << ": " << problem->message;
  }
  // The light index is checked against the lights wherever "terms" stands.
  EXPECT_TRUE(parse(R"({"terms": ["light:1"], "lights": [{}, {}]})").ok());
  EXPECT_FALSE(parse(R"({"terms": ["light:1"], "lights": [{}]})").ok());
  // The message says what is allowed and what was given.
  const ParseResult unknown = parse(with_terms(R"(["shiny"])"));
  ASSERT_FALSE(unknown.problems.empty());
  EXPECT_NE(unknown.problems[0].message.find("\"shiny\""), std::string::npos);
  EXPECT_NE(unknown.problems[0].message.find("light:N"), std::string::npos);
}

TEST(Terms, SelectTermsZeroesWhatIsLeftOut) {
  const Scene scene = parse_ok(R"({"lightModel": {"ambient": 0.3},
      "lights": [{"color": [0.2, 0.4, 0.6]}, {"color": [0.5, 0.5, 0.5]}],
      "objects": [{"shape": "sphere", "material": {"emission": 0.1}}], "terms": ["diffuse", "light:1"]})");
  const Scene s = select_terms(scene);
  EXPECT_TRUE(s.terms.empty());
  EXPECT_EQ(s.light_model.ambient, Color(0, 0, 0, 1));
  EXPECT_EQ(s.objects[0].material.emission, Color(0, 0, 0, 1));
  EXPECT_EQ(s.lights[0].ambient, Color(0, 0, 0, 1));
  EXPECT_EQ(s.lights[0].specular, Color(0, 0, 0, 1));
  EXPECT_EQ(s.lights[0].diffuse, scene.lights[0].diffuse);  // "diffuse": every light's
  EXPECT_EQ(s.lights[1], scene.lights[1]);                   // "light:1": all of it
  EXPECT_EQ(s.objects[0].material.diffuse, scene.objects[0].material.diffuse);  // alpha kept
}

// Random points, lights and materials with small colours (no clamping): the
// five disjoint terms' colours add up to the full one, and so do the lights'.
TEST(Terms, DisjointTermsAddUpToTheWholeEquation) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> unit(0, 1), signed_unit(-1, 1);
  auto small = [&] { return Color(0.15 * unit(rng), 0.15 * unit(rng), 0.15 * unit(rng), 1); };
  for (int trial = 0; trial < 300; ++trial) {
    Scene scene;
    scene.light_model.ambient = small();
    scene.light_model.local_viewer = trial % 2 == 0;
    scene.light_model.color_control = trial % 3 == 0 ? ColorControl::separate_specular : ColorControl::single;
    scene.light_model.specular_term = trial % 5 == 0 ? SpecularTerm::reflection : SpecularTerm::half_vector;
    scene.lights.clear();
    const int lights = 1 + trial % 4;
    for (int i = 0; i < lights; ++i) {
      Light light = default_light(i);
      light.position = glm::dvec4(signed_unit(rng), signed_unit(rng), 1 + unit(rng), trial % 2);
      light.ambient = small(), light.diffuse = small(), light.specular = small();
      if (i == 1) light.spot_cutoff_deg = 60, light.spot_exponent = 2;
      scene.lights.push_back(light);
    }
    Object object;
    object.material = {small(), small(), small(), small(), 1 + 60 * unit(rng)};
    scene.objects.push_back(object);
    const glm::dvec3 position(signed_unit(rng), signed_unit(rng), -3);
    const glm::dvec3 normal(signed_unit(rng), signed_unit(rng), 1);
    auto colour = [&](const Scene& s) {
      return glm::dvec3(light_point(s.light_model, eye_lights(s), s.objects[0].material, position, normal).sum());
    };
    const glm::dvec3 full = colour(scene);
    glm::dvec3 by_term(0), by_light(0);
    for (const char* term : {"emission", "globalAmbient", "ambient", "diffuse", "specular"}) {
      Scene part = scene;
      part.terms = {term};
      by_term += colour(select_terms(part));
    }
    Scene rest = scene;
    rest.terms = {"emission", "globalAmbient"};
    by_light += colour(select_terms(rest));
    for (int i = 0; i < lights; ++i) {
      Scene part = scene;
      part.terms = {"light:" + std::to_string(i)};
      by_light += colour(select_terms(part));
    }
    ASSERT_LT(glm::length(full - by_term), 1e-12) << trial;
    ASSERT_LT(glm::length(full - by_light), 1e-12) << trial;
  }
}

// The report is the sum: its terms add up to c_pri + c_sec before the clamps.
TEST(Terms, LightPointReportsTheTermsItSums) {
  Scene scene;
  scene.lights.push_back(default_light(1));
  scene.lights[1].position = glm::dvec4(0, 1, 1, 1);
  scene.lights[1].diffuse = Color(0.5, 0.2, 0.1, 1);
  scene.lights[1].specular = Color(1, 1, 1, 1);
  scene.lights[1].linear_attenuation = 0.5;
  Material material;
  material.specular = Color(0.6, 0.6, 0.6, 1);
  material.emission = Color(0.1, 0, 0, 1);
  material.shininess = 20;
  const glm::dvec3 position(0.2, 0.1, -4), normal(0.1, 0.3, 1);
  LightingReport report;
  const std::vector<EyeLight> lights = eye_lights(scene);
  const LitColor with = light_point(scene.light_model, lights, material, position, normal, &report);
  const LitColor without = light_point(scene.light_model, lights, material, position, normal);
  EXPECT_EQ(with.primary, without.primary);  // asking for the report changes no bit
  ASSERT_EQ(report.lights.size(), 2u);
  glm::dvec3 sum = report.emission + report.global_ambient;
  for (const LightTermReport& term : report.lights) sum += term.ambient + term.diffuse + term.specular;
  EXPECT_LT(glm::length(sum - (report.primary + report.secondary)), 1e-15);
  EXPECT_EQ(glm::dvec3(with.primary), glm::clamp(report.primary, 0.0, 1.0));
  EXPECT_TRUE(report.lights[1].positional);
  EXPECT_GT(report.lights[1].distance, 0);
  EXPECT_DOUBLE_EQ(report.lights[1].attenuation, 1 / (1 + 0.5 * report.lights[1].distance));
}

}  // namespace
}  // namespace glint
