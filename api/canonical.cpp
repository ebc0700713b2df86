// The canonical form: every field of the model, defaults applied, written
// through the same tables the validator reads (api/schema.h), so that nothing
// the parser accepts can be left out. Colours are always 4 numbers, materials
// are inlined, objects carry only their shape kind's parameters (less those
// detail "auto" chooses), transform steps stay
// steps (scale always as 3 numbers). Keys come out sorted (nlohmann::json).
#include "api/canonical.h"

#include "api/detail.h"
#include "api/parse_internal.h"
#include "api/schema.h"

namespace glint {
namespace parsing {

nlohmann::json value_json(bool value) { return value; }
nlohmann::json value_json(int value) { return value; }
nlohmann::json value_json(double value) { return value == 0 ? 0.0 : value; }
nlohmann::json value_json(const glm::dvec3& v) {
  return {value_json(v.x), value_json(v.y), value_json(v.z)};
}
nlohmann::json value_json(const glm::dvec4& v) {
  return {value_json(v.x), value_json(v.y), value_json(v.z), value_json(v.w)};
}
nlohmann::json value_json(const std::array<int, 2>& value) { return {value[0], value[1]}; }
nlohmann::json value_json(const std::vector<double>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : values) out.push_back(value_json(x));
  return out;
}
nlohmann::json value_json(const std::vector<std::uint32_t>& values) {
  return nlohmann::json(values);
}

}  // namespace parsing

namespace {

using nlohmann::json;

// The shape's kind under "shape" and its kind's parameters beside it.
void add_shape(json& out, const Shape& shape) {
  out.update(parsing::fields_json(shape_fields(shape.kind), shape));
  out["shape"] = parsing::value_json(shape.kind);
  // A mesh without normals or indices has none in the model; [] would not
  // parse back (and does not mean "absent").
  if (shape.kind == ShapeKind::mesh && shape.normals.empty()) out.erase("normals");
  if (shape.kind == ShapeKind::mesh && shape.indices.empty()) out.erase("indices");
}

json step_json(const TransformStep& step) {
  const TransformStepSpec& spec = transform_step_specs()[static_cast<std::size_t>(step.kind)];
  json values = json::array();
  for (int i = 0; i < spec.length; ++i) values.push_back(parsing::value_json(step.values[i]));
  return {{std::string(spec.name), values}};
}

json object_json(const Scene& scene, const Object& object) {
  json out = parsing::fields_json(object_fields(), object);
  add_shape(out, object.shape);
  // Under detail "auto" what auto chooses is not part of the scene: left out,
  // so that the text parses back (an object's own auto may not give them) and
  // counts that change nothing give the same text, hence the same ETag.
  if (is_automatic(scene, object))
    for (const std::string_view name : auto_parameters(object.shape.kind))
      out.erase(std::string(name));
  out["transform"] = json::array();
  for (const TransformStep& step : object.transform) out["transform"].push_back(step_json(step));
  out["material"] = parsing::fields_json(material_fields(), object.material);
  out["backMaterial"] = parsing::fields_json(material_fields(), object.back_material);
  return out;
}

}  // namespace

json canonical_json(const Scene& scene) {
  json out = parsing::fields_json(scene_fields(), scene);
  out["camera"] = parsing::fields_json(camera_fields(), scene.camera);
  out["lightModel"] = parsing::fields_json(light_model_fields(), scene.light_model);
  out["lights"] = json::array();
  for (const Light& light : scene.lights)
    out["lights"].push_back(parsing::fields_json(light_fields(), light));
  out["materials"] = json::object();
  out["objects"] = json::array();
  for (const Object& object : scene.objects) out["objects"].push_back(object_json(scene, object));
  return out;
}

std::string canonical_text(const Scene& scene) { return canonical_json(scene).dump(); }

}  // namespace glint
