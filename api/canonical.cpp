// The canonical form: every field of the model, defaults applied, written
// through the same tables the validator reads (api/schema.h), so that nothing
// the parser accepts can be left out. Colours are always 4 numbers, materials
// are inlined, objects carry only their shape kind's parameters (less those
// detail "auto" chooses), transform steps stay
// steps (scale always as 3 numbers). Keys come out sorted (nlohmann::json).
#include "api/canonical.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <span>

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
  if (shape.kind == ShapeKind::model) out["model"] = shape.model;  // custom: hand-written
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
  if (!scene.terms.empty()) out["terms"] = scene.terms;  // absent: every term (and the same ETag as before)
  return out;
}

namespace {

// canonical_text writes the bytes canonical_json(scene).dump() would, without
// the document: a scene of many small objects writes about 22 bytes per body
// byte (docs/RELIABILITY.md), and a DOM of them would cost far more in time
// and memory than the text. Numbers are nlohmann's (to_chars: shortest
// round trip, ".0" on integral doubles), keys sorted as its std::map sorts
// them; tests/api/canonical_test.cpp checks the two agree.
void put(std::string& out, bool value) { out += value ? "true" : "false"; }
void put(std::string& out, int value) { out += std::to_string(value); }
void put(std::string& out, std::uint32_t value) { out += std::to_string(value); }
void put(std::string& out, double value) {
  if (!std::isfinite(value)) {
    out += "null";
    return;
  }
  char buffer[64];
  const char* end = nlohmann::detail::to_chars(buffer, buffer + sizeof buffer, value == 0 ? 0.0 : value);
  out.append(buffer, static_cast<std::size_t>(end - buffer));
}
template <class E>
requires std::is_enum_v<E>
void put(std::string& out, E value) {  // enum names are plain identifiers: nothing to escape
  out += '"';
  out += enum_names<E>()[static_cast<std::size_t>(value)];
  out += '"';
}
template <class Range>
void put_array(std::string& out, const Range& values) {
  out += '[';
  bool first = true;
  for (const auto& x : values) {
    if (!first) out += ',';
    first = false;
    put(out, x);
  }
  out += ']';
}
void put(std::string& out, const glm::dvec3& v) { put_array(out, std::array{v.x, v.y, v.z}); }
void put(std::string& out, const glm::dvec4& v) { put_array(out, std::array{v.x, v.y, v.z, v.w}); }
void put(std::string& out, const std::array<int, 2>& v) { put_array(out, v); }
void put(std::string& out, const std::vector<double>& v) { put_array(out, v); }
void put(std::string& out, const std::vector<std::uint32_t>& v) { put_array(out, v); }

// One JSON object: members written in any order into a buffer, then sorted by key.
class ObjectText {
 public:
  template <class Write>
  void member(std::string_view key, Write&& write) {
    const std::size_t begin = text_.size();
    write(text_);
    members_.push_back({key, begin, text_.size()});
  }
  void erase(std::string_view key) {
    std::erase_if(members_, [&](const Member& m) { return m.key == key; });
  }
  template <class T>
  void fields(std::span<const Field<T>> fields, const T& object) {
    for (const Field<T>& field : fields) {
      if (field.spec.custom || parsing::omitted_from_canonical(field, object)) continue;
      std::visit(
          [&](auto pointer) {
            if constexpr (std::is_same_v<decltype(pointer), std::monostate>)
              member(field.spec.name, [](std::string& out) { out += "null"; });
            else
              member(field.spec.name, [&](std::string& out) { put(out, object.*pointer); });
          },
          field.member);
    }
  }
  void write(std::string& out) {
    std::sort(members_.begin(), members_.end(), [](const Member& a, const Member& b) { return a.key < b.key; });
    out += '{';
    for (std::size_t i = 0; i < members_.size(); ++i) {
      if (i > 0) out += ',';
      out += '"';
      out += members_[i].key;
      out += "\":";
      out.append(text_, members_[i].begin, members_[i].end - members_[i].begin);
    }
    out += '}';
  }

 private:
  struct Member {
    std::string_view key;
    std::size_t begin, end;
  };
  std::string text_;
  std::vector<Member> members_;
};

template <class T>
void put_fields(std::string& out, std::span<const Field<T>> fields, const T& object) {
  ObjectText text;
  text.fields(fields, object);
  text.write(out);
}

void put_object(std::string& out, const Scene& scene, const Object& object) {
  ObjectText text;
  text.fields(object_fields(), object);
  text.fields(shape_fields(object.shape.kind), object.shape);
  text.member("shape", [&](std::string& o) { put(o, object.shape.kind); });
  if (object.shape.kind == ShapeKind::mesh && object.shape.normals.empty()) text.erase("normals");
  if (object.shape.kind == ShapeKind::mesh && object.shape.indices.empty()) text.erase("indices");
  if (object.shape.kind == ShapeKind::model)  // the id: validated, so valid UTF-8
    text.member("model", [&](std::string& o) { o += nlohmann::json(object.shape.model).dump(); });
  if (is_automatic(scene, object))
    for (const std::string_view name : auto_parameters(object.shape.kind)) text.erase(name);
  text.member("transform", [&](std::string& o) {
    o += '[';
    for (std::size_t i = 0; i < object.transform.size(); ++i) {
      const TransformStep& step = object.transform[i];
      const TransformStepSpec& spec = transform_step_specs()[static_cast<std::size_t>(step.kind)];
      o += i > 0 ? ",{\"" : "{\"";
      o += spec.name;
      o += "\":";
      put_array(o, std::span<const double>(step.values.data(), static_cast<std::size_t>(spec.length)));
      o += '}';
    }
    o += ']';
  });
  text.member("material", [&](std::string& o) { put_fields(o, material_fields(), object.material); });
  text.member("backMaterial", [&](std::string& o) { put_fields(o, material_fields(), object.back_material); });
  text.write(out);
}

}  // namespace

std::string canonical_text(const Scene& scene) {
  std::string out;
  ObjectText text;
  text.fields(scene_fields(), scene);
  text.member("camera", [&](std::string& o) { put_fields(o, camera_fields(), scene.camera); });
  text.member("lightModel", [&](std::string& o) { put_fields(o, light_model_fields(), scene.light_model); });
  text.member("lights", [&](std::string& o) {
    o += '[';
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
      if (i > 0) o += ',';
      put_fields(o, light_fields(), scene.lights[i]);
    }
    o += ']';
  });
  text.member("materials", [](std::string& o) { o += "{}"; });
  // Absent when every term is drawn, so that scenes without it keep their text (and ETag).
  if (!scene.terms.empty())
    text.member("terms", [&](std::string& o) {
      o += '[';
      for (std::size_t i = 0; i < scene.terms.size(); ++i) {
        if (i > 0) o += ',';
        o += '"' + scene.terms[i] + '"';  // validated names: nothing to escape
      }
      o += ']';
    });
  text.member("objects", [&](std::string& o) {
    o += '[';
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      if (i > 0) o += ',';
      put_object(o, scene, scene.objects[i]);
    }
    o += ']';
  });
  text.write(out);
  return out;
}

}  // namespace glint
