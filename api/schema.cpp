// The JSON Schema (2020-12) and the web page's parameter table, both
// generated from the validator's tables (api/parse_tables.cpp) and the
// model's defaults, so neither can drift from what parse_scene accepts.
// Rules that a schema cannot state (near < far, invertible matrices, a
// non-parallel up, indices below the vertex count) are in the descriptions.
#include "api/schema.h"

#include <cmath>
#include <functional>

#include "api/classic_materials.h"
#include "api/parse_internal.h"

namespace glint {
namespace {

using nlohmann::json;

constexpr const char* kRef = "$ref";

json ref(std::string_view name) { return {{kRef, "#/$defs/" + std::string(name)}}; }

json numbers(int length, const char* item_type = "number") {
  return {{"type", "array"},
          {"items", {{"type", item_type}}},
          {"minItems", length},
          {"maxItems", length}};
}

void add_bounds(json& schema, const FieldSpec& spec, const Limits& limits) {
  const double max = field_max(spec, limits);
  if (std::isfinite(spec.min))
    schema[spec.min_exclusive ? "exclusiveMinimum" : "minimum"] = spec.min;
  if (std::isfinite(max)) schema[spec.max_exclusive ? "exclusiveMaximum" : "maximum"] = max;
}

json powers_of_two(double max) {
  json values = json::array();
  for (long long n = 1; n <= max; n *= 2) values.push_back(n);
  return values;
}

json value_schema(const FieldSpec& spec, const Limits& limits) {
  json schema;
  switch (spec.type) {
    case ValueType::boolean:
      return {{"type", "boolean"}};
    case ValueType::string:
      return {{"type", "string"}, {"enum", spec.enum_values}};
    case ValueType::color:
      return ref("color");
    case ValueType::vec3:
      return numbers(3);
    case ValueType::vec4:
      return numbers(4);
    case ValueType::number_array:
      return {{"type", "array"}, {"items", {{"type", "number"}}}};
    case ValueType::index_array:
      return {{"type", "array"},
              {"items", {{"type", "integer"}, {"minimum", 0}, {"maximum", kMaxIndex}}}};
    case ValueType::int_pair:
      schema = numbers(2, "integer");
      add_bounds(schema["items"], spec, limits);
      return schema;
    default:
      break;
  }
  schema["type"] = spec.type == ValueType::integer ? "integer" : "number";
  add_bounds(schema, spec, limits);
  if (spec.power_of_two) schema["enum"] = powers_of_two(field_max(spec, limits));
  if (spec.or_180) return {{"anyOf", {schema, {{"const", 180}}}}};
  return schema;
}

// Mesh arrays have no default value: absent means "none" (required, or computed).
bool has_default(const FieldSpec& spec) {
  return !spec.custom && spec.type != ValueType::number_array &&
         spec.type != ValueType::index_array;
}

void annotate(json& schema, const FieldSpec& spec) {
  if (!spec.description.empty()) schema["description"] = spec.description;
  if (!spec.gl_name.empty()) schema["x-glName"] = spec.gl_name;
}

// custom(spec) gives the schema of a hand-parsed field.
template <class T>
json object_schema(std::span<const Field<T>> fields, const T& defaults, const Limits& limits,
                   const std::function<json(const FieldSpec&)>& custom) {
  json properties = json::object();
  for (const Field<T>& field : fields) {
    json schema = field.spec.custom ? custom(field.spec) : value_schema(field.spec, limits);
    if (has_default(field.spec)) schema["default"] = parsing::member_json(field, defaults);
    annotate(schema, field.spec);
    properties[std::string(field.spec.name)] = schema;
  }
  return {{"type", "object"}, {"additionalProperties", false}, {"properties", properties}};
}

json color_only(const FieldSpec&) { return ref("color"); }

// A shape's custom parameters: the model id, or a colour.
json shape_custom(const FieldSpec& spec) {
  if (spec.name == "model") return {{"type", "string"}, {"minLength", 1}};
  return ref("color");
}

json material_ref() {
  return {{"oneOf",
           {ref("material"),
            {{"type", "string"},
             {"description",
              "a name in /materials, or else of a classic material (#/$defs/classicMaterial)"}}}}};
}

// The classic table (api/classic_materials.h): its names as an enum, their
// values under x-materials, for clients (the page's picker) to show.
json classic_material_schema() {
  json names = json::array(), values = json::object();
  for (const ClassicMaterial& entry : classic_materials()) {
    names.push_back(entry.name);
    values[std::string(entry.name)] = parsing::fields_json(material_fields(), entry.material);
  }
  return {{"type", "string"},
          {"enum", names},
          {"description",
           "a classic OpenGL material by name, usable where /materials does not define it "
           "(SGI's teapots.c, and the SIGGRAPH '99 advanced OpenGL notes' table 7; "
           "docs/SCENE.md)"},
          {"x-materials", values}};
}

json step_schema() {
  json one_of = json::array();
  for (const TransformStepSpec& spec : transform_step_specs()) {
    json value = numbers(spec.length);
    if (spec.kind == TransformStep::Kind::scale) value = {{"oneOf", {{{"type", "number"}}, value}}};
    value["description"] = spec.description;
    value["x-glName"] = spec.gl_name;
    const std::string name(spec.name);
    one_of.push_back({{"type", "object"},
                      {"additionalProperties", false},
                      {"required", {name}},
                      {"properties", {{name, value}}}});
  }
  return {{"oneOf", one_of}};
}

json object_custom(const FieldSpec& spec) {
  if (spec.name == "shape") return {{"type", "string"}, {"enum", spec.enum_values}};
  if (spec.name == "transform") return {{"type", "array"}, {"items", ref("transformStep")}};
  return material_ref();
}

// One closed branch per shape kind: the common fields, "shape" fixed to the
// kind, and the kind's parameters.
json object_schema_of(const ShapeSpec& spec, const Limits& limits, const json& common) {
  const std::string name = parsing::value_json(spec.kind).get<std::string>();
  json schema = common;
  const json parameters = object_schema<Shape>(shape_fields(spec.kind), default_shape(spec.kind),
                                               limits, shape_custom)["properties"];
  schema["properties"].update(parameters);
  schema["properties"]["shape"]["const"] = name;
  schema["properties"]["shape"].erase("enum");
  schema["required"] = spec.kind == ShapeKind::mesh    ? json{"shape", "positions"}
                       : spec.kind == ShapeKind::model ? json{"shape", "model"}
                                                       : json{"shape"};
  schema["description"] = "a " + name + ", like " + std::string(spec.like);
  return schema;
}

json objects_schema(const Limits& limits) {
  const json common = object_schema<Object>(object_fields(), Object{}, limits, object_custom);
  json one_of = json::array();
  for (const ShapeSpec& spec : shape_specs())
    one_of.push_back(object_schema_of(spec, limits, common));
  return {{"oneOf", one_of}};
}

json scene_custom(const FieldSpec& spec) {
  if (spec.name == "lights")
    return {{"type", "array"},
            {"maxItems", kMaxLights},
            {"prefixItems", {ref("light0")}},
            {"items", ref("light")}};
  if (spec.name == "materials")
    return {{"type", "object"}, {"additionalProperties", ref("material")}};
  if (spec.name == "objects") return {{"type", "array"}, {"items", ref("object")}};
  if (spec.name == "terms")
    return {{"type", "array"},
            {"minItems", 1},
            {"uniqueItems", true},
            {"default", {"emission", "globalAmbient", "ambient", "diffuse", "specular"}},
            {"items",
             {{"type", "string"},
              {"pattern", "^(emission|globalAmbient|ambient|diffuse|specular|light:(0|[1-9][0-9]*))$"}}}};
  return ref(spec.name);  // camera, lightModel
}

json definitions(const Limits& limits) {
  json defs;
  defs["color"] = {{"oneOf", {{{"type", "number"}}, numbers(3), numbers(4)}},
                   {"description", "[r,g,b] (alpha 1), [r,g,b,a], or a gray g: [g,g,g,1]"}};
  defs["camera"] = object_schema<Camera>(camera_fields(), Camera{}, limits, color_only);
  defs["lightModel"] =
      object_schema<LightModel>(light_model_fields(), LightModel{}, limits, color_only);
  defs["light0"] = object_schema<Light>(light_fields(), default_light(0), limits, color_only);
  defs["light"] = object_schema<Light>(light_fields(), default_light(1), limits, color_only);
  defs["material"] = object_schema<Material>(material_fields(), Material{}, limits, color_only);
  defs["classicMaterial"] = classic_material_schema();
  defs["object"] = objects_schema(limits);
  defs["transformStep"] = step_schema();
  return defs;
}

// The parameter table's rows.
class TableWriter {
 public:
  explicit TableWriter(const Limits& limits) : limits_(limits) {}

  template <class T>
  void add(const std::string& prefix, std::span<const Field<T>> fields, const T& defaults,
           const T* others = nullptr, const char* shape_type = nullptr) {
    for (const Field<T>& field : fields) {
      const FieldSpec& spec = field.spec;
      if (spec.custom && spec.type != ValueType::color && spec.name != "shape" && spec.name != "model")
        continue;
      json row = row_for(prefix + std::string(spec.name), spec);
      if (has_default(spec)) row["default"] = parsing::member_json(field, defaults);
      if (others != nullptr && has_default(spec) &&
          parsing::member_json(field, *others) != row["default"])
        row["defaultOthers"] = parsing::member_json(field, *others);
      if (shape_type != nullptr) row["shapeType"] = shape_type;
      rows_.push_back(row);
    }
  }

  void add_steps() {
    for (const TransformStepSpec& spec : transform_step_specs())
      rows_.push_back(
          {{"pointer", "/objects/*/transform/*/" + std::string(spec.name)},
           {"glName", spec.gl_name},
           {"type", spec.kind == TransformStep::Kind::scale ? "number or vec3" : "array"},
           {"length", spec.length},
           {"description", spec.description}});
  }

  json rows() const { return rows_; }

 private:
  json row_for(const std::string& pointer, const FieldSpec& spec) const {
    json row = {{"pointer", pointer}, {"type", type_name(spec.type)}};
    if (!spec.gl_name.empty()) row["glName"] = spec.gl_name;
    const double max = field_max(spec, limits_);
    if (std::isfinite(spec.min)) row["min"] = spec.min, row["exclusiveMin"] = spec.min_exclusive;
    if (std::isfinite(max)) row["max"] = max, row["exclusiveMax"] = spec.max_exclusive;
    if (spec.or_180) row["alsoAllowed"] = {180};
    if (!spec.enum_values.empty()) row["enum"] = spec.enum_values;
    if (spec.power_of_two) row["enum"] = powers_of_two(max);
    row["description"] = spec.description;
    return row;
  }

  static const char* type_name(ValueType type) {
    constexpr const char* kNames[] = {"boolean", "integer", "number",       "string",  "color",
                                      "vec3",    "vec4",    "integer pair", "numbers", "indices",
                                      "object",  "array",   "map"};
    return kNames[static_cast<std::size_t>(type)];
  }

  const Limits& limits_;
  json rows_ = json::array();
};

}  // namespace

json scene_json_schema(const Limits& limits) {
  json schema = object_schema<Scene>(scene_fields(), default_scene(limits), limits, scene_custom);
  schema["$schema"] = "https://json-schema.org/draft/2020-12/schema";
  schema["$id"] = "urn:glint:scene:v1";
  schema["title"] = "glint scene, version 1";
  schema["description"] =
      "A lit scene for glint's OpenGL 2.1 fixed-function renderer (docs/SCENE.md). Every "
      "field is optional and takes GL's default; unknown fields are errors.";
  schema["$defs"] = definitions(limits);
  return schema;
}

json parameter_table(const Limits& limits) {
  TableWriter table(limits);
  const Light light0 = default_light(0), light1 = default_light(1);
  table.add<Scene>("/", scene_fields(), default_scene(limits));
  table.add<Camera>("/camera/", camera_fields(), Camera{});
  table.add<LightModel>("/lightModel/", light_model_fields(), LightModel{});
  table.add<Light>("/lights/*/", light_fields(), light0, &light1);
  for (const char* prefix : {"/materials/*/", "/objects/*/material/", "/objects/*/backMaterial/"})
    table.add<Material>(prefix, material_fields(), Material{});
  table.add<Object>("/objects/*/", object_fields(), Object{});
  for (const ShapeSpec& spec : shape_specs()) {
    const std::string name = parsing::value_json(spec.kind).get<std::string>();
    table.add<Shape>("/objects/*/", shape_fields(spec.kind), default_shape(spec.kind), nullptr,
                     name.c_str());
  }
  table.add_steps();
  return table.rows();
}

}  // namespace glint
