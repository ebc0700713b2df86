// parse_scene's rejections: each with its exact pointer, code and message;
// several at once in document order; hostile input (overflow, 1e400,
// invalid UTF-8, malformed text).
#include <gtest/gtest.h>

#include <cmath>

#include "api_test_helpers.h"

namespace glint {
namespace {

struct Case {
  const char* text;
  const char* pointer;
  const char* code;
  const char* message_part;  // the message must contain it
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.text; }

class Rejects : public testing::TestWithParam<Case> {};

TEST_P(Rejects, WithOneProblemAtThePointer) {
  const Case& c = GetParam();
  const ParseResult result = test::parse(c.text);
  EXPECT_FALSE(result.scene.has_value());
  ASSERT_EQ(result.problems.size(), 1u)
      << (result.problems.empty() ? "" : to_string(result.problems[0]))
      << (result.problems.size() > 1 ? "\n" + to_string(result.problems[1]) : "");
  const Problem& p = result.problems[0];
  EXPECT_EQ(p.pointer, c.pointer) << to_string(p);
  EXPECT_EQ(p.code, c.code) << to_string(p);
  EXPECT_NE(p.message.find(c.message_part), std::string::npos) << to_string(p);
}

INSTANTIATE_TEST_SUITE_P(
    TopLevel, Rejects,
    testing::Values(
        Case{"[]", "", "wrong_type", "expected object, got array []"},
        Case{"null", "", "wrong_type", "expected object, got null"},
        Case{R"({"width": 0})", "/width", "out_of_range", "expected integer in [1, 4096]"},
        Case{R"({"height": 4097})", "/height", "out_of_range", "got 4097"},
        Case{R"({"width": 1.5})", "/width", "wrong_type", "expected integer, got number 1.5"},
        Case{R"({"width": "512"})", "/width", "wrong_type", "expected integer, got string \"512\""},
        Case{R"({"width": 4294967297})", "/width", "out_of_range", "got 4294967297"},
        Case{R"({"width": -4294967295})", "/width", "out_of_range", "got -4294967295"},
        Case{R"({"width": 1e300})", "/width", "out_of_range", "expected integer"},
        Case{R"({"samples": 3})", "/samples", "invalid_value", "expected a power of two"},
        Case{R"({"samples": 16})", "/samples", "out_of_range", "in [1, 8] (this server's limit)"},
        Case{R"({"samples": 0})", "/samples", "out_of_range", "got 0"},
        Case{R"({"samples": 4294967300})", "/samples", "out_of_range", "got 4294967300"},
        Case{R"({"format": "jpg"})", "/format", "invalid_value",
             R"(expected one of "png", "png16", "exr", got "jpg")"},
        Case{R"({"format": 1})", "/format", "wrong_type", "expected string, got number 1"},
        Case{R"({"shadeModel": "gouraud"})", "/shadeModel", "invalid_value", "\"phong\""},
        Case{R"({"background": [1, 0]})", "/background", "wrong_length",
             "expected a color of 3 or 4 numbers, got 2"},
        Case{R"({"background": [1, 0, 0, 1, 0]})", "/background", "wrong_length", "got 5"},
        Case{R"({"background": [1, "0", 0]})", "/background/1", "wrong_type",
             "expected number, got string \"0\""},
        Case{R"({"background": "red"})", "/background", "wrong_type",
             "expected color ([r,g,b], [r,g,b,a] or a gray number), got string \"red\""},
        Case{R"({"background": true})", "/background", "wrong_type", "got boolean true"},
        Case{R"({"widht": 5})", "/widht", "unknown_field", "(did you mean \"width\"?)"},
        Case{R"({"title": "x"})", "/title", "unknown_field", "got \"title\""},
        Case{R"({"camera": []})", "/camera", "wrong_type", "expected object, got array"},
        Case{R"({"lights": {}})", "/lights", "wrong_type", "expected array, got object"},
        Case{R"({"materials": []})", "/materials", "wrong_type", "expected object"},
        Case{R"({"objects": {}})", "/objects", "wrong_type", "expected array"},
        Case{R"({"lights": [{},{},{},{},{},{},{},{},{}]})", "/lights", "too_many_lights",
             "expected at most 8 lights (GL_MAX_LIGHTS), got 9"}));

INSTANTIATE_TEST_SUITE_P(
    Camera, Rejects,
    testing::Values(
        Case{R"({"camera": {"fovy": 0}})", "/camera/fovy", "out_of_range", "in (0, 180)"},
        Case{R"({"camera": {"fovy": 180}})", "/camera/fovy", "out_of_range", "got 180"},
        Case{R"({"camera": {"near": 0}})", "/camera/near", "out_of_range",
             "expected > 0 with a perspective projection, got 0"},
        Case{R"({"camera": {"near": -1}})", "/camera/near", "out_of_range", "got -1"},
        Case{R"({"camera": {"near": 5, "far": 5}})", "/camera/far", "out_of_range",
             "expected > near (5)"},
        Case{R"({"camera": {"near": 5, "far": 1}})", "/camera/far", "out_of_range", "got 1"},
        Case{R"({"camera": {"projection": "ortho", "near": 2, "far": 2}})", "/camera/far",
             "out_of_range", "expected a value different from near (2), got 2"},
        Case{R"({"camera": {"projection": "ortho", "left": 1, "right": 1}})", "/camera/right",
             "out_of_range", "different from left"},
        Case{R"({"camera": {"projection": "ortho", "bottom": 3, "top": 3}})", "/camera/top",
             "out_of_range", "different from bottom"},
        Case{R"({"camera": {"projection": "orthographic"}})", "/camera/projection", "invalid_value",
             "\"ortho\""},
        Case{R"({"camera": {"eye": [0, 0, 0], "center": [0, 0, 0]}})", "/camera/center",
             "degenerate_view", "different from eye"},
        Case{R"({"camera": {"eye": [0, 5, 0]}})", "/camera/up", "degenerate_view",
             "not parallel to center - eye"},
        Case{R"({"camera": {"up": [0, 0, 0]}})", "/camera/up", "degenerate_view", "non-zero"},
        Case{R"({"camera": {"eye": [0, 0]}})", "/camera/eye", "wrong_length",
             "expected 3 numbers, got 2"},
        Case{R"({"camera": {"eye": 5}})", "/camera/eye", "wrong_type",
             "expected array of 3 numbers, got number 5"},
        Case{R"({"camera": {"eyes": [0, 0, 5]}})", "/camera/eyes", "unknown_field",
             "did you mean \"eye\""}));

INSTANTIATE_TEST_SUITE_P(
    LightModel, Rejects,
    testing::Values(Case{R"({"lightModel": {"twoSide": 1}})", "/lightModel/twoSide", "wrong_type",
                         "expected boolean, got number 1"},
                    Case{R"({"lightModel": {"colorControl": "separate"}})",
                         "/lightModel/colorControl", "invalid_value", "\"separateSpecular\""},
                    Case{R"({"lightModel": {"specularTerm": "phong"}})", "/lightModel/specularTerm",
                         "invalid_value", "\"halfVector\", \"reflection\""},
                    Case{R"({"lightModel": {"twoSided": true}})", "/lightModel/twoSided",
                         "unknown_field", "did you mean \"twoSide\""}));

INSTANTIATE_TEST_SUITE_P(
    Lights, Rejects,
    testing::Values(
        Case{R"({"lights": [{}, {"spotCutoff": 120}]})", "/lights/1/spotCutoff", "out_of_range",
             "expected number in [0, 90] or exactly 180, got 120"},
        Case{R"({"lights": [{"spotCutoff": -1}]})", "/lights/0/spotCutoff", "out_of_range", "-1"},
        Case{R"({"lights": [{"spotExponent": 129}]})", "/lights/0/spotExponent", "out_of_range",
             "in [0, 128]"},
        Case{R"({"lights": [{"linearAttenuation": -0.5}]})", "/lights/0/linearAttenuation",
             "out_of_range", "expected number >= 0, got -0.5"},
        Case{R"({"lights": [{"constantAttenuation": 0}]})", "/lights/0/constantAttenuation",
             "zero_attenuation", "not all 0"},
        Case{R"({"lights": [{"spotCutoff": 30, "spotDirection": [0, 0, 0]}]})",
             "/lights/0/spotDirection", "zero_vector", "non-zero direction for a spotlight"},
        Case{R"({"lights": [{"position": [0, 0, 1]}]})", "/lights/0/position", "wrong_length",
             "expected 4 numbers, got 3"},
        Case{R"({"lights": [{"space": "camera"}]})", "/lights/0/space", "invalid_value",
             "\"world\", \"eye\""},
        Case{R"({"lights": [{"enabled": "yes"}]})", "/lights/0/enabled", "wrong_type",
             "expected boolean"},
        Case{R"({"lights": [{"color": [1, 1]}]})", "/lights/0/color", "wrong_length", "got 2"},
        Case{R"({"lights": [5]})", "/lights/0", "wrong_type", "expected object, got number 5"},
        Case{R"({"lights": [{"diffuse": [1, 1, 1], "shinyness": 3}]})", "/lights/0/shinyness",
             "unknown_field", "\"spotExponent\""}));

INSTANTIATE_TEST_SUITE_P(
    Materials, Rejects,
    testing::Values(
        Case{R"({"materials": {"m": {"shininess": 200}}})", "/materials/m/shininess",
             "out_of_range", "in [0, 128], got 200"},
        Case{R"({"materials": {"m": {"shinyness": 20}}})", "/materials/m/shinyness",
             "unknown_field", "(did you mean \"shininess\"?)"},
        Case{R"({"materials": {"a/b~c": {"x": 1}}})", "/materials/a~1b~0c/x", "unknown_field",
             "got \"x\""},
        Case{R"({"materials": {"m": 1}})", "/materials/m", "wrong_type", "expected object"},
        Case{R"({"objects": [{"shape": "cube", "material": "red"}], "materials": {"blue": {}}})",
             "/objects/0/material", "unknown_material",
             "expected the name of a material in /materials (\"blue\") or of a classic material ("},
        Case{R"({"objects": [{"shape": "cube", "backMaterial": "red"}]})",
             "/objects/0/backMaterial", "unknown_material", "(none defined)"},
        Case{R"({"objects": [{"shape": "cube", "material": 3}]})", "/objects/0/material",
             "wrong_type", "expected material object or the name of one (string), got number 3"},
        Case{R"({"objects": [{"shape": "cube", "material": {"emision": 1}}]})",
             "/objects/0/material/emision", "unknown_field", "did you mean \"emission\""}));

INSTANTIATE_TEST_SUITE_P(
    Objects, Rejects,
    testing::Values(
        Case{R"({"objects": [{}]})", "/objects/0/shape", "missing_field",
             "expected a shape (required), one of \"sphere\""},
        Case{R"({"objects": [{"shape": "sphear"}]})", "/objects/0/shape", "invalid_value",
             "got \"sphear\""},
        Case{R"({"objects": [{"shape": {"type": "sphere"}}]})", "/objects/0/shape", "wrong_type",
             "expected string, got object"},
        Case{R"({"objects": [{"shape": "sphear", "radius": 2}]})", "/objects/0/shape",
             "invalid_value", "\"sphere\""},  // its parameters cannot be checked: one problem
        Case{R"({"objects": [{"shape": "sphere", "height": 2}]})", "/objects/0/height",
             "unknown_field", "got \"height\""},
        Case{R"({"objects": [{"shape": "cube", "radius": 2}]})", "/objects/0/radius",
             "unknown_field", "\"size\""},
        Case{R"({"objects": [{"shape": "tetrahedron", "size": 2}]})", "/objects/0/size",
             "unknown_field", "got \"size\""},
        Case{R"({"objects": [{"shape": "cube", "colour": 2}]})", "/objects/0/colour",
             "unknown_field", "\"shadeModel\""},
        Case{R"({"objects": [{"shape": "sphere", "radius": 0}]})", "/objects/0/radius",
             "out_of_range", "expected number > 0, got 0"},
        Case{R"({"objects": [{"shape": "sphere", "slices": 2}]})", "/objects/0/slices",
             "out_of_range", "expected integer in [3, 1024], got 2"},
        Case{R"({"objects": [{"shape": "sphere", "stacks": 1}]})", "/objects/0/stacks",
             "out_of_range", "in [2, 1024]"},
        Case{R"({"objects": [{"shape": "cone", "stacks": 0}]})", "/objects/0/stacks",
             "out_of_range", "in [1, 1024]"},
        Case{R"({"objects": [{"shape": "sphere", "slices": 1025}]})", "/objects/0/slices",
             "out_of_range", "got 1025"},
        // Wrapping 4294967299 to int would give a valid 3: it must not.
        Case{R"({"objects": [{"shape": "cylinder", "slices": 240}]})", "/objects/0/slices",
             "out_of_range", "expected integer in [3, 239]"},
        Case{R"({"objects": [{"shape": "disk", "slices": 240}]})", "/objects/0/slices",
             "out_of_range", "expected integer in [3, 239]"},
        Case{R"({"objects": [{"shape": "sphere", "slices": 4294967299}]})", "/objects/0/slices",
             "out_of_range", "got 4294967299"},
        Case{R"({"objects": [{"shape": "torus", "innerRadius": 0}]})", "/objects/0/innerRadius",
             "out_of_range", "> 0"},
        Case{R"({"objects": [{"shape": "torus", "sides": 2}]})", "/objects/0/sides", "out_of_range",
             "in [3, 1024]"},
        Case{R"({"objects": [{"shape": "disk", "innerRadius": -0.1}]})", "/objects/0/innerRadius",
             "out_of_range", ">= 0"},
        Case{R"({"objects": [{"shape": "disk", "innerRadius": 1}]})", "/objects/0/innerRadius",
             "out_of_range", "expected < outerRadius (1), got 1"},
        Case{R"({"objects": [{"shape": "disk", "loops": 0}]})", "/objects/0/loops", "out_of_range",
             "in [1, 1024]"},
        Case{R"({"objects": [{"shape": "square", "subdivisions": [1, 0]}]})",
             "/objects/0/subdivisions/1", "out_of_range", "got 0"},
        Case{R"({"objects": [{"shape": "square", "subdivisions": 2}]})", "/objects/0/subdivisions",
             "wrong_type", "expected array of 2 integers"},
        Case{R"({"objects": [{"shape": "teapot", "size": -1}]})", "/objects/0/size", "out_of_range",
             "> 0"},
        Case{R"({"objects": [{"shape": "cube", "shadeModel": "faceted"}]})",
             "/objects/0/shadeModel", "invalid_value", "\"flat\""},
        Case{R"({"objects": [7]})", "/objects/0", "wrong_type", "expected object, got number 7"}));

INSTANTIATE_TEST_SUITE_P(
    Meshes, Rejects,
    testing::Values(
        Case{R"({"objects": [{"shape": "mesh"}]})", "/objects/0/positions", "missing_field",
             "required for a mesh"},
        Case{R"({"objects": [{"shape": "mesh", "positions": []}]})", "/objects/0/positions",
             "wrong_length", "non-empty multiple of 3 numbers"},
        Case{R"({"objects": [{"shape": "mesh", "positions": [0, 0, 0, 1]}]})",
             "/objects/0/positions", "wrong_length", "got 4"},
        Case{R"({"objects": [{"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0]}]})",
             "/objects/0/positions", "wrong_length", "a multiple of 9 numbers, got 6"},
        Case{R"({"objects": [{"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0],
                              "normals": [0, 0, 1]}]})",
             "/objects/0/normals", "wrong_length",
             "expected 9 numbers (as many as positions), got 3"},
        Case{R"({"objects": [{"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0],
                              "indices": [0, 1]}]})",
             "/objects/0/indices", "wrong_length", "multiple of 3 indices"},
        Case{R"({"objects": [{"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0],
                              "indices": []}]})",
             "/objects/0/indices", "wrong_length", "got 0"},
        Case{R"({"objects": [{"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0],
                              "indices": [0, 1, 3]}]})",
             "/objects/0/indices/2", "out_of_range",
             "expected an index < the vertex count 3, got 3"},
        Case{R"({"objects": [{"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0],
                              "indices": [0, 1, -2]}]})",
             "/objects/0/indices/2", "out_of_range", "got -2"},
        Case{R"({"objects": [{"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0],
                              "indices": [0, 1, 4294967296]}]})",
             "/objects/0/indices/2", "out_of_range", "got 4294967296"},
        Case{R"({"objects": [{"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0],
                              "indices": [0, 1, 1.5]}]})",
             "/objects/0/indices/2", "wrong_type", "expected integer, got number 1.5"},
        Case{R"({"objects": [{"shape": "mesh", "positions": [0, 0, 0, 1, "x", 0, 0, 1, 0]}]})",
             "/objects/0/positions/4", "wrong_type", "expected number, got string \"x\""}));

INSTANTIATE_TEST_SUITE_P(
    Transforms, Rejects,
    testing::Values(
        Case{R"({"objects": [{"shape": "cube", "transform": {}}]})", "/objects/0/transform",
             "wrong_type", "expected array"},
        Case{R"({"objects": [{"shape": "cube", "transform": [{"translate": [1, 2]}]}]})",
             "/objects/0/transform/0/translate", "wrong_length", "expected 3 numbers, got 2"},
        Case{R"({"objects": [{"shape": "cube", "transform": [{"rotate": [90, 0, 0, 0]}]}]})",
             "/objects/0/transform/0/rotate", "zero_vector", "a non-zero axis"},
        Case{R"({"objects": [{"shape": "cube", "transform": [{"rotate": [90, 0, 1]}]}]})",
             "/objects/0/transform/0/rotate", "wrong_length", "expected 4 numbers, got 3"},
        Case{R"({"objects": [{"shape": "cube", "transform": [{"scale": 0}]}]})",
             "/objects/0/transform/0/scale", "singular_matrix", "non-zero scale factors"},
        Case{R"({"objects": [{"shape": "cube", "transform": [{"scale": [1, 0, 1]}]}]})",
             "/objects/0/transform/0/scale", "singular_matrix", "got array [1,0,1]"},
        Case{R"({"objects": [{"shape": "cube", "transform": [{"matrix": [1, 0, 0, 0, 0, 1, 0, 0,
             0, 0, 1, 0, 0, 0, 0]}]}]})",
             "/objects/0/transform/0/matrix", "wrong_length", "expected 16 numbers, got 15"},
        Case{R"({"objects": [{"shape": "cube", "transform": [{"matrix": [1, 0, 0, 0, 2, 0, 0, 0,
             0, 0, 1, 0, 0, 0, 0, 1]}]}]})",
             "/objects/0/transform/0/matrix", "singular_matrix", "invertible upper 3x3"},
        Case{R"({"objects": [{"shape": "cube", "transform": [{"translate": [1, 2, 3],
             "scale": 2}]}]})",
             "/objects/0/transform/0", "invalid_value", "expected exactly one of"},
        Case{R"({"objects": [{"shape": "cube", "transform": [{}]}]})", "/objects/0/transform/0",
             "invalid_value", "got 0 keys"},
        Case{R"({"objects": [{"shape": "cube", "transform": [{"translat": [1, 2, 3]}]}]})",
             "/objects/0/transform/0/translat", "unknown_field", "did you mean \"translate\""},
        Case{R"({"objects": [{"shape": "cube", "transform": [[1, 2, 3]]}]})",
             "/objects/0/transform/0", "wrong_type", "expected object, got array"}));

TEST(ParseErrors, AllProblemsAtOnceInDocumentOrder) {
  const ParseResult result = test::parse(R"({
      "objects": [{"shape": "sphere", "radius": -1, "height": 1}, {"shape": "cube", "material": "nope"}],
      "width": 0,
      "lights": [{"spotCutoff": 100, "bogus": 1}],
      "materials": {"m": {"shininess": -1}},
      "zzz": 1,
      "camera": {"fovy": 200}})");
  std::vector<std::string> pointers;
  for (const Problem& p : result.problems) pointers.push_back(p.pointer);
  EXPECT_EQ(pointers, (std::vector<std::string>{"/objects/0/radius", "/objects/0/height",
                                                "/objects/1/material", "/width",
                                                "/lights/0/spotCutoff", "/lights/0/bogus",
                                                "/materials/m/shininess", "/zzz", "/camera/fovy"}));
  EXPECT_FALSE(result.scene);
}

TEST(ParseErrors, TooManyProblemsAreCapped) {
  std::string text = "{";
  for (int i = 0; i < 150; ++i)
    text += (i ? "," : "") + std::string("\"k") + std::to_string(i) + "\": 1";
  const ParseResult result = test::parse(text + "}");
  ASSERT_EQ(result.problems.size(), 101u);
  EXPECT_EQ(result.problems.back().code, "too_many_problems");
  EXPECT_EQ(result.problems[99].code, "unknown_field");
}

TEST(ParseErrors, LimitsComeFromTheServer) {
  Limits limits;
  limits.max_width = 100;
  limits.max_samples = 4;
  limits.max_pixels = 50 * 50;
  limits.max_triangles = 100;
  const auto codes = [&](const char* text) {
    std::string out;
    for (const Problem& p : test::parse(text, limits).problems)
      out += p.pointer + " " + p.code + ";";
    return out;
  };
  EXPECT_EQ(codes(R"({"width": 101, "height": 10})"), "/width out_of_range;");
  EXPECT_EQ(codes(R"({"width": 100, "height": 100})"), " too_many_pixels;");
  EXPECT_EQ(codes(R"({"width": 50, "height": 50, "samples": 8})"), "/samples out_of_range;");
  EXPECT_EQ(codes(R"({"width": 50, "height": 50, "samples": 4, "objects": [{"shape": "cube"}]})"),
            "");
  EXPECT_EQ(codes(R"({"width": 50, "height": 50, "objects": [{"shape": "sphere"}]})"),
            "/objects too_many_triangles;");
  const ParseResult samples = test::parse(R"({"width": 50, "height": 50, "samples": 8})", limits);
  EXPECT_NE(samples.problems.at(0).message.find("in [1, 4]"), std::string::npos);
}

TEST(ParseErrors, NumberBeyondDoubleIsMalformedJsonWithItsPlace) {
  const ParseResult result = test::parse("{\n  \"width\": 1e400\n}");
  ASSERT_EQ(result.problems.size(), 1u);
  EXPECT_EQ(result.problems[0].code, "malformed_json");
  EXPECT_EQ(result.problems[0].pointer, "");
  EXPECT_NE(result.problems[0].message.find("line 2"), std::string::npos)
      << result.problems[0].message;
  EXPECT_NE(result.problems[0].message.find("1e400"), std::string::npos);
}

TEST(ParseErrors, MalformedJsonGivesLineAndColumn) {
  const ParseResult result = test::parse("{\n  \"width\": 5,\n  \"height\": ,\n}");
  ASSERT_EQ(result.problems.size(), 1u);
  EXPECT_EQ(result.problems[0].code, "malformed_json");
  EXPECT_NE(result.problems[0].message.find("(line 3, column 13)"), std::string::npos)
      << result.problems[0].message;
  for (const char* text : {"", "{", "{\"a\" 1}", "[1,]", "nul", "{\"a\":1}}"}) {
    const ParseResult r = test::parse(text);
    ASSERT_EQ(r.problems.size(), 1u) << text;
    EXPECT_EQ(r.problems[0].code, "malformed_json") << text;
    EXPECT_NE(r.problems[0].message.find("line 1"), std::string::npos) << r.problems[0].message;
  }
}

// A message must be valid UTF-8: dump() of a string that is not throws.
void expect_valid_utf8(const std::string& text) {
  EXPECT_NO_THROW((void)nlohmann::json(text).dump()) << text;
}

TEST(ParseErrors, InvalidUtf8InTextIsSanitizedInTheMessage) {
  const ParseResult result = test::parse("{\"shape\xff\xfe\": 1}");
  ASSERT_EQ(result.problems.size(), 1u);
  EXPECT_EQ(result.problems[0].code, "malformed_json");
  expect_valid_utf8(result.problems[0].message);
  EXPECT_NE(result.problems[0].message.find("UTF-8"), std::string::npos)
      << result.problems[0].message;
}

TEST(ParseErrors, InvalidUtf8InABuiltDocumentIsSanitized) {
  nlohmann::json document;
  document["bad\xc3"] = 1;
  document["format"] = "p\xffng";
  document["materials"]["m\xe2\x82"] = {{"shininess", 500}};
  const ParseResult result = parse_scene(document);
  ASSERT_EQ(result.problems.size(), 3u);
  for (const Problem& p : result.problems) {
    expect_valid_utf8(p.pointer);
    expect_valid_utf8(p.message);
  }
  EXPECT_EQ(result.problems[0].code, "unknown_field");
  EXPECT_EQ(result.problems[0].pointer, "/bad\xef\xbf\xbd");
  EXPECT_EQ(result.problems[1].code, "invalid_value");
  EXPECT_EQ(result.problems[2].pointer, "/materials/m\xef\xbf\xbd\xef\xbf\xbd/shininess");
}

TEST(ParseErrors, NonFiniteNumbersInABuiltDocumentAreRejected) {
  nlohmann::json document;
  document["background"] = std::nan("");
  document["lights"] = {{{"spotExponent", INFINITY}}};
  const ParseResult result = parse_scene(document);
  ASSERT_EQ(result.problems.size(), 2u);
  EXPECT_EQ(result.problems[0].code, "not_finite");
  EXPECT_EQ(result.problems[1].pointer, "/lights/0/spotExponent");
}

TEST(ParseErrors, LongAndDeepValuesAreEchoedBounded) {
  for (const std::size_t levels : {std::size_t{60}, std::size_t{100000}}) {  // under, past kMaxJsonDepth
    const std::string deep = std::string(levels, '[') + std::string(levels, ']');
    const ParseResult result = test::parse("{\"width\": " + deep + "}");
    ASSERT_EQ(result.problems.size(), 1u);
    EXPECT_EQ(result.problems[0].code, levels < kMaxJsonDepth ? "wrong_type" : "too_deep");
    EXPECT_LT(result.problems[0].message.size(), 200u);
  }
}

// Found by tests/renderer/render_fuzz_test.cpp: an EXR writes the background
// unclamped as 32-bit floats, so 1e300 would be infinite there; a PNG clamps it.
TEST(ParseErrors, ExrBackgroundBeyondFloatRangeIsOutOfRange) {
  const ParseResult r = parse_scene_text(R"({"format": "exr", "background": [0.1, 0.2, -1e300]})");
  ASSERT_EQ(r.problems.size(), 1u);
  EXPECT_EQ(r.problems[0].pointer, "/background");
  EXPECT_EQ(r.problems[0].code, "out_of_range");
  EXPECT_NE(r.problems[0].message.find("-1e+300"), std::string::npos) << r.problems[0].message;
  EXPECT_TRUE(parse_scene_text(R"({"format": "exr", "background": [0.1, 0.2, -3e38]})").ok());
  EXPECT_TRUE(parse_scene_text(R"({"format": "png", "background": 1e300})").ok());
}

// An eye at 1e300 is far, not degenerate: the parallel test and the view
// matrix take their lengths rescaled (|f|^2 overflowed, and "up parallel to
// the view" was reported for [0, 1, 0] against [0, 0, -1e300]).
TEST(ParseErrors, AFarEyeIsNotADegenerateView) {
  const ParseResult r = parse_scene_text(R"({"camera": {"eye": [0, 0, 1e300]}})");
  ASSERT_TRUE(r.ok()) << to_string(r.problems.front());
  const glm::dmat4 view = view_matrix(r.scene->camera);
  for (int c = 0; c < 4; ++c)
    for (int k = 0; k < 4; ++k) EXPECT_TRUE(std::isfinite(view[c][k])) << c << k;
  EXPECT_EQ(glm::dvec3(view[2]), glm::dvec3(0, 0, 1));  // looking down -z, as from (0, 0, 5)
  EXPECT_FALSE(parse_scene_text(R"({"camera": {"eye": [0, 1e300, 0]}})").ok());  // up parallel: still said
}

TEST(ParseErrors, ToStringNamesPointerCodeAndMessage) {
  EXPECT_EQ(to_string(Problem{"/lights/2/spotCutoff", "out_of_range", "expected x, got y"}),
            "/lights/2/spotCutoff: out_of_range: expected x, got y");
}

}  // namespace
}  // namespace glint
