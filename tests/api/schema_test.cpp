// The JSON Schema and the parameter table against the validator: every
// example scene validates under both; schema-expressible mistakes are
// rejected by both; every key the schema lists parses and every key the
// canonical form writes is in the schema; table defaults are the parser's.
#include "api/schema.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <set>

#include "api/canonical.h"
#include "api/presets.h"
#include "api_test_helpers.h"

namespace glint {
namespace {

using nlohmann::json;

// A small JSON Schema 2020-12 validator for the keywords scene_json_schema
// uses; an unknown keyword fails the test, so the schema cannot outgrow it.
class MiniValidator {
 public:
  explicit MiniValidator(const json& root) : root_(root) {}

  bool valid(const json& value) { return valid(value, root_); }

 private:
  bool valid(const json& value, const json& schema) {
    if (schema.is_boolean()) return schema.get<bool>();
    for (const auto& [keyword, argument] : schema.items())
      if (!check(keyword, argument, value, schema)) return false;
    return true;
  }

  static bool is_type(const json& value, const std::string& type) {
    if (type == "object") return value.is_object();
    if (type == "array") return value.is_array();
    if (type == "string") return value.is_string();
    if (type == "boolean") return value.is_boolean();
    if (type == "number") return value.is_number();
    if (type == "integer")
      return value.is_number() && std::floor(value.get<double>()) == value.get<double>();
    ADD_FAILURE() << "unknown type " << type;
    return false;
  }

  bool check(const std::string& keyword, const json& arg, const json& value, const json& schema) {
    static const std::set<std::string> kAnnotations = {
        "$schema", "$id", "title", "description", "default", "x-glName", "$defs"};
    if (kAnnotations.contains(keyword)) return true;
    if (keyword == "$ref")
      return valid(value, root_.at(json::json_pointer(arg.get<std::string>().substr(1))));
    if (keyword == "type") return is_type(value, arg.get<std::string>());
    if (keyword == "enum") return std::find(arg.begin(), arg.end(), value) != arg.end();
    if (keyword == "const") return value == arg;
    if (keyword == "oneOf" || keyword == "anyOf") {
      int passing = 0;
      for (const json& sub : arg) passing += valid(value, sub) ? 1 : 0;
      return keyword == "oneOf" ? passing == 1 : passing >= 1;
    }
    if (!value.is_number() && (keyword == "minimum" || keyword == "maximum" ||
                               keyword == "exclusiveMinimum" || keyword == "exclusiveMaximum"))
      return true;
    if (keyword == "minimum") return value.get<double>() >= arg.get<double>();
    if (keyword == "maximum") return value.get<double>() <= arg.get<double>();
    if (keyword == "exclusiveMinimum") return value.get<double>() > arg.get<double>();
    if (keyword == "exclusiveMaximum") return value.get<double>() < arg.get<double>();
    if (keyword == "minLength")  // counted in bytes: enough for the ASCII ids it bounds
      return !value.is_string() || value.get_ref<const std::string&>().size() >= arg.get<std::size_t>();
    if (value.is_array()) return check_array(keyword, arg, value, schema);
    if (value.is_object()) return check_object(keyword, arg, value, schema);
    if (kArrayKeywords.contains(keyword) || kObjectKeywords.contains(keyword)) return true;
    ADD_FAILURE() << "keyword the mini validator does not know: " << keyword;
    return false;
  }

  bool check_array(const std::string& keyword, const json& arg, const json& value,
                   const json& schema) {
    const std::size_t prefix = schema.contains("prefixItems") ? schema["prefixItems"].size() : 0;
    if (keyword == "minItems") return value.size() >= arg.get<std::size_t>();
    if (keyword == "maxItems") return value.size() <= arg.get<std::size_t>();
    if (keyword == "prefixItems") {
      for (std::size_t i = 0; i < std::min(prefix, value.size()); ++i)
        if (!valid(value[i], arg[i])) return false;
      return true;
    }
    if (keyword == "items") {
      for (std::size_t i = prefix; i < value.size(); ++i)
        if (!valid(value[i], arg)) return false;
      return true;
    }
    return kObjectKeywords.contains(keyword);
  }

  bool check_object(const std::string& keyword, const json& arg, const json& value,
                    const json& schema) {
    if (keyword == "required") {
      for (const json& name : arg)
        if (!value.contains(name.get<std::string>())) return false;
      return true;
    }
    if (keyword == "properties") {
      for (const auto& [name, sub] : arg.items())
        if (value.contains(name) && !valid(value[name], sub)) return false;
      return true;
    }
    if (keyword == "additionalProperties") {
      const json properties = schema.value("properties", json::object());
      for (const auto& [name, item] : value.items())
        if (!properties.contains(name) && !valid(item, arg)) return false;
      return true;
    }
    return kArrayKeywords.contains(keyword);
  }

  inline static const std::set<std::string> kArrayKeywords = {"items", "prefixItems", "minItems",
                                                              "maxItems"};
  inline static const std::set<std::string> kObjectKeywords = {"properties", "required",
                                                               "additionalProperties"};
  const json& root_;
};

const json& schema() {
  static const json kSchema = scene_json_schema();
  return kSchema;
}

bool schema_accepts(const json& document) { return MiniValidator(schema()).valid(document); }

TEST(Schema, IsDraft202012WithDefinitions) {
  EXPECT_EQ(schema()["$schema"], "https://json-schema.org/draft/2020-12/schema");
  EXPECT_EQ(schema()["type"], "object");
  EXPECT_EQ(schema()["additionalProperties"], false);
  for (const char* name :
       {"color", "camera", "lightModel", "light0", "light", "material", "object", "transformStep"})
    EXPECT_TRUE(schema()["$defs"].contains(name)) << name;
}

TEST(Schema, AcceptsEverySceneTheParserAccepts) {
  for (const std::string& text : test::example_scenes())
    EXPECT_TRUE(schema_accepts(json::parse(text))) << text;
  for (const auto& path : test::golden_scene_files())
    EXPECT_TRUE(schema_accepts(json::parse(test::read_text(path)))) << path;
  for (const PresetInfo& preset : list_presets())
    EXPECT_TRUE(schema_accepts(*preset_scene(preset.name))) << preset.name;
  for (const std::string& text : test::example_scenes())
    EXPECT_TRUE(schema_accepts(canonical_json(test::parse_ok(text)))) << text;
}

TEST(Schema, RejectsWhatTheParserRejects) {
  for (const char* text :
       {R"({"widht": 5})",
        R"({"width": 0})",
        R"({"width": 1.5})",
        R"({"samples": 3})",
        R"({"samples": 16})",
        R"({"format": "jpg"})",
        R"({"background": [1, 0]})",
        R"({"camera": {"fovy": 180}})",
        R"({"camera": {"eyes": [0, 0, 5]}})",
        R"({"lightModel": {"twoSide": 1}})",
        R"({"lights": [{"spotCutoff": 120}]})",
        R"({"lights": [{"position": [0, 0, 1]}]})",
        R"({"lights": [{"bogus": 1}]})",
        R"({"lights": [{},{},{},{},{},{},{},{},{}]})",
        R"({"materials": {"m": {"shininess": 200}}})",
        R"({"materials": {"m": {"x": 1}}})",
        R"({"objects": [{}]})",
        R"({"objects": [{"shape": "sphear"}]})",
        R"({"objects": [{"shape": "sphere", "height": 2}]})",
        R"({"objects": [{"shape": "sphere", "slices": 2}]})",
        R"({"objects": [{"shape": "torus", "innerRadius": 0}]})",
        R"({"objects": [{"shape": "mesh"}]})",
        R"({"objects": [{"shape": "mesh", "positions": [0, 0, 0, 1, 0, 0, 0, 1, 0],
                            "indices": [0, 1, -2]}]})",
        R"({"objects": [{"shape": "cube", "material": 3}]})",
        R"({"objects": [{"shape": "cube", "transform": [{"translate": [1, 2]}]}]})",
        R"({"objects": [{"shape": "cube", "transform": [{"translate": [1, 2, 3], "scale": 2}]}]})",
        R"({"objects": [{"shape": "cube", "transform": [{}]}]})"}) {
    EXPECT_FALSE(test::parse(text).ok()) << text;
    EXPECT_FALSE(schema_accepts(json::parse(text))) << text;
  }
}

// Every property of an object schema, with a valid value for it.
json example_value(const json& property) {
  if (property.contains("default")) return property["default"];
  if (property.contains("const")) return property["const"];
  if (property.contains("enum")) return property["enum"][0];
  if (property.value("$ref", "") == "#/$defs/color") return 0.5;
  if (property.value("type", "") == "array") return json::array();  // lights, objects, transform
  if (property.value("type", "") == "object" || property.contains("oneOf")) return json::object();
  ADD_FAILURE() << "no example for " << property.dump();
  return nullptr;
}

void expect_each_key_parses(const json& properties,
                            const std::function<json(const std::string&, const json&)>& wrap) {
  for (const auto& [name, property] : properties.items()) {
    if (property.contains("$ref") && property["$ref"] != "#/$defs/color") continue;  // nested
    const json document = wrap(name, example_value(property));
    const ParseResult result = parse_scene(document);
    EXPECT_TRUE(result.ok()) << document.dump() << ": "
                             << (result.ok() ? "" : to_string(result.problems[0]));
  }
}

TEST(Schema, EveryKeyItListsIsAcceptedByTheParser) {
  const json& defs = schema()["$defs"];
  // Documents built by assignment: nested brace initialisers of nlohmann
  // 3.11.2 leak an array under clang 14 (LeakSanitizer, asan preset).
  expect_each_key_parses(schema()["properties"], [](auto& k, auto& v) {
    json document = json::object();
    document[k] = v;
    return document;
  });
  expect_each_key_parses(defs["camera"]["properties"], [](auto& k, auto& v) {
    json document = json::object();
    document["camera"][k] = v;
    return document;
  });
  expect_each_key_parses(defs["lightModel"]["properties"], [](auto& k, auto& v) {
    json document = json::object();
    document["lightModel"][k] = v;
    return document;
  });
  expect_each_key_parses(defs["light"]["properties"], [](auto& k, auto& v) {
    json light = json::object();
    light[k] = v;
    json document = json::object();
    document["lights"].push_back(light);
    return document;
  });
  expect_each_key_parses(defs["material"]["properties"], [](auto& k, auto& v) {
    json document = json::object();
    document["materials"]["m"][k] = v;
    return document;
  });
  for (const json& branch : defs["object"]["oneOf"]) {
    const json shape = branch["properties"]["shape"]["const"];
    if (shape == "model") continue;  // needs a model catalog: tests/api/model_shape_test.cpp
    const json positions = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    expect_each_key_parses(branch["properties"], [&](auto& k, auto& v) {
      json object = json::object();
      object["shape"] = shape;
      object[k] = v;
      if (shape == "mesh") object["positions"] = positions;
      if (k == "normals") object["normals"] = positions;
      if (k == "indices") object["indices"] = json::array({0, 1, 2});
      json document = json::object();
      document["objects"].push_back(object);
      return document;
    });
  }
}

// Every key of an object in the canonical form must be one the schema lists.
void expect_keys_listed(const json& object, const json& schema_object, const std::string& where) {
  for (const auto& [key, value] : object.items())
    EXPECT_TRUE(schema_object["properties"].contains(key)) << where << "/" << key;
  EXPECT_EQ(schema_object["additionalProperties"], false) << where;
}

TEST(Schema, EveryKeyTheParserAcceptsIsListed) {
  const json& defs = schema()["$defs"];
  for (const std::string& text : test::example_scenes()) {
    const json c = canonical_json(test::parse_ok(text));
    expect_keys_listed(c, schema(), "");
    expect_keys_listed(c["camera"], defs["camera"], "/camera");
    expect_keys_listed(c["lightModel"], defs["lightModel"], "/lightModel");
    for (const json& light : c["lights"]) expect_keys_listed(light, defs["light"], "/lights");
    for (const json& object : c["objects"]) {
      expect_keys_listed(object["material"], defs["material"], "/objects/material");
      bool branch_found = false;
      for (const json& branch : defs["object"]["oneOf"])
        if (branch["properties"]["shape"]["const"] == object["shape"]) {
          expect_keys_listed(object, branch, "/objects " + object["shape"].dump());
          branch_found = true;
        }
      EXPECT_TRUE(branch_found) << object["shape"];
    }
  }
  // The shorthands are listed though the canonical form never writes them.
  EXPECT_TRUE(defs["light"]["properties"].contains("color"));
  EXPECT_TRUE(defs["material"]["properties"].contains("color"));
}

TEST(Schema, LimitsShapeTheSchema) {
  Limits limits;
  limits.max_width = 1000;
  limits.max_samples = 4;
  const json s = scene_json_schema(limits);
  EXPECT_EQ(s["properties"]["width"]["maximum"], 1000);
  EXPECT_EQ(s["properties"]["samples"]["enum"], json({1, 2, 4}));
  EXPECT_EQ(s["$defs"]["light0"]["properties"]["diffuse"]["default"], json({1.0, 1.0, 1.0, 1.0}));
  EXPECT_EQ(s["$defs"]["light"]["properties"]["diffuse"]["default"], json({0.0, 0.0, 0.0, 1.0}));
}

const json* row(const json& table, const std::string& pointer, const char* shape = nullptr) {
  for (const json& r : table)
    if (r["pointer"] == pointer && (shape == nullptr || r.value("shapeType", "") == shape))
      return &r;
  return nullptr;
}

TEST(ParameterTable, DescribesEachParameterWithItsGlName) {
  const json table = parameter_table();
  const json* cutoff = row(table, "/lights/*/spotCutoff");
  ASSERT_NE(cutoff, nullptr);
  EXPECT_EQ((*cutoff)["glName"], "GL_SPOT_CUTOFF");
  EXPECT_EQ((*cutoff)["min"], 0);
  EXPECT_EQ((*cutoff)["max"], 90);
  EXPECT_EQ((*cutoff)["alsoAllowed"], json({180}));
  EXPECT_EQ((*cutoff)["default"], 180.0);
  EXPECT_FALSE((*cutoff)["description"].get<std::string>().empty());
  const json* diffuse = row(table, "/lights/*/diffuse");
  ASSERT_NE(diffuse, nullptr);
  EXPECT_EQ((*diffuse)["default"], json({1.0, 1.0, 1.0, 1.0}));
  EXPECT_EQ((*diffuse)["defaultOthers"], json({0.0, 0.0, 0.0, 1.0}));
  EXPECT_FALSE(row(table, "/lights/*/ambient")->contains("defaultOthers"));
  EXPECT_EQ((*row(table, "/objects/*/stacks", "cone"))["default"], 8);
  EXPECT_EQ((*row(table, "/objects/*/stacks", "sphere"))["min"], 2);
  EXPECT_EQ((*row(table, "/objects/*/innerRadius", "torus"))["default"], 0.25);
  EXPECT_EQ((*row(table, "/objects/*/innerRadius", "disk"))["exclusiveMin"], false);
  EXPECT_EQ((*row(table, "/camera/fovy"))["exclusiveMax"], true);
  EXPECT_NE(row(table, "/objects/*/transform/*/rotate"), nullptr);
  EXPECT_EQ(row(table, "/lights/*/bogus"), nullptr);
}

// Each default in the table is what the parser fills in: the canonical form
// of a scene that names the parameter's object and nothing else.
TEST(ParameterTable, DefaultsAreTheParsersDefaults) {
  const json lights = canonical_json(test::parse_ok(R"({"lights": [{}, {}]})"));
  int checked = 0;
  for (const json& r : parameter_table()) {
    if (!r.contains("default")) continue;
    if (r.value("shapeType", "") == "model") continue;  // needs a catalog: model_shape_test checks fit's default
    std::string pointer = r["pointer"];
    json canonical = lights;
    if (r.contains("shapeType")) {
      canonical =
          canonical_json(test::parse_ok(json{{"objects", {{{"shape", r["shapeType"]}}}}}.dump()));
    } else if (pointer.starts_with("/materials/")) {
      pointer = "/objects/0/material/" + pointer.substr(std::string("/materials/*/").size());
      canonical = canonical_json(test::parse_ok(R"({"objects": [{"shape": "cube"}]})"));
    } else if (pointer.starts_with("/objects/")) {
      canonical = canonical_json(test::parse_ok(R"({"objects": [{"shape": "cube"}]})"));
    }
    const auto replace_star = [&](const std::string& index) {
      std::string p = pointer;
      for (std::size_t at; (at = p.find('*')) != std::string::npos;) p.replace(at, 1, index);
      return p;
    };
    // Fields added after version 1 are left out of the canonical form at
    // their defaults (FieldSpec::canonical_omits_default): absent there.
    const json::json_pointer at(replace_star("0"));
    if (!canonical.contains(at)) {
      const std::string name = pointer.substr(pointer.rfind('/') + 1);
      bool omitted = false;
      for (const auto& f : scene_fields()) omitted |= f.spec.name == name && f.spec.canonical_omits_default;
      for (const auto& f : object_fields()) omitted |= f.spec.name == name && f.spec.canonical_omits_default;
      EXPECT_TRUE(omitted) << pointer << " is missing from the canonical form";
      ++checked;
      continue;
    }
    EXPECT_EQ(canonical.at(at), r["default"]) << pointer;
    if (r.contains("defaultOthers")) {
      EXPECT_EQ(canonical.at(json::json_pointer(replace_star("1"))), r["defaultOthers"]) << pointer;
    }
    ++checked;
  }
  EXPECT_GT(checked, 60);
}

}  // namespace
}  // namespace glint
