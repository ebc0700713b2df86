// canonical_json: parse(canonical(s)) == s on every example and on random
// scenes; equivalent inputs give the same text; different scenes do not.
#include "api/canonical.h"

#include <gtest/gtest.h>

#include <random>

#include "api/presets.h"
#include "api_test_helpers.h"

namespace glint {
namespace {

using nlohmann::json;
using test::parse_ok;

void expect_round_trip(const Scene& scene, const std::string& label) {
  const json canonical = canonical_json(scene);
  const ParseResult again = parse_scene(canonical);
  ASSERT_TRUE(again.ok()) << label << ": " << to_string(again.problems.at(0)) << "\n"
                          << canonical.dump();
  EXPECT_EQ(*again.scene, scene) << label;
  EXPECT_EQ(canonical_text(*again.scene), canonical_text(scene)) << label;
  EXPECT_EQ(canonical_text(scene), canonical.dump()) << label;  // written without the document
}

TEST(Canonical, RoundTripsEveryExampleGoldenAndPreset) {
  for (const std::string& text : test::example_scenes()) expect_round_trip(parse_ok(text), text);
  for (const auto& path : test::golden_scene_files())
    expect_round_trip(parse_ok(test::read_text(path)), path.string());
  for (const PresetInfo& preset : list_presets())
    expect_round_trip(*parse_scene(*preset_scene(preset.name)).scene, preset.name);
}

// A random valid scene document, covering every field's range.
class RandomScene {
 public:
  explicit RandomScene(unsigned seed) : rng_(seed) {}

  json document() {
    json d = json::object();
    maybe(d, "width", integer(1, 4096));
    maybe(d, "height", integer(1, 4096));
    maybe(d, "background", color());
    maybe(d, "samples", json(1 << integer(0, 3)));
    maybe(d, "format", pick({"png", "png16", "exr"}));
    maybe(d, "shadeModel", pick({"flat", "smooth", "phong"}));
    maybe(d, "detail", pick({"fixed", "auto"}));
    maybe(d, "maxPixelError", number(0.05, 4));
    maybe(d, "maxShadingError", number(0.25, 8));
    maybe(d, "lightModel",
          json{{"ambient", color()},
               {"twoSide", coin()},
               {"colorControl", pick({"single", "separateSpecular"})}});
    if (coin()) {
      d["lights"] = json::array();
      for (int i = integer(0, 8); i > 0; --i) d["lights"].push_back(light());
    }
    d["materials"] = {{"a", material()}, {"b", material()}};
    d["objects"] = json::array();
    for (int i = integer(0, 4); i > 0; --i) d["objects"].push_back(object());
    return d;
  }

 private:
  bool coin() { return std::uniform_int_distribution<int>(0, 1)(rng_) == 1; }
  int integer(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  double number(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(rng_);
  }
  json pick(std::initializer_list<const char*> names) {
    return *(names.begin() + integer(0, static_cast<int>(names.size()) - 1));
  }
  void maybe(json& d, const char* key, json value) {
    if (coin()) d[key] = std::move(value);
  }
  json vec(int n, double lo = -3, double hi = 3) {
    json v = json::array();
    for (int i = 0; i < n; ++i) v.push_back(number(lo, hi));
    return v;
  }
  json color() {
    switch (integer(0, 2)) {
      case 0:
        return number(-1, 2);
      case 1:
        return vec(3, 0, 1);
      default:
        return vec(4, 0, 1);
    }
  }
  json light() {
    json l = json::object();
    maybe(l, "enabled", coin());
    maybe(l, "position", json{number(-5, 5), number(-5, 5), number(1, 5), integer(0, 1)});
    maybe(l, "space", pick({"world", "eye"}));
    maybe(l, "color", color());
    maybe(l, coin() ? "diffuse" : "specular", color());
    maybe(l, "constantAttenuation", number(0.1, 2));
    maybe(l, "quadraticAttenuation", number(0, 1));
    maybe(l, "spotCutoff", coin() ? json(180) : json(number(0, 90)));
    maybe(l, "spotExponent", number(0, 128));
    maybe(l, "spotDirection", json{number(-1, 1), number(-1, 1), -1});
    return l;
  }
  json material() {
    json m = json::object();
    maybe(m, "color", color());
    maybe(m, "specular", color());
    maybe(m, "emission", color());
    maybe(m, "shininess", number(0, 128));
    return m;
  }
  json shape(json& o) {
    switch (integer(0, 5)) {
      case 0:
        o["radius"] = number(0.1, 3), o["slices"] = integer(3, 40);
        return "sphere";
      case 1:
        o["base"] = number(0.1, 2), o["stacks"] = integer(1, 9);
        return "cone";
      case 2:
        o["innerRadius"] = number(0.1, 0.5), o["rings"] = integer(3, 40);
        return "torus";
      case 3:
        o["innerRadius"] = number(0, 0.5), o["loops"] = integer(1, 4);
        return "disk";
      case 4:
        o["subdivisions"] = {integer(1, 9), integer(1, 9)};
        return "square";
      default:
        o["positions"] = vec(9);
        return "mesh";
    }
  }
  json step() {
    switch (integer(0, 3)) {
      case 0:
        return {{"translate", vec(3)}};
      case 1:
        return {{"rotate", json{number(-360, 360), 0.5, 1, number(-1, 1)}}};
      case 2:
        return {{"scale", coin() ? json(number(0.5, 2)) : vec(3, 0.5, 2)}};
      default:
        return {{"matrix", {2, 0, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 1, 2, 3, 1}}};
    }
  }
  json object() {
    json o = json::object();
    o["shape"] = shape(o);
    if (coin()) o["material"] = coin() ? json("a") : material();
    if (coin()) o["backMaterial"] = "b";
    maybe(o, "shadeModel", pick({"flat", "smooth", "phong"}));
    if (coin()) {
      o["detail"] = pick({"fixed", "auto"});
      if (o["detail"] == "auto")  // an object's own auto may not give what auto chooses
        for (const char* chosen : {"slices", "stacks", "sides", "rings", "subdivisions"}) o.erase(chosen);
    }
    o["transform"] = json::array();
    for (int i = integer(0, 3); i > 0; --i) o["transform"].push_back(step());
    return o;
  }

  std::mt19937 rng_;
};

TEST(Canonical, RoundTripsRandomScenes) {
  for (unsigned seed = 1; seed <= 300; ++seed) {
    const json document = RandomScene(seed).document();
    const ParseResult result = parse_scene(document);
    ASSERT_TRUE(result.ok()) << "seed " << seed << ": " << to_string(result.problems.at(0));
    expect_round_trip(*result.scene, "seed " + std::to_string(seed));
    if (HasFatalFailure()) return;
  }
}

TEST(Canonical, EquivalentInputsGiveTheSameText) {
  const auto same = [](const char* a, const char* b) {
    EXPECT_EQ(canonical_text(parse_ok(a)), canonical_text(parse_ok(b))) << a << "\nvs " << b;
  };
  same(R"({"background": 0.5})", R"({"background": [0.5, 0.5, 0.5, 1]})");
  same(R"({"background": [0.5, 0.5, 0.5]})", R"({"background": [0.5, 0.5, 0.5, 1.0]})");
  same("{}", R"({"width": 512, "height": 512, "samples": 1, "format": "png",
      "shadeModel": "smooth", "lights": [{"diffuse": 1, "specular": [1, 1, 1], "ambient": 0}],
      "camera": {"eye": [0, 0, 5], "fovy": 45}, "materials": {}, "objects": []})");
  same(R"({"lights": [{"color": [1, 0, 0]}]})",
       R"({"lights": [{"ambient": [1, 0, 0], "diffuse": [1, 0, 0], "specular": [1, 0, 0, 1]}]})");
  same(R"({"objects": [{"shape": "cube", "material": "m"}], "materials": {"m": {"color": 0.3}}})",
       R"({"objects": [{"shape": "cube", "material": {"ambient": 0.3, "diffuse": 0.3},
           "backMaterial": {"ambient": 0.3, "diffuse": 0.3}}]})");
  same(R"({"objects": [{"shape": "cone"}]})",
       R"({"objects": [{"shape": "cone", "stacks": 8, "slices": 32, "transform": []}]})");
  same(R"({"objects": [{"shape": "cube", "transform": [{"scale": 2}]}]})",
       R"({"objects": [{"shape": "cube", "transform": [{"scale": [2, 2, 2]}]}]})");
  same(R"({"shadeModel": "flat", "objects": [{"shape": "cube"}]})",
       R"({"shadeModel": "flat", "objects": [{"shape": "cube", "shadeModel": "flat"}]})");
  same(R"({"camera": {"eye": [0, -0.0, 5]}})", R"({"camera": {"eye": [0, 0, 5]}})");
  // Under a scene-wide auto, counts auto chooses change nothing drawn.
  same(R"({"detail": "auto", "objects": [{"shape": "sphere", "slices": 7, "stacks": 5}]})",
       R"({"detail": "auto", "objects": [{"shape": "sphere"}]})");
  // With nothing automatic, auto's targets change nothing drawn either.
  same(R"({"maxPixelError": 0.1, "maxShadingError": 3, "objects": [{"shape": "sphere"}]})",
       R"({"objects": [{"shape": "sphere"}]})");
}

// An object's own auto may not give what auto chooses, so the canonical text
// must not write it either: the worker parses exactly that text.
TEST(Canonical, AutoObjectsOmitWhatAutoChooses) {
  const json canonical = canonical_json(parse_ok(
      R"({"objects": [{"shape": "sphere", "detail": "auto"}, {"shape": "sphere", "slices": 9}]})"));
  EXPECT_FALSE(canonical["objects"][0].contains("slices"));
  EXPECT_FALSE(canonical["objects"][0].contains("stacks"));
  EXPECT_EQ(canonical["objects"][1]["slices"], 9);
  EXPECT_TRUE(parse_scene(canonical).ok());
}

TEST(Canonical, DifferentScenesGiveDifferentText) {
  const std::string base = canonical_text(parse_ok("{}"));
  for (const char* other :
       {R"({"width": 511})", R"({"lights": []})", R"({"lights": [{}, {}]})",
        R"({"camera": {"fovy": 46}})", R"({"lightModel": {"twoSide": true}})",
        R"({"objects": [{"shape": "cube"}]})", R"({"lights": [{"spotExponent": 1}]})"})
    EXPECT_NE(canonical_text(parse_ok(other)), base) << other;
  EXPECT_NE(canonical_text(parse_ok(R"({"objects": [{"shape": "cube", "transform": [
                {"translate": [1, 0, 0]}, {"rotate": [90, 0, 0, 1]}]}]})")),
            canonical_text(parse_ok(R"({"objects": [{"shape": "cube", "transform": [
                {"rotate": [90, 0, 0, 1]}, {"translate": [1, 0, 0]}]}]})")));
}

TEST(Canonical, WritesEveryFieldWithFourNumberColoursAndOnlyTheKindsParameters) {
  const json c =
      canonical_json(parse_ok(R"({"objects": [{"shape": "cube", "material": {"color": 0.5}},
      {"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0]}]})"));
  EXPECT_EQ(c["background"], json({0.0, 0.0, 0.0, 1.0}));
  EXPECT_EQ(c["lights"].size(), 1u);
  EXPECT_EQ(c["lights"][0].size(), 12u);  // every light field but the color shorthand
  EXPECT_FALSE(c["lights"][0].contains("color"));
  EXPECT_EQ(c["lights"][0]["diffuse"], json({1.0, 1.0, 1.0, 1.0}));
  EXPECT_EQ(c["camera"].size(), 11u);
  EXPECT_EQ(c["lightModel"].size(), 5u);
  const json& cube = c["objects"][0];
  EXPECT_EQ(cube["shape"], "cube");
  EXPECT_EQ(cube["size"], 1.0);
  EXPECT_FALSE(cube.contains("radius"));
  EXPECT_EQ(cube["material"]["ambient"], json({0.5, 0.5, 0.5, 1.0}));
  EXPECT_EQ(cube["backMaterial"], cube["material"]);
  EXPECT_EQ(cube["shadeModel"], "smooth");
  EXPECT_EQ(cube["transform"], json::array());
  const json& mesh = c["objects"][1];
  EXPECT_EQ(mesh["positions"].size(), 9u);
  EXPECT_FALSE(mesh.contains("normals"));  // absent stays absent
  EXPECT_FALSE(mesh.contains("indices"));
  EXPECT_FALSE(mesh.contains("size"));
  EXPECT_EQ(c["materials"], json::object());  // inlined into the objects
}

TEST(Canonical, TextIsCompactJson) {
  const std::string text = canonical_text(Scene{});
  EXPECT_EQ(text.find(' '), std::string::npos);
  EXPECT_EQ(text.find('\n'), std::string::npos);
  EXPECT_EQ(json::parse(text), canonical_json(Scene{}));
}

}  // namespace
}  // namespace glint
